"""The exercises of the lecture page itself: complex numbers, ijk, axis-angle, q p q*,
composing, and the sample question.

Every wrong value a judge recognises is computed here the way a student would compute
it (cos of 45 taken in radians, q* p q, q_x q_y...), so the mistakes stay true to the maths.

Examples
--------
>>> from quatlesson.exercises import check
>>> print(check("rotate-2d", -2 + 1j))  # doctest: +ELLIPSIS
✓ Correct. (1 + 2i)·e^(iπ/2) = (1 + 2i)·i = -2 + i: the point (-2, 1), a quarter turn ...
>>> check("rotate-2d", (2, -1)).correct
False
"""

from __future__ import annotations

import cmath
import math

import numpy as np

from quatlesson.exercises.answers import (
    ANGLE_RULE,
    ROUNDED_NOTE,
    axis_angle_verdict,
    close,
    close_point,
    expected,
    looks_like_quaternion,
    mistake,
    pure_quaternion_note,
    read_axis_angle,
    read_point2d,
    read_quaternion,
    read_turned_point,
    rotation_verdict,
    verdict,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise
from quatlesson.quaternion import Quaternion, i, j, k

DEGREES_AS_RADIANS = (
    "cos, sin and exp take radians: a number of degrees given to them is read as that many "
    "radians (90 radians is more than 14 turns). Convert first with math.radians(...), or "
    "write the angle as a fraction of π."
)

# ----- rotate-2d ---------------------------------------------------------------------------

START_2D = 1 + 2j
ROTATED_2D = START_2D * cmath.exp(1j * math.pi / 2)

MISTAKES_2D = [
    (
        START_2D * cmath.exp(-1j * math.pi / 2),
        mistake(
            "a rotation the wrong way (clockwise)",
            "A positive angle turns counterclockwise, from the x axis towards the y axis. "
            "Check the sign of the angle in e^(iθ).",
        ),
    ),
    (START_2D * cmath.exp(1j * 90), mistake("90 used as radians", DEGREES_AS_RADIANS)),
    (START_2D, mistake("the point not rotated at all", "Multiply it by e^(iθ) to turn it.")),
    (
        START_2D * -1,
        mistake(
            "a half turn (180°)", "Multiplying by i once is a quarter turn; by i² = -1 is two."
        ),
    ),
    (
        complex(START_2D.imag, START_2D.real),
        mistake(
            "x and y swapped",
            "Swapping the coordinates is a reflection in the line y = x, not a rotation. "
            "Multiply the complex number by e^(iθ) instead.",
        ),
    ),
]


@exercise(
    "rotate-2d",
    task="Rotate the point (1, 2) by 90° counterclockwise, using complex numbers.",
    accepts="the complex number -2 + 1j, or the point (-2, 1)",
    mistakes="rotated the wrong way, (2, -1); 90 used as radians in cos/sin/exp; not rotated; "
    "a half turn; x and y swapped",
)
def judge_rotate_2d(answer: object) -> Feedback:
    """Judge the rotated point of the plane."""
    return verdict(
        read_point2d(answer),
        ROTATED_2D,
        "(1 + 2i)·e^(iπ/2) = (1 + 2i)·i = -2 + i: the point (-2, 1), a quarter turn "
        "counterclockwise.",
        MISTAKES_2D,
        "Not the rotated point. Write (1, 2) as 1 + 2i, multiply by e^(iθ) with θ = 90° in "
        "radians, and read the point off as (real part, imaginary part).",
    )


# ----- q1-plus-q2 --------------------------------------------------------------------------

Q1 = Quaternion(1, 2, 0, 0)
Q2 = Quaternion(3, 0, 4, 0)

_A_PRODUCT = mistake(
    "a product, not a sum",
    "Adding quaternions is done part by part: w with w, i with i, j with j, k with k.",
)
MISTAKES_SUM = [
    (
        Quaternion(4, 0, 4, 0),
        mistake(
            "the i-component dropped (the lecture page prints this, a slip)",
            "Add part by part, and keep every part: q1 has an i part, so the sum has one too.",
        ),
    ),
    (Q1 * Q2, _A_PRODUCT),
    (Q2 * Q1, _A_PRODUCT),
    (Q1 - Q2, mistake("a difference", "The sum adds each part of q2 to the same part of q1.")),
    (Q2 - Q1, mistake("a difference", "The sum adds each part of q2 to the same part of q1.")),
]


@exercise(
    "q1-plus-q2",
    task="Add q1 = (1, 2, 0, 0) and q2 = (3, 0, 4, 0).",
    accepts="(4, 2, 4, 0), as a Quaternion, 4 numbers or text '4 + 2i + 4j'",
    mistakes="(4, 0, 4, 0): the i-component dropped (the page's slip); a product q1 q2 or "
    "q2 q1 instead of the sum; a difference",
)
def judge_q1_plus_q2(answer: object) -> Feedback:
    """Judge the sum q1 + q2."""
    return verdict(
        read_quaternion(answer),
        Q1 + Q2,
        "Part by part: (1 + 3) + (2 + 0)i + (0 + 4)j + (0 + 0)k = 4 + 2i + 4j. "
        "(The lecture page prints (4, 0, 4, 0): a slip.)",
        MISTAKES_SUM,
        "Not the sum. Add the four parts separately: w to w, x to x, y to y, z to z.",
    )


# ----- ij-products -------------------------------------------------------------------------

UNIT_PRODUCTS = {"ij": i * j, "ji": j * i, "jk": j * k, "kj": k * j, "ki": k * i, "ik": i * k}
REVERSED = {"ji": "ij", "kj": "jk", "ik": "ki"}


@exercise(
    "ij-products",
    task="Compute the products ij, ji, jk, kj, ki, ik: a dict with those keys, or a list in "
    "that order.",
    accepts="k, -k, i, -i, j, -j; each a Quaternion, 4 numbers or text such as '-k'",
    mistakes="ij = ji assumed (a reversed product with the same sign); ij = -k (JPL's "
    "convention, every sign reversed); the signs of a pair reversed; names the products that "
    "are wrong",
)
def judge_ij_products(answer: object) -> Feedback:
    """Judge the six products of two different units."""
    products = _read_products(answer)
    if isinstance(products, Feedback):
        return products
    wrong = [name for name, value in products.items() if not close(value, UNIT_PRODUCTS[name])]
    if not wrong:
        return Feedback(
            True,
            "ij = k, jk = i, ki = j, and each product in the other order has the opposite "
            "sign: the units do not commute.",
        )
    commuted = [name for name, first in REVERSED.items() if close(products[name], products[first])]
    if commuted:
        return mistake(
            "ij = ji assumed: "
            + ", ".join(f"{REVERSED[n]} and {n}" for n in commuted)
            + " are given the same value",
            "Quaternion units do not commute, just as 3D rotations do not. Look at the rule for "
            "a product of two different units, and at what happens when the order is swapped.",
        )
    flipped = [
        f"{first} and {name}"
        for name, first in REVERSED.items()
        if all(close(products[n], -UNIT_PRODUCTS[n]) for n in (first, name))
    ]
    if flipped:
        if len(flipped) == len(REVERSED):
            return mistake(
                "ij = -k (the JPL convention): the signs reversed for every product",
                "JPL's and Shuster's convention (aerospace) has ij = -k; this course follows "
                "Hamilton (as most of graphics and robotics do), whose rule i² = j² = k² = "
                "ijk = -1 fixes the sign of each product.",
            )
        return mistake(
            f"the signs reversed for {', '.join(flipped)}",
            "The cycle i → j → k → i gives the positive products, the other way round the "
            "negative ones: check which way round each product goes.",
        )
    return Feedback(
        False,
        f"Not yet right: {', '.join(wrong)}. Compute each with quatlesson's i, j, k "
        "(e.g. i * j), or from the rules i² = j² = k² = -1 and the cycle i → j → k.",
    )


def _six_items(answer: object) -> bool:
    """A list or tuple of six, or a numpy array of six rows (one quaternion a row)."""
    rows = isinstance(answer, (list, tuple)) or (
        isinstance(answer, np.ndarray) and answer.ndim == 2
    )
    return rows and len(answer) == len(UNIT_PRODUCTS)


def _read_products(answer: object) -> dict[str, Quaternion] | Feedback:
    """The six products as a dict {name: Quaternion}, from a dict or a list of six."""
    what = "the six products ij, ji, jk, kj, ki, ik"
    example = "{'ij': ..., 'ji': ..., ...} or a list of six values in that order"
    if isinstance(answer, dict):
        given = {str(key).replace(" ", "").replace("*", "").lower(): v for key, v in answer.items()}
        missing = [name for name in UNIT_PRODUCTS if name not in given]
        if missing:
            return expected(what, example, answer, f"missing {', '.join(missing)}")
    elif _six_items(answer):
        given = dict(zip(UNIT_PRODUCTS, answer))
    else:
        return expected(what, example, answer)
    products = {}
    for name in UNIT_PRODUCTS:
        value = read_quaternion(given[name], f"{name} as a quaternion")
        if isinstance(value, Feedback):
            return Feedback(False, f"For {name}: {value.message}")
        products[name] = value
    return products


# ----- axis-angle-quaternion ---------------------------------------------------------------

Z_AXIS_AS_GIVEN = (0, 0, 2)
Q_Z90 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)


