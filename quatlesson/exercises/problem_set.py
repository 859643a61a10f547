"""The problem set of notebook 09: problems that mix the whole course.

Each problem has a checker registered under an id ``ps-...``. Every checker knows the
right answer and the answers that the classic slips produce (each a value computed here
the way the slip computes it), and names the slip it recognises. A rotation given as
``-q`` counts as ``q``.

The problems, and the notebook each draws on:

==========================  ======================================================  =====
id                          the problem                                             from
==========================  ======================================================  =====
``ps-complex-2d``           turn the point (3, 1) by 120° with a complex number      01
``ps-inverse``              the inverse of q = 1 + 2i + 2j + 4k                      02
``ps-vector-to-vector``     the smallest turn taking (1, 1, 0) to (0, 1, 1)         03
``ps-composition-order``    where (1, 2, 3) goes: 90° about x, then 90° about y     04
``ps-sequence-of-turns``    the quaternion of three quarter turns x, y, z           04
``ps-read-rotation``        read the rotation of q = -0.5 + 0.5i + 0.5j + 0.5k       05
``ps-undo-rotation``        which point did q turn into (1, 2, 3)?                  03, 05
``ps-slerp-halfway``        halfway between two orientations, the shorter way       06
``ps-gimbal-lock``          at pitch 90°, the roll that does what yaw 40° does      07
``ps-small-step``           the step that, done 60 times, is a 120° turn            06
``ps-slerp-closed-form``    slerp's sine weights, a third of the way                06
``ps-sphere-opposite``      where −q lands on the projected 3-sphere                06
``ps-keyframe-sign``        a key's sign, chosen against the previous key           06
``ps-gimbal-axes-angle``    the angle between a gimbal's outer and inner axes       07
==========================  ======================================================  =====
"""

from __future__ import annotations

import cmath
import math

import numpy as np

from quatlesson.alternatives import from_euler
from quatlesson.animation import angle_between
from quatlesson.exercises.animating import judge_angle, judge_projected_point
from quatlesson.exercises.answers import (
    ANGLE_RULE,
    ROUNDED_NOTE,
    close,
    find_mistake,
    mistake,
    read_angle,
    read_point2d,
    read_quaternion,
    rounded_note,
    rounded_too_far,
    same_up_to_sign,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.reading import judge_reading
from quatlesson.exercises.registry import exercise
from quatlesson.exercises.rotating import Mistake, judge_point, judge_quaternion, named_mistakes
from quatlesson.quaternion import Quaternion, slerp

QUATERNION_ACCEPTS = "a Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'"
POINT_ACCEPTS = "a point: 3 numbers (x, y, z), or a pure quaternion xi + yj + zk"

QUARTER_X = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
QUARTER_Y = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
QUARTER_Z = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)


def _slip_quaternion(axis: object, half_angle: float) -> Quaternion:
    """``cos(h) + sin(h)(axis)`` with the axis used exactly as given (a slip may leave it
    unnormalised, or pass degrees, or the full angle, as ``h``)."""
    a = np.asarray(axis, dtype=float)
    return Quaternion(math.cos(half_angle), *(math.sin(half_angle) * a))


# ----- 1. a 2D rotation with a complex number (notebook 01) ------------------------------

COMPLEX_POINT = 3 + 1j
COMPLEX_ANGLE = math.radians(120)
COMPLEX_ANSWER = COMPLEX_POINT * cmath.exp(1j * COMPLEX_ANGLE)
COMPLEX_MISTAKES: list[Mistake] = [
    (
        COMPLEX_POINT * cmath.exp(-1j * COMPLEX_ANGLE),
        "a turn clockwise (by -120°)",
        "Multiplying by e^{iθ} with θ > 0 turns counterclockwise; e^{-iθ} turns the other way.",
    ),
    (
        COMPLEX_POINT * complex(math.cos(120), math.sin(120)),
        "degrees given to cos and sin",
        "math.cos and math.sin take radians: use math.radians(120), or cmath.exp(1j * θ) "
        "with θ in radians.",
    ),
    (
        COMPLEX_POINT + cmath.exp(1j * COMPLEX_ANGLE),
        "adding e^{iθ} instead of multiplying",
        "A rotation multiplies: z' = z e^{iθ}. Adding moves the point, it does not turn it.",
    ),
    (
        COMPLEX_POINT * 1j,
        "a quarter turn (multiplying by i)",
        "Multiplying by i turns by 90°; this asks for 120°: multiply by e^{i·120°}.",
    ),
]


