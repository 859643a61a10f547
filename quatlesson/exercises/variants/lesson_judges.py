"""The judges of the lesson notebooks' variants (01-05 and 07): each computes, from a
variant's numbers, the right answer and the answers of the same named mistakes as the
notebook's own checker (which judges the fixed variant, seed 0), each slip computed the
way a student makes it. What every judge does alike (reading the answer, the verdict,
registering) is in ``judge_parts``, so each judge here shows only its own exercise's
right answer, mistakes, words and worked solution. An answer key: it stays with the
teacher and the grader.
"""

from __future__ import annotations

import cmath
import math

import numpy as np

from quatlesson.exercises.answers import (
    close_point,
    mistake,
    pure_quaternion_note,
    read_point2d,
    read_quaternion,
    read_turned_point,
    same_up_to_sign,
)
from quatlesson.exercises.basics import DEGREES_AS_RADIANS
from quatlesson.exercises.composing import judge_axis_angle
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.reading import _reading_mistakes, judge_read_identity, judge_reading
from quatlesson.exercises.rotating import (
    Mistake,
    judge_point,
    judge_quaternion,
    judge_second_quaternion,
)
from quatlesson.exercises.variants.judge_parts import (
    add_judge,
    slip_quaternion,
    turn_quaternion,
    verdict_on,
)
from quatlesson.exercises.variants.judging import VariantJudge, per_variant, register_judge
from quatlesson.exercises.variants.lessons import PART_NAMES, UNIT_NAMES, turn_phrase, turn_text
from quatlesson.exercises.variants.seeds import Numbers, axis_name, number_text, point_text
from quatlesson.quaternion import Quaternion

# ----- rotate-2d ------------------------------------------------------------------------------


@per_variant
def rotate_2d_mistakes(numbers: Numbers) -> list[Mistake]:
    z, degrees = complex(*numbers["point"]), numbers["degrees"]
    theta = math.radians(degrees)
    return [
        (z * cmath.exp(-1j * theta), "a rotation the wrong way (clockwise)",
         "A positive angle turns counterclockwise, from the x axis towards the y axis. "
         "Check the sign of the angle in e^(iθ)."),
        (z * cmath.exp(1j * degrees), f"{degrees} used as radians", DEGREES_AS_RADIANS),
        (z, "the point not rotated at all", "Multiply it by e^(iθ) to turn it."),
        (-z, "a half turn (180°)", "Multiplying by i once is a quarter turn; by i² = -1 is two."),
        (complex(z.imag, z.real), "x and y swapped",
         "Swapping the coordinates is a reflection in the line y = x, not a rotation. "
         "Multiply the complex number by e^(iθ) instead."),
    ]  # fmt: skip


def right_rotate_2d(numbers: Numbers) -> complex:
    return complex(*numbers["point"]) * cmath.exp(1j * math.radians(numbers["degrees"]))


def judge_rotate_2d(answer: object, numbers: Numbers) -> Feedback:
    """Judge the point of the plane turned by ``z e^{iθ}``.

    Examples
    --------
    >>> judge_rotate_2d((-2, 1), {"point": (1, 2), "degrees": 90}).correct
    True
    """
    right = right_rotate_2d(numbers)
    return verdict_on(
        read_point2d(answer),
        right,
        f"{point_text(numbers['point'])} as a complex number times e^(i·{numbers['degrees']}°) "
        f"is the point ({number_text(right.real)}, {number_text(right.imag)}).",
        rotate_2d_mistakes(numbers),
        "Not the rotated point. Write the point as x + yi, multiply by e^(iθ) with θ in "
        "radians, and read the point off as (real part, imaginary part).",
    )


add_judge(
    "rotate-2d",
    judge_rotate_2d,
    right_rotate_2d,
    rotate_2d_mistakes,
    'point = complex(*numbers["point"])\n'
    'answer = point * cmath.exp(1j * math.radians(numbers["degrees"]))\n',
)


# ----- turn-by-45 -----------------------------------------------------------------------------


def _unnormalised_turn(degrees: int) -> tuple[complex, str, str]:
    """The turn's direction written with whole numbers and √3 (1 + i for 45°), its text and
    its length."""
    cos, sin = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if degrees % 45 == 0:
        z, length = complex(round(cos * 2**0.5), round(sin * 2**0.5)), "√2"
        parts = (number_text(z.real), number_text(z.imag))
    else:
        z, length = 2 * complex(cos, sin), "2"
        parts = tuple("√3" * (abs(abs(c) - 3**0.5) < 1e-9) or "1" for c in (z.real, z.imag))
        parts = tuple(("-" if c < 0 else "") + p for c, p in zip((z.real, z.imag), parts))
    imaginary = parts[1].lstrip("-")
    sign = "-" if z.imag < 0 else "+"
    text = f"{parts[0]} {sign} {'' if imaginary == '1' else imaginary}i"
    return z, text, length


@per_variant
def turn_mistakes(numbers: Numbers) -> list[Mistake]:
    degrees = numbers["degrees"]
    theta = math.radians(degrees)
    direction, text, length = _unnormalised_turn(degrees)
    return [
        (direction, f"{text}: the right direction, but its length is {length}",
         "Multiplying by a complex number of length r turns by its angle and also "
         f"stretches every point by r. A pure turn needs length 1: divide by |{text}|."),
        (cmath.exp(1j * degrees), f"{degrees} used as radians",
         f"cmath.exp(1j * θ) takes θ in radians. Convert first with math.radians({degrees})."),
        (cmath.exp(-1j * theta), "the turn clockwise",
         "A positive angle turns counterclockwise: e^(+iθ)."),
        (cmath.exp(1j * theta / 2), f"half the angle ({number_text(degrees / 2)}°)",
         "In the plane, multiplying by e^(iθ) once turns by the whole θ. (Quaternions "
         "use half angles, because q appears twice in q p q*: that comes in notebook 03.)"),
        (1j, "a quarter turn (90°)", f"i turns by 90°; this asks for {degrees}°."),
    ]  # fmt: skip