def _q_from_raw_axis(axis: tuple[float, float, float], angle_radians: float) -> Quaternion:
    """cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k) with the axis used as it is."""
    s = math.sin(angle_radians / 2)
    return Quaternion(math.cos(angle_radians / 2), s * axis[0], s * axis[1], s * axis[2])


_NOT_NORMALISED = mistake(
    "an axis not normalised",
    "The formula needs a unit axis (a_x² + a_y² + a_z² = 1): divide the axis by its length "
    "before multiplying by sin(θ/2). Normalising q afterwards gives a different rotation.",
)
_DEGREES_IN_Q = mistake("degrees used as radians", DEGREES_AS_RADIANS)
MISTAKES_AXIS_ANGLE = [
    (
        _q_from_raw_axis((0, 0, 1), math.pi),
        mistake(
            "the full angle",
            "q uses half the angle: q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k), because q "
            "acts twice in q p q*.",
        ),
    ),
    (_q_from_raw_axis(Z_AXIS_AS_GIVEN, math.pi / 2), _NOT_NORMALISED),
    (_q_from_raw_axis(Z_AXIS_AS_GIVEN, math.pi / 2).normalized(), _NOT_NORMALISED),
    (_q_from_raw_axis((0, 0, 1), 90), _DEGREES_IN_Q),
    (_q_from_raw_axis((0, 0, 1), 180), _DEGREES_IN_Q),
    (
        Quaternion(*Q_Z90.vector, Q_Z90.w),
        mistake(
            "the scalar written last (x, y, z, w)",
            "In this course a quaternion is (w, x, y, z): the scalar part comes first.",
        ),
    ),
    (
        Q_Z90.conjugate(),
        mistake(
            "q*, the rotation the other way",
            "With a positive angle, sin(θ/2) multiplies the axis with a plus sign.",
        ),
    ),
    (
        Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True),
        mistake("a rotation about x", "The axis part goes with the unit of that axis: k for z."),
    ),
    (
        Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True),
        mistake("a rotation about y", "The axis part goes with the unit of that axis: k for z."),
    ),
]


