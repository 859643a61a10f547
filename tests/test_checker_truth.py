"""The checkers judge right: no wrong answer passes, and the answers a student would
reasonably type (rounded, as text, with a typographic minus, in radians) are read as meant.

Each class of fault has its own test here, written against values derived in this file,
not taken from the checkers: the angle rule over a fine grid of every angle-taking
exercise, the readings of text and rounded numbers, the one message for a right rotation
that is not of norm 1, and a table of the wrong answers students give, each of which must
be named.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from quatlesson import Quaternion
from quatlesson.exercises import check

TWO_PI = 2 * math.pi
S3 = 1 / math.sqrt(3)

# ----- 1. one rule for a bare number: degrees, or radians only when |v| <= 2π and right ---

#: Every exercise whose answer holds an angle: how to give the angle v, and the right angle
#: in degrees about that axis (any whole number of turns more is the same rotation, except
#: for the speed per frame, which is one number).
ANGLE_EXERCISES = {
    "sample-question": (lambda v: ((0, 1, 0), v), 90.0, True),
    "composed-axis-angle": (lambda v: ((S3, -S3, S3), v), 120.0, True),
    "read-half-turn": (lambda v: ((0, 0, 1), v), 180.0, True),
    "read-minus-q": (lambda v: ((1, 0, 0), v), 90.0, True),
    "read-third-turn": (lambda v: ((S3, S3, S3), v), 120.0, True),
    "read-not-unit": (lambda v: ((0, 0, 1), v), 90.0, True),
    "read-identity": (lambda v: ((0, 0, 1), v), 0.0, True),
    "ps-read-rotation": (lambda v: ((S3, S3, S3), v), 240.0, True),
    "ps-gimbal-lock": (lambda v: v, -40.0, True),
    "alt-constant-speed": (lambda v: v, 4.0, False),
    "anim-nlerp-angle": (lambda v: v, 27.7958, False),
    "alt-ring-axes": (lambda v: v, 35.0, False),
    "ps-gimbal-axes-angle": (lambda v: v, 65.0, False),
}

#: Every 0.05 from -360 to 360, and every 0.01 where a number may be read as radians;
#: near each value that is right in radians, every 0.001 (below). A finer grid everywhere
#: takes a minute, and finds nothing these do not.
COARSE_GRID = [n / 20 for n in range(-7_200, 7_201)]
SMALL_GRID = [n / 100 for n in range(-630, 631)]

#: How far (degrees) from the right angle a passing answer may be: the checkers' tolerance
#: is far tighter; this only has to tell a right answer from a wrong one.
SLACK_DEGREES = 0.5


def _off_by(degrees: float, right: float, modulo_turns: bool) -> float:
    """How many degrees ``degrees`` is from ``right`` (modulo whole turns, if allowed)."""
    difference = degrees - right
    return abs(math.remainder(difference, 360.0)) if modulo_turns else abs(difference)


def _radian_aliases(right: float, modulo_turns: bool) -> list[float]:
    """The numbers that are right when read as radians, between -360 and 360."""
    base = math.radians(right)
    if not modulo_turns:
        return [base]
    return [base + TWO_PI * n for n in range(-60, 61) if abs(base + TWO_PI * n) <= 360]


@pytest.mark.parametrize("exercise_id", ANGLE_EXERCISES)
def test_a_bare_number_wrong_in_degrees_passes_only_as_radians_up_to_two_pi(exercise_id):
    give, right, modulo_turns = ANGLE_EXERCISES[exercise_id]
    aliases = _radian_aliases(right, modulo_turns)
    near_aliases = [a + n / 1000 for a in aliases for n in range(-10, 11)]
    wrongly_passed = []
    for value in COARSE_GRID + SMALL_GRID + near_aliases:
        if not check(exercise_id, give(value)).correct:
            continue
        right_in_degrees = _off_by(value, right, modulo_turns) <= SLACK_DEGREES
        right_in_radians = abs(value) <= TWO_PI + 1e-3 and (
            _off_by(math.degrees(value), right, modulo_turns) <= SLACK_DEGREES
        )
        if not (right_in_degrees or right_in_radians):
            wrongly_passed.append(round(value, 4))
    assert wrongly_passed == [], f"{exercise_id}: wrong in degrees, yet passed"


@pytest.mark.parametrize("exercise_id", ANGLE_EXERCISES)
def test_the_right_angle_passes_in_degrees_and_in_radians_with_a_note(exercise_id):
    give, right, modulo_turns = ANGLE_EXERCISES[exercise_id]
    in_degrees = check(exercise_id, give(right))
    assert in_degrees.correct and "radians" not in in_degrees.message
    for text in (f"{right:g}°", f"{right:g} degrees", f"{math.radians(right):.6f} rad"):
        assert check(exercise_id, give(text)).correct, text
    if right:  # 0 is 0 in both units
        as_radians = check(exercise_id, give(round(math.radians(right), 4)))
        assert as_radians.correct
        assert "read as radians" in as_radians.message.lower()
    for alias in _radian_aliases(right, modulo_turns):
        if abs(alias) > TWO_PI + 1e-3:
            assert not check(exercise_id, give(alias)).correct, alias


def test_the_typographic_minus_reads_in_an_angle():
    assert check("ps-gimbal-lock", "−40°").correct
    assert check("ps-gimbal-lock", "−40").correct
    assert check("sample-question", ((0, -1, 0), "−90°")).correct


# ----- 2. answers a student would reasonably type --------------------------------------

H = math.sqrt(2) / 2
C30, S30 = math.cos(math.radians(30)), math.sin(math.radians(30))

#: The right answer of every exercise whose answer is numbers, derived by hand here.
EXACT_ANSWERS = {
    "dot-product": 32,
    "cross-product": (-3, 6, -3),
    "rotate-2d": (-2, 1),
    "q1-plus-q2": (4, 2, 4, 0),
    "axis-angle-quaternion": (H, 0, 0, H),
    "rotate-point": (0, 1, 2),
    "compose": (0.5, 0.5, 0.5, -0.5),
    "turn-by-45": (H, H),
    "undo-quarter-turn": (0, -1),
    "ijk-product": -1,
    "inverse-q1": (0.2, -0.4, 0, 0),
    "half-turn-x": (0, 1, 0, 0),
    "other-quaternion": (-0.5, -0.5, -0.5, -0.5),
    "rotate-diagonal": (3, 1, 2),
    "undo-composition": (0.5, -0.5, -0.5, 0.5),
    "ps-complex-2d": (-1.5 - math.sqrt(3) / 2, 1.5 * math.sqrt(3) - 0.5),
    "ps-inverse": (0.04, -0.08, -0.08, -0.16),
    "ps-vector-to-vector": (C30, S30 * S3, -S30 * S3, S30 * S3),
    "ps-composition-order": (2, -3, -1),
    "ps-sequence-of-turns": (H, 0, H, 0),
    "ps-undo-rotation": (2, 3, 1),
    "ps-slerp-halfway": (2 / math.sqrt(6), 1 / math.sqrt(6), 1 / math.sqrt(6), 0),
    "ps-small-step": (math.cos(math.radians(1)), 0, 0, math.sin(math.radians(1))),
    "alt-euler-to-quaternion": (0.5, 0.5, 0.5, 0.5),
    "alt-repair-quaternion": (0.6, 0, 0, 0.8),
}

#: The exercises whose answer is a rotation quaternion (where -q is right too).
ROTATIONS = [
    "axis-angle-quaternion",
    "compose",
    "half-turn-x",
    "undo-composition",
    "ps-vector-to-vector",
    "ps-sequence-of-turns",
    "ps-slerp-halfway",
    "ps-small-step",
    "alt-euler-to-quaternion",
    "alt-repair-quaternion",
]


def _as_text(numbers) -> str:
    """Numbers as a student copies them from the notebook: '(0.5, −0.5, 0)', with U+2212."""
    if isinstance(numbers, (int, float)):
        return f"{numbers:g}".replace("-", "−")
    return "(" + ", ".join(f"{v:g}".replace("-", "−") for v in numbers) + ")"


@pytest.mark.parametrize("exercise_id", EXACT_ANSWERS)
def test_the_right_answer_passes_exact_as_text_and_rounded(exercise_id):
    right = EXACT_ANSWERS[exercise_id]
    assert check(exercise_id, right).correct
    assert check(exercise_id, _as_text(right)).correct, _as_text(right)
    if not isinstance(right, (int, float)):
        items = [_as_text(v) for v in right]
        assert check(exercise_id, items).correct, items
    for decimals in (3, 4):
        rounded = np.round(right, decimals)
        assert check(exercise_id, rounded).correct, rounded
        assert check(exercise_id, _as_text(rounded.tolist())).correct


@pytest.mark.parametrize("exercise_id", ROTATIONS)
def test_minus_q_is_the_same_rotation(exercise_id):
    assert check(exercise_id, tuple(-np.array(EXACT_ANSWERS[exercise_id]))).correct


def test_text_that_students_type():
    assert check("dot-product", " 32 ").correct
    assert check("ijk-product", "−1").correct
    assert check("rotate-2d", "−2 + i").correct
    assert check("inverse-q1", "0.2 − 0.4i").correct
    assert check("rotate-point", "j + 2k").correct
    assert check("ps-complex-2d", "−2.366 + 2.098i").correct


def _rounded_q(axis, degrees) -> Quaternion:
    """The quaternion of (axis, angle) with each component rounded to 3 decimals, as a
    student computes it from the notebook's printed 0.707, 0.866, 0.577."""
    return Quaternion(
        *np.round(Quaternion.from_axis_angle(axis, degrees, degrees=True).to_array(), 3)
    )


