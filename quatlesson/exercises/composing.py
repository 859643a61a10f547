"""Exercises of notebook 04 (composing rotations), beyond ``compose``: the axis and angle
of a combination, read off its quaternion, and the quaternion that undoes a combination.
"""

from __future__ import annotations

from collections.abc import Sequence

from quatlesson.exercises.answers import axis_angle_verdict, read_axis_angle
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise
from quatlesson.exercises.rotating import Mistake, judge_quaternion, named_mistakes
from quatlesson.quaternion import Quaternion

QUARTER_X = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
QUARTER_Y = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
QUARTER_Z = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)


def judge_axis_angle(
    answer: object, right: Quaternion, praise: str, mistakes: Sequence[Mistake]
) -> Feedback:
    """Judge an ``(axis, angle)`` answer against the rotation ``right`` (any equivalent
    pair counts: ``(-axis, -angle)``, or the angle plus a whole turn), naming the
    rotations that classic mistakes give. The axis must be a unit vector. A bare number
    is degrees (radians only as :class:`~quatlesson.exercises.answers.Angle` says).

    Examples
    --------
    >>> judge_axis_angle(((0, 0, 1), 90), QUARTER_Z, "Right.", []).correct
    True
    >>> judge_axis_angle(((0, 0, 1), -270), QUARTER_Z, "Right.", []).correct
    True
    >>> print(judge_axis_angle(((0, 0, 1), 1.5708), QUARTER_Z, "Right.", []))
    ✓ Correct. Right. (Read as radians: 1.5708 rad = 90°.)
    """
    read = read_axis_angle(answer)
    if isinstance(read, Feedback):
        return read
    axis, angle = read
    hint = (
        "That is a different rotation. Read the axis and angle off q: "
        "θ = 2·atan2(|v|, w) and axis = v / |v|, where v is q's vector part."
    )
    return axis_angle_verdict(axis, angle, right, praise, named_mistakes(mistakes), hint)


# ----- the axis and angle of a combination -----------------------------------------------

#: First 90° about z, then 90° about x: the single quaternion q_x q_z.
Z_THEN_X = QUARTER_X * QUARTER_Z


@exercise(
    "composed-axis-angle",
    task="Turn 90° about z, then 90° about x. As one rotation, what are its axis "
    "(a unit vector) and its angle? Answer (axis, angle in degrees).",
    accepts="(axis, angle): 3 numbers then an angle, e.g. ((1, 0, 0), 30); the angle in "
    "degrees, or text such as '2*pi/3'",
    mistakes="the order reversed (q_z q_x); half the angle (the factor 2 forgotten); "
    "the axis not normalised",
)
def judge_composed_axis_angle(answer: object) -> Feedback:
    """Judge the axis and angle of "first 90° about z, then 90° about x": 120° about
    (1, -1, 1)/√3.

    Examples
    --------
    >>> import math
    >>> s = 1 / math.sqrt(3)
    >>> judge_composed_axis_angle(((s, -s, s), 120)).correct
    True
    """
    half = Quaternion.from_axis_angle(Z_THEN_X.vector, 60, degrees=True)
    return judge_axis_angle(
        answer,
        Z_THEN_X,
        "q = q_x q_z = 0.5 + 0.5i - 0.5j + 0.5k: w = 0.5 = cos 60°, so θ = 120°, and the "
        "axis is the direction of (0.5, -0.5, 0.5). Two quarter turns make a third of a turn.",
        [
            (
                QUARTER_Z * QUARTER_X,
                "the order reversed",
                (
                    "q_z q_x is first x, then z. 'First q1, then q2' is q2 q1: the first rotation "
                    "stands next to p."
                ),
            ),
            (
                half,
                "half the angle (the factor 2 forgotten)",
                "w = cos(θ/2): the angle is twice the one whose cosine is w.",
            ),
        ],
    )


# ----- undoing a combination -------------------------------------------------------------

#: First 90° about x, then 90° about y: q_y q_x; its inverse is q_x* q_y*.
X_THEN_Y = QUARTER_Y * QUARTER_X