def right_turn(numbers: Numbers) -> complex:
    return cmath.exp(1j * math.radians(numbers["degrees"]))


def judge_turn(answer: object, numbers: Numbers) -> Feedback:
    """Judge the complex number of a turn by ``degrees``: ``e^{iθ}``.

    Examples
    --------
    >>> judge_turn(0.5 + 0.866j, {"degrees": 60}).correct
    True
    """
    degrees = numbers["degrees"]
    return verdict_on(
        read_point2d(answer),
        right_turn(numbers),
        f"e^(i·{degrees}°) = cos {degrees}° + i sin {degrees}°: length 1, angle {degrees}°.",
        turn_mistakes(numbers),
        "Not this turn. The number that turns by θ is e^(iθ) = cos θ + i sin θ, with θ in radians.",
    )


add_judge(
    "turn-by-45",
    judge_turn,
    right_turn,
    turn_mistakes,
    'theta = math.radians(numbers["degrees"])\nanswer = math.cos(theta) + 1j * math.sin(theta)\n',
)


# ----- undo-quarter-turn ----------------------------------------------------------------------


@per_variant
def undo_mistakes(numbers: Numbers) -> list[Mistake]:
    degrees = numbers["degrees"]
    turn = 1j if degrees == 90 else cmath.exp(1j * math.radians(degrees))
    again = "the same quarter turn again" if degrees == 90 else "the same turn again"
    return [
        (turn, again, f"Multiplying by {turn_text(degrees)} twice turns by {2 * degrees}°. To "
         "come back, turn the other way."),
        (-1 + 0j, "a half turn", "-1 = e^(iπ) turns every point by 180°, not back."),
        (1 + 0j, "no turn at all", "1 leaves every point where it is, the turned one too."),
    ]  # fmt: skip


def right_undo(numbers: Numbers) -> complex:
    return cmath.exp(-1j * math.radians(numbers["degrees"]))


def judge_undo(answer: object, numbers: Numbers) -> Feedback:
    """Judge the number that undoes a turn: ``e^{-iθ}``, the conjugate.

    Examples
    --------
    >>> judge_undo(-1j, {"degrees": 90}).correct
    True
    """
    degrees = numbers["degrees"]
    return verdict_on(
        read_point2d(answer),
        right_undo(numbers),
        f"e^(-i·{degrees}°) turns by -{degrees}°, back: it is the conjugate of "
        f"{turn_text(degrees)}, and for a number of length 1 the conjugate is the inverse.",
        undo_mistakes(numbers),
        "Not the undoing turn. Look for the number w with (the turn)·w = 1, or the turn by -θ.",
    )


add_judge(
    "undo-quarter-turn",
    judge_undo,
    right_undo,
    undo_mistakes,
    'turn = cmath.exp(1j * math.radians(numbers["degrees"]))\nanswer = 1 / turn\n',
)


# ----- ijk-product ----------------------------------------------------------------------------


def _product(units: object) -> Quaternion:
    result = Quaternion(1)
    for unit in units:
        result = result * Quaternion(*unit)
    return result


def _names(units: object) -> list[str]:
    return [UNIT_NAMES[tuple(unit)] for unit in units]


@per_variant
def ijk_mistakes(numbers: Numbers) -> list[Mistake]:
    a, b, _ = _names(numbers["units"])
    first_two = numbers["units"][:2]
    right = _product(numbers["units"])
    return [
        (-right, f"{'+1' if right.w < 0 else '-1'}, from ij = -k (the JPL convention)",
         "Check the first step: with Hamilton's rules (this course's) i j = k, "
         "not -k."),
        (_product(first_two), f"{a} {b} alone",
         f"{a} {b} is the first step; the product still needs the third unit."),
        (-_product(first_two), f"{b} {a}, or {a} {b} with the sign flipped",
         "i j = k: the cycle i → j → k is positive, the other way round negative."),
        (Quaternion(0), "zero", "No product of units is zero: each of i, j, k has length 1."),
    ]  # fmt: skip


def judge_ijk(answer: object, numbers: Numbers) -> Feedback:
    """Judge a product of the three units in some order.

    Examples
    --------
    >>> judge_ijk(1, {"units": ((0, 0, 0, 1), (0, 0, 1, 0), (0, 1, 0, 0))}).correct
    True
    """
    a, b, c = _names(numbers["units"])
    first = _product(numbers["units"][:2])
    return verdict_on(
        read_quaternion(answer, "the product"),
        _product(numbers["units"]),
        f"({a} {b}) {c} = ({first}) {c} = {_product(numbers['units'])}, two factors at a time.",
        ijk_mistakes(numbers),
        "Not this product. Multiply two at a time: first the first two (a unit, with a "
        "sign), then that times the third.",
    )


add_judge(
    "ijk-product",
    judge_ijk,
    lambda numbers: _product(numbers["units"]),
    ijk_mistakes,
    "answer = Quaternion(1)\n"
    'for unit in numbers["units"]:\n'
    "    answer = answer * Quaternion(*unit)\n",
)


# ----- q1-plus-q2 -----------------------------------------------------------------------------