def _rounded_rotation(q: Quaternion, point) -> tuple:
    """q p q* with q as given (not normalised): what a student's own sandwich gives."""
    return (q * Quaternion.from_point(point) * q.conjugate()).vector


def test_points_turned_with_a_rounded_quaternion_pass():
    q_x, q_y = _rounded_q((1, 0, 0), 90), _rounded_q((0, 1, 0), 90)
    cases = {
        "rotate-point": _rounded_rotation(_rounded_q((0, 0, 1), 90), (1, 0, 2)),
        "rotate-diagonal": _rounded_rotation(_rounded_q((1, 1, 1), 120), (1, 2, 3)),
        "ps-composition-order": _rounded_rotation(q_y * q_x, (1, 2, 3)),
        "ps-undo-rotation": _rounded_rotation(
            Quaternion(0.5, 0.5, 0.5, 0.5).conjugate(), (1, 2, 3)
        ),
    }
    for exercise_id, point in cases.items():
        assert check(exercise_id, point).correct, (exercise_id, point)
    # Products of rounded quaternions are rotations close enough to pass too.
    assert check("compose", q_y * q_x).correct
    q_z = _rounded_q((0, 0, 1), 90)
    assert check("ps-sequence-of-turns", q_z * q_y * q_x).correct
    assert check("alt-euler-to-quaternion", q_z * q_x).correct


