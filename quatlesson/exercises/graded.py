"""Checkers for graded homework: they check an answer's form, never whether it is right.

In a hand-out where a notebook is *graded* (see :mod:`quatlesson.course.handing_out`),
the module holding its real checkers is replaced by one that registers the same exercise
ids with the judges made here. Such a judge reads the answer with the same readers the
real checkers use (:mod:`quatlesson.exercises.answers`), says whether it is well formed
(a number, a point, a unit quaternion, an axis and an angle...) and that it will be graded
after the deadline. Nothing here knows an answer: a right and a wrong answer of the same
form get the very same verdict. The teacher's grader judges with the full checkers.

Examples
--------
>>> judge = form_judge("unit quaternion")
>>> print(judge((1, 0, 0, 0)))
✉ Received. Well formed: a unit quaternion. It will be graded after the deadline.
>>> judge((1, 0, 0, 0)) == judge((0, 1, 0, 0))
True
>>> print(judge((1, 1, 0, 0)))  # doctest: +ELLIPSIS
✗ Not yet. Not well formed: a unit quaternion has norm 1, this one has norm 1.414...
"""

from __future__ import annotations

import html
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from quatlesson.exercises.answers import (
    ANGLE_RULE,
    is_unit,
    read_angle,
    read_axis_angle,
    read_number,
    read_point2d,
    read_quaternion,
    read_vector3,
    read_whole_number,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import Judge, exercise

GRADED_LATER = "It will be graded after the deadline."


@dataclass(frozen=True)
class ToBeGraded(Feedback):
    """The verdict on a well-formed answer to a graded exercise: received, not judged.

    ``correct`` is always False (nothing here can know) and ``answered`` True.

    Examples
    --------
    >>> print(ToBeGraded(False, "Well formed: a number. " + GRADED_LATER))
    ✉ Received. Well formed: a number. It will be graded after the deadline.
    >>> bool(ToBeGraded(False, "Well formed."))
    False
    """

    def _mark(self) -> str:
        return "✉ Received."

    def _repr_html_(self) -> str:
        return (
            f'<div style="color: #0969da; font-weight: bold;">{self._mark()} '
            f'<span style="font-weight: normal;">{html.escape(self.message)}</span></div>'
        )


def received(form: str) -> ToBeGraded:
    """The one verdict every well-formed answer of ``form`` gets.

    Examples
    --------
    >>> received("a point (x, y, z)").message
    'Well formed: a point (x, y, z). It will be graded after the deadline.'
    """
    return ToBeGraded(False, f"Well formed: {form}. {GRADED_LATER}")


def not_well_formed(why: str) -> Feedback:
    """The verdict on an answer of the right kind that breaks a rule of its form.

    Examples
    --------
    >>> print(not_well_formed("the axis has no direction."))
    ✗ Not yet. Not well formed: the axis has no direction.
    """
    return Feedback(False, f"Not well formed: {why}")


def _unit_quaternion(answer: object) -> Feedback:
    q = read_quaternion(answer, "a unit quaternion")
    if isinstance(q, Feedback):
        return q
    if not is_unit(q.to_array()):
        return not_well_formed(
            f"a unit quaternion has norm 1, this one has norm {q.norm():.4g}. If that comes "
            "from rounding (to 2 decimals, say), keep 3 decimals or more; otherwise normalise "
            "(q.normalized())."
        )
    return received("a unit quaternion")


def _axis_and_angle(answer: object) -> Feedback:
    read = read_axis_angle(answer)
    if isinstance(read, Feedback):
        return read
    axis, _ = read
    if not is_unit(axis):
        return not_well_formed(
            f"the axis has length {np.linalg.norm(axis):.4g}; give a unit axis (divide it "
            "by its length)."
        )
    return received("an axis and an angle")


def _read_then_receive(reader: Callable[[object], object], form: str) -> Judge:
    def judge(answer: object) -> Feedback:
        read = reader(answer)
        return read if isinstance(read, Feedback) else received(form)

    return judge


#: What each form of answer accepts, as the exercise table says it (no example answer).
FORMS: dict[str, tuple[Judge, str]] = {
    "number": (_read_then_receive(read_number, "a number"), "a number"),
    "whole number": (_read_then_receive(read_whole_number, "a whole number"), "a whole number"),
    "angle": (
        _read_then_receive(read_angle, "an angle"),
        f"an angle: a number of degrees, or text such as '30°' or 'pi/6'; {ANGLE_RULE}",
    ),
    "point of the plane": (
        _read_then_receive(read_point2d, "a point of the plane"),
        "a complex number x + yj, or two numbers (x, y)",
    ),
    "point": (
        _read_then_receive(read_vector3, "a point (x, y, z)"),
        "a point: 3 numbers (x, y, z), or a pure quaternion xi + yj + zk",
    ),
    "quaternion": (
        _read_then_receive(read_quaternion, "a quaternion"),
        "a Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'",
    ),
    "unit quaternion": (
        _unit_quaternion,
        "a unit Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'",
    ),
    "axis and angle": (
        _axis_and_angle,
        "(axis, angle): a unit axis of 3 numbers, then an angle, e.g. ((1, 0, 0), 30)",
    ),
}

#: The form of the answer of each exercise that can be handed out graded. An exercise
#: missing here is graded as "any answer" (only ``answer = ...`` is refused).
ANSWER_FORMS: dict[str, str] = {
    "ps-complex-2d": "point of the plane",
    "ps-inverse": "quaternion",
    "ps-vector-to-vector": "unit quaternion",
    "ps-composition-order": "point",
    "ps-sequence-of-turns": "unit quaternion",
    "ps-read-rotation": "axis and angle",
    "ps-undo-rotation": "point",
    "ps-slerp-halfway": "unit quaternion",
    "ps-gimbal-lock": "angle",
    "ps-small-step": "unit quaternion",
    "ps-slerp-closed-form": "unit quaternion",
    "ps-sphere-opposite": "point",
    "ps-keyframe-sign": "unit quaternion",
    "ps-gimbal-axes-angle": "angle",
    "dot-product": "whole number",
    "cross-product": "point",
    "anim-sphere-point": "point",
    "anim-nlerp-angle": "angle",
    "alt-ring-axes": "angle",
    "alt-constant-speed": "angle",
    "alt-euler-to-quaternion": "unit quaternion",
    "alt-repair-quaternion": "unit quaternion",
    "practice-from-scipy": "unit quaternion",
    "practice-antiparallel": "unit quaternion",
    "practice-body-rate": "unit quaternion",
    "practice-log": "quaternion",
    "practice-vertex-cost": "whole number",
}


def _any_answer(answer: object) -> Feedback:
    return received("an answer")


def form_judge(form: str) -> Judge:
    """The judge of the form ``form`` (a key of :data:`FORMS`; any other: any answer).

    Examples
    --------
    >>> print(form_judge("angle")("90°"))
    ✉ Received. Well formed: an angle. It will be graded after the deadline.
    >>> print(form_judge("point")("abc"))  # doctest: +ELLIPSIS
    ✗ Not yet. Expected a point (x, y, z), ...
    """
    return FORMS[form][0] if form in FORMS else _any_answer


def register_graded(exercise_id: str, task: str) -> Judge:
    """Register ``exercise_id`` with the judge of its answer's form, as graded homework.

    Examples
    --------
    >>> from quatlesson.exercises.registry import _EXERCISES, check
    >>> _ = register_graded("demo-graded", "Give a number.")
    >>> print(check("demo-graded", 7))
    ✉ Received. Well formed: an answer. It will be graded after the deadline.
    >>> _ = _EXERCISES.pop("demo-graded")  # tidy up: this one was only an example
    """
    form = ANSWER_FORMS.get(exercise_id)
    accepts = FORMS[form][1] if form in FORMS else "any answer"
    register = exercise(
        exercise_id,
        task=task,
        accepts=accepts,
        mistakes="graded after the deadline (this copy of the course has no answers)",
    )
    return register(form_judge(form))
