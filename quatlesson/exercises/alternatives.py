"""Exercises of notebooks 06 (animating rotations) and 07 (the alternatives): Euler angles to a
quaternion, the constant speed of slerp, and repairing a drifted quaternion.
"""

from __future__ import annotations

from quatlesson.alternatives import from_euler
from quatlesson.exercises.animating import judge_angle
from quatlesson.exercises.answers import ANGLE_RULE
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.problem_set import QUATERNION_ACCEPTS
from quatlesson.exercises.registry import exercise
from quatlesson.exercises.rotating import Mistake, judge_quaternion
from quatlesson.quaternion import Quaternion

QUARTER_X = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
QUARTER_Z = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)

# ----- Euler angles to a quaternion -------------------------------------------------------

EULER_ANSWER = from_euler(90, 0, 90, degrees=True)
EULER_MISTAKES: list[Mistake] = [
    (
        QUARTER_X * QUARTER_Z,
        "q_x q_z, the order reversed",
        "Intrinsic z-y'-x'' turns about z first and then about the object's new x; in fixed "
        "axes that is first x, then z, which is q_z q_y q_x.",
    ),
    (
        (QUARTER_X + QUARTER_Z).normalized(),
        "adding the quaternions",
        "Rotations combine by multiplying: q = q_z q_y q_x.",
    ),
    (
        Quaternion(0, 0, 0, 1) * Quaternion(0, 1, 0, 0),
        "the full angle in each quaternion",
        "A 90° turn is cos 45° + sin 45° (axis): half the angle.",
    ),
]


@exercise(
    "alt-euler-to-quaternion",
    task="Give the unit quaternion of yaw = 90°, pitch = 0, roll = 90° (intrinsic z-y'-x'').",
    accepts=QUATERNION_ACCEPTS,
    mistakes="the order reversed (q_x q_z); adding the quaternions; the full angle",
)
def judge_euler_to_quaternion(answer: object) -> Feedback:
    """Judge ``q_z(90°) q_y(0) q_x(90°) = 0.5 + 0.5i + 0.5j + 0.5k``.

    Examples
    --------
    >>> judge_euler_to_quaternion((0.5, 0.5, 0.5, 0.5)).correct
    True
    >>> judge_euler_to_quaternion(QUARTER_X * QUARTER_Z).correct
    False
    """
    return judge_quaternion(
        answer,
        EULER_ANSWER,
        "q = q_z(90°) q_y(0°) q_x(90°) = (0.707 + 0.707k)(0.707 + 0.707i) = "
        "0.5 + 0.5i + 0.5j + 0.5k: 120° about (1, 1, 1)/√3.",
        EULER_MISTAKES,
    )


# ----- the constant speed of slerp --------------------------------------------------------

SLERP_TOTAL_DEGREES = 120.0
SLERP_FRAMES = 31  # t = 0, 1/30, ..., 1
SPEED_ANSWER_DEGREES = SLERP_TOTAL_DEGREES / (SLERP_FRAMES - 1)
SPEED_MISTAKES: list[Mistake] = [
    (
        SLERP_TOTAL_DEGREES / SLERP_FRAMES,
        "120° divided by the 31 frames",
        "31 frames have 30 gaps between them: the object turns 30 times.",
    ),
    (
        SLERP_TOTAL_DEGREES,
        "the whole turn, not one frame's",
        "120° is the turn from the first frame to the last; between two frames the object "
        "turns by a share of it.",
    ),
    (
        SPEED_ANSWER_DEGREES / 2,
        "half the angle",
        "The quaternion of each step holds half its angle, but the object turns the whole of it.",
    ),
]


@exercise(
    "alt-constant-speed",
    task="An animation slerps between two orientations 120° apart, with frames at "
    "t = 0, 1/30, 2/30, ..., 1. By what angle does the object turn from one frame to the "
    "next?",
    accepts="an angle: a number of degrees, or text such as '4°' or 'pi/45'; " + ANGLE_RULE,
    mistakes="dividing by the number of frames (31) instead of the gaps (30); half the angle; "
    "the whole 120°",
)
def judge_constant_speed(answer: object) -> Feedback:
    """Judge the angle per frame: 120° / 30 = 4°, the same for every frame.

    Examples
    --------
    >>> judge_constant_speed(4).correct
    True
    >>> judge_constant_speed("4 degrees").correct
    True
    >>> judge_constant_speed(120 / 31).correct
    False
    """
    return judge_angle(
        answer,
        SPEED_ANSWER_DEGREES,
        "Slerp turns at constant angular speed: 120° over 30 equal steps of t is 4° per "
        "frame, every frame (notebook 06 prints the angles to check).",
        SPEED_MISTAKES,
        "Not that. The total is 120°; how many steps are there?",
        tolerance=1e-4,
    )


# ----- repairing a drifted quaternion -----------------------------------------------------

DRIFTED = Quaternion(0.606, 0.0, 0.0, 0.808)  # 0.6 + 0.8k after a 1% drift in length
REPAIRED = DRIFTED.normalized()
REPAIR_MISTAKES: list[Mistake] = [
    (
        DRIFTED / DRIFTED.norm_squared(),
        "dividing by |q|² instead of |q|",
        "q / |q|² has norm 1/|q|; to get norm 1, divide by |q| itself.",
    ),
    (
        DRIFTED.conjugate() / DRIFTED.norm(),
        "the conjugate",
        "The conjugate turns the other way. Keep the direction of q: divide it by |q|.",
    ),
]


@exercise(
    "alt-repair-quaternion",
    task="After many products in 32-bit floats, q = 0.606 + 0.808k has drifted. Give the "
    "rotation it stands for as a unit quaternion.",
    accepts=QUATERNION_ACCEPTS,
    mistakes="q / |q|²; the conjugate; q itself (not of norm 1)",
)
def judge_repair_quaternion(answer: object) -> Feedback:
    """Judge ``q / |q| = 0.6 + 0.8k``.

    Examples
    --------
    >>> judge_repair_quaternion((0.6, 0, 0, 0.8)).correct
    True
    >>> judge_repair_quaternion(DRIFTED).correct
    False
    """
    return judge_quaternion(
        answer,
        REPAIRED,
        f"|q| = {DRIFTED.norm():.4g}, so q / |q| = 0.6 + 0.8k. Any non-zero quaternion "
        "divided by its norm is a rotation: four numbers, one obvious repair. A drifted "
        "matrix can be repaired too (SVD, Gram–Schmidt), but in more ways and at more cost.",
        REPAIR_MISTAKES,
    )