_A_PRODUCT = (
    "a product, not a sum",
    "Adding quaternions is done part by part: w with w, i with i, j with j, k with k.",
)
_A_DIFFERENCE = ("a difference", "The sum adds each part of q2 to the same part of q1.")


@per_variant
def sum_mistakes(numbers: Numbers) -> list[Mistake]:
    q1, q2 = Quaternion(*numbers["q1"]), Quaternion(*numbers["q2"])
    own = next(n for n in range(4) if numbers["q1"][n] and not numbers["q2"][n])
    dropped = list(q1 + q2)
    dropped[own] = 0
    page = " (the lecture page prints this, a slip)" if numbers["q1"] == (1, 2, 0, 0) else ""
    return [
        (Quaternion(*dropped), f"the {PART_NAMES[own]}-component dropped{page}",
         f"Add part by part, and keep every part: q1 has a {PART_NAMES[own]} part, so the "
         "sum has one too."),
        (q1 * q2, *_A_PRODUCT),
        (q2 * q1, *_A_PRODUCT),
        (q1 - q2, *_A_DIFFERENCE),
        (q2 - q1, *_A_DIFFERENCE),
    ]  # fmt: skip


def right_sum(numbers: Numbers) -> Quaternion:
    return Quaternion(*numbers["q1"]) + Quaternion(*numbers["q2"])


def judge_sum(answer: object, numbers: Numbers) -> Feedback:
    """Judge the sum q1 + q2, part by part.

    Examples
    --------
    >>> judge_sum((4, 2, 4, 0), {"q1": (1, 2, 0, 0), "q2": (3, 0, 4, 0)}).correct
    True
    """
    return verdict_on(
        read_quaternion(answer),
        right_sum(numbers),
        f"Part by part: {point_text(numbers['q1'])} + {point_text(numbers['q2'])} = "
        f"{point_text(right_sum(numbers))}.",
        sum_mistakes(numbers),
        "Not the sum. Add the four parts separately: w to w, x to x, y to y, z to z.",
    )


add_judge(
    "q1-plus-q2",
    judge_sum,
    right_sum,
    sum_mistakes,
    'q1, q2 = Quaternion(*numbers["q1"]), Quaternion(*numbers["q2"])\nanswer = q1 + q2\n',
)


# ----- inverse-q1 -----------------------------------------------------------------------------


@per_variant
def inverse_mistakes(numbers: Numbers) -> list[Mistake]:
    q = Quaternion(*numbers["q"])
    square = q.norm_squared()
    return [
        (q.conjugate(), "the conjugate q1*",
         f"q1 q1* = |q1|² = {square}, not 1: divide the conjugate by |q1|²."),
        (q.conjugate() / q.norm(), "the conjugate divided by |q1|",
         f"q1 q1* = |q1|², so divide by |q1|² = {square}, the norm squared, not by |q1|."),
        (q / square, "q1 divided by |q1|²",
         "The inverse uses the conjugate: q1⁻¹ = q1* / |q1|², with the sign of the vector "
         "part flipped."),
        (Quaternion(*(1 / c if c else 0 for c in numbers["q"])), "one over each component",
         "Quaternions are not divided component by component. Use q1⁻¹ = q1* / |q1|², "
         "so that q1 q1⁻¹ = q1 q1* / |q1|² = 1."),
        (-q, "-q1", "The negative undoes an addition, not a product: q1 (-q1) = -q1²."),
    ]  # fmt: skip


def right_inverse_of_q1(numbers: Numbers) -> Quaternion:
    q = Quaternion(*numbers["q"])
    return q.conjugate() / q.norm_squared()


def judge_inverse_of_q1(answer: object, numbers: Numbers) -> Feedback:
    """Judge ``q1⁻¹ = q1* / |q1|²`` (the sign matters: it is a number, not a rotation).

    Examples
    --------
    >>> judge_inverse_of_q1((0.2, -0.4, 0, 0), {"q": (1, 2, 0, 0)}).correct
    True
    """
    square = Quaternion(*numbers["q"]).norm_squared()
    return verdict_on(
        read_quaternion(answer, "the inverse of q1"),
        right_inverse_of_q1(numbers),
        f"q1⁻¹ = q1* / |q1|² = q1*/{square} = {right_inverse_of_q1(numbers)}, and q1 q1⁻¹ = 1.",
        inverse_mistakes(numbers),
        "Not the inverse. Check your answer: q1 times it should give 1. Start from the "
        "conjugate q1* and think about what q1 q1* is.",
    )


add_judge(
    "inverse-q1",
    judge_inverse_of_q1,
    right_inverse_of_q1,
    inverse_mistakes,
    'q1 = Quaternion(*numbers["q"])\nanswer = q1.conjugate() / q1.norm_squared()\n',
)


# ----- axis-angle-quaternion ------------------------------------------------------------------

_NOT_NORMALISED = (
    "an axis not normalised",
    "The formula needs a unit axis (a_x² + a_y² + a_z² = 1): divide the axis by its length "
    "before multiplying by sin(θ/2). Normalising q afterwards gives a different rotation.",
)


def _unit_of(axis: object) -> tuple[float, ...]:
    length = math.sqrt(sum(c * c for c in axis))
    return tuple(c / length for c in axis)