@pytest.mark.parametrize("exercise_id", ROTATIONS)
@pytest.mark.parametrize("scale", [2.0, math.sqrt(2), 0.5])
def test_a_right_rotation_not_of_norm_one_gets_the_one_message(exercise_id, scale):
    scaled = Quaternion(*EXACT_ANSWERS[exercise_id]) * scale
    feedback = check(exercise_id, scaled)
    assert not feedback.correct
    assert feedback.mistake == "the right rotation, but not of norm 1"
    assert f"|q| = {scale:.4g}:" in feedback.message
    assert "a rotation quaternion has norm 1" in feedback.message


def test_the_unnormalised_quarter_turn_about_z():
    feedback = check("axis-angle-quaternion", (1, 0, 0, 1))
    assert feedback.mistake == "the right rotation, but not of norm 1"
    assert "|q| = 1.414:" in feedback.message


# ----- 3. every exercise names the mistakes students make --------------------------------


def _q(axis, degrees) -> Quaternion:
    return Quaternion.from_axis_angle(axis, degrees, degrees=True)


def _slip(axis, half_angle) -> Quaternion:
    """cos(h) + sin(h)(axis), the axis as given and h in radians: the slips' quaternion."""
    return Quaternion(math.cos(half_angle), *(math.sin(half_angle) * np.asarray(axis, float)))


def _jpl(p: Quaternion, q: Quaternion) -> Quaternion:
    """The product p q under ij = -k (the JPL convention): Hamilton's q p."""
    return q * p


def _turn(q: Quaternion, point) -> tuple:
    return tuple((q * Quaternion.from_point(point) * q.conjugate()).vector)


QX, QY, QZ = _q((1, 0, 0), 90), _q((0, 1, 0), 90), _q((0, 0, 1), 90)
UI, UJ, UK = (Quaternion(0, *row) for row in np.eye(3))
CYC = Quaternion(0.5, 0.5, 0.5, 0.5)
UNIT_111 = (S3, S3, S3)

