"""Exercises of notebooks 06 (animating rotations: nlerp, the 3-sphere) and 07 (the
three-ring gimbal), and the shared judges of an angle and of a projected point.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from quatlesson.exercises.answers import (
    ANGLE_RULE,
    Angle,
    close_point,
    find_mistake,
    read_angle,
    read_vector3,
    verdict,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise
from quatlesson.exercises.rotating import Mistake, named_mistakes
from quatlesson.interpolation import nlerp
from quatlesson.quaternion import Quaternion
from quatlesson.sphere import stereographic

ANGLE_ACCEPTS = "an angle: a number of degrees, or text such as '30°' or 'pi/6'; " + ANGLE_RULE
POINT_ACCEPTS = "a point of space: 3 numbers (x, y, z)"


def means_degrees(angle: Angle, degrees: float, tolerance: float = 1e-3) -> str | None:
    """The note of :meth:`Angle.match` when ``angle`` is ``degrees`` to within ``tolerance``
    radians, read the way the student most likely meant it; ``None`` when it is not.

    Examples
    --------
    >>> from quatlesson.exercises.answers import read_angle
    >>> means_degrees(read_angle("pi/6"), 30)
    ''
    >>> means_degrees(read_angle(31), 30) is None
    True
    """
    return angle.match(lambda radians: abs(radians - math.radians(degrees)) <= tolerance)


def judge_angle(
    answer: object,
    degrees: float,
    praise: str,
    mistakes: Sequence[Mistake],
    otherwise: str,
    tolerance: float = 1e-3,
) -> Feedback:
    """Judge an angle answer against ``degrees`` and named wrong angles, each to within
    ``tolerance`` radians (by default 1e-3, about 0.06°).

    Examples
    --------
    >>> judge_angle("30°", 30, "Yes.", [(60, "double", "Halve it.")], "No.").correct
    True
    >>> judge_angle(60, 30, "Yes.", [(60, "double", "Halve it.")], "No.").mistake
    'double'
    >>> judge_angle(30.01, 30, "Yes.", [], "No.", tolerance=1e-4).correct
    False
    """
    angle = read_angle(answer)
    if isinstance(angle, Feedback):
        return angle
    note = means_degrees(angle, degrees, tolerance)
    if note is not None:
        return Feedback(True, praise + note)

    def means(given: Angle, wrong_degrees: float) -> bool:
        return means_degrees(given, wrong_degrees, tolerance) is not None

    return find_mistake(angle, named_mistakes(mistakes), means, Feedback(False, otherwise))


def judge_projected_point(
    answer: object, right: object, praise: str, mistakes: Sequence[Mistake], otherwise: str
) -> Feedback:
    """Judge a point of the projected 3-sphere (3 numbers) against ``right`` and mistakes.

    Examples
    --------
    >>> judge_projected_point((0, 0, 1), (0, 0, 1), "Yes.", [], "No.").correct
    True
    """
    return verdict(
        read_vector3(answer, "a point (x, y, z)", "(0, 0, 0.5)"),
        right,
        praise,
        named_mistakes(mistakes),
        otherwise,
        close_point,
    )


# ----- 06: where a rotation lands on the projected 3-sphere -------------------------------

THIRD_TURN_Z = Quaternion.from_axis_angle((0, 0, 1), 120, degrees=True)  # 0.5 + 0.866k
SPHERE_POINT_ANSWER = stereographic(THIRD_TURN_Z)  # (0, 0, tan 30°)
SPHERE_POINT_MISTAKES: list[Mistake] = [
    (
        THIRD_TURN_Z.vector,
        "the vector part, not divided by 1 + w",
        "The projection divides the vector part (x, y, z) by 1 + w.",
    ),
    (
        THIRD_TURN_Z.vector / (1 - THIRD_TURN_Z.w),
        "dividing by 1 − w (projecting from +1)",
        "The course projects from −1, so that 1 (no turn) lands at the origin: divide by 1 + w.",
    ),
    (
        stereographic(-THIRD_TURN_Z),
        "the point of −q",
        "−q is the same orientation but a different point of the sphere: project q itself.",
    ),
]


@exercise(
    "anim-sphere-point",
    task="q is the turn by 120° about z, q = cos 60° + sin 60° k. Where does stereographic "
    "projection from −1, p = (x, y, z) / (1 + w), put it? Give the point (x, y, z).",
    accepts=POINT_ACCEPTS,
    mistakes="the vector part not divided; dividing by 1 − w; the point of −q",
)
def judge_sphere_point(answer: object) -> Feedback:
    """Judge ``(0, 0, sin 60° / (1 + cos 60°)) = (0, 0, tan 30°) ≈ (0, 0, 0.577)``.

    Examples
    --------
    >>> judge_sphere_point((0, 0, 0.577)).correct
    True
    >>> judge_sphere_point((0, 0, 0.866)).mistake
    'the vector part, not divided by 1 + w'
    """
    return judge_projected_point(
        answer,
        SPHERE_POINT_ANSWER,
        "(0, 0, 0.866) / 1.5 = (0, 0, 0.577), which is tan 30°: a turn by θ about an axis "
        "lands at tan(θ/4) along that axis, inside the unit sphere of half turns.",
        SPHERE_POINT_MISTAKES,
        "Not that point. Write q = w + xi + yj + zk and compute (x, y, z) / (1 + w).",
    )


# ----- 06: how far nlerp has turned at a quarter of the way -------------------------------

NLERP_T = 0.25
NLERP_ANSWER_DEGREES = nlerp(Quaternion(1.0), THIRD_TURN_Z, NLERP_T).to_axis_angle(degrees=True)[1]
NLERP_MISTAKES: list[Mistake] = [
    (
        120 * NLERP_T,
        "slerp's angle, a quarter of 120°",
        "That is slerp's answer. nlerp walks the straight chord between the two 4-vectors "
        "and normalises: compute (0.75·1 + 0.25 q) / |…| and read its angle.",
    ),
    (
        NLERP_ANSWER_DEGREES / 2,
        "half the angle",
        "atan2(|v|, w) is θ/2: the object turns by twice it.",
    ),
    (
        120 * (1 - NLERP_T),
        "t and 1 − t swapped",
        "At t = 0 nlerp is q0 = 1; the weight of q1 is t.",
    ),
]


@exercise(
    "anim-nlerp-angle",
    task="nlerp from q0 = 1 to q1 = cos 60° + sin 60° k (120° about z), at t = 0.25: by what "
    "angle has the object turned? (Degrees, to 0.1°.)",
    accepts=ANGLE_ACCEPTS,
    mistakes="slerp's 30°; half the angle; t and 1 − t swapped",
)
def judge_nlerp_angle(answer: object) -> Feedback:
    """Judge ``2 atan2(0.25 sin 60°, 0.75 + 0.25 cos 60°) ≈ 27.8°``.

    Examples
    --------
    >>> judge_nlerp_angle(27.8).correct
    True
    >>> judge_nlerp_angle(30).mistake
    "slerp's angle, a quarter of 120°"
    """
    return judge_angle(
        answer,
        NLERP_ANSWER_DEGREES,
        f"{NLERP_ANSWER_DEGREES:.1f}°, not slerp's 30°: nlerp lags at the ends and hurries "
        "in the middle, so its speed is not constant.",
        NLERP_MISTAKES,
        "Not that. Compute m = 0.75·(1, 0, 0, 0) + 0.25·(w, x, y, z) of q1, then the angle "
        "2·atan2(|v|, w) of m (normalising does not change it).",
    )


# ----- 07: how far apart the outer and inner rings' axes are ------------------------------

RING_PITCH = 55.0
RING_ANSWER_DEGREES = 90.0 - RING_PITCH
RING_MISTAKES: list[Mistake] = [
    (RING_PITCH, "the pitch itself", "Pitch turns the roll axis away from the horizontal."),
    (90.0, "the angle at rest", "At rest the axes are at right angles; pitch changes that."),
    (0.0, "gimbal lock", "The axes line up only at pitch ±90°."),
]


@exercise(
    "alt-ring-axes",
    task="A gimbal at yaw 0°, pitch 55°, roll 0°: what is the angle between the axis of the "
    "outer (yaw) ring and the axis of the inner (roll) ring?",
    accepts=ANGLE_ACCEPTS,
    mistakes="the pitch itself (55°); the angle at rest (90°); 0° (gimbal lock)",
)
def judge_ring_axes(answer: object) -> Feedback:
    """Judge ``90° − 55° = 35°``: the roll axis is x pitched by 55°, the yaw axis is z.

    Examples
    --------
    >>> judge_ring_axes("35°").correct
    True
    >>> judge_ring_axes(55).mistake
    'the pitch itself'
    """
    return judge_angle(
        answer,
        RING_ANSWER_DEGREES,
        "35°: pitch tilts the roll axis (x) 55° out of the horizontal, so 90° − 55° is left; at "
        "pitch 90° nothing is left, and two rings turn about one line.",
        RING_MISTAKES,
        "Not that. Turn the x axis by the pitch about y and measure its angle from z.",
    )