@per_variant
def axis_angle_mistakes(numbers: Numbers) -> list[Mistake]:
    given, degrees = numbers["axis"], numbers["degrees"]
    unit = _unit_of(given)
    right = turn_quaternion(unit, degrees)
    theta = math.radians(degrees)
    others = [axis for axis in ((1, 0, 0), (0, 1, 0), (0, 0, 1)) if abs(np.dot(axis, unit)) < 0.5]
    return [
        (slip_quaternion(unit, theta), "the full angle",
         "q uses half the angle: q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k), because q "
         "acts twice in q p q*."),
        (slip_quaternion(given, theta / 2), *_NOT_NORMALISED),
        (slip_quaternion(given, theta / 2).normalized(), *_NOT_NORMALISED),
        (slip_quaternion(unit, degrees / 2), "degrees used as radians", DEGREES_AS_RADIANS),
        (slip_quaternion(unit, degrees), "degrees used as radians", DEGREES_AS_RADIANS),
        (Quaternion(*right.vector, right.w), "the scalar written last (x, y, z, w)",
         "In this course a quaternion is (w, x, y, z): the scalar part comes first."),
        (right.conjugate(), "q*, the rotation the other way",
         "With a positive angle, sin(θ/2) multiplies the axis with a plus sign."),
        *[(turn_quaternion(axis, degrees), f"a rotation about {axis_name(axis)}",
           f"The axis part goes with the unit of that axis: {_unit_letter(unit)} for "
           f"{axis_name(_rounded(unit))}.") for axis in others],
    ]  # fmt: skip


def _rounded(axis: object) -> tuple[int, ...]:
    return tuple(int(round(c)) for c in axis)


def _unit_letter(axis: object) -> str:
    return "ijk"[int(np.argmax(np.abs(axis)))]


def right_axis_angle(numbers: Numbers) -> Quaternion:
    return turn_quaternion(_unit_of(numbers["axis"]), numbers["degrees"])


def judge_axis_angle_quaternion(answer: object, numbers: Numbers) -> Feedback:
    """Judge the unit quaternion of ``degrees`` about an axis given unnormalised.

    Examples
    --------
    >>> judge_axis_angle_quaternion((0.7071, 0, 0, 0.7071),
    ...                             {"axis": (0, 0, 2), "degrees": 90}).correct
    True
    """
    half = number_text(numbers["degrees"] / 2)
    return verdict_on(
        read_quaternion(answer),
        right_axis_angle(numbers),
        f"cos {half}° + sin {half}° times the unit axis: the half angle, about the axis "
        f"{point_text(numbers['axis'])} divided by its length.",
        axis_angle_mistakes(numbers),
        "Not this rotation. Normalise the axis, halve the angle, and use "
        "q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k).",
        rotation=True,
    )


add_judge(
    "axis-angle-quaternion",
    judge_axis_angle_quaternion,
    right_axis_angle,
    axis_angle_mistakes,
    'axis = np.array(numbers["axis"], dtype=float)\n'
    "a_x, a_y, a_z = axis / np.linalg.norm(axis)\n"
    'half = math.radians(numbers["degrees"]) / 2\n'
    "answer = Quaternion(math.cos(half), *(math.sin(half) * np.array([a_x, a_y, a_z])))\n",
)


# ----- rotate-point ---------------------------------------------------------------------------

_ONE_SIDED = (
    "q p without q* (one side only)",
    "q p alone is not even a point (its scalar part is not 0). The rotation is the "
    "sandwich q p q*: q on the left and its conjugate on the right.",
)


def _point_parts(numbers: Numbers) -> tuple[Quaternion, Quaternion]:
    q = turn_quaternion(numbers["axis"], numbers["degrees"])
    return q, Quaternion.from_point(numbers["point"])


def _one_sided(numbers: Numbers) -> list[Quaternion]:
    q, p = _point_parts(numbers)
    return [q * p, p * q.conjugate()]


@per_variant
def rotate_point_mistakes(numbers: Numbers) -> list[Mistake]:
    q, p = _point_parts(numbers)
    axis, degrees = numbers["axis"], numbers["degrees"]
    full = slip_quaternion(axis, math.radians(degrees))
    raw_degrees = slip_quaternion(axis, degrees / 2)
    return [
        ((q.conjugate() * p * q).vector, "the inverse rotation q* p q",
         "q* p q turns the other way (a passive rotation: it turns the axes, not the point). "
         "The conjugate goes on the right: p' = q p q*."),
        *[(one.vector, *_ONE_SIDED) for one in _one_sided(numbers)],
        (p.vector, "the point not rotated at all", "Compute q p q* and take its vector."),
        ((full * p * full.conjugate()).vector, "a half turn: q built with the full angle",
         "q uses half the angle, θ/2."),
        ((raw_degrees * p * raw_degrees.conjugate()).vector, "degrees used as radians",
         DEGREES_AS_RADIANS),
    ]  # fmt: skip


def right_rotate_point(numbers: Numbers) -> np.ndarray:
    q, p = _point_parts(numbers)
    return (q * p * q.conjugate()).vector


def judge_rotate_point(answer: object, numbers: Numbers) -> Feedback:
    """Judge the 3D point turned by ``q p q*``.

    Examples
    --------
    >>> judge_rotate_point((0, 1, 2), {"point": (1, 0, 2), "axis": (0, 0, 1),
    ...                                "degrees": 90}).correct
    True
    """
    given, point = read_turned_point(answer, _one_sided(numbers), mistake(*_ONE_SIDED))
    return verdict_on(
        point,
        right_rotate_point(numbers),
        f"q p q* turns {point_text(numbers['point'])} by {numbers['degrees']}° about "
        f"{axis_name(numbers['axis'])}: the coordinate along the axis stays."
        + pure_quaternion_note(given),
        rotate_point_mistakes(numbers),
        "Not the rotated point. Build q (half angle, unit axis), write the point as the "
        "pure quaternion p = p_x i + p_y j + p_z k, and compute q p q*.",
        same=close_point,
    )