#: For every exercise: wrong answers a student gives, and a phrase its verdict must name.
WRONG_ANSWERS = {
    "dot-product": [
        ((4, 10, 18), "part by part"),
        ((-3, 6, -3), "cross product"),
        ((5, 7, 9), "the sum u + v"),
    ],
    "cross-product": [
        ((3, -6, 3), "v × u"),
        ((4, 10, 18), "part by part"),
        (32, "single number"),
        ((-3, -6, -3), "middle component"),
    ],
    "rotate-2d": [
        ((2, -1), "wrong way"),
        ((1, 2), "not rotated"),
        ((-1, -2), "half turn"),
        ((2, 1), "swapped"),
        ((1 + 2j) * complex(math.cos(90), math.sin(90)), "radians"),
    ],
    "q1-plus-q2": [
        ((4, 0, 4, 0), "i-component dropped"),
        (Quaternion(1, 2, 0, 0) * Quaternion(3, 0, 4, 0), "a product"),
        ((-2, 2, -4, 0), "a difference"),
    ],
    "ij-products": [
        ([UK, UK, UI, UI, UJ, UJ], "ij = ji"),
        ([-UK, UK, -UI, UI, -UJ, UJ], "JPL"),
    ],
    "axis-angle-quaternion": [
        ((0, 0, 0, 1), "full angle"),
        (_slip((0, 0, 2), math.pi / 4), "not normalised"),
        (_slip((0, 0, 1), 45), "degrees"),
        ((0, 0, H, H), "scalar written last"),
        ((H, 0, 0, -H), "the other way"),
        (QX, "about x"),
        ((1, 0, 0, 0), "identity"),
    ],
    "rotate-point": [
        ((0, -1, 2), "inverse rotation"),
        ((0, -1, 2), "JPL"),
        ((1, 0, 2), "not rotated"),
        ((-1, 0, 2), "full angle"),
        (_turn(_slip((0, 0, 1), 45), (1, 0, 2)), "degrees"),
        (QZ * Quaternion.from_point((1, 0, 2)), "one side only"),
    ],
    "compose": [
        (QX * QY, "reversed order"),
        (_jpl(QY, QX), "JPL"),
        (QX + QY, "added"),
        (UJ * UI, "full angles"),
        ((1, 0, 0, 0), "identity"),
    ],
    "sample-question": [
        (((0, 1, 0), 45), "factor 2 forgotten"),
        (((0, 1, 0), math.pi / 4), "factor 2 forgotten"),
        (((0, 0.707, 0), 90), "not normalised"),
        (((0, -1, 0), 90), "the other way"),
        (((1, 0, 0), 90), "another axis"),
        ((0.707, 0, 0.707, 0), "quaternion"),
        (((0.707, 0, 0.707, 0), 90), "4 numbers"),
    ],
    "turn-by-45": [
        (1 + 1j, "length is √2"),
        (complex(math.cos(45), math.sin(45)), "radians"),
        ((H, -H), "clockwise"),
        ((math.cos(math.pi / 8), math.sin(math.pi / 8)), "half the angle"),
        (1j, "quarter turn"),
    ],
    "undo-quarter-turn": [
        (1j, "same quarter turn"),
        (-1, "half turn"),
        (1, "no turn"),
    ],
    "ijk-product": [
        (1, "JPL"),
        (UK, "i j alone"),
        (-UK, "sign flipped"),
        (0, "zero"),
    ],
    "inverse-q1": [
        ((1, -2, 0, 0), "conjugate q1*"),
        ((1 / math.sqrt(5), -2 / math.sqrt(5), 0, 0), "divided by |q1|"),
        ((0.2, 0.4, 0, 0), "q1 divided by |q1|²"),
        ((1, 0.5, 0, 0), "one over each component"),
        ((-1, -2, 0, 0), "-q1"),
    ],
    "half-turn-x": [
        (-1, "full angle"),
        (-1, "identity"),
        ((math.cos(90), math.sin(90), 0, 0), "degrees"),
        (UJ, "about y"),
        (UK, "about z"),
        (1, "identity"),
    ],
    "other-quaternion": [
        (CYC, "q itself"),
        (CYC.conjugate(), "conjugate"),
        (2 * CYC, "multiple of q"),
        (-2 * CYC, "not of norm 1"),
    ],
    "rotate-diagonal": [
        ((2, 3, 1), "other way"),
        ((2, 3, 1), "q* p q"),
        (_turn(_slip((1, 1, 1), math.radians(60)), (1, 2, 3)), "not normalised"),
        (_turn(_slip(UNIT_111, 60), (1, 2, 3)), "degrees"),
        ((1, 2, 3), "not rotated"),
    ],
    "composed-axis-angle": [
        (((S3, S3, S3), 120), "order reversed"),
        (((S3, -S3, S3), 60), "half the angle"),
        (((1, -1, 1), 120), "not normalised"),
        (((-S3, S3, -S3), 120), "the other way"),
    ],
    "undo-composition": [
        (QY.conjugate() * QX.conjugate(), "q2* q1*"),
        (QY * QX, "q2 q1 itself"),
        (QX * QY, "q1 q2"),
        ((1, 0, 0, 0), "identity"),
    ],
    "body-axes": [
        (_q((0, 1, 0), 60) * _q((0, 0, 1), 90), "the world's y"),
        (_q((0, 0, 1), 180) * _q((0, 1, 0), 120), "full angles"),
        (_q((0, 0, 1), 90) * _q((-1, 0, 0), 60), "wrong side"),
    ],
    "read-half-turn": [
        (((0, 0, 1), 90), "half the angle"),
        (((0, 0, 2), 180), "not normalised"),
    ],
    "read-minus-q": [
        (((1, 0, 0), 45), "half the angle"),
        (((1, 0, 0), 270), "the other way"),
        (((-1, 0, 0), 90), "the other way"),
    ],
    "read-third-turn": [
        (((S3, S3, S3), 60), "half the angle"),
        (((1, 1, 1), 120), "not normalised"),
        (((-S3, -S3, -S3), 120), "the other way"),
    ],
    "read-not-unit": [
        (((0, 0, 1), 45), "half the angle"),
        (((0, 0, 1), 0), "not normalised"),
        (((0, 0, -1), 90), "the other way"),
    ],
    "read-identity": [
        (((0, 0, 1), 90), "a turn"),
        (((0, 0, 1), 180), "a turn"),
    ],
    "ps-complex-2d": [
        ((3 + 1j) * complex(-0.5, -math.sqrt(3) / 2), "clockwise"),
        ((3 + 1j) * complex(math.cos(120), math.sin(120)), "degrees"),
        ((3 + 1j) + complex(-0.5, math.sqrt(3) / 2), "adding"),
        ((3 + 1j) * 1j, "quarter turn"),
    ],
    "ps-inverse": [
        ((1, -2, -2, -4), "conjugate q* alone"),
        ((0.2, -0.4, -0.4, -0.8), "divided by |q|"),
        ((0.04, 0.08, 0.08, 0.16), "without the conjugate"),
        ((-1, -2, -2, -4), "-q"),
        ((-0.04, 0.08, 0.08, 0.16), "-q⁻¹"),
    ],
    "ps-vector-to-vector": [
        (_q((-1, 1, -1), 60), "v to u"),
        (_slip((S3, -S3, S3), math.radians(60)), "full angle"),
        (_slip((1, -1, 1), math.radians(30)), "not normalised"),
        (_slip((S3, -S3, S3), 30), "degrees"),
    ],
    "ps-composition-order": [
        (_turn(QX * QY, (1, 2, 3)), "order reversed"),
        (_turn((QY * QX).conjugate(), (1, 2, 3)), "other way"),
        (_turn(_jpl(QY, QX).conjugate(), (1, 2, 3)), "JPL"),
        (_turn(QX, (1, 2, 3)), "only the first"),
        (_turn(QY, (1, 2, 3)), "only the turn about y"),
    ],
    "ps-sequence-of-turns": [
        (QX * QY * QZ, "order reversed"),
        (_jpl(_jpl(QZ, QY), QX), "JPL"),
        ((QX + QY + QZ).normalized(), "adding"),
        (UK * UJ * UI, "full angle"),
    ],
    "ps-read-rotation": [
        (((S3, S3, S3), 120), "the other way"),
        (((S3, S3, S3), 240 / 2), "the other way"),
        (((-S3, -S3, -S3), 60), "half the angle"),
        (((1, 1, 1), 240), "not normalised"),
    ],
    "ps-undo-rotation": [
        (_turn(CYC, (1, 2, 3)), "turning the point again"),
        ((1, 2, 3), "not turned back"),
    ],
    "ps-slerp-halfway": [
        ((QX + (-QY)) / 2, "long way round"),
        ((QY * QX.conjugate()) ** 0.5, "half of the turn"),
    ],
    "ps-gimbal-lock": [
        (40, "wrong sign"),
        (0, "no roll"),
    ],
    "ps-small-step": [
        (_q((0, 0, 1), 120) / 60, "divided by 60"),
        (_q((0, 0, 1), -2), "the other way"),
        (_q((0, 0, 1), 4), "a 4° step"),
        (_q((0, 0, 1), 1), "a 1° step"),
    ],
    "alt-euler-to-quaternion": [
        (QX * QZ, "order reversed"),
        ((QX + QZ).normalized(), "adding"),
        (UK * UI, "full angle"),
    ],
    "alt-constant-speed": [
        (120 / 31, "31 frames"),
        (2, "half the angle"),
        (120, "the whole turn"),
    ],
    "alt-repair-quaternion": [
        (Quaternion(0.606, 0, 0, 0.808) / 1.01**2, "|q|²"),
        ((0.6, 0, 0, -0.8), "conjugate"),
        ((0.606, 0, 0, 0.808), "not of norm 1"),
    ],
    "anim-sphere-point": [
        ((0, 0, 0.866), "not divided"),
        ((0, 0, 1.732), "1 − w"),
        ((0, 0, -1.732), "−q"),
    ],
    "anim-nlerp-angle": [(30, "slerp"), (13.9, "half the angle"), (90, "swapped")],
    "alt-ring-axes": [(55, "the pitch"), (90, "at rest"), (0, "gimbal lock")],
    "ps-slerp-closed-form": [
        ((0.9675, 0.2527, 0, 0), "nlerp"),
        (Quaternion.from_axis_angle((1, 0, 0), 60, degrees=True), "swapped"),
        ((0.9024, 0.2357, 0, 0), "not of norm 1"),
    ],
    "ps-sphere-opposite": [((0, -0.5, 0), "mirrored"), ((0, 0.5, 0), "p itself")],
    "ps-keyframe-sign": [
        ((0.5, 0, 0, -0.866), "as stored"),
        ((-1, 0, 0, 1.732), "not of norm 1"),
    ],
    "ps-gimbal-axes-angle": [(25, "the pitch"), (0, "gimbal lock"), (115, "lines")],
    "practice-to-xyzw": [
        ((0.1, 0.5, 0.5, 0.7), "the course's own order"),
        ((0.7, 0.5, 0.5, 0.1), "reversed"),
    ],
    "practice-from-scipy": [(Quaternion(0.48, 0.6, 0, 0.64), "the course's order")],
    "practice-antiparallel": [(Quaternion(0), "zero quaternion"), (Quaternion(1), "identity")],
    "practice-body-rate": [(Quaternion(0.6205, 0.6205, 0.339, 0.339), "world axes")],
    "practice-log": [("30j", "degrees"), ("0.5j", "vector part")],
    "practice-vertex-cost": [(9000, "without making the matrix"), (32000, "two hamilton products")],
}