@exercise(
    "ps-complex-2d",
    task="Turn the point (3, 1) about the origin by 120° counterclockwise, using a "
    "complex number. Give the new point.",
    accepts="a complex number x + yj, or two numbers (x, y)",
    mistakes="clockwise (e^{-iθ}); degrees given to cos/sin; adding instead of "
    "multiplying; multiplying by i (90°)",
)
def judge_complex_2d(answer: object) -> Feedback:
    """Judge (3, 1) turned by 120°: ``(3 + i) e^{i 2π/3} ≈ -2.366 + 2.098i``.

    Examples
    --------
    >>> judge_complex_2d(COMPLEX_ANSWER).correct
    True
    >>> judge_complex_2d((COMPLEX_ANSWER.real, COMPLEX_ANSWER.imag)).correct
    True
    """
    z = read_point2d(answer)
    if isinstance(z, Feedback):
        return z
    if close(z, COMPLEX_ANSWER):
        return Feedback(
            True,
            "z' = (3 + i) e^{i·120°} = (3 + i)(-1/2 + (√3/2) i) ≈ -2.366 + 2.098i: the point "
            "(-2.366, 2.098). Its length is still √10 ≈ 3.162.",
        )
    named = find_mistake(z, named_mistakes(COMPLEX_MISTAKES))
    if named is not None:  # a Feedback of a mistake is falsy: compare with None
        return named
    if abs(abs(z) - abs(COMPLEX_POINT)) > 1e-3:
        return Feedback(
            False,
            f"Your point is at distance {abs(z):.4g} from the origin; a rotation keeps "
            f"the distance, √10 ≈ {abs(COMPLEX_POINT):.4g}. Multiply by e^{{iθ}}, which has "
            "|e^{iθ}| = 1.",
        )
    return Feedback(False, "Right distance, wrong angle. Multiply 3 + i by e^{iθ}, θ = 120°.")


# ----- 2. the inverse of a quaternion that is not of norm 1 (notebook 02) -----------------

INVERSE_Q = Quaternion(1, 2, 2, 4)
INVERSE_ANSWER = INVERSE_Q.inverse()
INVERSE_MISTAKES: list[Mistake] = [
    (
        INVERSE_Q.conjugate(),
        "the conjugate q* alone",
        "q q* = |q|² = 25, not 1: divide the conjugate by |q|².",
    ),
    (
        INVERSE_Q.conjugate() / INVERSE_Q.norm(),
        "q* divided by |q|",
        "q q*/|q| = |q| = 5, not 1: divide by |q|² = 25, not by |q|.",
    ),
    (
        INVERSE_Q / INVERSE_Q.norm_squared(),
        "q divided by |q|², without the conjugate",
        "The vector part changes sign: q⁻¹ = q* / |q|².",
    ),
    (-INVERSE_Q, "-q", "-q is q times -1; the inverse satisfies q q⁻¹ = 1."),
    (
        -INVERSE_ANSWER,
        "-q⁻¹",
        "As rotations q⁻¹ and -q⁻¹ are the same, but here the number is asked: q q⁻¹ = 1, "
        "while q (-q⁻¹) = -1.",
    ),
]


@exercise(
    "ps-inverse",
    task="q = 1 + 2i + 2j + 4k. Give its inverse q⁻¹, the quaternion with q q⁻¹ = 1.",
    accepts=QUATERNION_ACCEPTS,
    mistakes="q* alone; q* / |q|; q / |q|²; -q or -q⁻¹",
)
def judge_inverse(answer: object) -> Feedback:
    """Judge ``q⁻¹ = q* / |q|² = (1 - 2i - 2j - 4k) / 25``. The sign matters here.

    Examples
    --------
    >>> judge_inverse((0.04, -0.08, -0.08, -0.16)).correct
    True
    >>> judge_inverse(INVERSE_Q.conjugate()).correct
    False
    """
    q = read_quaternion(answer)
    if isinstance(q, Feedback):
        return q
    if close(q, INVERSE_ANSWER, tol=1e-4):
        return Feedback(
            True,
            "|q|² = 1 + 4 + 4 + 16 = 25, so q⁻¹ = q*/25 = 0.04 - 0.08i - 0.08j - 0.16k; "
            "check: q q⁻¹ = q q*/25 = 25/25 = 1.",
        )
    product = INVERSE_Q * q
    otherwise = Feedback(False, f"q times your answer is {product}, not 1. Try q* / |q|².")
    return find_mistake(q, named_mistakes(INVERSE_MISTAKES), _close_exact, otherwise=otherwise)


