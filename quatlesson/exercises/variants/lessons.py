"""The generators of the lesson notebooks' exercises (01-05 and 07): each exercise's
numbers, drawn so the work can be done by hand (small whole numbers, angles in steps of 15°
or 30°, axes such as z or (1, 1, 1)/√3), and its task text built from them. Seed 0 gives
the numbers each notebook has always had, and its text is the exercise's registered task.

What the generators draw from (the coordinate axes, the diagonals, the plane's angles) and
how they draw and register (``choose_each``, ``add_generator``) are shared with the problem
set's generators, in ``drawing``. Nothing here judges an answer: the judges are in
``lesson_judges``.
"""

from __future__ import annotations

import itertools
import random

from quatlesson.exercises.answers import ROUNDED_NOTE
from quatlesson.exercises.variants.drawing import (
    COORDINATE_AXES,
    DIAGONALS,
    PLANE_ANGLES,
    SCRAMBLED_POINTS,
    X,
    Y,
    Z,
    add_generator,
    choose_each,
)
from quatlesson.exercises.variants.seeds import (
    Numbers,
    axis_name,
    number_text,
    point_text,
    quaternion_text,
)

#: √2/2 rounded as the lecture page rounds it.
ROUNDED_HALF_ROOT_2 = 0.707
#: The coordinate axes with their signs (about -y is the turn the other way about y).
SIGNED_AXES = [tuple(sign * c for c in axis) for axis in COORDINATE_AXES for sign in (1, -1)]


def rotation_task(numbers: Numbers, how: str) -> str:
    """The task of turning a variant's point by its degrees, ``how`` saying about what.

    Examples
    --------
    >>> rotation_task({"point": (1, 2), "degrees": 90}, "counterclockwise")
    'Rotate the point (1, 2) by 90° counterclockwise.'
    """
    return f"Rotate the point {point_text(numbers['point'])} by {numbers['degrees']}° {how}."


# ----- 01: rotate-2d, turn-by-45, undo-quarter-turn -------------------------------------------

#: Both coordinates non-zero and of different sizes: swapping x and y must not give the
#: point itself, its half turn, or the turned point.
ROTATE_2D_POINTS = [
    (a, b) for a in range(-3, 4) for b in range(-3, 4) if a and b and abs(a) != abs(b)
]


add_generator(
    "rotate-2d",
    {"point": (1, 2), "degrees": 90},
    choose_each(point=ROTATE_2D_POINTS, degrees=(90, 270)),
    lambda numbers: rotation_task(numbers, "counterclockwise, using complex numbers"),
)

#: The plane's angles but the fixed 45° and 240° (half of it, 120°, is also the turn
#: clockwise).
TURN_BY_DEGREES = [d for d in PLANE_ANGLES if d not in (45, 240)]


def _task_turn_by(numbers: Numbers) -> str:
    return (
        f"Give the complex number that turns every point of the plane by {numbers['degrees']}° "
        "counterclockwise when you multiply by it."
    )


add_generator("turn-by-45", {"degrees": 45}, choose_each(degrees=TURN_BY_DEGREES), _task_turn_by)


def turn_text(degrees: int) -> str:
    """The complex number that turns by ``degrees``, as a task writes it.

    Examples
    --------
    >>> turn_text(90), turn_text(60)
    ('i', 'e^(i·60°)')
    """
    return "i" if degrees == 90 else f"e^(i·{degrees}°)"


def _task_undo_turn(numbers: Numbers) -> str:
    degrees = numbers["degrees"]
    return (
        f"Multiplying by {turn_text(degrees)} turns the plane by {degrees}°. Give the complex "
        "number that undoes that turn (multiplying by it brings every turned point back)."
    )


add_generator(
    "undo-quarter-turn",
    {"degrees": 90},
    choose_each(degrees=[30, 45, 60, 120, 135, 150]),
    _task_undo_turn,
)


# ----- 02: ijk-product, q1-plus-q2, inverse-q1 ------------------------------------------------