add_judge(
    "rotate-point",
    judge_rotate_point,
    right_rotate_point,
    rotate_point_mistakes,
    'q = Quaternion.from_axis_angle(numbers["axis"], numbers["degrees"], degrees=True)\n'
    'point = Quaternion.from_point(numbers["point"])\n'
    "answer = (q * point * q.conjugate()).vector\n",
)


# ----- half-turn-x ----------------------------------------------------------------------------


@per_variant
def half_turn_mistakes(numbers: Numbers) -> list[Mistake]:
    axis = numbers["axis"]
    halving = f"Use half the angle: cos(90°) + sin(90°) {_unit_letter(axis)}."
    others = [a for a in ((1, 0, 0), (0, 1, 0), (0, 0, 1)) if a != tuple(axis)]
    return [
        (Quaternion(-1, 0, 0, 0), "the full angle",
         f"cos 180° + sin 180° {_unit_letter(axis)} = -1, which does not rotate at all (-1 is "
         "-(1), the identity). " + halving),
        (slip_quaternion(axis, 90), "degrees given to cos and sin",
         "math.cos and math.sin take radians: use math.radians(90) or math.pi / 2."),
        (slip_quaternion(axis, 180), "degrees given to cos and sin, and the full angle",
         "math.cos and math.sin take radians, and q needs half the angle."),
        *[(Quaternion(0, *other), f"a half turn about {axis_name(other)}",
           f"The axis is {axis_name(axis)}: the {_unit_letter(axis)} part.") for other in others],
    ]  # fmt: skip


def judge_half_turn(answer: object, numbers: Numbers) -> Feedback:
    """Judge the quaternion of a half turn about a coordinate axis.

    Examples
    --------
    >>> judge_half_turn((0, 0, -1, 0), {"axis": (0, 1, 0)}).correct
    True
    """
    letter = _unit_letter(numbers["axis"])
    return verdict_on(
        read_quaternion(answer),
        Quaternion(0, *numbers["axis"]),
        f"cos 90° + sin 90° {letter} = {letter}: a half turn is a pure quaternion, its scalar "
        f"part cos(θ/2) is 0. (-{letter} is the same rotation.)",
        half_turn_mistakes(numbers),
        "Not this rotation. Build it as cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k).",
        rotation=True,
    )


add_judge(
    "half-turn-x",
    judge_half_turn,
    lambda numbers: Quaternion(0, *numbers["axis"]),
    half_turn_mistakes,
    "half = math.radians(180) / 2\n"
    'answer = Quaternion(math.cos(half), *(math.sin(half) * np.array(numbers["axis"])))\n',
)


# ----- rotate-diagonal ------------------------------------------------------------------------


def _turned(axis: object, half_angle: float, point: object) -> np.ndarray:
    q = slip_quaternion(axis, half_angle)
    return (q * Quaternion.from_point(point) * q.conjugate()).vector


@per_variant
def diagonal_mistakes(numbers: Numbers) -> list[Mistake]:
    axis, point, degrees = numbers["axis"], numbers["point"], numbers["degrees"]
    unit, half = _unit_of(axis), degrees / 2
    return [
        (_turned(unit, math.radians(-half), point),
         f"the rotation the other way round (-{degrees}°)",
         f"Either q* p q was computed instead of q p q*, or q was built with the full angle, "
         f"{2 * degrees}°, which is the same as -{degrees}°. q = cos {number_text(half)}° + "
         f"sin {number_text(half)}° (axis), then q p q*."),
        (_turned(axis, math.radians(half), point), "the axis not normalised",
         f"With {point_text(axis)} as it is, |q| is not 1 and the point is scaled as well as "
         "turned. Divide the axis by its length, √3, first."),
        (_turned(unit, half, point), "degrees given to cos and sin",
         f"math.cos and math.sin take radians: use math.radians({number_text(half)})."),
        (point, "the point not rotated", "Compute q p q* and read its vector part."),
    ]  # fmt: skip


def right_diagonal(numbers: Numbers) -> np.ndarray:
    return turn_quaternion(numbers["axis"], numbers["degrees"]).rotate(numbers["point"])


def judge_rotate_diagonal(answer: object, numbers: Numbers) -> Feedback:
    """Judge a point turned about a diagonal axis.

    Examples
    --------
    >>> judge_rotate_diagonal((3, 1, 2), {"point": (1, 2, 3), "axis": (1, 1, 1),
    ...                                   "degrees": 120}).correct
    True
    """
    return judge_point(
        answer,
        right_diagonal(numbers),
        f"A turn by {numbers['degrees']}° about the diagonal {point_text(numbers['axis'])} "
        "moves the coordinates round, signs and all.",
        diagonal_mistakes(numbers),
    )


add_judge(
    "rotate-diagonal",
    judge_rotate_diagonal,
    right_diagonal,
    diagonal_mistakes,
    'axis = np.array(numbers["axis"], dtype=float)\n'
    "a_x, a_y, a_z = axis / np.linalg.norm(axis)\n"
    'half = math.radians(numbers["degrees"]) / 2\n'
    "q = Quaternion(math.cos(half), *(math.sin(half) * np.array([a_x, a_y, a_z])))\n"
    'answer = (q * Quaternion.from_point(numbers["point"]) * q.conjugate()).vector\n',
)


# ----- other-quaternion -----------------------------------------------------------------------


def judge_other(answer: object, numbers: Numbers) -> Feedback:
    """Judge a second quaternion for the rotation of q: only ``-q`` is right.

    Examples
    --------
    >>> judge_other((-0.5, -0.5, -0.5, -0.5), {"q": (0.5, 0.5, 0.5, 0.5)}).correct
    True
    """
    return judge_second_quaternion(answer, Quaternion(*numbers["q"]))


