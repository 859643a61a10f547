"""Exercises of notebook 03 (rotating a point), beyond ``axis-angle-quaternion`` and
``rotate-point``: the quaternion of a half turn, a second quaternion for the same
rotation, and a point turned about a diagonal axis.

Also two small judging helpers the exercises of notebooks 03-05 share:
:func:`judge_quaternion` and :func:`judge_point` compare an answer with the right value
and with a list of named mistakes, each a value that a classic slip produces.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from quatlesson.exercises.answers import (
    close,
    close_point,
    mistake,
    not_of_norm_one,
    point_tolerance,
    pure_quaternion_note,
    read_quaternion,
    read_vector3,
    rotation_verdict,
    same_up_to_sign,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise
from quatlesson.quaternion import Quaternion

#: A named mistake: the value it produces, what it looks like, and how to think instead.
Mistake = tuple[object, str, str]


def judge_quaternion(
    answer: object, right: Quaternion, praise: str, mistakes: Sequence[Mistake] = ()
) -> Feedback:
    """Judge a rotation given as a quaternion: ``right`` or ``-right`` is correct, each
    mistake's quaternion (or its negative) is named, and a quaternion not of norm 1 is
    judged by its direction as well (see
    :func:`~quatlesson.exercises.answers.rotation_verdict`).

    Examples
    --------
    >>> from quatlesson import i
    >>> judge_quaternion(-i, i, "Half a turn about x.").correct
    True
    >>> print(judge_quaternion(-1, i, "", [(Quaternion(-1), "the full angle", "Halve it.")]))
    ✗ Not yet. This looks like the full angle. Halve it.
    >>> judge_quaternion(2 * i, i, "Half a turn about x.").mistake
    'the right rotation, but not of norm 1'
    """
    q = read_quaternion(answer)
    if isinstance(q, Feedback):
        return q
    hint = (
        f"{q} is not the quaternion asked for. Build it as cos(θ/2) + sin(θ/2)(a_x i + a_y j "
        "+ a_z k), with a unit axis."
    )
    return rotation_verdict(q, right, praise, named_mistakes(mistakes), hint)


def named_mistakes(mistakes: Sequence[Mistake]) -> list[tuple[object, Feedback]]:
    """Turn ``(value, looks like, how to think)`` triples into the ``(value, Feedback)``
    pairs of :func:`~quatlesson.exercises.answers.find_mistake`.

    Examples
    --------
    >>> [(value, str(f)) for value, f in named_mistakes([(2, "two", "Halve it.")])]
    [(2, '✗ Not yet. This looks like two. Halve it.')]
    """
    return [(value, mistake(looks_like, how)) for value, looks_like, how in mistakes]


def judge_point(
    answer: object, right: object, praise: str, mistakes: Sequence[Mistake] = ()
) -> Feedback:
    """Judge a point answer (3 numbers, or a pure quaternion) against ``right`` and the
    points that named mistakes give.

    Examples
    --------
    >>> judge_point((0, 1, 0), (0, 1, 0), "Right.").correct
    True
    >>> print(judge_point((1, 0, 0), (0, 1, 0), "", [((1, 0, 0), "p itself", "Rotate it.")]))
    ✗ Not yet. This looks like p itself. Rotate it.
    """
    point = read_vector3(answer)
    if isinstance(point, Feedback):
        return point
    if close_point(point, right):
        return Feedback(True, praise + pure_quaternion_note(answer))
    for value, looks_like, how_to_think in mistakes:
        if close_point(point, value):
            return mistake(looks_like, how_to_think)
    length, expected_length = np.linalg.norm(point), np.linalg.norm(right)
    if abs(length - expected_length) > point_tolerance(right):
        return Feedback(
            False,
            f"Your point has length {length:.4g}, but a rotation keeps lengths: the answer "
            f"has length {expected_length:.4g}, like p. Compute q p q* with a unit q.",
        )
    return Feedback(
        False, "Right length, wrong direction. Compute q p q* and read its vector part."
    )


def _turned(axis: Sequence[float], half_angle: float, point: Sequence[float]) -> np.ndarray:
    """``q p q*`` with ``q = cos(h) + sin(h)(axis)``, the axis used as given (a mistake
    may leave it unnormalised, or pass degrees as ``h``)."""
    q = Quaternion(math.cos(half_angle), *(math.sin(half_angle) * a for a in axis))
    return (q * Quaternion.from_point(point) * q.conjugate()).vector


# ----- the quaternion of a half turn about x ---------------------------------------------

HALF_TURN_X = Quaternion.from_axis_angle((1, 0, 0), 180, degrees=True)


@exercise(
    "half-turn-x",
    task="Give the unit quaternion of a 180° rotation about the x axis.",
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'",
    mistakes="the full angle (cos 180° + sin 180° i = -1); degrees given to cos/sin; "
    "the wrong axis; a quaternion that is not of norm 1",
)
def judge_half_turn_x(answer: object) -> Feedback:
    """Judge the quaternion of a half turn about x: ``i`` (or ``-i``).

    Examples
    --------
    >>> from quatlesson import i
    >>> judge_half_turn_x(i).correct
    True
    """
    halving = "Use half the angle: cos(90°) + sin(90°) i."
    return judge_quaternion(
        answer,
        HALF_TURN_X,
        "cos 90° + sin 90° i = i: a half turn is a pure quaternion, its scalar part "
        "cos(θ/2) is 0. (-i is the same rotation.)",
        [
            (
                Quaternion(-1, 0, 0, 0),
                "the full angle",
                "cos 180° + sin 180° i = -1, which does not rotate at all (-1 is -(1), the "
                "identity). " + halving,
            ),
            (
                Quaternion(math.cos(90), math.sin(90), 0, 0),
                "degrees given to cos and sin",
                "math.cos and math.sin take radians: use math.radians(90) or math.pi / 2.",
            ),
            (
                Quaternion(math.cos(180), math.sin(180), 0, 0),
                "degrees given to cos and sin, and the full angle",
                "math.cos and math.sin take radians, and q needs half the angle.",
            ),
            (Quaternion(0, 0, 1, 0), "a half turn about y", "The axis is x: the i part."),
            (Quaternion(0, 0, 0, 1), "a half turn about z", "The axis is x: the i part."),
        ],
    )


# ----- a second quaternion for the same rotation -----------------------------------------

#: The quaternion of exercise "other-quaternion": 120° about (1, 1, 1).
CYCLIC = Quaternion(0.5, 0.5, 0.5, 0.5)


@exercise(
    "other-quaternion",
    task="q = 0.5 + 0.5i + 0.5j + 0.5k. Give a different quaternion that rotates every "
    "point exactly as q does.",
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'",
    mistakes="q itself; q* (the inverse rotation); a multiple of q that is not of norm 1",
)
def judge_other_quaternion(answer: object) -> Feedback:
    """Judge a second quaternion for the rotation of ``CYCLIC``: only ``-q`` is right.

    Examples
    --------
    >>> judge_other_quaternion(-CYCLIC).correct
    True
    >>> judge_other_quaternion(CYCLIC).correct
    False
    """
    return judge_second_quaternion(answer, CYCLIC)


def judge_second_quaternion(answer: object, given: Quaternion) -> Feedback:
    """Judge a quaternion other than the unit quaternion ``given`` that rotates every point
    as it does: only ``-given`` is right (its variants' judge uses this too).

    Examples
    --------
    >>> from quatlesson import i
    >>> judge_second_quaternion(-i, i).correct, judge_second_quaternion(2 * i, i).mistake
    (True, 'a multiple of q')
    """
    q = read_quaternion(answer)
    if isinstance(q, Feedback):
        return q
    if close(q, -given):
        return Feedback(
            True,
            "-q rotates exactly like q: q appears twice in q p q*, so the two minus signs "
            "cancel, (-q) p (-q)* = q p q*.",
        )
    if close(q, given):
        return mistake("q itself", "It does rotate like q, but it is q: find a different one.")
    if same_up_to_sign(q, given.conjugate()):
        return mistake("q* (the conjugate)", "q* turns the other way: it undoes q.")
    if q.norm() > 0 and close(q / q.norm(), -given):
        return not_of_norm_one(q, right=-given)
    if abs(q.norm() - 1) > 1e-3 and same_up_to_sign(q.normalized(), given):
        return mistake(
            "a multiple of q",
            f"Your quaternion has norm {q.norm():.4g}, so q p q* would also scale every "
            "point by its norm squared. Keep the norm 1: which other multiple of q is that?",
        )
    return Feedback(False, f"{q} is a different rotation. Which multiples of q have norm 1?")


# ----- a point turned about a diagonal axis ----------------------------------------------

DIAGONAL_AXIS = (1, 1, 1)
DIAGONAL_POINT = (1, 2, 3)
DIAGONAL_ANSWER = Quaternion.from_axis_angle(DIAGONAL_AXIS, 120, degrees=True).rotate(
    DIAGONAL_POINT
)
_UNIT_DIAGONAL = np.array(DIAGONAL_AXIS) / math.sqrt(3)


@exercise(
    "rotate-diagonal",
    task="Rotate the point (1, 2, 3) by 120° about the axis (1, 1, 1).",
    accepts="a point: 3 numbers (x, y, z), or a pure quaternion xi + yj + zk",
    mistakes="q* p q or the full angle (both turn the other way); the axis not normalised; "
    "degrees given to cos/sin; the point not rotated",
)
def judge_rotate_diagonal(answer: object) -> Feedback:
    """Judge the point (1, 2, 3) turned by 120° about (1, 1, 1): it is (3, 1, 2).

    Examples
    --------
    >>> judge_rotate_diagonal((3, 1, 2)).correct
    True
    >>> judge_rotate_diagonal((2, 3, 1)).correct
    False
    """
    return judge_point(
        answer,
        DIAGONAL_ANSWER,
        "A third of a turn about (1, 1, 1) moves x to y, y to z and z to x, so the "
        "coordinates (1, 2, 3) move round to (3, 1, 2).",
        [
            (
                _turned(_UNIT_DIAGONAL, math.radians(-60), DIAGONAL_POINT),
                "the rotation the other way round (-120°)",
                (
                    "Either q* p q was computed instead of q p q*, or q was built with the full "
                    "angle, 240°, which is the same as -120°. q = cos 60° + sin 60° (axis), then "
                    "q p q*."
                ),
            ),
            (
                _turned(DIAGONAL_AXIS, math.radians(60), DIAGONAL_POINT),
                "the axis not normalised",
                (
                    "With (1, 1, 1) as it is, |q| is not 1 and the point is scaled as well as "
                    "turned. Divide the axis by its length, √3, first."
                ),
            ),
            (
                _turned(_UNIT_DIAGONAL, 60, DIAGONAL_POINT),
                "degrees given to cos and sin",
                "math.cos and math.sin take radians: use math.radians(60).",
            ),
            (DIAGONAL_POINT, "the point not rotated", "Compute q p q* and read its vector part."),
        ],
    )