#: The units i, j, k as quaternions (w, x, y, z), and their names.
UNIT_NAMES = {(0, 1, 0, 0): "i", (0, 0, 1, 0): "j", (0, 0, 0, 1): "k"}


def _draw_ijk(rng: random.Random) -> dict:
    return {"units": tuple(rng.sample(list(UNIT_NAMES), 3))}


def _task_ijk(numbers: Numbers) -> str:
    names = " ".join(UNIT_NAMES[tuple(unit)] for unit in numbers["units"])
    stone = " (the rule Hamilton carved in the stone of Brougham Bridge)"
    return f"Compute the product {names}{stone if names == 'i j k' else ''}."


add_generator("ijk-product", {"units": tuple(UNIT_NAMES)}, _draw_ijk, _task_ijk)

#: The parts of a quaternion, by position (w, x, y, z).
PART_NAMES = ("w", "i", "j", "k")
_SUM_VALUES = [1, 2, 3, 4, 5, -1, -2, -3]


def _draw_sum(rng: random.Random) -> dict:
    """q1 with parts at positions {shared, own1}, q2 at {shared, own2}, as on the lecture
    page (1 + 2i and 3 + 4j share w): one part of the sum comes from q1 alone."""
    shared, own1, own2 = rng.sample(range(4), 3)
    q1, q2 = [0] * 4, [0] * 4
    q1[shared], q1[own1] = rng.choice(_SUM_VALUES), rng.choice(_SUM_VALUES)
    q2[shared], q2[own2] = rng.choice(_SUM_VALUES), rng.choice(_SUM_VALUES)
    return {"q1": tuple(q1), "q2": tuple(q2)}


def _task_sum(numbers: Numbers) -> str:
    return f"Add q1 = {point_text(numbers['q1'])} and q2 = {point_text(numbers['q2'])}."


add_generator("q1-plus-q2", {"q1": (1, 2, 0, 0), "q2": (3, 0, 4, 0)}, _draw_sum, _task_sum)


def _draw_inverse(rng: random.Random) -> dict:
    """q1 = a + b u, with u one of i, j, k: |q1|² = a² + b², worked by hand."""
    a, b = rng.choice(range(1, 4)), rng.choice((1, 2, 3, -1, -2, -3))
    q = [a, 0, 0, 0]
    q[rng.choice((1, 2, 3))] = b
    return {"q": tuple(q)}


def _task_inverse(numbers: Numbers) -> str:
    return (
        f"Compute the inverse of q1 = {quaternion_text(numbers['q'])}: the quaternion q1⁻¹ "
        "with q1 q1⁻¹ = 1."
    )


add_generator("inverse-q1", {"q": (1, 2, 0, 0)}, _draw_inverse, _task_inverse)


# ----- 03: axis-angle-quaternion, rotate-point, half-turn-x, rotate-diagonal, other-quaternion


#: A coordinate axis given 2, 3 or 4 long (normalising matters), and an angle that is
#: neither 120° (its full angle is q* turned round) nor 180° (q* is -q). Left out: 90°
#: about x (the scalar written last is then 90° about z) and 60° about an axis 3 long
#: (normalising q afterwards gives the full angle's q).
AXIS_ANGLE_TASKS = [
    (tuple(scale * c for c in axis), degrees)
    for axis in COORDINATE_AXES
    for scale in (2, 3, 4)
    for degrees in (30, 45, 60, 90, 135, 150)
    if (axis, degrees) != (X, 90) and (scale, degrees) != (3, 60)
]


def _draw_axis_angle(rng: random.Random) -> dict:
    axis, degrees = rng.choice(AXIS_ANGLE_TASKS)
    return {"axis": axis, "degrees": degrees}