register_judge(
    VariantJudge(
        "other-quaternion",
        judge_other,
        lambda numbers: -Quaternion(*numbers["q"]),
        lambda numbers: [
            (Quaternion(*numbers["q"]), "q itself"),
            (Quaternion(*numbers["q"]).conjugate(), "q* (the conjugate)"),
            (2 * Quaternion(*numbers["q"]), "a multiple of q"),
        ],
        'answer = -Quaternion(*numbers["q"])\n',
    )
)


# ----- the reading quiz of 05 -----------------------------------------------------------------


def _reading(q: Quaternion) -> tuple[tuple[float, ...], float]:
    """The (axis, degrees) of a quaternion, as an answer gives it."""
    axis, angle = q.normalized().to_axis_angle()
    return tuple(float(c) for c in axis), math.degrees(angle)


def reading_slips(numbers: Numbers) -> list[tuple[object, str]]:
    """The (axis, degrees) answers of the reading's slips that are another rotation."""
    q = Quaternion(*numbers["q"])
    return [
        (_reading(value), looks_like)
        for value, looks_like, _ in _reading_mistakes(q)
        if not same_up_to_sign(value, q.normalized())
    ]


def judge_quiz(answer: object, numbers: Numbers) -> Feedback:
    """Judge an (axis, angle) reading of the variant's q.

    Examples
    --------
    >>> judge_quiz(((1, 0, 0), 180), {"q": (0, 1, 0, 0)}).correct
    True
    """
    q = Quaternion(*numbers["q"])
    axis, degrees = _reading(q)
    return judge_reading(
        answer,
        q,
        f"|q| = {q.norm():.4g}; θ = 2·atan2(|v|, w) = {degrees:.4g}° about v/|v| = "
        f"{point_text([round(c, 3) for c in axis])}.",
    )


_QUIZ_SOLUTION = (
    'q = Quaternion(*numbers["q"]).normalized()\n'
    "w, v = q.scalar, q.vector\n"
    "theta = 2 * math.atan2(np.linalg.norm(v), w)\n"
    "answer = (v / np.linalg.norm(v), math.degrees(theta))\n"
)

for _id in ("read-half-turn", "read-minus-q", "read-third-turn", "read-not-unit"):
    register_judge(
        VariantJudge(
            _id,
            judge_quiz,
            lambda numbers: _reading(Quaternion(*numbers["q"])),
            reading_slips,
            _QUIZ_SOLUTION,
        )
    )

register_judge(
    VariantJudge(
        "read-identity",
        lambda answer, numbers: judge_read_identity(answer),
        lambda numbers: (None, 0),
        lambda numbers: [(((0, 0, 1), 180), "a turn by something")],
        'q = Quaternion(numbers["q"])\n'
        "answer = (None, 2 * math.degrees(math.atan2(np.linalg.norm(q.vector), abs(q.w))))\n",
    )
)


# ----- 04: compose, undo-composition, composed-axis-angle, body-axes --------------------------


def _two_turns(numbers: Numbers) -> tuple[Quaternion, Quaternion]:
    """q1 and q2, the first turn and the second, of a variant's axes and degrees."""
    (first, second), (d1, d2) = numbers["axes"], numbers["degrees"]
    return turn_quaternion(first, d1), turn_quaternion(second, d2)


_ADDED = (
    "the two quaternions added",
    "Rotations combine by multiplying quaternions, not adding them (a sum is not even a unit "
    "quaternion, and normalising it does not fix that).",
)
_FULL_ANGLES = ("the full angles", "Each q uses half its angle, θ/2.")


@per_variant
def compose_mistakes(numbers: Numbers) -> list[Mistake]:
    q1, q2 = _two_turns(numbers)
    (a1, a2), (d1, d2) = numbers["axes"], numbers["degrees"]
    full1, full2 = turn_quaternion(a1, 2 * d1), turn_quaternion(a2, 2 * d2)
    return [
        (q1 * q2, "the reversed order",
         "Quaternion products do not commute. In q p q*, the factor next to p acts first: "
         "which of the two rotations should sit next to p? (Multiplying with ij = -k, the "
         "JPL convention, reverses every product and gives this too.)"),
        (q1 + q2, *_ADDED),
        ((q1 + q2).normalized(), *_ADDED),
        (full2 * full1, *_FULL_ANGLES),
        (full1 * full2, *_FULL_ANGLES),
    ]  # fmt: skip


def right_compose(numbers: Numbers) -> Quaternion:
    q1, q2 = _two_turns(numbers)
    return q2 * q1


def judge_compose_turns(answer: object, numbers: Numbers) -> Feedback:
    """Judge the single quaternion of "first q1, then q2": ``q2 q1``.

    Examples
    --------
    >>> judge_compose_turns((0.5, 0.5, 0.5, -0.5),
    ...                     {"axes": ((1, 0, 0), (0, 1, 0)), "degrees": (90, 90)}).correct
    True
    """
    first, second = (turn_phrase(a, d) for a, d in zip(numbers["axes"], numbers["degrees"]))
    return verdict_on(
        read_quaternion(answer),
        right_compose(numbers),
        f"First {first}, then {second}: the product q2 q1, the first turn next to p in q p q*.",
        compose_mistakes(numbers),
        "Not this rotation. Build the two quaternions (half angles) and multiply them, in the "
        "order that makes the first rotation act first in q p q*.",
        rotation=True,
    )


_TWO_TURNS_CODE = (
    '(axis_1, axis_2), (degrees_1, degrees_2) = numbers["axes"], numbers["degrees"]\n'
    "first = Quaternion.from_axis_angle(axis_1, degrees_1, degrees=True)\n"
    "second = Quaternion.from_axis_angle(axis_2, degrees_2, degrees=True)\n"
)