@exercise(
    "axis-angle-quaternion",
    task="Give the quaternion for a rotation by 90° about the z axis, the axis given as (0, 0, 2).",
    accepts="(√2/2, 0, 0, √2/2) or its negative (0.707 is close enough)",
    mistakes="the full angle, (0, 0, 0, 1); the axis (0, 0, 2) not normalised; degrees used as "
    "radians; scalar last; q* (the other way); the wrong axis",
)
def judge_axis_angle_quaternion(answer: object) -> Feedback:
    """Judge the unit quaternion of 90° about z."""
    return rotation_verdict(
        read_quaternion(answer),
        Q_Z90,
        "cos 45° + sin 45° k: the half angle, about the unit axis z.",
        MISTAKES_AXIS_ANGLE,
        "Not this rotation. Normalise the axis, halve the angle, and use "
        "q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k).",
        minus_note=" (You gave -q: the same rotation, q and -q turn every point the same way.)",
    )


# ----- rotate-point ------------------------------------------------------------------------

POINT = Quaternion.from_point((1, 0, 2))
ROTATED_POINT = (Q_Z90 * POINT * Q_Z90.conjugate()).vector
ONE_SIDED = [Q_Z90 * POINT, POINT * Q_Z90.conjugate()]
_ONE_SIDED = mistake(
    "q p without q* (one side only)",
    "q p alone is not even a point (its scalar part is not 0). The rotation is the "
    "sandwich q p q*: q on the left and its conjugate on the right.",
)
_Q_FULL_ANGLE = _q_from_raw_axis((0, 0, 1), math.pi)
_Q_DEGREES = _q_from_raw_axis((0, 0, 1), 90)
MISTAKES_ROTATE_POINT = [
    (
        (Q_Z90.conjugate() * POINT * Q_Z90).vector,
        mistake(
            "the inverse rotation q* p q",
            "q* p q turns the other way (a passive rotation: it turns the axes, not the point). "
            "The conjugate goes on the right: p' = q p q*. (q p q* multiplied out with "
            "ij = -k, the JPL convention, gives this too; this course uses Hamilton's ij = k.)",
        ),
    ),
    (ONE_SIDED[0].vector, _ONE_SIDED),
    (ONE_SIDED[1].vector, _ONE_SIDED),
    (POINT.vector, mistake("the point not rotated at all", "Compute q p q* and take its vector.")),
    (
        (_Q_FULL_ANGLE * POINT * _Q_FULL_ANGLE.conjugate()).vector,
        mistake("a half turn: q built with the full angle", "q uses half the angle, θ/2."),
    ),
    (
        (_Q_DEGREES * POINT * _Q_DEGREES.conjugate()).vector,
        mistake("degrees used as radians", DEGREES_AS_RADIANS),
    ),
]