def _task_axis_angle(numbers: Numbers) -> str:
    axis = numbers["axis"]
    unit = tuple(c // max(axis) for c in axis)
    return (
        f"Give the quaternion for a rotation by {numbers['degrees']}° about the "
        f"{axis_name(unit)} axis, the axis given as {point_text(axis)}."
    )


add_generator(
    "axis-angle-quaternion",
    {"axis": (0, 0, 2), "degrees": 90},
    _draw_axis_angle,
    _task_axis_angle,
)

#: Small points with no coordinate 0 (so no point lies on a coordinate axis).
SMALL_POINTS = [p for p in itertools.product((-2, -1, 1, 2, 3), repeat=3) if len(set(p)) > 1]


def _task_rotate_point(numbers: Numbers) -> str:
    return rotation_task(numbers, f"about the {axis_name(numbers['axis'])} axis with p' = q p q*")


add_generator(
    "rotate-point",
    {"point": (1, 0, 2), "axis": (0, 0, 1), "degrees": 90},
    choose_each(point=SMALL_POINTS, axis=COORDINATE_AXES, degrees=(90, 270)),
    _task_rotate_point,
)


def _task_half_turn(numbers: Numbers) -> str:
    axis = axis_name(numbers["axis"])
    return f"Give the unit quaternion of a 180° rotation about the {axis} axis."


add_generator("half-turn-x", {"axis": X}, choose_each(axis=[Y, Z]), _task_half_turn)

add_generator(
    "rotate-diagonal",
    {"point": (1, 2, 3), "axis": (1, 1, 1), "degrees": 120},
    choose_each(point=SCRAMBLED_POINTS, axis=DIAGONALS, degrees=(120, 240)),
    lambda numbers: rotation_task(numbers, f"about the axis {point_text(numbers['axis'])}"),
)

_HALF = 0.5
#: 0.5 + 0.5(±i ± j ± k): a third of a turn about a diagonal.
THIRD_TURN_QS = [(_HALF, *(_HALF * s for s in signs)) for signs in DIAGONALS]
#: Unit quaternions with w > 0 and a vector part: every part ±0.5 (120° about a
#: diagonal), or √2/2 on w and one unit (90° about an axis).
OTHER_QS = THIRD_TURN_QS + [
    tuple(2**-0.5 * c for c in (1, *(sign * a for a in axis)))
    for axis in COORDINATE_AXES
    for sign in (1, -1)
]


def _task_other(numbers: Numbers) -> str:
    return (
        f"q = {quaternion_text(numbers['q'])}. Give a different quaternion that rotates every "
        "point exactly as q does."
    )


add_generator("other-quaternion", {"q": (0.5, 0.5, 0.5, 0.5)}, choose_each(q=OTHER_QS), _task_other)


# ----- 05: the reading quiz -----------------------------------------------------------------


def is_rounded(q: object) -> bool:
    """True when a part of q is √2/2 rounded to 0.707 (so |q| is not exactly 1).

    Examples
    --------
    >>> is_rounded((0.707, 0, 0.707, 0)), is_rounded((0.5, 0.5, 0.5, 0.5))
    (True, False)
    """
    return any(abs(abs(float(c)) - ROUNDED_HALF_ROOT_2) < 1e-12 for c in q)


def _task_reading(numbers: Numbers) -> str:
    text = (
        f"What rotation does q = {quaternion_text(numbers['q'])} represent? Answer (axis, "
        "angle in degrees)."
    )
    return text + (f" {ROUNDED_NOTE}" if is_rounded(numbers["q"]) else "")


def _face_diagonals() -> list[tuple[float, ...]]:
    """(±1, ±1, 0)/√2 and the like, rounded to 0.707 as the lecture page rounds."""
    return [
        tuple(ROUNDED_HALF_ROOT_2 * c for c in v)
        for v in itertools.product((-1, 0, 1), repeat=3)
        if sum(map(abs, v)) == 2
    ]


#: Half turns: w = 0, about a signed coordinate axis or a face diagonal.
HALF_TURN_QS = [(0, *axis) for axis in SIGNED_AXES if axis != Z] + [
    (0, *axis) for axis in _face_diagonals()
]
#: -q of a quarter turn about a coordinate axis (rounded), or of a third of a turn about a
#: diagonal: w < 0.
MINUS_QS = [
    (-ROUNDED_HALF_ROOT_2, *(-ROUNDED_HALF_ROOT_2 * c for c in axis)) for axis in SIGNED_AXES
] + [(-_HALF, *(-_HALF * s for s in signs)) for signs in DIAGONALS]
#: Not of norm 1: 1 + (a unit), 1 ± i ± j ± k, 2 + 2(a unit), and 3 + 3(a unit).
NOT_UNIT_QS = (
    [(1, *axis) for axis in SIGNED_AXES]
    + [(1, *signs) for signs in DIAGONALS]
    + [(scale, *(scale * c for c in axis)) for scale in (2, 3) for axis in SIGNED_AXES]
)
NOT_UNIT_QS.remove((1, 0, 0, 1))


add_generator("read-half-turn", {"q": (0, 0, 0, 1)}, choose_each(q=HALF_TURN_QS), _task_reading)
add_generator(
    "read-minus-q",
    {"q": (-ROUNDED_HALF_ROOT_2, -ROUNDED_HALF_ROOT_2, 0, 0)},
    choose_each(q=[q for q in MINUS_QS if q[1] != -ROUNDED_HALF_ROOT_2]),
    _task_reading,
)
add_generator(
    "read-third-turn",
    {"q": (_HALF, _HALF, _HALF, _HALF)},
    choose_each(q=THIRD_TURN_QS[1:]),
    _task_reading,
)
add_generator("read-not-unit", {"q": (1, 0, 0, 1)}, choose_each(q=NOT_UNIT_QS), _task_reading)

#: Real quaternions: each is the identity (-1 and 2 once divided by their norm, and -1 = -(1)).
IDENTITY_QS = [-1, 2, -2, 3, 0.5]


def _task_identity(numbers: Numbers) -> str:
    return (
        f"What rotation does q = {number_text(numbers['q'])} represent? Answer (axis, angle in "
        "degrees); if any axis will do, give None as the axis."
    )


add_generator("read-identity", {"q": 1}, choose_each(q=IDENTITY_QS), _task_identity)

#: The exercises of the lesson notebooks that have generators, in the course's order.
LESSON_IDS = [
    "rotate-2d",
    "turn-by-45",
    "undo-quarter-turn",
    "ijk-product",
    "q1-plus-q2",
    "inverse-q1",
    "axis-angle-quaternion",
    "rotate-point",
    "half-turn-x",
    "rotate-diagonal",
    "other-quaternion",
    "compose",
    "undo-composition",
    "body-axes",
    "composed-axis-angle",
    "read-identity",
    "read-half-turn",
    "read-minus-q",
    "read-third-turn",
    "read-not-unit",
    "alt-euler-to-quaternion",
    "alt-repair-quaternion",
]


# ----- 04: compose, undo-composition, composed-axis-angle, body-axes --------------------------

#: Two turns about different coordinate axes, each by an angle a student works by hand (a
#: quarter turn, or a third or a sixth of one more): the two orders differ.
TURN_DEGREES = [60, 90, 120]


def _draw_two_turns(rng: random.Random) -> dict:
    first, second = rng.sample(COORDINATE_AXES, 2)
    return {
        "axes": (first, second),
        "degrees": (rng.choice(TURN_DEGREES), rng.choice(TURN_DEGREES)),
    }


def turn_phrase(axis: object, degrees: int) -> str:
    """A turn as a task writes it.

    Examples
    --------
    >>> turn_phrase((0, -1, 0), 90)
    '90° about -y'
    """
    return f"{degrees}° about {axis_name(axis)}"


def _turns(numbers: Numbers) -> tuple[str, str]:
    return tuple(turn_phrase(a, d) for a, d in zip(numbers["axes"], numbers["degrees"]))


def _task_compose(numbers: Numbers) -> str:
    first, second = _turns(numbers)
    return f"Give one quaternion for: first {first}, then {second}."


_QUARTERS_X_Y = {"axes": (X, Y), "degrees": (90, 90)}
add_generator("compose", _QUARTERS_X_Y, _draw_two_turns, _task_compose)


def _task_undo_composition(numbers: Numbers) -> str:
    first, second = _turns(numbers)
    return (
        f"q1 = {first}, q2 = {second}. Give the single unit quaternion that undoes 'first q1, "
        "then q2', i.e. brings every point back."
    )


add_generator("undo-composition", _QUARTERS_X_Y, _draw_two_turns, _task_undo_composition)


def _draw_quarter_turns(rng: random.Random) -> dict:
    """Two quarter turns about signed coordinate axes at right angles: one turn by 120°
    about a diagonal, read off by hand."""
    first = rng.choice(SIGNED_AXES)
    second = rng.choice([a for a in SIGNED_AXES if sum(x * y for x, y in zip(a, first)) == 0])
    return {"axes": (first, second), "degrees": (90, 90)}


def _task_composed_axis_angle(numbers: Numbers) -> str:
    first, second = _turns(numbers)
    return (
        f"Turn {first}, then {second}. As one rotation, what are its axis (a unit vector) "
        "and its angle? Answer (axis, angle in degrees)."
    )


add_generator(
    "composed-axis-angle",
    {"axes": (Z, X), "degrees": (90, 90)},
    _draw_quarter_turns,
    _task_composed_axis_angle,
)

#: The drone's yaw about the world's z and its pitch about its own y, in steps of 30° or
#: 45°, neither a half turn.
YAW_DEGREES = [30, 45, 60, 90, 120, -90]
PITCH_DEGREES = [30, 45, 60, 90, -30, -60]


def _task_body_axes(numbers: Numbers) -> str:
    pitch = numbers["pitch"]
    return (
        f"A drone first yaws {numbers['yaw']}° about the world's z axis (q1), then pitches "
        f"{pitch}° about its own y axis, as that axis points after the yaw (q2 = {pitch}° "
        "about y). Give the single quaternion of both turns."
    )


add_generator(
    "body-axes",
    {"yaw": 90, "pitch": 60},
    choose_each(yaw=YAW_DEGREES, pitch=PITCH_DEGREES),
    _task_body_axes,
)


# ----- 07: alt-euler-to-quaternion, alt-repair-quaternion -------------------------------------

#: Yaw and roll in steps of 30° (pitch 0: two turns to build by hand), none a half turn.
EULER_DEGREES = [30, 60, 90, 120, -30, -60, -90]


def _draw_euler(rng: random.Random) -> dict:
    return {"yaw": rng.choice(EULER_DEGREES), "pitch": 0, "roll": rng.choice(EULER_DEGREES)}


def _task_euler(numbers: Numbers) -> str:
    return (
        f"Give the unit quaternion of yaw = {numbers['yaw']}°, pitch = {numbers['pitch']}, "
        f"roll = {numbers['roll']}° (intrinsic z-y'-x'')."
    )


add_generator(
    "alt-euler-to-quaternion", {"yaw": 90, "pitch": 0, "roll": 90}, _draw_euler, _task_euler
)

#: Unit quaternions with parts 0.6 and 0.8 (a 3-4-5 triangle: |q| by hand), w > 0.
PYTHAGOREAN_QS = [
    tuple(w if n == 0 else (v if n == unit else 0) for n in range(4))
    for w, v in ((0.6, 0.8), (0.8, 0.6), (0.6, -0.8), (0.8, -0.6))
    for unit in (1, 2, 3)
]
#: How much a quaternion's length has drifted: 1% or 2% either way.
DRIFTS = [1.01, 1.02, 0.99, 0.98]


def _draw_drifted(rng: random.Random) -> dict:
    drift = rng.choice(DRIFTS)
    return {"q": tuple(round(drift * c, 3) + 0.0 for c in rng.choice(PYTHAGOREAN_QS))}


def _task_drifted(numbers: Numbers) -> str:
    return (
        f"After many products in 32-bit floats, q = {quaternion_text(numbers['q'])} has "
        "drifted. Give the rotation it stands for as a unit quaternion."
    )


add_generator("alt-repair-quaternion", {"q": (0.606, 0, 0, 0.808)}, _draw_drifted, _task_drifted)