def _close_exact(a: object, b: object) -> bool:
    """Close within 1e-4: the inverse's parts are exact fractions, so be strict."""
    return close(a, b, 1e-4)


# ----- 3. the quaternion taking one vector to another (notebook 03) -----------------------

VECTOR_FROM = np.array([1.0, 1.0, 0.0])
VECTOR_TO = np.array([0.0, 1.0, 1.0])
_CROSS = np.cross(VECTOR_FROM, VECTOR_TO)  # (1, -1, 1), of length √3
_ANGLE = math.acos(VECTOR_FROM @ VECTOR_TO / (np.linalg.norm(VECTOR_FROM) ** 2))  # 60°
VECTOR_ANSWER = Quaternion.from_axis_angle(_CROSS, _ANGLE)
VECTOR_MISTAKES: list[Mistake] = [
    (
        Quaternion.from_axis_angle(-_CROSS, _ANGLE),
        "the turn from v to u",
        "The axis v × u turns the other way; the axis of the turn from u to v is u × v "
        "(right-hand rule).",
    ),
    (
        _slip_quaternion(_CROSS / math.sqrt(3), _ANGLE),
        "the full angle in cos and sin",
        "q = cos(θ/2) + sin(θ/2)(axis): half of 60° goes into cos and sin.",
    ),
    (
        _slip_quaternion(_CROSS, _ANGLE / 2),
        "the axis not normalised",
        "u × v = (1, -1, 1) has length √3: divide it by its length before using it in q.",
    ),
    (
        _slip_quaternion(_CROSS / math.sqrt(3), 30),
        "degrees given to cos and sin",
        "math.cos and math.sin take radians: use math.radians(30).",
    ),
]


@exercise(
    "ps-vector-to-vector",
    task="Give the unit quaternion of the smallest rotation that takes the direction "
    "u = (1, 1, 0) to the direction v = (0, 1, 1).",
    accepts=QUATERNION_ACCEPTS,
    mistakes="the axis v × u (the turn back); the full angle; the axis u × v not "
    "normalised; degrees given to cos/sin; a rotation that takes u to v but turns further",
)
def judge_vector_to_vector(answer: object) -> Feedback:
    """Judge the smallest turn from (1, 1, 0) to (0, 1, 1): 60° about (1, -1, 1)/√3.

    Examples
    --------
    >>> judge_vector_to_vector(VECTOR_ANSWER).correct
    True
    >>> judge_vector_to_vector(-VECTOR_ANSWER).correct
    True
    """
    q = read_quaternion(answer)
    if not isinstance(q, Feedback) and abs(q.norm() - 1) <= 1e-6:
        takes_u_to_v = close(q.rotate(VECTOR_FROM), VECTOR_TO)
        if takes_u_to_v and not same_up_to_sign(q, VECTOR_ANSWER):
            turned = math.degrees(q.to_axis_angle()[1])
            return Feedback(
                False,
                f"Your q does take u to v, but it turns by {turned:.4g}°: the smallest turn "
                "is about the axis perpendicular to both, u × v, by the angle between them.",
            )
    return judge_quaternion(
        answer,
        VECTOR_ANSWER,
        "The axis is u × v = (1, -1, 1), normalised to (1, -1, 1)/√3; the angle is "
        "acos(u·v / (|u||v|)) = acos(1/2) = 60°, so q = cos 30° + sin 30° (i - j + k)/√3.",
        VECTOR_MISTAKES,
    )


# ----- 4. where a point goes under two turns, in order (notebook 04) ----------------------

ORDER_POINT = (1.0, 2.0, 3.0)
ORDER_ANSWER = (QUARTER_Y * QUARTER_X).rotate(ORDER_POINT)
ORDER_MISTAKES: list[Mistake] = [
    (
        (QUARTER_X * QUARTER_Y).rotate(ORDER_POINT),
        "the order reversed (first y, then x)",
        "'First q1, then q2' is q2 q1: the first rotation stands next to p, "
        "p' = q2 (q1 p q1*) q2*.",
    ),
    (
        (QUARTER_Y * QUARTER_X).conjugate().rotate(ORDER_POINT),
        "both turns the other way",
        "That is q* p q for each: it undoes the rotations. Rotating is q p q*.",
    ),
    (
        (QUARTER_X * QUARTER_Y).conjugate().rotate(ORDER_POINT),
        "ij = -k (the JPL convention)",
        "Multiplying with ij = -k reverses every product, so both q_y q_x and q p q* come out "
        "turned round. This course uses Hamilton's ij = k: p' = q p q* with q = q_y q_x.",
    ),
    (QUARTER_X.rotate(ORDER_POINT), "only the first turn", "Then turn the result about y."),
    (QUARTER_Y.rotate(ORDER_POINT), "only the turn about y", "Turn about x first."),
]


