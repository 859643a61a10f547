"""The problem set's generators: each problem's numbers, drawn so the work can be done by
hand (small whole numbers, angles in steps of 15° or 30°, axes such as x or (1, 1, 1)/√3),
and its task text built from them (what they draw from and how: ``drawing``). Seed 0 gives
the numbers notebook 09 prints.

Nothing here judges an answer: the judges are in ``problem_set_judges``, so that this
module may go to students without an answer key.
"""

from __future__ import annotations

import itertools
import math
import random

from quatlesson.exercises.answers import ROUNDED_NOTE
from quatlesson.exercises.variants.drawing import (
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
from quatlesson.quaternion import Quaternion

#: The six signed coordinate axes, x, y, z first (the lessons' SIGNED_AXES pair each axis
#: with its opposite: each order is kept, so each seed keeps its numbers).
SIGNED_AXES = [X, Y, Z, (-1, 0, 0), (0, -1, 0), (0, 0, -1)]


def _unit_quaternion(axis: tuple, degrees: float) -> tuple[float, ...]:
    """The parts (w, x, y, z) of the turn by ``degrees`` about ``axis``."""
    return tuple(Quaternion.from_axis_angle(axis, degrees, degrees=True).to_array().tolist())


def _turn_text(degrees: float, axis: tuple) -> str:
    return f"{number_text(degrees)}° about {axis_name(axis)}"


# ----- 1. ps-complex-2d ----------------------------------------------------------------------

#: Both coordinates non-zero: on an axis at distance 1, adding e^{iθ} can land where
#: turning the other way does.
PLANE_POINTS = [(a, b) for a in range(-3, 4) for b in range(-3, 4) if a and b]
#: A point of the plane with small whole coordinates, and an angle.
draw_complex_2d = choose_each(point=PLANE_POINTS, degrees=PLANE_ANGLES)


def task_complex_2d(numbers: Numbers) -> str:
    return (
        f"Turn the point {point_text(numbers['point'])} about the origin by "
        f"{numbers['degrees']}° counterclockwise, using a complex number. Give the new point."
    )


# ----- 2. ps-inverse -------------------------------------------------------------------------

#: q = w + xi + yj + zk with 1 ≤ w ≤ 4, |x|, |y|, |z| ≤ 4 and |q| a whole number > 1:
#: |q|² is worked by hand, and q⁻¹ is neither q* (|q| = 1) nor -q* (w = 0).
INVERSE_QS = [
    q
    for q in itertools.product(range(1, 5), *[range(-4, 5)] * 3)
    if any(q[1:])
    and math.isqrt(sum(c * c for c in q)) ** 2 == sum(c * c for c in q)
    and sum(c * c for c in q) > 1
]


draw_inverse = choose_each(q=INVERSE_QS)


def task_inverse(numbers: Numbers) -> str:
    return (
        f"q = {quaternion_text(numbers['q'])}. Give its inverse q⁻¹, the quaternion with q q⁻¹ = 1."
    )


# ----- 3. ps-vector-to-vector ----------------------------------------------------------------

_SMALL_VECTORS = [v for v in itertools.product((-1, 0, 1), repeat=3) if any(v)]


def _angle_between(u: tuple, v: tuple) -> float:
    dot = sum(a * b for a, b in zip(u, v))
    return math.degrees(math.acos(dot / math.sqrt(sum(a * a for a in u) * sum(b * b for b in v))))


def _cross_length_squared(u: tuple, v: tuple) -> int:
    cross = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    return sum(c * c for c in cross)


#: Pairs of directions of the same length, at an angle that is a multiple of 15° other
#: than 0° and 180° (and 120°, where the full angle, 240°, is the turn back), whose cross
#: product is not of length 1 (normalising it must matter).
DIRECTION_PAIRS = [
    (u, v)
    for u in _SMALL_VECTORS
    for v in _SMALL_VECTORS
    if sum(a * a for a in u) == sum(b * b for b in v)
    and _cross_length_squared(u, v) not in (0, 1)
    and abs(_angle_between(u, v) / 15 - round(_angle_between(u, v) / 15)) < 1e-9
    and abs(_angle_between(u, v) - 120) > 1e-9
]


def draw_vector_to_vector(rng: random.Random) -> dict:
    u, v = rng.choice(DIRECTION_PAIRS)
    return {"u": u, "v": v}


def task_vector_to_vector(numbers: Numbers) -> str:
    return (
        "Give the unit quaternion of the smallest rotation that takes the direction "
        f"u = {point_text(numbers['u'])} to the direction v = {point_text(numbers['v'])}."
    )


# ----- 4. ps-composition-order ---------------------------------------------------------------


def draw_composition_order(rng: random.Random) -> dict:
    first, second = rng.sample([X, Y, Z], 2)
    return {"point": rng.choice(SCRAMBLED_POINTS), "first_axis": first, "second_axis": second}


def task_composition_order(numbers: Numbers) -> str:
    return (
        f"Turn the point {point_text(numbers['point'])} by 90° about "
        f"{axis_name(numbers['first_axis'])}, then by 90° about "
        f"{axis_name(numbers['second_axis'])}. Where is it?"
    )


# ----- 5. ps-sequence-of-turns ---------------------------------------------------------------


def draw_sequence_of_turns(rng: random.Random) -> dict:
    """Three turns about x, y and z in some order, each by 90° or -90° (with a half turn
    the order can stop mattering)."""
    axes = rng.sample([X, Y, Z], 3)
    return {"axes": tuple(axes), "degrees": tuple(rng.choice((90, -90)) for _ in axes)}


def task_sequence_of_turns(numbers: Numbers) -> str:
    turns = [f"{d}° about {axis_name(a)}" for a, d in zip(numbers["axes"], numbers["degrees"])]
    return (
        f"An object turns {turns[0]}, then {turns[1]}, then {turns[2]} (fixed axes). "
        "Give the single unit quaternion of its final orientation."
    )


# ----- 6. ps-read-rotation -------------------------------------------------------------------

_DIAGONALS = [
    tuple(s / math.sqrt(3) for s in signs) for signs in itertools.product((1, -1), repeat=3)
]
_FACE_DIAGONALS = [
    tuple(c / math.sqrt(2) for c in v) for v in _SMALL_VECTORS if sum(map(abs, v)) == 2
]
#: Turns by more than 180°, so w < 0 (mind its sign), but not by 240°: then half the angle,
#: 120°, is also the turn the other way, and the two mistakes cannot be told apart.
READ_TURNS = (
    [(axis, degrees) for axis in SIGNED_AXES for degrees in (270, 300)]
    + [(axis, 300) for axis in _DIAGONALS]
    + [(axis, 270) for axis in _FACE_DIAGONALS]
)


def draw_read_rotation(rng: random.Random) -> dict:
    axis, degrees = rng.choice(READ_TURNS)
    return {"q": _unit_quaternion(axis, degrees)}


def task_read_rotation(numbers: Numbers) -> str:
    return (
        f"What rotation does q = {quaternion_text(numbers['q'])} represent? Answer (axis, "
        "angle in degrees)."
    )


# ----- 7. ps-undo-rotation -------------------------------------------------------------------

#: 120° or 240° about a diagonal: every part ±0.5.
UNDO_QS = [(w, *v) for w in (0.5, -0.5) for v in itertools.product((0.5, -0.5), repeat=3)]


draw_undo_rotation = choose_each(q=UNDO_QS, seen=SCRAMBLED_POINTS)


def task_undo_rotation(numbers: Numbers) -> str:
    return (
        f"A point was turned by q = {quaternion_text(numbers['q'])} and is now at "
        f"{point_text(numbers['seen'])}. Where was it before?"
    )


# ----- 8. ps-slerp-halfway -------------------------------------------------------------------


def draw_slerp_halfway(rng: random.Random) -> dict:
    """q0 a turn about one axis, q1 minus a turn about a perpendicular one: q0 · q1 < 0."""
    first, second = rng.sample(SIGNED_AXES, 2)
    while abs(sum(a * b for a, b in zip(first, second))) == 1:  # the same line: draw again
        second = rng.choice(SIGNED_AXES)
    q0 = _unit_quaternion(first, rng.choice((60, 90, 120)))
    q1 = tuple(-c for c in _unit_quaternion(second, rng.choice((60, 90, 120))))
    return {"q0": q0, "q1": q1}


def task_slerp_halfway(numbers: Numbers) -> str:
    return (
        f"q0 = {quaternion_text(numbers['q0'])} and q1 = {quaternion_text(numbers['q1'])} "
        "are two orientations. Give the orientation halfway between them, along the "
        "shortest path (constant speed). " + ROUNDED_NOTE
    )


# ----- 9. ps-gimbal-lock ---------------------------------------------------------------------

GIMBAL_YAWS = [-150, -135, -120, -60, -45, -30, 30, 45, 60, 120, 135, 150]


draw_gimbal_lock = choose_each(yaw=GIMBAL_YAWS, pitch=(90, -90))


def task_gimbal_lock(numbers: Numbers) -> str:
    pitch = numbers["pitch"]
    return (
        f"Euler angles yaw, pitch, roll (intrinsic z-y'-x''). With pitch = {pitch}°, "
        f"yaw = {numbers['yaw']}° and roll = 0 give some orientation. Which roll, with "
        f"yaw = 0 and pitch = {pitch}°, gives the same orientation?"
    )


# ----- 10. ps-small-step ---------------------------------------------------------------------


draw_small_step = choose_each(axis=[X, Y, Z], degrees=(60, 90, 120, 150), steps=(10, 15, 30, 60))


def task_small_step(numbers: Numbers) -> str:
    q = _unit_quaternion(numbers["axis"], numbers["degrees"])
    return (
        f"q = {quaternion_text(q)} turns by {_turn_text(numbers['degrees'], numbers['axis'])}. "
        f"Give the unit quaternion s of the small step that, done {numbers['steps']} times, "
        "gives q. " + ROUNDED_NOTE
    )


# ----- 11. ps-slerp-closed-form --------------------------------------------------------------

#: (q1's turn in degrees, t): Ω = half the turn, and tΩ, (1 − t)Ω multiples of 15°.
CLOSED_FORM_CASES = [
    (90, 1 / 3), (90, 2 / 3), (180, 1 / 3), (180, 2 / 3),
    (180, 1 / 6), (180, 5 / 6), (120, 1 / 4), (120, 3 / 4),
]  # fmt: skip
_UNIT_NAMES = dict(zip(SIGNED_AXES, ("i", "j", "k", "i", "j", "k")))


def draw_slerp_closed_form(rng: random.Random) -> dict:
    degrees, t = rng.choice(CLOSED_FORM_CASES)
    return {"axis": rng.choice(SIGNED_AXES), "degrees": degrees, "t": t}


def fraction_text(t: float) -> str:
    """``1/3`` for a third, as the task writes t.

    Examples
    --------
    >>> fraction_text(0.25), fraction_text(2 / 3)
    ('1/4', '2/3')
    """
    from fractions import Fraction

    return str(Fraction(t).limit_denominator(12))


def task_slerp_closed_form(numbers: Numbers) -> str:
    axis, degrees = tuple(numbers["axis"]), numbers["degrees"]
    half = number_text(degrees / 2)
    sign = "-" if sum(axis) < 0 else "+"
    q1 = f"cos {half}° {sign} sin {half}° {_UNIT_NAMES[axis]}"
    return (
        f"q0 = 1 and q1 = {q1} ({_turn_text(degrees, axis)}). Use slerp's closed form, "
        "(sin((1 − t)Ω) q0 + sin(tΩ) q1) / sin Ω with cos Ω = q0 · q1, to give the "
        f"orientation at t = {fraction_text(numbers['t'])}."
    )


# ----- 12. ps-sphere-opposite ----------------------------------------------------------------

_TWO_PART_VECTORS = [
    tuple(s * c for s, c in zip(signs, order))
    for order in set(itertools.permutations((1, 2, 0)))
    for signs in itertools.product((1, -1), repeat=3)
    if all(c != 0 or s == 1 for s, c in zip(signs, order))
]
#: Projected points p with |p|² neither 1 (then -q lands at -p) nor 1/2 (then at -2p):
#: along an axis at 1/3, 1/2, 2 or 3, or u/5 and u for u = (1, 2, 0) in any order and signs.
SPHERE_POINTS = (
    [tuple(s * c for c in axis) for axis in SIGNED_AXES for s in (1 / 3, 0.5, 2, 3)]
    + [tuple(c / 5 for c in u) for u in _TWO_PART_VECTORS]
    + _TWO_PART_VECTORS
)


draw_sphere_opposite = choose_each(p=SPHERE_POINTS)


def task_sphere_opposite(numbers: Numbers) -> str:
    return (
        "Stereographic projection from −1, p = (x, y, z) / (1 + w), puts a unit quaternion q "
        f"at p = {point_text(numbers['p'])}. Where does it put −q?"
    )


# ----- 13. ps-keyframe-sign ------------------------------------------------------------------

#: (k1's turn, k2's turn the other way) in degrees: k1 · k2 < 0 < k0 · k2.
KEY_TURNS = [(90, 120), (120, 90), (120, 120), (180, 60), (180, 90), (180, 120)]


def _rounded(parts: tuple) -> tuple[float, ...]:
    """The parts as from_matrix printed them, to 3 decimals."""
    return tuple(round(c, 3) + 0.0 for c in parts)


def draw_keyframe_sign(rng: random.Random) -> dict:
    axis = rng.choice(SIGNED_AXES)
    first, second = rng.choice(KEY_TURNS)
    return {
        "k1": _rounded(_unit_quaternion(axis, first)),
        "k2": _rounded(_unit_quaternion(axis, -second)),
    }


def task_keyframe_sign(numbers: Numbers) -> str:
    k1, k2 = (quaternion_text(numbers[k]).replace(" - ", " − ") for k in ("k1", "k2"))
    return (
        f"Three keyframes: k0 = 1, k1 = {k1}, and k2 = {k2} (as from_matrix stored it, "
        "w ≥ 0). Give k2 with its sign chosen for the animation through the keys. " + ROUNDED_NOTE
    )


# ----- 14. ps-gimbal-axes-angle --------------------------------------------------------------

#: Pitches between 10° and 80°, but not 45° (then the answer is the pitch itself).
GIMBAL_PITCHES = [p for p in range(10, 85, 5) if p != 45]


def draw_gimbal_axes_angle(rng: random.Random) -> dict:
    return {
        "yaw": rng.randrange(0, 360, 10),
        "pitch": rng.choice(GIMBAL_PITCHES),
        "roll": rng.randrange(-90, 100, 10),
    }


def task_gimbal_axes_angle(numbers: Numbers) -> str:
    return (
        f"A three-ring gimbal at yaw {numbers['yaw']}°, pitch {numbers['pitch']}°, roll "
        f"{numbers['roll']}°. What is the angle between the axes of its outer (yaw) and "
        "inner (roll) rings?"
    )


# ----- the registry: seed 0 is notebook 09's numbers -----------------------------------------

for _generator in (
    ("ps-complex-2d", {"point": (3, 1), "degrees": 120}, draw_complex_2d,
     task_complex_2d),
    ("ps-inverse", {"q": (1, 2, 2, 4)}, draw_inverse, task_inverse),
    ("ps-vector-to-vector", {"u": (1, 1, 0), "v": (0, 1, 1)}, draw_vector_to_vector,
     task_vector_to_vector),
    ("ps-composition-order", {"point": (1, 2, 3), "first_axis": X, "second_axis": Y},
     draw_composition_order, task_composition_order),
    ("ps-sequence-of-turns", {"axes": (X, Y, Z), "degrees": (90, 90, 90)},
     draw_sequence_of_turns, task_sequence_of_turns),
    ("ps-read-rotation", {"q": (-0.5, 0.5, 0.5, 0.5)}, draw_read_rotation,
     task_read_rotation),
    ("ps-undo-rotation", {"q": (0.5, 0.5, 0.5, 0.5), "seen": (1, 2, 3)},
     draw_undo_rotation, task_undo_rotation),
    ("ps-slerp-halfway",
     {"q0": _unit_quaternion(X, 90), "q1": tuple(-c for c in _unit_quaternion(Y, 90))},
     draw_slerp_halfway, task_slerp_halfway),
    ("ps-gimbal-lock", {"yaw": 40, "pitch": 90}, draw_gimbal_lock, task_gimbal_lock),
    ("ps-small-step", {"axis": Z, "degrees": 120, "steps": 60}, draw_small_step,
     task_small_step),
    ("ps-slerp-closed-form", {"axis": X, "degrees": 90, "t": 1 / 3},
     draw_slerp_closed_form, task_slerp_closed_form),
    ("ps-sphere-opposite", {"p": (0, 0.5, 0)}, draw_sphere_opposite,
     task_sphere_opposite),
    ("ps-keyframe-sign", {"k1": (0.5, 0, 0, 0.866), "k2": (0.5, 0, 0, -0.866)},
     draw_keyframe_sign, task_keyframe_sign),
    ("ps-gimbal-axes-angle", {"yaw": 50, "pitch": 25, "roll": 10},
     draw_gimbal_axes_angle, task_gimbal_axes_angle),
):  # fmt: skip
    add_generator(*_generator)