add_judge(
    "compose",
    judge_compose_turns,
    right_compose,
    compose_mistakes,
    _TWO_TURNS_CODE + "answer = second * first\n",
)


@per_variant
def undo_composition_mistakes(numbers: Numbers) -> list[Mistake]:
    q1, q2 = _two_turns(numbers)
    return [
        (q2.conjugate() * q1.conjugate(), "q2* q1*",
         "That undoes q1 first, but q2 was done last, so it must be undone first: the "
         "conjugate of a product reverses the order, (q2 q1)* = q1* q2*."),
        (q2 * q1, "q2 q1 itself", "That does the combination again. Undo it: conjugate."),
        (q1 * q2, "q1 q2", "That is first q2, then q1, forwards. To undo q2 q1, conjugate it."),
        (Quaternion(1), "the identity",
         "The identity does nothing; it undoes nothing. Conjugate q2 q1."),
    ]  # fmt: skip


def right_undo_composition(numbers: Numbers) -> Quaternion:
    return right_compose(numbers).conjugate()


def judge_undo_turns(answer: object, numbers: Numbers) -> Feedback:
    """Judge the inverse of "first q1, then q2": ``(q2 q1)* = q1* q2*``.

    Examples
    --------
    >>> judge_undo_turns((0.5, -0.5, -0.5, 0.5),
    ...                  {"axes": ((1, 0, 0), (0, 1, 0)), "degrees": (90, 90)}).correct
    True
    """
    return judge_quaternion(
        answer,
        right_undo_composition(numbers),
        "(q2 q1)* = q1* q2*: to undo, turn back q2 first, then q1, like taking off shoes "
        f"after socks. It is {right_undo_composition(numbers)}.",
        undo_composition_mistakes(numbers),
    )


add_judge(
    "undo-composition",
    judge_undo_turns,
    right_undo_composition,
    undo_composition_mistakes,
    _TWO_TURNS_CODE + "answer = first.conjugate() * second.conjugate()\n",
)


@per_variant
def composed_axis_angle_mistakes(numbers: Numbers) -> list[Mistake]:
    q1, q2 = _two_turns(numbers)
    combined = q2 * q1
    return [
        (q1 * q2, "the order reversed",
         "q1 q2 is the second turn first. 'First q1, then q2' is q2 q1: the first rotation "
         "stands next to p."),
        (Quaternion.from_axis_angle(combined.vector, 60, degrees=True),
         "half the angle (the factor 2 forgotten)",
         "w = cos(θ/2): the angle is twice the one whose cosine is w."),
    ]  # fmt: skip


def right_composed_axis_angle(numbers: Numbers) -> tuple[tuple[float, ...], float]:
    return _reading(right_compose(numbers))


def judge_composed_turns(answer: object, numbers: Numbers) -> Feedback:
    """Judge the axis and angle of two quarter turns in a row: 120° about a diagonal.

    Examples
    --------
    >>> s = 3 ** -0.5
    >>> judge_composed_turns(((s, -s, s), 120),
    ...                      {"axes": ((0, 0, 1), (1, 0, 0)), "degrees": (90, 90)}).correct
    True
    """
    combined = right_compose(numbers)
    axis, degrees = _reading(combined)
    return judge_axis_angle(
        answer,
        combined,
        f"q = q2 q1 = {combined}: w = {number_text(combined.w)} = cos "
        f"{number_text(degrees / 2)}°, so θ = {number_text(degrees)}°, about the direction of "
        f"its vector part, {point_text([round(c, 3) for c in axis])}. Two quarter turns make a "
        "third of a turn.",
        composed_axis_angle_mistakes(numbers),
    )


_COMBINED_AXIS_ANGLE_CODE = (
    "combined = second * first\n"
    "w, v = combined.scalar, combined.vector\n"
    "theta = 2 * math.atan2(np.linalg.norm(v), w)\n"
    "answer = (v / np.linalg.norm(v), math.degrees(theta))\n"
)

register_judge(
    VariantJudge(
        "composed-axis-angle",
        judge_composed_turns,
        right_composed_axis_angle,
        lambda numbers: [
            (_reading(q), looks_like) for q, looks_like, _ in composed_axis_angle_mistakes(numbers)
        ],
        _TWO_TURNS_CODE + _COMBINED_AXIS_ANGLE_CODE,
    )
)


def _drone_turns(numbers: Numbers) -> tuple[Quaternion, Quaternion]:
    return turn_quaternion((0, 0, 1), numbers["yaw"]), turn_quaternion((0, 1, 0), numbers["pitch"])


@per_variant
def body_axes_mistakes(numbers: Numbers) -> list[Mistake]:
    yaw, pitch = _drone_turns(numbers)
    about_own_y = turn_quaternion(yaw.rotate((0, 1, 0)), numbers["pitch"])
    full_yaw = turn_quaternion((0, 0, 1), 2 * numbers["yaw"])
    full = full_yaw * turn_quaternion((0, 1, 0), 2 * numbers["pitch"])
    return [
        (pitch * yaw, "q2 q1, the world's y",
         "q2 q1 pitches about the world's y axis, which the yaw has not moved. About the "
         "drone's own y, the turns compose in the order they are made: q1 q2."),
        (full, "the full angles", "Each quaternion uses half its angle: cos(θ/2) + sin(θ/2) a."),
        (yaw * about_own_y, "the turn about its own y on the wrong side",
         "The pitch about its own y (along q1 y q1*) is a turn about a world direction, done "
         "after q1: it goes on the left, (turn about own y) q1, which is q1 q2."),
    ]  # fmt: skip