@exercise(
    "ps-composition-order",
    task="Turn the point (1, 2, 3) by 90° about x, then by 90° about y. Where is it?",
    accepts=POINT_ACCEPTS,
    mistakes="the order reversed; q* p q (both turns the other way); ij = -k (JPL) used; "
    "one turn only",
)
def judge_composition_order(answer: object) -> Feedback:
    """Judge (1, 2, 3) after 90° about x, then 90° about y: (2, -3, -1).

    Examples
    --------
    >>> judge_composition_order((2, -3, -1)).correct
    True
    >>> judge_composition_order((3, 1, 2)).correct
    False
    """
    return judge_point(
        answer,
        ORDER_ANSWER,
        "90° about x takes (1, 2, 3) to (1, -3, 2); then 90° about y takes that to "
        "(2, -3, -1). In one go: q = q_y q_x, p' = q p q*.",
        ORDER_MISTAKES,
    )


# ----- 5. the orientation after a sequence of turns (notebook 04) -------------------------

SEQUENCE_ANSWER = QUARTER_Z * QUARTER_Y * QUARTER_X
_FULL_X, _FULL_Y, _FULL_Z = (_slip_quaternion(axis, math.pi / 2) for axis in np.eye(3))
SEQUENCE_MISTAKES: list[Mistake] = [
    (
        QUARTER_X * QUARTER_Y * QUARTER_Z,
        "the order reversed (q_x q_y q_z)",
        "'First q1, then q2, then q3' is q3 q2 q1: the first turn stands on the right. "
        "(Multiplying with ij = -k, the JPL convention, reverses every product and gives "
        "this too.)",
    ),
    (
        (QUARTER_X + QUARTER_Y + QUARTER_Z).normalized(),
        "adding the quaternions",
        "Rotations combine by multiplying, not adding.",
    ),
    (
        _FULL_Z * _FULL_Y * _FULL_X,
        "the full angle in each quaternion",
        "Each quarter turn is cos 45° + sin 45° (axis), half of 90°.",
    ),
]


@exercise(
    "ps-sequence-of-turns",
    task="An object turns 90° about x, then 90° about y, then 90° about z (fixed axes). "
    "Give the single unit quaternion of its final orientation.",
    accepts=QUATERNION_ACCEPTS,
    mistakes="the order reversed (or JPL's ij = -k); adding the quaternions; the full angle "
    "in each",
)
def judge_sequence_of_turns(answer: object) -> Feedback:
    """Judge ``q_z q_y q_x``, which is 90° about y: ``0.707 + 0.707j``.

    Examples
    --------
    >>> judge_sequence_of_turns(QUARTER_Y).correct
    True
    >>> judge_sequence_of_turns(QUARTER_X * QUARTER_Y * QUARTER_Z).correct
    False
    """
    return judge_quaternion(
        answer,
        SEQUENCE_ANSWER,
        "q = q_z q_y q_x = 0.707 + 0.707j: the three quarter turns together are one "
        "quarter turn about y. The reverse order, q_x q_y q_z, is a half turn about "
        "(1, 0, 1)/√2, which is why order matters.",
        SEQUENCE_MISTAKES,
    )


# ----- 6. reading a rotation off a quaternion (notebook 05) -------------------------------

READ_Q = Quaternion(-0.5, 0.5, 0.5, 0.5)


@exercise(
    "ps-read-rotation",
    task="What rotation does q = -0.5 + 0.5i + 0.5j + 0.5k represent? Answer (axis, angle "
    "in degrees).",
    accepts="(axis, angle): 3 numbers then an angle, e.g. ((1, 0, 0), 30)",
    mistakes="half the angle; the rotation the other way; the axis not normalised",
)
def judge_read_rotation(answer: object) -> Feedback:
    """Judge the reading of ``-0.5 + 0.5i + 0.5j + 0.5k``: 240° about (1, 1, 1)/√3,
    which is 120° about -(1, 1, 1)/√3.

    Examples
    --------
    >>> s = 1 / math.sqrt(3)
    >>> judge_read_rotation(((s, s, s), 240)).correct
    True
    >>> judge_read_rotation(((-s, -s, -s), 120)).correct
    True
    >>> judge_read_rotation(((s, s, s), 120)).correct
    False
    """
    return judge_reading(
        answer,
        READ_Q,
        "θ = 2·atan2(|v|, w) = 2·atan2(0.866, -0.5) = 240° about (1, 1, 1)/√3: the same "
        "rotation as 120° about -(1, 1, 1)/√3, which you read off "
        "-q = 0.5 - 0.5i - 0.5j - 0.5k.",
    )