def test_every_exercise_has_its_wrong_answers_listed():
    from quatlesson.exercises import all_exercises

    assert sorted(WRONG_ANSWERS) == sorted(found.id for found in all_exercises())


@pytest.mark.parametrize("exercise_id", WRONG_ANSWERS)
def test_each_wrong_answer_is_named(exercise_id):
    unnamed = []
    for answer, name in WRONG_ANSWERS[exercise_id]:
        feedback = check(exercise_id, answer)
        assert not feedback.correct, (answer, feedback)
        if feedback.mistake is None or name.lower() not in feedback.message.lower():
            unnamed.append((name, str(feedback)))
    assert unnamed == []


# ----- 4. a task with rounded numbers says to normalise first ----------------------------

#: Numbers a task may print rounded: √2/2 and √3/2 to 3 places.
ROUNDED_NUMBERS = ("0.707", "0.866")


def test_every_task_with_rounded_numbers_says_to_normalise_first():
    from quatlesson.exercises import all_exercises

    rounded = [found for found in all_exercises() if any(n in found.task for n in ROUNDED_NUMBERS)]
    assert {found.id for found in rounded} >= {"sample-question", "read-minus-q", "ps-small-step"}
    for found in rounded:
        assert "normalise first" in found.task, found.id


def test_every_exercise_that_takes_an_angle_is_on_the_grid():
    """A new angle exercise must join ANGLE_EXERCISES, so the grid test covers it."""
    from quatlesson.exercises import all_exercises
    from quatlesson.exercises.answers import ANGLE_RULE

    takes_an_angle = {e.id for e in all_exercises() if ANGLE_RULE in e.accepts}
    assert takes_an_angle <= set(ANGLE_EXERCISES)
