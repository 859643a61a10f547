"""The seed rule, a variant's numbers and text, and the registry of generators.

The seed rule (no secret in it, so anyone can work out anyone's variant; copying is caught
by comparing answers with other students' variants, see ``copying``):

- no student (``student = None``, the teacher's edition): seed 0, the fixed variant whose
  numbers are the ones the notebook has always printed;
- a student: their name or id is tidied (spaces at either end dropped, runs of spaces made
  one, letters made lower case, so ``" Alice  Smith"`` is ``"alice smith"``), then
  ``seed = int.from_bytes(sha256(f"{student}:{exercise_id}")[:8], "big")`` (1 should that
  ever be 0), so each exercise of a student has its own seed;
- a generator turns a seed other than 0 into numbers with ``random.Random(seed)``, drawing
  from short lists of numbers that can be worked by hand.
"""

from __future__ import annotations

import hashlib
import random
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction

from quatlesson.quaternion import Quaternion

#: The numbers of one variant: a name for each, plain Python numbers and tuples of them.
Numbers = Mapping[str, object]

#: The seed of the teacher's fixed variant (the notebook's own numbers).
FIXED_SEED = 0


def student_key(student: object) -> str:
    """The tidied name or id that the seed is made from.

    Examples
    --------
    >>> student_key("  Alice   Smith ")
    'alice smith'
    """
    return " ".join(str(student).split()).casefold()


def seed_of(student: object, exercise_id: str) -> int:
    """The seed of ``student``'s variant of ``exercise_id`` (see the module's seed rule).

    Examples
    --------
    >>> seed_of(None, "ps-inverse")
    0
    >>> seed_of("alice", "ps-inverse") == seed_of(" Alice", "ps-inverse")
    True
    >>> seed_of("alice", "ps-inverse") != seed_of("alice", "ps-small-step")
    True
    """
    if student is None:
        return FIXED_SEED
    digest = hashlib.sha256(f"{student_key(student)}:{exercise_id}".encode()).digest()
    return int.from_bytes(digest[:8], "big") or 1


@dataclass(frozen=True)
class Generator:
    """How an exercise makes its variants: the fixed numbers (seed 0), a draw of other
    numbers from a random generator, and the task's text built from the numbers."""

    exercise_id: str
    fixed: Numbers
    draw: Callable[[random.Random], dict]
    task: Callable[[Numbers], str]

    def numbers(self, seed: int) -> Numbers:
        """The numbers of the variant of ``seed``: the fixed ones for seed 0."""
        if seed == FIXED_SEED:
            return dict(self.fixed)
        return self.draw(random.Random(seed))


@dataclass(frozen=True)
class Variant:
    """One exercise's numbers for one student, and the task's text showing them.

    Examples
    --------
    >>> import quatlesson.exercises.variants
    >>> variant = variant_of("ps-inverse", None)
    >>> variant.numbers
    {'q': (1, 2, 2, 4)}
    >>> print(variant)
    q = 1 + 2i + 2j + 4k. Give its inverse q⁻¹, the quaternion with q q⁻¹ = 1.
    """

    exercise_id: str
    seed: int
    numbers: Numbers = field(hash=False)
    text: str

    def __str__(self) -> str:
        return self.text

    def __repr__(self) -> str:
        return self.text


_GENERATORS: dict[str, Generator] = {}


def register(made: Generator) -> Generator:
    """Add a generator to the registry (once per exercise id); returns it."""
    if made.exercise_id in _GENERATORS:
        raise ValueError(f"exercise {made.exercise_id!r} has a generator already")
    _GENERATORS[made.exercise_id] = made
    return made


def generators() -> dict[str, Generator]:
    """Every registered generator, by exercise id, in the order they were registered.

    Examples
    --------
    >>> import quatlesson.exercises.variants
    >>> "ps-inverse" in generators()
    True
    """
    return dict(_GENERATORS)


def has_variants(exercise_id: object) -> bool:
    """True when ``exercise_id`` has a generator.

    Examples
    --------
    >>> import quatlesson.exercises.variants
    >>> has_variants("ps-inverse"), has_variants("dot-product"), has_variants(None)
    (True, False, False)
    """
    return isinstance(exercise_id, str) and exercise_id in _GENERATORS


def variant_from_seed(exercise_id: str, seed: int) -> Variant:
    """The variant of ``exercise_id`` made from ``seed`` (a KeyError for an id without
    a generator).

    Examples
    --------
    >>> import quatlesson.exercises.variants
    >>> variant_from_seed("ps-inverse", 0).numbers
    {'q': (1, 2, 2, 4)}
    """
    made = _GENERATORS[exercise_id]
    numbers = made.numbers(seed)
    return Variant(exercise_id, seed, numbers, made.task(numbers))


def variant_of(exercise_id: str, student: object) -> Variant:
    """The variant of ``exercise_id`` that ``student`` gets (``None``: the fixed one).

    Examples
    --------
    >>> import quatlesson.exercises.variants
    >>> variant_of("ps-inverse", "alice") == variant_of("ps-inverse", "ALICE")
    True
    """
    return variant_from_seed(exercise_id, seed_of(student, exercise_id))


# ----- numbers as a task shows them ----------------------------------------------------------


def number_text(value: float) -> str:
    """A number as a task prints it: whole, a third or a sixth as a fraction, else at most
    3 decimals (so √2/2 shows as 0.707).

    Examples
    --------
    >>> [number_text(x) for x in (3, -2.0, 0.5, 1 / 3, 2 ** -0.5, -0.0)]
    ['3', '-2', '0.5', '1/3', '0.707', '0']
    """
    if abs(value - round(value)) < 1e-9:
        return str(int(round(value)))
    fraction = Fraction(value).limit_denominator(12)
    if abs(float(fraction) - value) < 1e-9 and fraction.denominator in (3, 6, 9, 12):
        return str(fraction)
    return f"{value:.3f}".rstrip("0")


def point_text(point: object) -> str:
    """A point as a task prints it.

    Examples
    --------
    >>> point_text((1.0, -2, 0.5))
    '(1, -2, 0.5)'
    """
    return "(" + ", ".join(number_text(float(c)) for c in point) + ")"


def quaternion_text(q: object) -> str:
    """A quaternion as a task prints it, each part to at most 3 decimals.

    Examples
    --------
    >>> quaternion_text((2 ** -0.5, 0, 0, -(2 ** -0.5)))
    '0.707 - 0.707k'
    >>> quaternion_text((1, 2, 2, 4))
    '1 + 2i + 2j + 4k'
    """
    parts = [c if isinstance(c, int) else round(float(c), 3) + 0.0 for c in q]
    return str(Quaternion(*parts))


AXIS_NAMES = {
    (1, 0, 0): "x",
    (0, 1, 0): "y",
    (0, 0, 1): "z",
    (-1, 0, 0): "-x",
    (0, -1, 0): "-y",
    (0, 0, -1): "-z",
}


def axis_name(axis: object) -> str:
    """The name of a coordinate axis (``x``, ``-z``), or the axis as a point.

    Examples
    --------
    >>> axis_name((0, 1, 0)), axis_name((1, 1, 0))
    ('y', '(1, 1, 0)')
    """
    key = tuple(int(round(float(c))) for c in axis)
    if key in AXIS_NAMES and all(abs(float(c) - k) < 1e-12 for c, k in zip(axis, key)):
        return AXIS_NAMES[key]
    return point_text(axis)