# ----- 7. undoing a rotation: where was the point before? (notebooks 03, 05) --------------

UNDO_Q = Quaternion(0.5, 0.5, 0.5, 0.5)
UNDO_SEEN = (1.0, 2.0, 3.0)
UNDO_ANSWER = UNDO_Q.conjugate().rotate(UNDO_SEEN)
UNDO_MISTAKES: list[Mistake] = [
    (
        UNDO_Q.rotate(UNDO_SEEN),
        "turning the point again with q p q*",
        "That turns (1, 2, 3) a second time, forwards. To undo q, use q*: p = q* p' q.",
    ),
    (UNDO_SEEN, "the point as seen, not turned back", "Undo the rotation: p = q* p' q."),
]


@exercise(
    "ps-undo-rotation",
    task="A point was turned by q = 0.5 + 0.5i + 0.5j + 0.5k and is now at (1, 2, 3). "
    "Where was it before?",
    accepts=POINT_ACCEPTS,
    mistakes="q p' q* (turning again instead of back); the point unchanged",
)
def judge_undo_rotation(answer: object) -> Feedback:
    """Judge the point before the turn: ``q* (1, 2, 3) q = (2, 3, 1)``.

    Examples
    --------
    >>> judge_undo_rotation((2, 3, 1)).correct
    True
    >>> judge_undo_rotation((3, 1, 2)).correct
    False
    """
    return judge_point(
        answer,
        UNDO_ANSWER,
        "q is 120° about (1, 1, 1), which moves x to y, y to z, z to x; q* undoes it: "
        "p = q* p' q = (2, 3, 1). Check: q (2, 3, 1) q* = (1, 2, 3).",
        UNDO_MISTAKES,
    )


# ----- 8. slerp halfway, the shorter way (notebook 06) ------------------------------------

SLERP_FROM = QUARTER_X
SLERP_TO = -QUARTER_Y  # the same orientation as QUARTER_Y, written with the other sign
SLERP_ANSWER = slerp(SLERP_FROM, SLERP_TO, 0.5)
SLERP_MISTAKES: list[Mistake] = [
    (
        SLERP_FROM * (SLERP_FROM.conjugate() * SLERP_TO) ** 0.5,
        "halfway the long way round",
        "q0 · q1 < 0 here, so going straight from q0 towards q1 as written turns the long way. "
        "Use -q1 (the same orientation) first, as slerp does.",
    ),
    (
        (-SLERP_TO * SLERP_FROM.conjugate()) ** 0.5,
        "half of the turn from q0 to q1, not the orientation halfway",
        "That is the turn r^(1/2), r = q1 q0*. The orientation halfway "
        "is that turn applied after q0: r^(1/2) q0.",
    ),
]


@exercise(
    "ps-slerp-halfway",
    task="q0 = 0.707 + 0.707i and q1 = -0.707 - 0.707j are two orientations. Give the "
    "orientation halfway between them, along the shortest path (constant speed). " + ROUNDED_NOTE,
    accepts=QUATERNION_ACCEPTS,
    mistakes="the long way round (q1 used with its sign as written); half the relative "
    "turn without q0; the average (q0 + q1)/2 not normalised",
)
def judge_slerp_halfway(answer: object) -> Feedback:
    """Judge ``slerp(q0, q1, 0.5)``, which heads for ``-q1``.

    Examples
    --------
    >>> judge_slerp_halfway(SLERP_ANSWER).correct
    True
    >>> judge_slerp_halfway(((QUARTER_X + QUARTER_Y) / 2).normalized()).correct
    True
    """
    angle = angle_between(SLERP_FROM, SLERP_TO, degrees=True)
    return judge_quaternion(
        answer,
        SLERP_ANSWER,
        f"The two orientations are {angle:.4g}° apart. q0 · q1 < 0, so slerp heads for "
        "-q1 = 0.707 + 0.707j, and halfway is (q0 - q1)/|q0 - q1| = 0.816 + 0.408i + 0.408j, "
        f"{angle / 2:.4g}° from each.",
        SLERP_MISTAKES,
    )


# ----- 9. gimbal lock (notebook 07) -------------------------------------------------------

GIMBAL_YAW = 40.0
GIMBAL_TARGET = from_euler(GIMBAL_YAW, 90, 0, degrees=True)


