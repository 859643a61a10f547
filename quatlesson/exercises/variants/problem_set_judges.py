"""The judges of the problem set's variants: each computes, from a variant's numbers, the
right answer and the answers of the same named mistakes as the checkers of
:mod:`quatlesson.exercises.problem_set` (which judge the fixed variant, seed 0), the
same way each slip computes them. An answer key: it stays with the teacher and the grader.
"""

from __future__ import annotations

import cmath
import math

import numpy as np

from quatlesson.alternatives import from_euler
from quatlesson.exercises.animating import judge_angle, judge_projected_point
from quatlesson.exercises.answers import (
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
from quatlesson.exercises.composing import judge_axis_angle
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.rotating import Mistake, judge_point, judge_quaternion, named_mistakes
from quatlesson.exercises.variants.judge_parts import add_judge, slip_quaternion, turn_quaternion
from quatlesson.exercises.variants.judging import VariantJudge, per_variant, register_judge
from quatlesson.exercises.variants.problem_set import fraction_text
from quatlesson.exercises.variants.seeds import (
    Numbers,
    axis_name,
    number_text,
    point_text,
    quaternion_text,
)
from quatlesson.quaternion import Quaternion, slerp


def root_text(square: float) -> str:
    """The square root of a whole number as a task writes it: ``2``, or ``√3``.

    Examples
    --------
    >>> root_text(4.0), root_text(3.0)
    ('2', '√3')
    """
    root = math.sqrt(square)
    return number_text(root) if abs(root - round(root)) < 1e-9 else f"√{number_text(square)}"


def direction_text(axis: object) -> str:
    """A unit axis as a hand would write it: ``x``, ``(1, 1, 1)/√3``, else its numbers.

    Examples
    --------
    >>> direction_text((0, 0, -1)), direction_text(np.ones(3) / math.sqrt(3))
    ('-z', '(1, 1, 1)/√3')
    >>> direction_text((0.6, 0.8, 0))
    '(3, 4, 0)/5'
    """
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    for scale in range(1, 6):
        whole = axis / np.abs(axis[np.abs(axis) > 1e-9]).min() * scale
        if np.allclose(whole, np.round(whole), atol=1e-9) and np.abs(whole).max() <= 5:
            whole = np.round(whole) + 0.0
            square = float(whole @ whole)
            return axis_name(whole) if square == 1 else f"{point_text(whole)}/{root_text(square)}"
    return point_text(axis)


# ----- 1. ps-complex-2d ----------------------------------------------------------------------


def _complex_parts(numbers: Numbers) -> tuple[complex, float, int]:
    degrees = numbers["degrees"]
    return complex(*numbers["point"]), math.radians(degrees), degrees


@per_variant
def complex_mistakes(numbers: Numbers) -> list[Mistake]:
    point, angle, degrees = _complex_parts(numbers)
    return [
        (
            point * cmath.exp(-1j * angle),
            f"a turn clockwise (by -{degrees}°)",
            "Multiplying by e^{iθ} with θ > 0 turns counterclockwise; e^{-iθ} turns the other way.",
        ),
        (
            point * complex(math.cos(degrees), math.sin(degrees)),
            "degrees given to cos and sin",
            f"math.cos and math.sin take radians: use math.radians({degrees}), or "
            "cmath.exp(1j * θ) with θ in radians.",
        ),
        (
            point + cmath.exp(1j * angle),
            "adding e^{iθ} instead of multiplying",
            "A rotation multiplies: z' = z e^{iθ}. Adding moves the point, it does not turn it.",
        ),
        (
            point * 1j,
            "a quarter turn (multiplying by i)",
            f"Multiplying by i turns by 90°; this asks for {degrees}°: multiply by "
            f"e^{{i·{degrees}°}}.",
        ),
    ]


def _turn_text(degrees: float) -> str:
    """``e^{iθ}`` as ``cos θ + i sin θ``, each part to 3 decimals.

    Examples
    --------
    >>> _turn_text(120)
    '-0.5 + 0.866i'
    """
    angle = math.radians(degrees)
    return quaternion_text((math.cos(angle), math.sin(angle)))


@per_variant
def right_complex_2d(numbers: Numbers) -> complex:
    point, angle, _ = _complex_parts(numbers)
    return point * cmath.exp(1j * angle)


def judge_complex_2d(answer: object, numbers: Numbers) -> Feedback:
    """Judge the point turned in the plane: ``z e^{iθ}``.

    Examples
    --------
    >>> judge_complex_2d((1j) * (1 + 1j), {"point": (1, 1), "degrees": 90}).correct
    True
    """
    point, _, degrees = _complex_parts(numbers)
    z = read_point2d(answer)
    if isinstance(z, Feedback):
        return z
    right = right_complex_2d(numbers)
    length = f"{root_text(abs(point) ** 2)} ≈ {abs(point):.4g}"
    if close(z, right):
        return Feedback(
            True,
            f"z' = ({quaternion_text((point.real, point.imag))}) e^{{i·{degrees}°}} = "
            f"({quaternion_text((point.real, point.imag))})({_turn_text(degrees)}) ≈ "
            f"{right.real:.4g} + {right.imag:.4g}i: the point ({right.real:.4g}, "
            f"{right.imag:.4g}). Its length is still {length}.",
        )
    named = find_mistake(z, named_mistakes(complex_mistakes(numbers)))
    if named is not None:  # a Feedback of a mistake is falsy: compare with None
        return named
    if abs(abs(z) - abs(point)) > 1e-3:
        return Feedback(
            False,
            f"Your point is at distance {abs(z):.4g} from the origin; a rotation keeps "
            f"the distance, {length}. Multiply by e^{{iθ}}, which has |e^{{iθ}}| = 1.",
        )
    return Feedback(False, f"Right distance, wrong angle. Multiply by e^{{iθ}}, θ = {degrees}°.")


add_judge(
    "ps-complex-2d",
    judge_complex_2d,
    right_complex_2d,
    complex_mistakes,
    'point = complex(*numbers["point"])\n'
    'answer = point * cmath.exp(1j * math.radians(numbers["degrees"]))\n',
)


# ----- 2. ps-inverse -------------------------------------------------------------------------


@per_variant
def inverse_mistakes(numbers: Numbers) -> list[Mistake]:
    q = Quaternion(*numbers["q"])
    square, norm = q.norm_squared(), number_text(q.norm())
    inverse = q.inverse()
    return [
        (q.conjugate(), "the conjugate q* alone", f"q q* = |q|² = {square}, not 1: divide "
         "the conjugate by |q|²."),
        (q.conjugate() / q.norm(), "q* divided by |q|", f"q q*/|q| = |q| = {norm}, not 1: "
         f"divide by |q|² = {square}, not by |q|."),
        (q / square, "q divided by |q|², without the conjugate",
         "The vector part changes sign: q⁻¹ = q* / |q|²."),
        (-q, "-q", "-q is q times -1; the inverse satisfies q q⁻¹ = 1."),
        (-inverse, "-q⁻¹", "As rotations q⁻¹ and -q⁻¹ are the same, but here the number is "
         "asked: q q⁻¹ = 1, while q (-q⁻¹) = -1."),
    ]  # fmt: skip


def judge_inverse(answer: object, numbers: Numbers) -> Feedback:
    """Judge ``q⁻¹ = q* / |q|²``; the sign matters, and the parts are checked to 1e-4.

    Examples
    --------
    >>> judge_inverse((0.5, -0.5, 0, 0), {"q": (1, 1, 0, 0)}).correct
    True
    """
    q = Quaternion(*numbers["q"])
    given = read_quaternion(answer)
    if isinstance(given, Feedback):
        return given
    if close(given, q.inverse(), tol=1e-4):
        squares = " + ".join(str(c * c) for c in numbers["q"] if c)
        return Feedback(
            True,
            f"|q|² = {squares} = {q.norm_squared()}, so q⁻¹ = q*/{q.norm_squared()} = "
            f"{quaternion_text(q.inverse())}; check: q q⁻¹ = q q*/{q.norm_squared()} = "
            f"{q.norm_squared()}/{q.norm_squared()} = 1.",
        )
    otherwise = Feedback(False, f"q times your answer is {q * given}, not 1. Try q* / |q|².")
    return find_mistake(
        given, named_mistakes(inverse_mistakes(numbers)), _close_exact, otherwise=otherwise
    )


def _close_exact(a: object, b: object) -> bool:
    """Close within 1e-4: the inverse's parts are exact fractions, so be strict."""
    return close(a, b, 1e-4)


add_judge(
    "ps-inverse",
    judge_inverse,
    lambda numbers: Quaternion(*numbers["q"]).inverse(),
    inverse_mistakes,
    'q = Quaternion(*numbers["q"])\nanswer = q.conjugate() / q.norm_squared()\n',
)


# ----- 3. ps-vector-to-vector ----------------------------------------------------------------


@per_variant
def _directions(numbers: Numbers) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    u, v = np.array(numbers["u"], dtype=float), np.array(numbers["v"], dtype=float)
    cross = np.cross(u, v)
    angle = math.acos(u @ v / (np.linalg.norm(u) * np.linalg.norm(v)))
    return u, v, cross, angle


@per_variant
def vector_mistakes(numbers: Numbers) -> list[Mistake]:
    _, _, cross, angle = _directions(numbers)
    length = float(np.linalg.norm(cross))
    half_degrees = number_text(math.degrees(angle) / 2)
    return [
        (Quaternion.from_axis_angle(-cross, angle), "the turn from v to u",
         "The axis v × u turns the other way; the axis of the turn from u to v is u × v "
         "(right-hand rule)."),
        (slip_quaternion(cross / length, angle), "the full angle in cos and sin",
         f"q = cos(θ/2) + sin(θ/2)(axis): half of {number_text(math.degrees(angle))}° goes "
         "into cos and sin."),
        (slip_quaternion(cross, angle / 2), "the axis not normalised",
         f"u × v = {point_text(cross)} has length {root_text(length ** 2)}: divide it by "
         "its length before using it in q."),
        (slip_quaternion(cross / length, math.degrees(angle) / 2),
         "degrees given to cos and sin",
         f"math.cos and math.sin take radians: use math.radians({half_degrees})."),
    ]  # fmt: skip


@per_variant
def right_vector_to_vector(numbers: Numbers) -> Quaternion:
    _, _, cross, angle = _directions(numbers)
    return Quaternion.from_axis_angle(cross, angle)


def judge_vector_to_vector(answer: object, numbers: Numbers) -> Feedback:
    """Judge the smallest turn from u to v: the angle between them about u × v.

    Examples
    --------
    >>> right = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> judge_vector_to_vector(right, {"u": (1, 0, 0), "v": (0, 1, 0)}).correct
    True
    """
    u, v, cross, angle = _directions(numbers)
    right = right_vector_to_vector(numbers)
    q = read_quaternion(answer)
    if not isinstance(q, Feedback) and abs(q.norm() - 1) <= 1e-6:
        turned = q.rotate(u)
        takes_u_to_v = close(turned / np.linalg.norm(turned), v / np.linalg.norm(v))
        if takes_u_to_v and not same_up_to_sign(q, right):
            degrees = math.degrees(q.to_axis_angle()[1])
            return Feedback(
                False,
                f"Your q does take u to v, but it turns by {degrees:.4g}°: the smallest turn "
                "is about the axis perpendicular to both, u × v, by the angle between them.",
            )
    cosine, degrees = number_text(math.cos(angle)), number_text(math.degrees(angle))
    half = number_text(math.degrees(angle) / 2)
    return judge_quaternion(
        answer,
        right,
        f"The axis is u × v = {point_text(cross)}, normalised to {point_text(cross)}/"
        f"{root_text(float(cross @ cross))}; the angle is acos(u·v / (|u||v|)) = "
        f"acos({cosine}) = {degrees}°, so q = cos {half}° + sin {half}° (axis) = "
        f"{quaternion_text(right)}.",
        vector_mistakes(numbers),
    )


add_judge(
    "ps-vector-to-vector",
    judge_vector_to_vector,
    right_vector_to_vector,
    vector_mistakes,
    'u, v = np.array(numbers["u"], dtype=float), np.array(numbers["v"], dtype=float)\n'
    "axis = np.cross(u, v)\n"
    "angle = math.acos(u @ v / (np.linalg.norm(u) * np.linalg.norm(v)))\n"
    "answer = Quaternion.from_axis_angle(axis, angle)\n",
)


# ----- 4. ps-composition-order ---------------------------------------------------------------


def _two_turns(numbers: Numbers) -> tuple[Quaternion, Quaternion, str, str]:
    first, second = numbers["first_axis"], numbers["second_axis"]
    return (
        turn_quaternion(first, 90),
        turn_quaternion(second, 90),
        axis_name(first),
        axis_name(second),
    )


@per_variant
def order_mistakes(numbers: Numbers) -> list[Mistake]:
    q1, q2, a, b = _two_turns(numbers)
    point = numbers["point"]
    return [
        ((q1 * q2).rotate(point), f"the order reversed (first {b}, then {a})",
         "'First q1, then q2' is q2 q1: the first rotation stands next to p, "
         "p' = q2 (q1 p q1*) q2*."),
        ((q2 * q1).conjugate().rotate(point), "both turns the other way",
         "That is q* p q for each: it undoes the rotations. Rotating is q p q*."),
        ((q1 * q2).conjugate().rotate(point), "ij = -k (the JPL convention)",
         f"Multiplying with ij = -k reverses every product, so both q_{b} q_{a} and q p q* "
         f"come out turned round. This course uses Hamilton's ij = k: p' = q p q* with "
         f"q = q_{b} q_{a}."),
        (q1.rotate(point), "only the first turn", f"Then turn the result about {b}."),
        (q2.rotate(point), f"only the turn about {b}", f"Turn about {a} first."),
    ]  # fmt: skip


@per_variant
def right_composition_order(numbers: Numbers) -> np.ndarray:
    q1, q2, _, _ = _two_turns(numbers)
    return (q2 * q1).rotate(numbers["point"])


def judge_composition_order(answer: object, numbers: Numbers) -> Feedback:
    """Judge the point after 90° about one axis, then 90° about another.

    Examples
    --------
    >>> numbers = {"point": (1, 2, 3), "first_axis": (1, 0, 0), "second_axis": (0, 1, 0)}
    >>> judge_composition_order((2, -3, -1), numbers).correct
    True
    """
    q1, _, a, b = _two_turns(numbers)
    halfway, right = q1.rotate(numbers["point"]), right_composition_order(numbers)
    return judge_point(
        answer,
        right,
        f"90° about {a} takes {point_text(numbers['point'])} to {point_text(halfway)}; then "
        f"90° about {b} takes that to {point_text(right)}. In one go: q = q_{b} q_{a}, "
        "p' = q p q*.",
        order_mistakes(numbers),
    )


add_judge(
    "ps-composition-order",
    judge_composition_order,
    right_composition_order,
    order_mistakes,
    'q1 = Quaternion.from_axis_angle(numbers["first_axis"], 90, degrees=True)\n'
    'q2 = Quaternion.from_axis_angle(numbers["second_axis"], 90, degrees=True)\n'
    'answer = (q2 * q1).rotate(numbers["point"])\n',
)


# ----- 5. ps-sequence-of-turns ---------------------------------------------------------------


def _three_turns(numbers: Numbers) -> list[Quaternion]:
    return [
        turn_quaternion(axis, degrees) for axis, degrees in zip(numbers["axes"], numbers["degrees"])
    ]


@per_variant
def sequence_mistakes(numbers: Numbers) -> list[Mistake]:
    q1, q2, q3 = _three_turns(numbers)
    n1, n2, n3 = (axis_name(axis) for axis in numbers["axes"])
    f1, f2, f3 = (
        slip_quaternion(axis, math.radians(degrees))
        for axis, degrees in zip(numbers["axes"], numbers["degrees"])
    )
    return [
        (q1 * q2 * q3, f"the order reversed (q_{n1} q_{n2} q_{n3})",
         "'First q1, then q2, then q3' is q3 q2 q1: the first turn stands on the right. "
         "(Multiplying with ij = -k, the JPL convention, reverses every product and gives "
         "this too.)"),
        ((q1 + q2 + q3).normalized(), "adding the quaternions",
         "Rotations combine by multiplying, not adding."),
        (f3 * f2 * f1, "the full angle in each quaternion",
         "Each turn's quaternion is cos(θ/2) + sin(θ/2)(axis), half of its angle: "
         + ", ".join(f"cos {number_text(d / 2)}° + sin {number_text(d / 2)}° (axis) for "
                     f"{d}°" for d in dict.fromkeys(numbers["degrees"])) + "."),
    ]  # fmt: skip


def _turn_words(q: Quaternion) -> str:
    """How far q turns, and about which axis, as a sentence says it.

    Examples
    --------
    >>> _turn_words(Quaternion(1, 1, 0, 0).normalized())
    '90° about x'
    >>> _turn_words(Quaternion(0, 1, 0, 1).normalized())
    '180° about (1, 0, 1)/√2'
    """
    axis, angle = q.to_axis_angle(degrees=True)
    return f"{angle:.4g}° about {direction_text(axis)}"


@per_variant
def right_sequence_of_turns(numbers: Numbers) -> Quaternion:
    q1, q2, q3 = _three_turns(numbers)
    return q3 * q2 * q1


def judge_sequence_of_turns(answer: object, numbers: Numbers) -> Feedback:
    """Judge the orientation after three turns about fixed axes: ``q3 q2 q1``.

    Examples
    --------
    >>> numbers = {"axes": ((1, 0, 0), (0, 1, 0), (0, 0, 1)), "degrees": (90, 90, 90)}
    >>> judge_sequence_of_turns(Quaternion(1, 0, 1, 0).normalized(), numbers).correct
    True
    """
    right = right_sequence_of_turns(numbers)
    q1, q2, q3 = _three_turns(numbers)
    names = [axis_name(a) for a in numbers["axes"]]
    return judge_quaternion(
        answer,
        right,
        f"q = q_{names[2]} q_{names[1]} q_{names[0]} = {quaternion_text(right)}: "
        f"{_turn_words(right)}. The reverse order, q_{names[0]} q_{names[1]} q_{names[2]}, "
        f"is {_turn_words(q1 * q2 * q3)}, which is why order matters.",
        sequence_mistakes(numbers),
    )


add_judge(
    "ps-sequence-of-turns",
    judge_sequence_of_turns,
    right_sequence_of_turns,
    sequence_mistakes,
    "q1, q2, q3 = (\n"
    "    Quaternion.from_axis_angle(axis, angle, degrees=True)\n"
    '    for axis, angle in zip(numbers["axes"], numbers["degrees"])\n'
    ")\n"
    "answer = q3 * q2 * q1\n",
)


# ----- 6. ps-read-rotation -------------------------------------------------------------------


@per_variant
def _reading(numbers: Numbers) -> tuple[Quaternion, np.ndarray, float]:
    q = Quaternion(*numbers["q"])
    length = float(np.linalg.norm(q.vector))
    return q, np.asarray(q.vector) / length, math.degrees(2 * math.atan2(length, q.w))


HALF_ANGLE = "half the angle (the factor 2 forgotten)"
HALF_ANGLE_ADVICE = "w = cos(θ/2), so θ is twice the angle whose cosine is w: θ = 2·atan2(|v|, w)."


@per_variant
def read_mistakes(numbers: Numbers) -> list[Mistake]:
    """The readings' slips as notebook 05's quiz names them, then atan2(|v|, w) without
    its factor 2 about v/|v| (for w < 0 that is not half of the smaller turn)."""
    q, axis, degrees = _reading(numbers)
    smaller_axis, smaller = q.normalized().to_axis_angle()
    return [
        (Quaternion.from_axis_angle(smaller_axis, smaller / 2), HALF_ANGLE, HALF_ANGLE_ADVICE),
        (Quaternion.from_axis_angle(-smaller_axis, smaller), "the rotation the other way",
         "The axis is v/|v|, with v = (x, y, z) as written in q, and the angle "
         "2·atan2(|v|, w) turns counterclockwise about it (right-hand rule)."),
        (turn_quaternion(axis, degrees / 2), HALF_ANGLE, HALF_ANGLE_ADVICE),
    ]  # fmt: skip


def read_slips(numbers: Numbers) -> list[tuple[object, str]]:
    """The answers the slips give, written as a student writes them: (axis, degrees)."""
    q, axis, degrees = _reading(numbers)
    return [
        ((tuple(axis), degrees / 2), HALF_ANGLE),
        ((tuple(-axis), degrees), "the rotation the other way"),
        ((tuple(q.vector), degrees), "the axis not normalised"),
    ]


def judge_read_rotation(answer: object, numbers: Numbers) -> Feedback:
    """Judge the reading ``(axis, angle)`` of q: ``θ = 2·atan2(|v|, w)``, ``axis = v/|v|``.

    Examples
    --------
    >>> judge_read_rotation(((0, 0, 1), 270), {"q": (-0.5 ** 0.5, 0, 0, 0.5 ** 0.5)}).correct
    True
    """
    q, axis, degrees = _reading(numbers)
    length = float(np.linalg.norm(q.vector))
    return judge_axis_angle(
        answer,
        q.normalized(),
        f"θ = 2·atan2(|v|, w) = 2·atan2({length:.3g}, {q.w:.3g}) = {degrees:.4g}° about "
        f"{direction_text(axis)}: the same rotation as {360 - degrees:.4g}° about "
        f"{direction_text(-axis)}, which you read off -q = {quaternion_text(-q)}.",
        read_mistakes(numbers),
    )


register_judge(
    VariantJudge(
        "ps-read-rotation",
        judge_read_rotation,
        lambda numbers: (tuple(_reading(numbers)[1]), _reading(numbers)[2]),
        read_slips,
        'q = Quaternion(*numbers["q"])\n'
        "length = np.linalg.norm(q.vector)\n"
        "answer = (q.vector / length, math.degrees(2 * math.atan2(length, q.w)))\n",
    )
)


# ----- 7. ps-undo-rotation -------------------------------------------------------------------


@per_variant
def undo_mistakes(numbers: Numbers) -> list[Mistake]:
    q, seen = Quaternion(*numbers["q"]), numbers["seen"]
    return [
        (q.rotate(seen), "turning the point again with q p q*",
         f"That turns {point_text(seen)} a second time, forwards. To undo q, use q*: "
         "p = q* p' q."),
        (tuple(seen), "the point as seen, not turned back", "Undo the rotation: p = q* p' q."),
    ]  # fmt: skip


@per_variant
def right_undo_rotation(numbers: Numbers) -> np.ndarray:
    return Quaternion(*numbers["q"]).conjugate().rotate(numbers["seen"])


def judge_undo_rotation(answer: object, numbers: Numbers) -> Feedback:
    """Judge the point before the turn: ``q* p' q``.

    Examples
    --------
    >>> judge_undo_rotation((2, 3, 1), {"q": (0.5, 0.5, 0.5, 0.5), "seen": (1, 2, 3)}).correct
    True
    """
    right = right_undo_rotation(numbers)
    return judge_point(
        answer,
        right,
        f"q is {_turn_words(Quaternion(*numbers['q']))}; q* undoes it: p = q* p' q = "
        f"{point_text(right)}. Check: q {point_text(right)} q* = "
        f"{point_text(numbers['seen'])}.",
        undo_mistakes(numbers),
    )


add_judge(
    "ps-undo-rotation",
    judge_undo_rotation,
    right_undo_rotation,
    undo_mistakes,
    'q = Quaternion(*numbers["q"])\nanswer = q.conjugate().rotate(numbers["seen"])\n',
)


# ----- 8. ps-slerp-halfway -------------------------------------------------------------------


def orientations(numbers: Numbers) -> tuple[Quaternion, Quaternion]:
    return Quaternion(*numbers["q0"]).normalized(), Quaternion(*numbers["q1"]).normalized()


@per_variant
def slerp_mistakes(numbers: Numbers) -> list[Mistake]:
    q0, q1 = orientations(numbers)
    return [
        (q0 * (q0.conjugate() * q1) ** 0.5, "halfway the long way round",
         "q0 · q1 < 0 here, so going straight from q0 towards q1 as written turns the long "
         "way. Use -q1 (the same orientation) first, as slerp does."),
        ((-q1 * q0.conjugate()) ** 0.5,
         "half of the turn from q0 to q1, not the orientation halfway",
         "That is the turn r^(1/2), r = q1 q0*. The orientation halfway is that turn applied "
         "after q0: r^(1/2) q0."),
    ]  # fmt: skip


def judge_slerp_halfway(answer: object, numbers: Numbers) -> Feedback:
    """Judge ``slerp(q0, q1, 0.5)``, which heads for ``-q1`` when ``q0 · q1 < 0``.

    Examples
    --------
    >>> numbers = {"q0": (1, 0, 0, 0), "q1": (-0.5 ** 0.5, 0, 0, -0.5 ** 0.5)}
    >>> judge_slerp_halfway(Quaternion.from_axis_angle((0, 0, 1), 45, degrees=True),
    ...                     numbers).correct
    True
    """
    q0, q1 = orientations(numbers)
    right = slerp(q0, q1, 0.5)
    angle = math.degrees(2 * math.acos(min(1.0, abs(q0.to_array() @ q1.to_array()))))
    return judge_quaternion(
        answer,
        right,
        f"The two orientations are {angle:.4g}° apart. q0 · q1 < 0, so slerp heads for "
        f"-q1 = {quaternion_text(-q1)}, and halfway is (q0 - q1)/|q0 - q1| = "
        f"{quaternion_text(right)}, "
        f"{angle / 2:.4g}° from each.",
        slerp_mistakes(numbers),
    )


add_judge(
    "ps-slerp-halfway",
    judge_slerp_halfway,
    lambda numbers: slerp(*orientations(numbers), 0.5),
    slerp_mistakes,
    'q0 = Quaternion(*numbers["q0"]).normalized()\n'
    'q1 = Quaternion(*numbers["q1"]).normalized()\n'
    "answer = slerp(q0, q1, 0.5)\n",
)


# ----- 9. ps-gimbal-lock ---------------------------------------------------------------------


def _gimbal_roll(numbers: Numbers) -> float:
    """The roll, in degrees, that copies the yaw: at pitch 90° the roll axis points down
    the yaw axis (roll = -yaw), at pitch -90° up it (roll = yaw)."""
    return -numbers["yaw"] if numbers["pitch"] > 0 else numbers["yaw"]


def judge_gimbal_lock(answer: object, numbers: Numbers) -> Feedback:
    """Judge the roll that, at pitch ±90°, does what the yaw does.

    Examples
    --------
    >>> judge_gimbal_lock(30, {"yaw": 30, "pitch": -90}).correct
    True
    >>> judge_gimbal_lock(-30, {"yaw": 30, "pitch": -90}).mistake
    'the right size with the wrong sign'
    """
    yaw, pitch = numbers["yaw"], numbers["pitch"]
    angle = read_angle(answer)
    if isinstance(angle, Feedback):
        return angle
    pitch_radians = math.radians(pitch)
    target = from_euler(yaw, pitch, 0, degrees=True)
    note = angle.match(lambda roll: same_up_to_sign(from_euler(0, pitch_radians, roll), target))
    roll, down = number_text(_gimbal_roll(numbers)), "down" if pitch > 0 else "up"
    if note is not None:
        return Feedback(
            True,
            f"At pitch {pitch}° the roll axis has been turned onto the yaw axis (pointing "
            f"{down} it), so roll {roll}° does what yaw {yaw}° does: yaw and roll are one "
            "degree of freedom there. That is gimbal lock." + note,
        )
    opposite = from_euler(-yaw, pitch, 0, degrees=True)
    note = angle.match(lambda roll: same_up_to_sign(from_euler(0, pitch_radians, roll), opposite))
    if note is not None:
        way = "the other way round z from" if pitch > 0 else "the same way round z as"
        return mistake(
            "the right size with the wrong sign",
            f"At pitch {pitch:+}° the roll axis (the object's x) points along "
            f"{'-' if pitch > 0 else '+'}z, so a roll turns it {way} a yaw." + note,
        )
    if angle.match(lambda roll: abs(math.remainder(roll, 2 * math.pi)) < 1e-3) is not None:
        return mistake(
            "no roll at all",
            f"Roll 0 leaves the orientation of yaw 0, pitch {pitch}°. Move the roll slider in "
            "the gimbal-lock demo of notebook 07 and watch which way the object turns.",
        )
    return Feedback(False, "That roll gives a different orientation. Try the gimbal demo.")


register_judge(
    VariantJudge(
        "ps-gimbal-lock",
        judge_gimbal_lock,
        _gimbal_roll,
        lambda numbers: [
            (-_gimbal_roll(numbers), "the right size with the wrong sign"),
            (0, "no roll at all"),
        ],
        "# at pitch ±90° the roll axis (x) is turned onto the yaw axis z, pointing down or up\n"
        'roll_axis = from_euler(0, numbers["pitch"], 0, degrees=True).rotate((1, 0, 0))\n'
        'answer = numbers["yaw"] * round(roll_axis[2])  # a roll about -z is a yaw backwards\n',
    )
)


# ----- 10. ps-small-step ---------------------------------------------------------------------


@per_variant
def small_step_mistakes(numbers: Numbers) -> list[Mistake]:
    axis, degrees, steps = numbers["axis"], numbers["degrees"], numbers["steps"]
    q = turn_quaternion(axis, degrees)
    step = degrees / steps
    return [
        (q / steps, f"q divided by {steps}", f"q / {steps} has norm 1/{steps}, so it is not a "
         f"rotation (it shrinks). Divide the angle: q^(1/{steps})."),
        (q ** (-1 / steps), "a step the other way",
         f"q^(-1/{steps}) turns backwards; the step is q^(1/{steps})."),
        (turn_quaternion(axis, 2 * step), f"a {number_text(2 * step)}° step",
         "A quaternion holds half the angle of its turn: cos(φ) + sin(φ) (axis) turns by 2φ. "
         "Work out the step's turn in degrees first, then halve it for the quaternion."),
        (turn_quaternion(axis, step / 2), f"a {number_text(step / 2)}° step",
         "from_axis_angle halves the angle for you: give it the angle of the step's turn "
         f"itself, {degrees}° shared out over {steps} steps."),
    ]  # fmt: skip


@per_variant
def right_small_step(numbers: Numbers) -> Quaternion:
    return turn_quaternion(numbers["axis"], numbers["degrees"]) ** (1 / numbers["steps"])


def judge_small_step(answer: object, numbers: Numbers) -> Feedback:
    """Judge ``s = q ** (1/n)``, the step whose n-th power is q.

    Examples
    --------
    >>> numbers = {"axis": (0, 0, 1), "degrees": 90, "steps": 30}
    >>> judge_small_step(Quaternion.from_axis_angle((0, 0, 1), 3, degrees=True),
    ...                  numbers).correct
    True
    """
    steps, right = numbers["steps"], right_small_step(numbers)
    step = numbers["degrees"] / steps
    turn, half = number_text(step), number_text(step / 2)
    return judge_quaternion(
        answer,
        right,
        f"s = q^(1/{steps}) = cos {half}° + sin {half}° (axis) ≈ {right}, a {turn}° turn: "
        f"{steps} of them make "
        f"{numbers['degrees']}°. For a matrix this needs an eigen-decomposition; for q it is "
        f"q ** (1/{steps}).",
        small_step_mistakes(numbers),
    )


add_judge(
    "ps-small-step",
    judge_small_step,
    right_small_step,
    small_step_mistakes,
    'q = Quaternion.from_axis_angle(numbers["axis"], numbers["degrees"], degrees=True)\n'
    'answer = q ** (1 / numbers["steps"])\n',
)


# ----- 11. ps-slerp-closed-form --------------------------------------------------------------

_FRACTION_WORDS = {"1/3": "a third", "2/3": "two thirds", "1/4": "a quarter",
                   "3/4": "three quarters", "1/6": "a sixth", "5/6": "five sixths"}  # fmt: skip


@per_variant
def closed_form_mistakes(numbers: Numbers) -> list[Mistake]:
    axis, degrees, t = numbers["axis"], numbers["degrees"], numbers["t"]
    chord = (1 - t) * Quaternion(1.0).to_array() + t * turn_quaternion(axis, degrees).to_array()
    swapped = _FRACTION_WORDS.get(fraction_text(1 - t), fraction_text(1 - t))
    weights = f"{fraction_text(1 - t)} and {fraction_text(t)}"
    return [
        (Quaternion(*(chord / np.linalg.norm(chord))), "nlerp, not slerp",
         f"Weights {weights} are nlerp's: close, but not constant speed. Slerp's weights are "
         "sin((1 − t)Ω)/sin Ω and sin(tΩ)/sin Ω, with cos Ω = q0 · q1."),
        (turn_quaternion(axis, (1 - t) * degrees), f"t and 1 − t swapped ({swapped} of the way)",
         "The weight of q0 is sin((1 − t)Ω)/sin Ω: at t = 0 it is 1."),
        (Quaternion(*chord), "the weighted sum, not of norm 1",
         f"With slerp's sine weights the sum has norm 1 by itself; with {weights} it does "
         "not."),
    ]  # fmt: skip


@per_variant
def right_slerp_closed_form(numbers: Numbers) -> Quaternion:
    return turn_quaternion(numbers["axis"], numbers["t"] * numbers["degrees"])


def judge_slerp_closed_form(answer: object, numbers: Numbers) -> Feedback:
    """Judge slerp from 1 to q1 at t by its sine weights: the turn t times q1's.

    Examples
    --------
    >>> numbers = {"axis": (1, 0, 0), "degrees": 90, "t": 1 / 3}
    >>> judge_slerp_closed_form(Quaternion.from_axis_angle((1, 0, 0), 30, degrees=True),
    ...                         numbers).correct
    True
    """
    degrees, t = numbers["degrees"], numbers["t"]
    right = right_slerp_closed_form(numbers)
    omega, half = number_text(degrees / 2), number_text(t * degrees / 2)
    return judge_quaternion(
        answer,
        right,
        f"Ω = {omega}°, so q = (sin {number_text((1 - t) * degrees / 2)}° · 1 + "
        f"sin {number_text(t * degrees / 2)}° q1) / sin {omega}° = cos {half}° + sin {half}° "
        f"(axis) ≈ {right}: {number_text(t * degrees)}° about {axis_name(numbers['axis'])}, "
        f"{_FRACTION_WORDS.get(fraction_text(t), fraction_text(t))} of the {degrees}°.",
        closed_form_mistakes(numbers),
    )


add_judge(
    "ps-slerp-closed-form",
    judge_slerp_closed_form,
    right_slerp_closed_form,
    closed_form_mistakes,
    "q0 = Quaternion(1.0)\n"
    'q1 = Quaternion.from_axis_angle(numbers["axis"], numbers["degrees"], degrees=True)\n'
    "omega = math.acos(q0.to_array() @ q1.to_array())\n"
    't = numbers["t"]\n'
    "answer = (math.sin((1 - t) * omega) * q0 + math.sin(t * omega) * q1) / math.sin(omega)\n",
)


# ----- 12. ps-sphere-opposite ----------------------------------------------------------------


@per_variant
def sphere_mistakes(numbers: Numbers) -> list[Mistake]:
    p = np.array(numbers["p"], dtype=float)
    return [
        (-p, "−p, the point mirrored", "−q lands opposite, but not at the same distance."),
        (p, "p itself", "q and −q are one orientation, but two points of the sphere."),
        (-2 * p, "−p doubled", "Find q from p first: w = (1 − |p|²)/(1 + |p|²), "
         "(x, y, z) = 2p/(1 + |p|²)."),
    ]  # fmt: skip


@per_variant
def right_sphere_opposite(numbers: Numbers) -> np.ndarray:
    p = np.array(numbers["p"], dtype=float)
    return -p / (p @ p)


def _divisor_text(value: float) -> str:
    """A number to divide by, in parentheses when it is a fraction.

    Examples
    --------
    >>> _divisor_text(0.4), _divisor_text(1 / 3)
    ('0.4', '(1/3)')
    """
    shown = number_text(value)
    return f"({shown})" if "/" in shown else shown


def judge_sphere_opposite(answer: object, numbers: Numbers) -> Feedback:
    """Judge where −q lands: ``−p / |p|²``.

    Examples
    --------
    >>> judge_sphere_opposite((0, -2, 0), {"p": (0, 0.5, 0)}).correct
    True
    """
    p = np.array(numbers["p"], dtype=float)
    square = p @ p
    q = Quaternion((1 - square) / (1 + square), *(2 * p / (1 + square)))
    right = right_sphere_opposite(numbers)
    where = "outside the unit sphere, as −q has w < 0" if q.w > 0 else "inside the unit sphere"
    return judge_projected_point(
        answer,
        right,
        f"q = {quaternion_text(q)}, so −q = {quaternion_text(-q)} lands at "
        f"{point_text(-np.asarray(q.vector))} / {_divisor_text(1 - q.w)} = {point_text(right)}: "
        f"the opposite direction, at distance 1/|p| = {1 / math.sqrt(square):.4g} ({where}).",
        sphere_mistakes(numbers),
        "Not that. Recover q from p, negate it, and project −q.",
    )


add_judge(
    "ps-sphere-opposite",
    judge_sphere_opposite,
    right_sphere_opposite,
    sphere_mistakes,
    'p = np.array(numbers["p"], dtype=float)\n'
    "q = Quaternion((1 - p @ p) / (1 + p @ p), *(2 * p / (1 + p @ p)))  # back from p to q\n"
    "minus = -q\n"
    "answer = np.array(minus.vector) / (1 + minus.w)\n",
)


# ----- 13. ps-keyframe-sign ------------------------------------------------------------------


@per_variant
def keys_of(numbers: Numbers) -> tuple[Quaternion, Quaternion, Quaternion]:
    """k1 and k2 normalised, and k2 with the sign the animation uses."""
    k1 = Quaternion(*numbers["k1"]).normalized()
    k2 = Quaternion(*numbers["k2"]).normalized()
    return k1, k2, -k2 if k1.to_array() @ k2.to_array() < 0 else k2


def judge_keyframe_sign(answer: object, numbers: Numbers) -> Feedback:
    """Judge k2 with its sign chosen against k1 (here the sign matters).

    Examples
    --------
    >>> numbers = {"k1": (0.5, 0, 0, 0.866), "k2": (0.5, 0, 0, -0.866)}
    >>> judge_keyframe_sign((-0.5, 0, 0, 0.866), numbers).correct
    True
    """
    k1, k2, right = keys_of(numbers)
    q = read_quaternion(answer)
    if isinstance(q, Feedback):
        return q
    if close(q.to_array(), right.to_array()):
        dot = k1.to_array() @ k2.to_array()
        terms = " + ".join(f"{a * b:.3g}" for a, b in zip(numbers["k1"], numbers["k2"]) if a * b)
        long_way = math.degrees(2 * math.acos(max(-1.0, dot)))
        return Feedback(
            True,
            f"k1 · k2 = {terms.replace('+ -', '− ')} = {dot:.3g} < 0, so the animation uses "
            f"−k2 = {quaternion_text(right)}: each key against the previous key. Against k0 "
            f"(dot {k2.w:.3g}) it would stay, and the step from k1 would go the long way, "
            f"{long_way:.4g}° instead of {360 - long_way:.4g}°." + rounded_note(q),
        )
    rounded = rounded_too_far(q, right)
    if rounded is not None:
        return rounded
    if close(q.to_array(), k2.to_array()):
        return mistake(
            "k2 as stored, or chosen against the first key",
            "Compare k2 with the key just before it, k1: their dot product decides.",
        )
    if same_up_to_sign(q.normalized() if q.norm() > 0 else q, right):
        return mistake(
            "the right key, but not of norm 1",
            f"{_rounded_parts(numbers['k2'])} rounded: normalise first (q.normalized()).",
        )
    return Feedback(False, "Not that key. It is k2 or −k2: which one has k1 · k2 ≥ 0?")


def _rounded_parts(parts: tuple) -> str:
    """Which of a stored key's parts are rounded, as the advice to normalise says it.

    Examples
    --------
    >>> _rounded_parts((0.5, 0, 0, -0.866)), _rounded_parts((0.707, 0.707, 0, 0))
    ('0.866 is', '0.707 is')
    """
    rounded = dict.fromkeys(number_text(abs(c)) for c in parts if 0 < abs(c) < 1 and c * c != 0.25)
    if not rounded:
        return "The numbers are"
    return " and ".join(rounded) + (" are" if len(rounded) > 1 else " is")


register_judge(
    VariantJudge(
        "ps-keyframe-sign",
        judge_keyframe_sign,
        lambda numbers: keys_of(numbers)[2],
        lambda numbers: [
            (keys_of(numbers)[1], "k2 as stored, or chosen against the first key"),
            (2 * keys_of(numbers)[2], "the right key, but not of norm 1"),
        ],
        'k1 = Quaternion(*numbers["k1"]).normalized()\n'
        'k2 = Quaternion(*numbers["k2"]).normalized()\n'
        "answer = -k2 if k1.to_array() @ k2.to_array() < 0 else k2\n",
    )
)


# ----- 14. ps-gimbal-axes-angle --------------------------------------------------------------


@per_variant
def gimbal_axes_mistakes(numbers: Numbers) -> list[Mistake]:
    pitch = numbers["pitch"]
    return [
        (pitch, "the pitch itself", "Pitch tilts the roll axis out of the horizontal."),
        (90.0, "the angle at rest", "At rest the axes are at right angles; pitch changes that."),
        (0.0, "gimbal lock", "The axes line up only at pitch ±90°."),
        (90.0 + abs(pitch), "the angle between the arrows, not the lines", "An axis is a line."),
    ]


@per_variant
def right_gimbal_axes_angle(numbers: Numbers) -> float:
    return 90.0 - abs(numbers["pitch"])


def judge_gimbal_axes_angle(answer: object, numbers: Numbers) -> Feedback:
    """Judge the angle between a gimbal's yaw and roll axes: ``90° − |pitch|``.

    Examples
    --------
    >>> judge_gimbal_axes_angle(60, {"yaw": 0, "pitch": 30, "roll": 0}).correct
    True
    """
    pitch, right = numbers["pitch"], right_gimbal_axes_angle(numbers)
    return judge_angle(
        answer,
        right,
        f"{number_text(right)}° = 90° − {pitch}°: yaw turns both axes together and roll "
        "turns about the roll axis itself, so only the pitch changes the angle; at pitch "
        "±90° it is 0 (gimbal lock).",
        gimbal_axes_mistakes(numbers),
        "Not that. The roll axis is x turned by the pitch (then the yaw); the yaw axis is z.",
    )


add_judge(
    "ps-gimbal-axes-angle",
    judge_gimbal_axes_angle,
    right_gimbal_axes_angle,
    gimbal_axes_mistakes,
    'turned = from_euler(numbers["yaw"], numbers["pitch"], 0, degrees=True)\n'
    "roll_axis = turned.rotate((1, 0, 0))\n"
    "answer = math.degrees(math.acos(abs(roll_axis[2])))\n",
)
