"""Exercises of notebook 05 (reading a rotation off a quaternion), beyond
``sample-question``: a quiz of quaternions whose axis and angle the student reads.

Each quiz question gives a quaternion ``q`` and asks for ``(axis, angle in degrees)``.
Every equivalent answer counts: ``(-axis, 360° - angle)`` is the same rotation, and so is
the answer the formula gives for ``-q``. The named mistakes are the ones of the method
``θ = 2·atan2(|v|, w)``, ``axis = v/|v|``: forgetting the factor 2, reading ``w`` as
``cos(θ/2)`` without normalising first, and turning the wrong way.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from quatlesson.exercises.answers import (
    ROUNDED_NOTE,
    Angle,
    mistake,
    read_angle,
    read_axis_angle,
    read_numbers,
)
from quatlesson.exercises.composing import judge_axis_angle
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise
from quatlesson.exercises.rotating import Mistake
from quatlesson.quaternion import Quaternion

ACCEPTS = (
    "(axis, angle): 3 numbers then an angle, e.g. ((1, 0, 0), 30), the angle in degrees "
    "or as text such as 'pi/2'"
)
MISTAKES = (
    "half the angle (the factor 2 forgotten); the axis not normalised; the rotation the "
    "other way (axis or angle sign flipped)"
)

#: The quiz: exercise id, the quaternion to read, what a right answer is told.
QUIZ = {
    "read-half-turn": (
        Quaternion(0, 0, 0, 1),
        (
            "w = 0 means cos(θ/2) = 0: θ = 180°, a half turn, about (0, 0, 1). A half turn "
            "about -z is the same rotation, so -k says the same."
        ),
    ),
    "read-minus-q": (
        Quaternion(-0.707, -0.707, 0, 0),
        (
            "This is -(0.707 + 0.707i), so it is the same rotation as 0.707 + 0.707i: 90° about "
            "(1, 0, 0). The formula read straight gives 270° about (-1, 0, 0): the same turn."
        ),
    ),
    "read-third-turn": (
        Quaternion(0.5, 0.5, 0.5, 0.5),
        (
            "w = 0.5 = cos 60°, so θ = 120°; v = (0.5, 0.5, 0.5) points along (1, 1, 1), "
            "normalised (1, 1, 1)/√3 = (0.577, 0.577, 0.577)."
        ),
    ),
    "read-not-unit": (
        Quaternion(1, 0, 0, 1),
        (
            "|q| = √2, so q/|q| = 0.707 + 0.707k: 90° about (0, 0, 1). (atan2(|v|, w) gives "
            "the same without normalising, since it only uses the ratio |v|/w.)"
        ),
    ),
}


@functools.lru_cache(maxsize=128)  # one q per exercise, read answer after answer
def _reading_mistakes(q: Quaternion) -> tuple[Mistake, ...]:
    """The rotations that the classic slips give when reading ``q``."""
    unit = q.normalized()
    axis, angle = unit.to_axis_angle()
    slips: list[Mistake] = [
        (
            Quaternion.from_axis_angle(axis, angle / 2),
            "half the angle (the factor 2 forgotten)",
            "w = cos(θ/2), so θ is twice the angle whose cosine is w: θ = 2·atan2(|v|, w).",
        ),
        (
            Quaternion.from_axis_angle(-axis, angle),
            "the rotation the other way",
            (
                "The axis is v/|v|, with v = (x, y, z) as written in q, and the angle "
                "2·atan2(|v|, w) turns counterclockwise about it (right-hand rule)."
            ),
        ),
    ]
    if abs(q.norm() - 1) > 1e-3 and abs(q.w) <= 1:
        unnormalised_angle = 2 * math.acos(q.w)
        slips.append(
            (
                Quaternion.from_axis_angle(axis, unnormalised_angle),
                "θ = 2·acos(w) with q not normalised",
                (
                    f"|q| = {q.norm():.4g}, not 1, so w is not cos(θ/2) yet: divide q by |q| "
                    "first (or use θ = 2·atan2(|v|, w), which does not mind the scale)."
                ),
            )
        )
    return tuple(slips)


def judge_reading(answer: object, q: Quaternion, praise: str) -> Feedback:
    """Judge an ``(axis, angle)`` reading of the quaternion ``q`` (any norm).

    Examples
    --------
    >>> judge_reading(((0, 1, 0), 90), Quaternion(0.707, 0, 0.707, 0), "Yes.").correct
    True
    >>> judge_reading(((0, 1, 0), 45), Quaternion(0.707, 0, 0.707, 0), "Yes.").correct
    False
    """
    return judge_axis_angle(answer, q.normalized(), praise, _reading_mistakes(q))


def _is_rounded(q: Quaternion) -> bool:
    """True when q is printed with rounded components such as 0.707: its norm is nearly,
    but not exactly, 1 (1 + k is not rounded: its norm is √2)."""
    return 0 < abs(q.norm() - 1) <= 0.01


def _register(exercise_id: str, q: Quaternion, praise: str) -> None:
    @exercise(
        exercise_id,
        task=f"What rotation does q = {q} represent? Answer (axis, angle in degrees)."
        + (f" {ROUNDED_NOTE}" if _is_rounded(q) else ""),
        accepts=ACCEPTS,
        mistakes=MISTAKES,
    )
    def judge(answer: object) -> Feedback:
        return judge_reading(answer, q, praise)


for _id, (_q, _praise) in QUIZ.items():
    _register(_id, _q, _praise)


# ----- the identity: every axis will do ---------------------------------------------------


@exercise(
    "read-identity",
    task="What rotation does q = 1 represent? Answer (axis, angle in degrees); "
    "if any axis will do, give None as the axis.",
    accepts="(axis, angle) with the axis 3 numbers, or None (or (0, 0, 0)) for no axis",
    mistakes="an angle other than 0 (or 360°); thinking 1 has an axis of its own",
)
def judge_read_identity(answer: object) -> Feedback:
    """Judge the reading of ``q = 1``: a turn by 0° about any axis (or None).

    Examples
    --------
    >>> judge_read_identity((None, 0)).correct
    True
    >>> judge_read_identity(((0, 0, 1), 360)).correct
    True
    >>> judge_read_identity(((0, 0, 1), 90)).correct
    False
    """
    praise = (
        "v = 0, so θ = 2·atan2(0, 1) = 0: no turn at all, the identity. With no turn, "
        "every axis is as good as any other: v/|v| = 0/0 has no answer, and none is needed."
    )
    if isinstance(answer, (list, tuple)) and len(answer) == 2 and _no_axis(answer[0]):
        angle = read_angle(answer[1])
    else:
        read = read_axis_angle(answer)
        if isinstance(read, Feedback):
            return read
        angle = read[1]
    if isinstance(angle, Feedback):
        return angle
    note = _no_turn(angle)
    if note is not None:
        return Feedback(True, praise + note)
    return mistake(
        "a turn by something",
        "q = 1 has w = 1 = cos(θ/2) and v = 0 = sin(θ/2)·axis: what angle has sine 0 and cosine 1?",
    )


def _no_axis(axis: object) -> bool:
    """True for an axis given as None or as (0, 0, 0): "no axis"."""
    if axis is None:
        return True
    numbers = read_numbers(axis, 3, "an axis", "(0, 0, 1)")
    return not isinstance(numbers, Feedback) and not np.any(numbers)


def _no_turn(angle: Angle) -> str | None:
    """The note of the reading (see :class:`Angle`) in which the angle is a whole number of
    turns, or None if it is not."""
    return angle.match(lambda radians: abs(math.remainder(radians, 2 * math.pi)) <= 1e-3)


def quiz_ids() -> list[str]:
    """The ids of the reading quiz, in the order notebook 05 asks them.

    Examples
    --------
    >>> quiz_ids()[0]
    'read-identity'
    """
    return ["read-identity", *QUIZ]
