"""The parts a variant judge is built from, so that a judge says only what is its own
exercise's: the answer read, the right answer, the praise, the named mistakes, the hint.

- :func:`verdict_on` is the usual end of a judge: an answer that could not be read gets
  the reader's message, else it is right, a named mistake, or wrong with the hint;
- :func:`slips_of` turns a judge's mistakes into its slips, the ``(answer, name)`` pairs
  the fairness tests and the copying check use;
- :func:`add_judge` registers a judge whose slips are its mistakes;
- :func:`turn_quaternion` and :func:`slip_quaternion` build the quaternions a judge's
  right answer and its slips are made of.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from quatlesson.exercises.answers import rotation_verdict, verdict
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.rotating import Mistake, named_mistakes
from quatlesson.exercises.variants.judging import VariantJudge, register_judge
from quatlesson.exercises.variants.seeds import Numbers
from quatlesson.quaternion import Quaternion


def turn_quaternion(axis: object, degrees: float) -> Quaternion:
    """The unit quaternion of the turn by ``degrees`` about ``axis`` (normalised here).

    Examples
    --------
    >>> print(turn_quaternion((0, 0, 2), 180))
    k
    """
    return Quaternion.from_axis_angle(axis, degrees, degrees=True)


def slip_quaternion(axis: object, half_angle: float) -> Quaternion:
    """``cos(h) + sin(h)(axis)`` with the axis used exactly as given, as a slip builds it:
    the axis left unnormalised, or degrees, or the full angle passed as ``h``.

    Examples
    --------
    >>> print(slip_quaternion((0, 0, 2), math.pi / 2))  # the axis not normalised
    2k
    >>> slip_quaternion((0, 0, 1), 90) == turn_quaternion((0, 0, 1), 180)  # 90 as radians
    False
    """
    return Quaternion(math.cos(half_angle), *(math.sin(half_angle) * np.asarray(axis, float)))


def verdict_on(
    given: object,
    right: object,
    praise: str,
    mistakes: Sequence[Mistake],
    hint: str,
    *,
    rotation: bool = False,
    same: Callable[[object, object], bool] | None = None,
) -> Feedback:
    """The verdict on an answer as a reader gave it back.

    ``given`` is what a reader (``read_quaternion``, ``read_point2d``...) made of the
    answer: a :class:`Feedback` when it could not read it, returned as it is. Otherwise it
    is compared with ``right`` and with each ``(value, looks like, how to think)`` mistake by
    :func:`~quatlesson.exercises.answers.verdict` (``same``, ``close`` by default), or, for
    a ``rotation``, by :func:`~quatlesson.exercises.answers.rotation_verdict` (``-right``
    is right too, and a quaternion not of norm 1 is told so).

    Examples
    --------
    >>> from quatlesson.exercises.answers import read_point2d
    >>> halved = [(0.5j, "half of it", "Take all of it.")]
    >>> print(verdict_on(read_point2d((0, 1)), 1j, "All of it.", halved, "Not that."))
    ✓ Correct. All of it.
    >>> print(verdict_on(read_point2d((0, 0.5)), 1j, "All of it.", halved, "Not that."))
    ✗ Not yet. This looks like half of it. Take all of it.
    >>> print(verdict_on(read_point2d("up"), 1j, "All of it.", halved, "Not that."))
    ✗ Not yet. Expected a point of the plane, e.g. (-1, 3) or ... got the text 'up', ...
    >>> from quatlesson import i
    >>> verdict_on(-i, i, "Half a turn about x.", [], "Not that.", rotation=True).correct
    True
    """
    if rotation:
        return rotation_verdict(given, right, praise, named_mistakes(mistakes), hint)
    return verdict(given, right, praise, named_mistakes(mistakes), hint, same)


def slips_of(
    mistakes: Callable[[Numbers], Sequence[Mistake]],
) -> Callable[[Numbers], list[tuple[object, str]]]:
    """The slips of a judge whose mistakes are ``mistakes(numbers)``: each mistake's answer
    and its name, without the advice.

    Examples
    --------
    >>> def halved(numbers):
    ...     return [(numbers["n"] / 2, "half of it", "Take all of it.")]
    >>> slips_of(halved)({"n": 3})
    [(1.5, 'half of it')]
    """

    def slips(numbers: Numbers) -> list[tuple[object, str]]:
        return [(value, looks_like) for value, looks_like, _ in mistakes(numbers)]

    return slips


def add_judge(
    exercise_id: str,
    judge: Callable[[object, Numbers], Feedback],
    right: Callable[[Numbers], object],
    mistakes: Callable[[Numbers], Sequence[Mistake]],
    solution: str,
) -> VariantJudge:
    """Register the variant judge of ``exercise_id``: its ``judge(answer, numbers)``, its
    ``right(numbers)`` answer, its ``mistakes(numbers)`` (whose answers are its slips) and
    its worked ``solution``, code that computes ``answer`` from ``numbers``.

    Examples
    --------
    >>> from quatlesson.exercises.variants.judging import variant_judges
    >>> judge = variant_judges()["rotate-2d"]  # each lesson's judge is added so
    >>> judge.slips({"point": (1, 2), "degrees": 90})[0][1]
    'a rotation the wrong way (clockwise)'
    >>> add_judge("rotate-2d", judge.judge, judge.right, lambda numbers: [], "answer = 0")
    Traceback (most recent call last):
    ...
    ValueError: exercise 'rotate-2d' has a variant judge already
    """
    return register_judge(VariantJudge(exercise_id, judge, right, slips_of(mistakes), solution))