@exercise(
    "rotate-point",
    task="Rotate the point (1, 0, 2) by 90° about the z axis with p' = q p q*.",
    accepts="(0, 1, 2), or the pure quaternion 1j + 2k (its vector part is the point)",
    mistakes="the inverse rotation q* p q, (0, -1, 2), also what ij = -k (JPL) gives; q p "
    "without q*; not rotated, (1, 0, 2); "
    "a half turn (full angle in q); degrees used as radians",
)
def judge_rotate_point(answer: object) -> Feedback:
    """Judge the rotated 3D point."""
    given, point = read_turned_point(answer, ONE_SIDED, _ONE_SIDED)
    return verdict(
        point,
        ROTATED_POINT,
        "The point turns a quarter turn about z: x goes to y, and z stays."
        + pure_quaternion_note(given),
        MISTAKES_ROTATE_POINT,
        "Not the rotated point. Build q for 90° about z (half angle, unit axis), write the point "
        "as the pure quaternion p = p_x i + p_y j + p_z k, and compute q p q*.",
        close_point,
    )


# ----- compose -----------------------------------------------------------------------------

Q_X90 = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
Q_Y90 = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
_ADDED = mistake(
    "the two quaternions added",
    "Rotations combine by multiplying quaternions, not adding them (a sum is not even a unit "
    "quaternion, and normalising it does not fix that).",
)
MISTAKES_COMPOSE = [
    (
        Q_X90 * Q_Y90,
        mistake(
            "the reversed order",
            "Quaternion products do not commute. In q p q*, the factor next to p acts first: "
            "which of the two rotations should sit next to p? (Multiplying with ij = -k, the "
            "JPL convention, reverses every product and gives this too.)",
        ),
    ),
    (Q_X90 + Q_Y90, _ADDED),
    ((Q_X90 + Q_Y90).normalized(), _ADDED),
    (j * i, mistake("the full angles", "Each q uses half its angle, θ/2.")),
    (i * j, mistake("the full angles", "Each q uses half its angle, θ/2.")),
]


@exercise(
    "compose",
    task="Give one quaternion for: first 90° about x, then 90° about y.",
    accepts="q_y q_x = (0.5, 0.5, 0.5, -0.5) or its negative",
    mistakes="the reversed order q_x q_y (or the right order with JPL's ij = -k); the "
    "quaternions added (also normalised); full angles; the identity",
)
def judge_compose(answer: object) -> Feedback:
    """Judge the single quaternion of two rotations in a row."""
    return rotation_verdict(
        read_quaternion(answer),
        Q_Y90 * Q_X90,
        "First q_x, then q_y: the product q_y q_x, applied as q p q*.",
        MISTAKES_COMPOSE,
        "Not this rotation. Build the two quaternions (90° about x, 90° about y, half angles) "
        "and multiply them, in the order that makes the x rotation act first in q p q*.",
        minus_note=" (You gave -q: the same rotation.)",
    )


# ----- sample-question ---------------------------------------------------------------------

SAMPLE_Q = Quaternion(0.707, 0, 0.707, 0)
SAMPLE_AXIS = SAMPLE_Q.vector / np.linalg.norm(SAMPLE_Q.vector)
SAMPLE_ANGLE = 2 * math.atan2(np.linalg.norm(SAMPLE_Q.vector), SAMPLE_Q.w)


@exercise(
    "sample-question",
    task="What rotation does q = 0.707 + 0.707j represent? Give (axis, angle). " + ROUNDED_NOTE,
    accepts="((0, 1, 0), 90), the angle in degrees or as text such as 'pi/2', or any equal "
    "rotation such as ((0, -1, 0), -90); " + ANGLE_RULE,
    mistakes="45°, the factor 2 forgotten; the axis (0, 0.707, 0) not normalised; the axis "
    "given as 4 numbers; a wrong axis",
)
def judge_sample_question(answer: object) -> Feedback:
    """Judge the axis and angle read off q = 0.707 + 0.707j."""
    if looks_like_quaternion(answer):
        return mistake(
            "the quaternion itself, not its axis and angle",
            "The answer is the rotation q stands for, as ((x, y, z), angle): read the axis "
            "off q's vector part and the angle off w and |v|.",
        )
    reading = read_axis_angle(answer)
    if isinstance(reading, Feedback):
        return reading
    axis, angle = reading
    half = Quaternion.from_axis_angle(SAMPLE_AXIS, 45, degrees=True)
    factor_two = mistake(
        "the factor 2 forgotten",
        "q = cos(θ/2) + sin(θ/2)(axis): the angle you read from w is θ/2, half the rotation.",
    )
    return axis_angle_verdict(
        axis,
        angle,
        SAMPLE_Q.normalized(),
        "A 90° turn about the y axis: θ = 2·atan2(|v|, w), axis = v / |v|.",
        [(half, factor_two)],
        "Not this rotation. The axis is the direction of the vector part, v / |v|; the angle "
        "is θ = 2·atan2(|v|, w).",
    )