def right_body_axes(numbers: Numbers) -> Quaternion:
    yaw, pitch = _drone_turns(numbers)
    return yaw * pitch


def judge_drone_turns(answer: object, numbers: Numbers) -> Feedback:
    """Judge "yaw about the world's z, then pitch about the drone's own y": ``q1 q2``.

    Examples
    --------
    >>> judge_drone_turns((0.612, -0.354, 0.354, 0.612), {"yaw": 90, "pitch": 60}).correct
    True
    """
    return judge_quaternion(
        answer,
        right_body_axes(numbers),
        "About the drone's own axes the product keeps the order of the turns: q1 q2. (The "
        "same as the pitch about its own y, q1 y q1*, times q1.)",
        body_axes_mistakes(numbers),
    )


add_judge(
    "body-axes",
    judge_drone_turns,
    right_body_axes,
    body_axes_mistakes,
    'yaw = Quaternion.from_axis_angle((0, 0, 1), numbers["yaw"], degrees=True)\n'
    'pitch = Quaternion.from_axis_angle((0, 1, 0), numbers["pitch"], degrees=True)\n'
    "answer = yaw * pitch\n",
)


# ----- 07: alt-euler-to-quaternion, alt-repair-quaternion -------------------------------------


def _euler_turns(numbers: Numbers) -> tuple[Quaternion, Quaternion, Quaternion]:
    """q_z(yaw), q_y(pitch), q_x(roll)."""
    return (
        turn_quaternion((0, 0, 1), numbers["yaw"]),
        turn_quaternion((0, 1, 0), numbers["pitch"]),
        turn_quaternion((1, 0, 0), numbers["roll"]),
    )


@per_variant
def euler_mistakes(numbers: Numbers) -> list[Mistake]:
    q_z, q_y, q_x = _euler_turns(numbers)
    full = [turn_quaternion(axis, 2 * numbers[name]) for axis, name in
            (((0, 0, 1), "yaw"), ((0, 1, 0), "pitch"), ((1, 0, 0), "roll"))]  # fmt: skip
    return [
        (q_x * q_y * q_z, "q_x q_z, the order reversed",
         "Intrinsic z-y'-x'' turns about z first and then about the object's new x; in fixed "
         "axes that is first x, then z, which is q_z q_y q_x."),
        ((q_x + q_y + q_z - 1).normalized(), "adding the quaternions",
         "Rotations combine by multiplying: q = q_z q_y q_x."),
        (full[0] * full[1] * full[2], "the full angle in each quaternion",
         "Each turn is cos(θ/2) + sin(θ/2) (axis): half the angle."),
    ]  # fmt: skip


def right_euler(numbers: Numbers) -> Quaternion:
    q_z, q_y, q_x = _euler_turns(numbers)
    return q_z * q_y * q_x


def judge_euler(answer: object, numbers: Numbers) -> Feedback:
    """Judge ``q_z(yaw) q_y(pitch) q_x(roll)``.

    Examples
    --------
    >>> judge_euler((0.5, 0.5, 0.5, 0.5), {"yaw": 90, "pitch": 0, "roll": 90}).correct
    True
    """
    return judge_quaternion(
        answer,
        right_euler(numbers),
        f"q = q_z({numbers['yaw']}°) q_y({numbers['pitch']}°) q_x({numbers['roll']}°) = "
        f"{right_euler(numbers)}: roll first, then pitch, then yaw, about the fixed axes.",
        euler_mistakes(numbers),
    )


add_judge(
    "alt-euler-to-quaternion",
    judge_euler,
    right_euler,
    euler_mistakes,
    'q_yaw = Quaternion.from_axis_angle((0, 0, 1), numbers["yaw"], degrees=True)\n'
    'q_pitch = Quaternion.from_axis_angle((0, 1, 0), numbers["pitch"], degrees=True)\n'
    'q_roll = Quaternion.from_axis_angle((1, 0, 0), numbers["roll"], degrees=True)\n'
    "answer = q_yaw * q_pitch * q_roll\n",
)


@per_variant
def repair_mistakes(numbers: Numbers) -> list[Mistake]:
    drifted = Quaternion(*numbers["q"])
    return [
        (drifted / drifted.norm_squared(), "dividing by |q|² instead of |q|",
         "q / |q|² has norm 1/|q|; to get norm 1, divide by |q| itself."),
        (drifted.conjugate() / drifted.norm(), "the conjugate",
         "The conjugate turns the other way. Keep the direction of q: divide it by |q|."),
    ]  # fmt: skip


def right_repair(numbers: Numbers) -> Quaternion:
    return Quaternion(*numbers["q"]).normalized()


def judge_repair(answer: object, numbers: Numbers) -> Feedback:
    """Judge the drifted quaternion repaired: ``q / |q|``.

    Examples
    --------
    >>> judge_repair((0.6, 0, 0, 0.8), {"q": (0.606, 0, 0, 0.808)}).correct
    True
    """
    drifted = Quaternion(*numbers["q"])
    return judge_quaternion(
        answer,
        right_repair(numbers),
        f"|q| = {drifted.norm():.4g}, so q / |q| = {right_repair(numbers)}. Any non-zero "
        "quaternion divided by its norm is a rotation: four numbers, one obvious repair.",
        repair_mistakes(numbers),
    )


add_judge(
    "alt-repair-quaternion",
    judge_repair,
    right_repair,
    repair_mistakes,
    'q = Quaternion(*numbers["q"])\nanswer = q / q.norm()\n',
)
