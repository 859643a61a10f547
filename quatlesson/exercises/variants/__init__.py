"""Variants: a problem's numbers made from a seed, so each student gets their own.

See :mod:`quatlesson.exercises.variants.seeds` for the seed rule. Importing this package
registers the generators of the problem set (``ps-...``) and of the lesson notebooks'
exercises (``lessons``); each has a judge in ``problem_set_judges`` or ``lesson_judges``,
which :func:`~quatlesson.exercises.variants.judging.check_variant` uses.

Examples
--------
>>> from quatlesson.exercises.variants import variant_of
>>> variant_of("ps-complex-2d", None).numbers  # the teacher's fixed variant
{'point': (3, 1), 'degrees': 120}
"""

# isort: off
from quatlesson.exercises.variants import problem_set  # noqa: F401  (registers generators)
from quatlesson.exercises.variants import lessons  # noqa: F401  (those of notebooks 01-05)

# isort: on
from quatlesson.exercises.variants.seeds import (
    FIXED_SEED,
    Generator,
    Variant,
    generators,
    has_variants,
    seed_of,
    student_key,
    variant_from_seed,
    variant_of,
)

__all__ = [
    "FIXED_SEED",
    "Generator",
    "Variant",
    "generators",
    "has_variants",
    "seed_of",
    "student_key",
    "variant_from_seed",
    "variant_of",
]