@exercise(
    "undo-composition",
    task="q1 = 90° about x, q2 = 90° about y. Give the single unit quaternion that "
    "undoes 'first q1, then q2', i.e. brings every point back.",
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'",
    mistakes="q2* q1* (the undoing done in the wrong order); q2 q1 itself (no conjugate); q1 q2",
)
def judge_undo_composition(answer: object) -> Feedback:
    """Judge the inverse of "first q1, then q2": ``(q2 q1)* = q1* q2*``.

    Examples
    --------
    >>> judge_undo_composition(QUARTER_X.conjugate() * QUARTER_Y.conjugate()).correct
    True
    >>> judge_undo_composition(QUARTER_Y.conjugate() * QUARTER_X.conjugate()).correct
    False
    """
    return judge_quaternion(
        answer,
        X_THEN_Y.conjugate(),
        "(q2 q1)* = q1* q2*: to undo, turn back q2 first, then q1, like taking off shoes "
        "after socks. It is 0.5 - 0.5i - 0.5j + 0.5k.",
        [
            (
                QUARTER_Y.conjugate() * QUARTER_X.conjugate(),
                "q2* q1*",
                (
                    "That undoes q1 first, but q2 was done last, so it must be undone first: "
                    "the conjugate of a product reverses the order, (q2 q1)* = q1* q2*."
                ),
            ),
            (X_THEN_Y, "q2 q1 itself", "That does the combination again. Undo it: conjugate."),
            (
                QUARTER_X * QUARTER_Y,
                "q1 q2",
                "That is first q2, then q1, forwards. To undo q2 q1, conjugate it.",
            ),
            (
                Quaternion(1, 0, 0, 0),
                "the identity",
                "The identity does nothing; it undoes nothing. Conjugate q2 q1.",
            ),
        ],
    )


# ----- turns about the object's own axes --------------------------------------------------

#: The drone's yaw (90° about the world's z) and its pitch (60° about y).
DRONE_YAW = QUARTER_Z
DRONE_PITCH = Quaternion.from_axis_angle((0, 1, 0), 60, degrees=True)
#: The pitch about its own y axis, as it points after the yaw, done after the yaw.
YAW_THEN_OWN_PITCH = DRONE_YAW * DRONE_PITCH


@exercise(
    "body-axes",
    task="A drone first yaws 90° about the world's z axis (q1), then pitches 60° about "
    "its own y axis, as that axis points after the yaw (q2 = 60° about y). Give the single "
    "quaternion of both turns.",
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'",
    mistakes="q2 q1 (the pitch about the world's y, not its own); the full angles; "
    "the turn about its own y multiplied on the wrong side",
)
def judge_body_axes(answer: object) -> Feedback:
    """Judge "yaw 90° about z, then pitch 60° about its own y": ``q1 q2``.

    Examples
    --------
    >>> judge_body_axes(DRONE_YAW * DRONE_PITCH).correct
    True
    >>> print(judge_body_axes(DRONE_PITCH * DRONE_YAW).mistake)
    q2 q1, the world's y
    """
    own_y = DRONE_YAW.rotate((0, 1, 0))
    about_own_y = Quaternion.from_axis_angle(own_y, 60, degrees=True)
    full = Quaternion.from_axis_angle((0, 0, 1), 180, degrees=True) * (
        Quaternion.from_axis_angle((0, 1, 0), 120, degrees=True)
    )
    return judge_quaternion(
        answer,
        YAW_THEN_OWN_PITCH,
        "About the drone's own axes the product keeps the order of the turns: q1 q2. (The "
        "same as 60° about its own y, which points along -x after the yaw, times q1.)",
        [
            (
                DRONE_PITCH * DRONE_YAW,
                "q2 q1, the world's y",
                "q2 q1 pitches about the world's y axis, which the yaw has not moved. About "
                "the drone's own y, the turns compose in the order they are made: q1 q2.",
            ),
            (
                full,
                "the full angles",
                "Each quaternion uses half its angle: cos(θ/2) + sin(θ/2) a.",
            ),
            (
                DRONE_YAW * about_own_y,
                "the turn about its own y on the wrong side",
                "60° about its own y (along q1 y q1*) is a turn about a world direction, done "
                "after q1: it goes on the left, (turn about own y) q1, which is q1 q2.",
            ),
        ],
    )
