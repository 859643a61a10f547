"""Exercises of notebook 08 (quaternions in practice): storage orders, the turn between
opposite directions, a gyroscope step in body axes, the logarithm, and the cost of
rotating many vertices.

``practice-to-xyzw``       q = 0.1 + 0.5i + 0.5j + 0.7k in the order [x, y, z, w]
``practice-from-scipy``    scipy's as_quat() [0.48, 0.6, 0, 0.64] as the course's q
``practice-antiparallel``  the smallest turn taking (0, 0, 1) to (0, 0, -1)
``practice-body-rate``     q after 0.5 s at ω = (0, 0, 2) rad/s in body axes
``practice-log``           log of cos 30° + sin 30° j
``practice-vertex-cost``   multiplications to rotate 1000 vertices via the matrix
"""

from __future__ import annotations

import math

import numpy as np

from quatlesson.composition import (
    MATRIX_MULTIPLICATIONS,
    POINT_MULTIPLICATIONS,
    PRODUCT_MULTIPLICATIONS,
)
from quatlesson.exercises.answers import (
    ROUNDED_NOTE,
    TOLERANCE,
    close,
    mistake,
    not_of_norm_one,
    read_numbers,
    read_quaternion,
    read_whole_number,
    same_up_to_sign,
    verdict,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise
from quatlesson.exercises.rotating import Mistake, judge_quaternion, named_mistakes
from quatlesson.practice import exp
from quatlesson.quaternion import Quaternion

# ----- storage orders -----------------------------------------------------------------------

STORED = Quaternion(0.1, 0.5, 0.5, 0.7)
XYZW_ANSWER = STORED.to_xyzw()
XYZW_MISTAKES = [
    (
        np.array(tuple(STORED), dtype=float),
        mistake(
            "the course's own order (w, x, y, z)",
            "scipy and ROS put the scalar w LAST: first the i, j, k parts, then w.",
        ),
    ),
    (
        np.array(tuple(STORED), dtype=float)[::-1],
        mistake(
            "the four numbers reversed",
            "Only w moves, to the end; x, y, z keep their order.",
        ),
    ),
]


@exercise(
    "practice-to-xyzw",
    task="A ROS message (like scipy's Rotation.from_quat) wants the four numbers of "
    f"q = {STORED} in the order [x, y, z, w]. Give them.",
    accepts="4 numbers [x, y, z, w] (a tuple, list or array, e.g. q.to_xyzw())",
    mistakes="the course's order (w, x, y, z) kept; the four numbers reversed; a Quaternion "
    "given instead of the stored numbers",
)
def judge_to_xyzw(answer: object) -> Feedback:
    """Judge ``[x, y, z, w]`` for q = 0.1 + 0.5i + 0.5j + 0.7k.

    Examples
    --------
    >>> judge_to_xyzw([0.5, 0.5, 0.7, 0.1]).correct
    True
    >>> judge_to_xyzw([0.1, 0.5, 0.5, 0.7]).mistake
    "the course's own order (w, x, y, z)"
    """
    if isinstance(answer, Quaternion):
        return mistake(
            "a Quaternion, not the four stored numbers",
            "A Quaternion is the course's object; the message needs the plain numbers in "
            "its own order, e.g. as an array.",
        )
    values = read_numbers(answer, 4, "4 numbers [x, y, z, w]", "[0.1, 0.2, 0.3, 0.9]")
    if isinstance(values, Feedback):
        return values
    if close(values, -XYZW_ANSWER):
        return Feedback(True, "Those are the numbers of -q: the same rotation, so it works.")
    return verdict(
        values,
        XYZW_ANSWER,
        "[x, y, z, w] = [0.5, 0.5, 0.7, 0.1]: q.to_xyzw() gives it.",
        XYZW_MISTAKES,
        "Write q as w + xi + yj + zk, read off w, x, y, z, and put w at the end.",
    )


SCIPY_XYZW = (0.48, 0.6, 0.0, 0.64)
FROM_SCIPY_ANSWER = Quaternion.from_xyzw(SCIPY_XYZW)
FROM_SCIPY_MISTAKES: list[Mistake] = [
    (
        Quaternion(*SCIPY_XYZW),
        "the numbers read in the course's order",
        "scipy's as_quat() gives [x, y, z, w]: its LAST number is the scalar w.",
    ),
    (
        Quaternion(*SCIPY_XYZW[::-1]),
        "the four numbers reversed",
        "Only w moves, from the end to the front; x, y, z keep their order.",
    ),
]


@exercise(
    "practice-from-scipy",
    task=f"scipy's r.as_quat() prints {list(SCIPY_XYZW)}. Give the same rotation as the "
    "course's Quaternion(w, x, y, z).",
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text such as '0.64 + 0.48i'",
    mistakes="the numbers read scalar first; the four numbers reversed",
)
def judge_from_scipy(answer: object) -> Feedback:
    """Judge the course's quaternion for scipy's ``[0.48, 0.6, 0, 0.64]``.

    Examples
    --------
    >>> judge_from_scipy(Quaternion(0.64, 0.48, 0.6, 0)).correct
    True
    >>> judge_from_scipy(Quaternion(0.48, 0.6, 0, 0.64)).mistake
    "the numbers read in the course's order"
    """
    return judge_quaternion(
        answer,
        FROM_SCIPY_ANSWER,
        "w is scipy's last number: q = 0.64 + 0.48i + 0.6j, Quaternion.from_xyzw(...) reads it.",
        FROM_SCIPY_MISTAKES,
    )


# ----- opposite directions -------------------------------------------------------------------

ANTIPARALLEL_FROM = np.array([0.0, 0.0, 1.0])
ANTIPARALLEL_MISTAKES = [
    (
        Quaternion(0, 0, 0, 1),
        mistake(
            "a half turn about u itself",
            "Turning about the line of u leaves u where it is: the axis must be "
            "perpendicular to u.",
        ),
    ),
]


def _is_half_turn_across(q: Quaternion) -> bool:
    """True for a unit q of 180° about an axis perpendicular to z (it takes z to -z)."""
    return abs(q.norm() - 1) <= TOLERANCE and close(q.rotate(ANTIPARALLEL_FROM), -ANTIPARALLEL_FROM)


@exercise(
    "practice-antiparallel",
    task="Give the unit quaternion of a smallest rotation taking u = (0, 0, 1) to v = (0, 0, -1).",
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text such as 'i'",
    mistakes="the zero quaternion that (1 + u·v, u × v) gives; the identity; a half turn "
    "about u itself; a half turn not of norm 1",
)
def judge_antiparallel(answer: object) -> Feedback:
    """Judge a half turn about any axis perpendicular to z.

    Examples
    --------
    >>> judge_antiparallel(Quaternion(0, 0.6, 0.8, 0)).correct
    True
    >>> judge_antiparallel(Quaternion(0, 0, 0, 0)).mistake
    'the zero quaternion of (1 + u·v, u × v)'
    """
    q = read_quaternion(answer)
    if isinstance(q, Feedback):
        return q
    if q.norm() <= TOLERANCE:
        return mistake(
            "the zero quaternion of (1 + u·v, u × v)",
            "For opposite directions u·v = -1 and u × v = 0, so the formula gives 0, no "
            "rotation at all. Every axis perpendicular to u works here: choose one.",
        )
    unit = q.normalized()
    if _is_half_turn_across(unit):
        if abs(q.norm() - 1) > TOLERANCE:
            return not_of_norm_one(q, right=unit)
        axis = "(" + ", ".join(f"{c + 0.0:.3f}" for c in unit.vector) + ")"
        return Feedback(
            True, f"180° about {axis}, perpendicular to u: any such axis is a smallest turn."
        )
    for wrong, feedback in ANTIPARALLEL_MISTAKES:
        if same_up_to_sign(unit, wrong):
            return feedback
    if same_up_to_sign(unit, Quaternion(1)):
        return mistake("the identity", "The identity leaves u = (0, 0, 1) where it is.")
    return Feedback(
        False,
        "That q does not take (0, 0, 1) to (0, 0, -1). Opposite directions need a half turn "
        "(180°) about an axis perpendicular to u.",
    )


# ----- a gyroscope step in body axes -----------------------------------------------------------

GYRO_START = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
GYRO_RATE = (0.0, 0.0, 2.0)  # rad/s, in the body's own axes
GYRO_TIME = 0.5  # seconds
_GYRO_TURN = exp(0.5 * GYRO_TIME * Quaternion.from_point(GYRO_RATE))  # 1 rad about z
GYRO_ANSWER = GYRO_START * _GYRO_TURN
GYRO_MISTAKES: list[Mistake] = [
    (
        _GYRO_TURN * GYRO_START,
        "the turn in world axes (Δ q)",
        "A gyroscope measures ω in the body's own axes: q̇ = ½ q ω, so the turn Δ "
        "multiplies on the right, q Δ.",
    ),
    (
        GYRO_START * exp(GYRO_TIME * Quaternion.from_point(GYRO_RATE)),
        "the ½ of q̇ = ½ q ω forgotten",
        "ω t = 1 rad is the angle turned; the quaternion of that turn has half of it: "
        "exp(½ ω t) = cos(0.5) + sin(0.5) k.",
    ),
    (
        (GYRO_START + GYRO_TIME * 0.5 * GYRO_START * Quaternion.from_point(GYRO_RATE)).normalized(),
        "one Euler step of 0.5 s",
        "q + t q̇ is only close for small steps; ω is constant, so the exact step "
        "q exp(½ ω t) is one line.",
    ),
]


@exercise(
    "practice-body-rate",
    task="A body starts at q0 = 90° about x. Its gyroscope reads ω = (0, 0, 2) rad/s, in "
    "the body's own axes, steadily for 0.5 s. Give its orientation q afterwards.",
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text",
    mistakes="the turn applied in world axes (Δ q0); the ½ forgotten; one coarse Euler step",
)
def judge_body_rate(answer: object) -> Feedback:
    """Judge ``q0 exp(½ ω t)``, a turn of 1 rad about the body's own z.

    Examples
    --------
    >>> judge_body_rate(GYRO_ANSWER).correct
    True
    >>> judge_body_rate(_GYRO_TURN * GYRO_START).mistake
    'the turn in world axes (Δ q)'
    """
    return judge_quaternion(
        answer,
        GYRO_ANSWER,
        "The body turns by |ω| t = 1 rad about its own z: q = q0 (cos 0.5 + sin 0.5 k).",
        GYRO_MISTAKES,
    )


# ----- the logarithm -----------------------------------------------------------------------------

LOG_OF = Quaternion.from_axis_angle((0, 1, 0), 60, degrees=True)
LOG_ANSWER = Quaternion(0, 0, math.pi / 6, 0)
LOG_MISTAKES = named_mistakes(
    [
        (
            Quaternion(0, 0, math.pi / 3, 0),
            "the whole angle (the rotation vector θ a)",
            "log q has half the angle: q = exp((θ/2) a), so log q = (θ/2) a.",
        ),
        (
            Quaternion(0, 0, 30, 0),
            "the angle in degrees",
            "exp and log work in radians: 30° is π/6.",
        ),
        (
            Quaternion(0, 0, 0.5, 0),
            "q's own vector part, sin 30° j",
            "log q is the angle times the axis, (θ/2) a, not sin(θ/2) a.",
        ),
    ]
)


@exercise(
    "practice-log",
    task=f"Give log q for q = cos 30° + sin 30° j (= {LOG_OF}), as a quaternion. " + ROUNDED_NOTE,
    accepts="a Quaternion, 4 numbers (w, x, y, z), or text such as '0.5j'",
    mistakes="the whole angle θ a; degrees; q's vector part sin 30° j",
)
def judge_log(answer: object) -> Feedback:
    """Judge ``log q = (π/6) j``.

    Examples
    --------
    >>> judge_log(Quaternion(0, 0, 0.5236, 0)).correct
    True
    >>> judge_log(Quaternion(0, 0, math.pi / 3, 0)).mistake
    'the whole angle (the rotation vector θ a)'
    """
    return verdict(
        read_quaternion(answer),
        LOG_ANSWER,
        "log q = (θ/2) a = (π/6) j ≈ 0.5236j: a pure quaternion, half the rotation vector.",
        LOG_MISTAKES,
        "For a unit q = cos(θ/2) + sin(θ/2) a, log q = (θ/2) a: read θ/2 and a off q.",
    )


# ----- the cost of many vertices ------------------------------------------------------------------

VERTICES = 1000
VERTEX_COST = MATRIX_MULTIPLICATIONS + VERTICES * POINT_MULTIPLICATIONS["matrix"]
VERTEX_MISTAKES = named_mistakes(
    [
        (
            VERTICES * POINT_MULTIPLICATIONS["matrix"],
            "the vertices without making the matrix",
            f"Turning q into its matrix costs {MATRIX_MULTIPLICATIONS} multiplications, once.",
        ),
        (
            VERTICES * POINT_MULTIPLICATIONS["products"],
            "two Hamilton products per vertex",
            "That is q p q* for each vertex; the question converts q to a matrix first.",
        ),
        (
            VERTICES * POINT_MULTIPLICATIONS["fast"],
            "the 18-multiplication formula per vertex",
            "That formula beats two products, but a matrix made once costs less per vertex.",
        ),
        (
            POINT_MULTIPLICATIONS["matrix"],
            "the cost of one vertex",
            "Count all the vertices, and the conversion once.",
        ),
        (
            VERTICES * PRODUCT_MULTIPLICATIONS,
            "one Hamilton product per vertex",
            "A matrix times a point is 3 rows of 3 multiplications.",
        ),
    ]
)


@exercise(
    "practice-vertex-cost",
    task=f"A mesh has {VERTICES} vertices, all turned by one unit quaternion q. Converting "
    f"q once to its matrix costs {MATRIX_MULTIPLICATIONS} multiplications. How many "
    "multiplications of two numbers in all, to rotate every vertex that way?",
    accepts="a whole number",
    mistakes="the conversion left out; q p q* or the 18-multiplication formula per "
    "vertex; one vertex only; one product per vertex",
)
def judge_vertex_cost(answer: object) -> Feedback:
    """Judge 9 + 1000 × 9 = 9009.

    Examples
    --------
    >>> judge_vertex_cost(9009).correct
    True
    >>> judge_vertex_cost(9000).mistake
    'the vertices without making the matrix'
    """
    return verdict(
        read_whole_number(answer, "a whole number", "1234"),
        VERTEX_COST,
        f"{MATRIX_MULTIPLICATIONS} once, then 9 per vertex: {VERTEX_COST}. Two Hamilton "
        f"products a vertex would cost {VERTICES * POINT_MULTIPLICATIONS['products']}.",
        VERTEX_MISTAKES,
        "A 3×3 matrix times a point takes 3 × 3 multiplications; add the conversion once.",
    )
