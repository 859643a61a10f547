"""Judging an answer against a variant: the registry of variant judges and ``check_variant``.

A variant judge knows, from a variant's numbers, the right answer, the answers the named
mistakes give, and the worked solution (code that computes ``answer`` from ``numbers``).
This module and the judges are an answer key: they stay with the teacher and the grader.
"""

from __future__ import annotations

import cmath
import functools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from quatlesson.alternatives import from_euler
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import judged
from quatlesson.exercises.variants.seeds import Numbers, Variant, point_text
from quatlesson.quaternion import Quaternion, slerp


@dataclass(frozen=True)
class VariantJudge:
    """How to judge the variants of one exercise.

    ``judge(answer, numbers)`` gives the verdict; ``right(numbers)`` is an answer it calls
    correct; ``slips(numbers)`` are ``(answer, mistake's name)`` pairs, the answer each
    named mistake gives; ``solution`` is code that computes ``answer`` from ``numbers``
    by the course's method.
    """

    exercise_id: str
    judge: Callable[[object, Numbers], Feedback]
    right: Callable[[Numbers], object]
    slips: Callable[[Numbers], list[tuple[object, str]]]
    solution: str


_JUDGES: dict[str, VariantJudge] = {}


def per_variant(compute: Callable[[Numbers], object]) -> Callable[[Numbers], object]:
    """Remember what ``compute(numbers)`` gave for the last few hundred variants, so that
    judging answer after answer to one variant builds its mistakes once.

    Examples
    --------
    >>> @per_variant
    ... def doubled(numbers):
    ...     return [2 * numbers["n"]]
    >>> doubled({"n": 3}), doubled({"n": 3}) is doubled({"n": 3})
    ((6,), True)
    """

    @functools.lru_cache(maxsize=512)
    def cached(key: tuple) -> object:
        made = compute(dict(key))
        return tuple(made) if isinstance(made, list) else made

    @functools.wraps(compute)
    def remembered(numbers: Numbers) -> object:
        return cached(tuple((name, _hashable(value)) for name, value in numbers.items()))

    return remembered


def _hashable(value: object) -> object:
    """Lists (as JSON gives them back) made tuples, all the way down."""
    if isinstance(value, (list, tuple)):
        return tuple(_hashable(item) for item in value)
    return value


def register_judge(made: VariantJudge) -> VariantJudge:
    """Add a variant judge (once per exercise id); returns it."""
    if made.exercise_id in _JUDGES:
        raise ValueError(f"exercise {made.exercise_id!r} has a variant judge already")
    _JUDGES[made.exercise_id] = made
    return made


def variant_judges() -> dict[str, VariantJudge]:
    """Every variant judge, by exercise id.

    Examples
    --------
    >>> "ps-inverse" in variant_judges()
    True
    """
    _load_judges()
    return dict(_JUDGES)


def _load_judges() -> None:
    """Import the modules of judges (they register themselves); not at import time, since
    they import this module."""
    import quatlesson.exercises.variants.lesson_judges  # noqa: F401
    import quatlesson.exercises.variants.problem_set_judges  # noqa: F401


def check_variant(exercise_id: str, answer: object, variant: Variant) -> Feedback:
    """Judge ``answer`` to ``exercise_id`` against ``variant``'s numbers. Never raises.

    Examples
    --------
    >>> from quatlesson.exercises.variants import variant_from_seed
    >>> variant = variant_from_seed("ps-inverse", 1)
    >>> check_variant("ps-inverse", (0.04, -0.08, 0.08, 0.16), variant).correct
    True
    >>> check_variant("ps-inverse", ..., variant).answered
    False
    """
    _load_judges()
    found = _JUDGES.get(exercise_id) if isinstance(exercise_id, str) else None
    if found is None or getattr(variant, "exercise_id", None) != exercise_id:
        return Feedback(False, f"There is no variant of {exercise_id!r} to judge this against.")
    return judged(
        exercise_id, lambda given: found.judge(given, variant.numbers), answer, variant.text
    )


#: What a worked solution's code may use, as notebook 09's first cell imports it.
SOLUTION_NAMES = {
    "cmath": cmath,
    "math": math,
    "np": np,
    "Quaternion": Quaternion,
    "slerp": slerp,
    "from_euler": from_euler,
}


def solution_code(variant: Variant) -> str:
    """The worked solution of ``variant``: its numbers, then the code that computes
    ``answer`` from them.

    Examples
    --------
    >>> from quatlesson.exercises.variants import variant_from_seed
    >>> print(solution_code(variant_from_seed("ps-inverse", 1)))
    numbers = {'q': (1, 2, -2, -4)}
    q = Quaternion(*numbers["q"])
    answer = q.conjugate() / q.norm_squared()
    """
    code = variant_judges()[variant.exercise_id].solution.strip()
    return f"numbers = {dict(variant.numbers)!r}\n{code}"


def solve(variant: Variant) -> object:
    """The answer the worked solution computes for ``variant`` (running its code).

    Examples
    --------
    >>> from quatlesson.exercises.variants import variant_from_seed
    >>> print(solve(variant_from_seed("ps-inverse", 1)))
    1/25 - (2/25)i + (2/25)j + (4/25)k
    """
    names = {**SOLUTION_NAMES, "numbers": dict(variant.numbers)}
    exec(_compiled(variant_judges()[variant.exercise_id].solution), names)  # noqa: S102 (our own code)
    return names["answer"]


@functools.lru_cache(maxsize=64)
def _compiled(code: str) -> object:
    return compile(code, "<worked solution>", "exec")


def solution_text(variant: Variant) -> str:
    """The worked solution of the variant in front of a learner, as ``solution(id)`` shows
    it: the task with its numbers, the code, and what to do with it.

    Examples
    --------
    >>> from quatlesson.exercises.variants import variant_from_seed
    >>> print(solution_text(variant_from_seed("ps-inverse", 1)))  # doctest: +ELLIPSIS
    Worked solution of your variant of 'ps-inverse'. q = 1 + 2i - 2j - 4k. ...
    <BLANKLINE>
    numbers = {'q': (1, 2, -2, -4)}
    ...
    """
    return (
        f"Worked solution of your variant of {variant.exercise_id!r}. {variant.text}\n\n"
        f"{solution_code(variant)}\n\n"
        "Put this in the exercise cell and run it: check judges your variant."
    )


def numbers_text(numbers: Numbers) -> str:
    """A variant's numbers in one line, as a grade report shows them beside a verdict.

    Examples
    --------
    >>> numbers_text({"q": (1, 2, 2, 4), "t": 1 / 3})
    'q = (1, 2, 2, 4); t = 1/3'
    >>> numbers_text({"axes": ((1, 0, 0), (0, 1, 0)), "degrees": (90, -90)})
    'axes = (1, 0, 0), (0, 1, 0); degrees = (90, -90)'
    """
    parts = []
    for name, value in numbers.items():
        if isinstance(value, (tuple, list)) and value and isinstance(value[0], (tuple, list)):
            shown = ", ".join(point_text(item) for item in value)
        elif isinstance(value, (tuple, list)):
            shown = point_text(value)
        else:
            shown = point_text([value])[1:-1]
        parts.append(f"{name} = {shown}")
    return "; ".join(parts)