def _roll_gives(roll_radians: float) -> Quaternion:
    return from_euler(0, math.pi / 2, roll_radians)


@exercise(
    "ps-gimbal-lock",
    task="Euler angles yaw, pitch, roll (intrinsic z-y'-x''). With pitch = 90°, yaw = 40° "
    "and roll = 0 give some orientation. Which roll, with yaw = 0 and pitch = 90°, gives "
    "the same orientation?",
    accepts="an angle: a number of degrees, or text such as '-40°' or '-2*pi/9'; " + ANGLE_RULE,
    mistakes="+40° (the sign); 0 (no roll can do it)",
)
def judge_gimbal_lock(answer: object) -> Feedback:
    """Judge the roll that copies yaw 40° at pitch 90°: ``-40°`` (or 320°).

    Examples
    --------
    >>> judge_gimbal_lock(-40).correct
    True
    >>> judge_gimbal_lock("-2*pi/9").correct
    True
    >>> judge_gimbal_lock(40).correct
    False
    """
    angle = read_angle(answer)
    if isinstance(angle, Feedback):
        return angle
    note = angle.match(lambda roll: same_up_to_sign(_roll_gives(roll), GIMBAL_TARGET))
    if note is not None:
        return Feedback(
            True,
            "At pitch 90° the roll axis has been turned onto the yaw axis (pointing down it), "
            "so roll -40° does what yaw 40° does: yaw and roll are one degree of freedom "
            "there. That is gimbal lock." + note,
        )
    opposite = from_euler(-GIMBAL_YAW, 90, 0, degrees=True)
    note = angle.match(lambda roll: same_up_to_sign(_roll_gives(roll), opposite))
    if note is not None:
        return mistake(
            "the right size with the wrong sign",
            "At pitch +90° the roll axis (the object's x) points along -z, so a roll turns "
            "it the other way round z from a yaw." + note,
        )
    if angle.match(lambda roll: abs(math.remainder(roll, 2 * math.pi)) < 1e-3) is not None:
        return mistake(
            "no roll at all",
            "Roll 0 leaves the orientation of yaw 0, pitch 90°. Move the roll slider in the "
            "gimbal-lock demo of notebook 07 and watch which way the object turns.",
        )
    return Feedback(False, "That roll gives a different orientation. Try the gimbal demo.")


# ----- 10. the small step that, repeated, makes a turn (notebook 06) ----------------------

STEP_TURN = Quaternion.from_axis_angle((0, 0, 1), 120, degrees=True)
STEP_COUNT = 60
STEP_ANSWER = STEP_TURN ** (1 / STEP_COUNT)
STEP_MISTAKES: list[Mistake] = [
    (
        STEP_TURN / STEP_COUNT,
        "q divided by 60",
        "q / 60 has norm 1/60, so it is not a rotation (it shrinks). Divide the angle: q^(1/60).",
    ),
    (
        STEP_TURN ** (-1 / STEP_COUNT),
        "a step the other way",
        "q^(-1/60) turns backwards; the step is q^(1/60).",
    ),
    (
        Quaternion.from_axis_angle((0, 0, 1), 4, degrees=True),
        "a 4° step",
        "A quaternion holds half the angle of its turn: cos(φ) + sin(φ) k turns by 2φ. "
        "Work out the step's turn in degrees first, then halve it for the quaternion.",
    ),
    (
        Quaternion.from_axis_angle((0, 0, 1), 1, degrees=True),
        "a 1° step",
        "from_axis_angle halves the angle for you: give it the angle of the step's turn "
        "itself, 120° shared out over 60 steps.",
    ),
]


@exercise(
    "ps-small-step",
    task="q = 0.5 + 0.866k turns by 120° about z. Give the unit quaternion s of the small "
    "step that, done 60 times, gives q. " + ROUNDED_NOTE,
    accepts=QUATERNION_ACCEPTS,
    mistakes="q / 60 (not a rotation); the step backwards; 4° or 1° steps (the half angle "
    "counted twice or not at all)",
)
def judge_small_step(answer: object) -> Feedback:
    """Judge ``s = q ** (1/60)``: 2° about z, ``cos 1° + sin 1° k``.

    Examples
    --------
    >>> judge_small_step(STEP_TURN ** (1 / 60)).correct
    True
    >>> judge_small_step(STEP_TURN / 60).correct
    False
    """
    return judge_quaternion(
        answer,
        STEP_ANSWER,
        "s = q^(1/60) = cos 1° + sin 1° k ≈ 0.99985 + 0.017452k, a 2° turn: 60 of them "
        "make 120°. For a matrix this needs an eigen-decomposition; for q it is q ** (1/60).",
        STEP_MISTAKES,
    )


# ----- 11. slerp in closed form, a third of the way (notebook 06) -------------------------

CLOSED_FORM_END = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
CLOSED_FORM_ANSWER = Quaternion.from_axis_angle((1, 0, 0), 30, degrees=True)
_CHORD = (2 / 3) * Quaternion(1.0).to_array() + (1 / 3) * CLOSED_FORM_END.to_array()
CLOSED_FORM_MISTAKES: list[Mistake] = [
    (
        Quaternion(*(_CHORD / np.linalg.norm(_CHORD))),
        "nlerp, not slerp",
        "Weights 2/3 and 1/3 are nlerp's: close, but not constant speed. Slerp's weights are "
        "sin((1 − t)Ω)/sin Ω and sin(tΩ)/sin Ω, with cos Ω = q0 · q1.",
    ),
    (
        Quaternion.from_axis_angle((1, 0, 0), 60, degrees=True),
        "t and 1 − t swapped (two thirds of the way)",
        "The weight of q0 is sin((1 − t)Ω)/sin Ω: at t = 0 it is 1.",
    ),
    (
        Quaternion(*(_CHORD)),
        "the weighted sum, not of norm 1",
        "With slerp's sine weights the sum has norm 1 by itself; with 2/3 and 1/3 it does not.",
    ),
]


@exercise(
    "ps-slerp-closed-form",
    task="q0 = 1 and q1 = cos 45° + sin 45° i (90° about x). Use slerp's closed form, "
    "(sin((1 − t)Ω) q0 + sin(tΩ) q1) / sin Ω with cos Ω = q0 · q1, to give the orientation "
    "at t = 1/3.",
    accepts=QUATERNION_ACCEPTS,
    mistakes="nlerp's weights 2/3 and 1/3; t and 1 − t swapped; the unnormalised chord",
)
def judge_slerp_closed_form(answer: object) -> Feedback:
    """Judge ``cos 15° + sin 15° i``: Ω = 45°, weights sin 30°/sin 45° and sin 15°/sin 45°.

    Examples
    --------
    >>> judge_slerp_closed_form(CLOSED_FORM_ANSWER).correct
    True
    >>> judge_slerp_closed_form(CLOSED_FORM_MISTAKES[1][0]).mistake
    't and 1 − t swapped (two thirds of the way)'
    """
    return judge_quaternion(
        answer,
        CLOSED_FORM_ANSWER,
        "Ω = 45°, so q = (sin 30° · 1 + sin 15° q1) / sin 45° = cos 15° + sin 15° i "
        "≈ 0.965926 + 0.258819i: 30° about x, a third of the 90°.",
        CLOSED_FORM_MISTAKES,
    )


# ----- 12. -q on the projected 3-sphere (notebook 06) -------------------------------------

OPPOSITE_GIVEN = np.array([0.0, 0.5, 0.0])
OPPOSITE_ANSWER = -OPPOSITE_GIVEN / (OPPOSITE_GIVEN @ OPPOSITE_GIVEN)
OPPOSITE_MISTAKES: list[Mistake] = [
    (-OPPOSITE_GIVEN, "−p, the point mirrored", "−q lands opposite, but not at the same distance."),
    (OPPOSITE_GIVEN, "p itself", "q and −q are one orientation, but two points of the sphere."),
    (
        -OPPOSITE_GIVEN * 2,
        "−p doubled",
        "Find q from p first: w = (1 − |p|²)/(1 + |p|²), (x, y, z) = 2p/(1 + |p|²).",
    ),
]


@exercise(
    "ps-sphere-opposite",
    task="Stereographic projection from −1, p = (x, y, z) / (1 + w), puts a unit quaternion q "
    "at p = (0, 0.5, 0). Where does it put −q?",
    accepts=POINT_ACCEPTS,
    mistakes="−p; p itself; −p doubled",
)
def judge_sphere_opposite(answer: object) -> Feedback:
    """Judge ``−p / |p|² = (0, −2, 0)``: q = 0.6 + 0.8j, −q = −0.6 − 0.8j.

    Examples
    --------
    >>> judge_sphere_opposite((0, -2, 0)).correct
    True
    >>> judge_sphere_opposite((0, -0.5, 0)).mistake
    '−p, the point mirrored'
    """
    return judge_projected_point(
        answer,
        OPPOSITE_ANSWER,
        "q = 0.6 + 0.8j, so −q = −0.6 − 0.8j lands at (0, −0.8, 0) / 0.4 = (0, −2, 0): the "
        "opposite direction, at distance 1/|p| = 2 (outside the unit sphere, as w < 0).",
        OPPOSITE_MISTAKES,
        "Not that. Recover q from p, negate it, and project −q.",
    )


# ----- 13. a keyframe's sign, against the previous key (notebook 06) ----------------------

KEY_PREVIOUS = Quaternion(0.5, 0, 0, 0.866).normalized()  # 120° about z
KEY_STORED = Quaternion(0.5, 0, 0, -0.866).normalized()  # 240° about z, stored with w >= 0
KEY_ANSWER = -KEY_STORED


@exercise(
    "ps-keyframe-sign",
    task="Three keyframes: k0 = 1, k1 = 0.5 + 0.866k, and k2 = 0.5 − 0.866k (as from_matrix "
    "stored it, w ≥ 0). Give k2 with its sign chosen for the animation through the keys. "
    + ROUNDED_NOTE,
    accepts=QUATERNION_ACCEPTS + " (here the sign matters)",
    mistakes="k2 as stored (or chosen against the first key, which keeps it); not of norm 1",
)
def judge_keyframe_sign(answer: object) -> Feedback:
    """Judge ``−k2 = −0.5 + 0.866k``: k1 · k2 < 0, so k2 flips (and k0 · k2 would not).

    Examples
    --------
    >>> judge_keyframe_sign(-KEY_STORED).correct
    True
    >>> judge_keyframe_sign(KEY_STORED).mistake
    'k2 as stored, or chosen against the first key'
    """
    q = read_quaternion(answer)
    if isinstance(q, Feedback):
        return q
    if close(q.to_array(), KEY_ANSWER.to_array()):
        return Feedback(
            True,
            "k1 · k2 = 0.25 − 0.75 = −0.5 < 0, so the animation uses −k2 = −0.5 + 0.866k: "
            "each key against the previous key. Against k0 (dot 0.5) it would stay, and the "
            "step from k1 would go the long way, 240° instead of 120°." + rounded_note(q),
        )
    rounded = rounded_too_far(q, KEY_ANSWER)
    if rounded is not None:
        return rounded
    if close(q.to_array(), KEY_STORED.to_array()):
        return mistake(
            "k2 as stored, or chosen against the first key",
            "Compare k2 with the key just before it, k1: their dot product decides.",
        )
    if same_up_to_sign(q.normalized() if q.norm() > 0 else q, KEY_ANSWER):
        return mistake(
            "the right key, but not of norm 1",
            "0.866 is rounded: normalise first (q.normalized()).",
        )
    return Feedback(False, "Not that key. It is k2 or −k2: which one has k1 · k2 ≥ 0?")


# ----- 14. the rings' axes of a gimbal (notebook 07) ---------------------------------------

GIMBAL_PITCH = 25.0
GIMBAL_AXES_ANSWER = 90.0 - GIMBAL_PITCH
GIMBAL_AXES_MISTAKES: list[Mistake] = [
    (GIMBAL_PITCH, "the pitch itself", "Pitch tilts the roll axis out of the horizontal."),
    (90.0, "the angle at rest", "At rest the axes are at right angles; pitch changes that."),
    (0.0, "gimbal lock", "The axes line up only at pitch ±90°."),
    (180 - GIMBAL_AXES_ANSWER, "the angle between the arrows, not the lines", "An axis is a line."),
]


@exercise(
    "ps-gimbal-axes-angle",
    task="A three-ring gimbal at yaw 50°, pitch 25°, roll 10°. What is the angle between the "
    "axes of its outer (yaw) and inner (roll) rings?",
    accepts="an angle: a number of degrees, or text such as '30°'; " + ANGLE_RULE,
    mistakes="the pitch itself; 90° (at rest); 0° (gimbal lock); 115° (arrows, not lines)",
)
def judge_gimbal_axes_angle(answer: object) -> Feedback:
    """Judge ``90° − 25° = 65°``: yaw and roll do not change it, only pitch does.

    Examples
    --------
    >>> judge_gimbal_axes_angle(65).correct
    True
    >>> judge_gimbal_axes_angle(25).mistake
    'the pitch itself'
    """
    return judge_angle(
        answer,
        GIMBAL_AXES_ANSWER,
        "65° = 90° − 25°: yaw turns both axes together and roll turns about the roll axis "
        "itself, so only the pitch changes the angle; at pitch ±90° it is 0 (gimbal lock).",
        GIMBAL_AXES_MISTAKES,
        "Not that. The roll axis is x turned by the pitch (then the yaw); the yaw axis is z.",
    )
