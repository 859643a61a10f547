"""Tests of notebooks 03-05's package parts: composing and counting, the eigenvector
route to an axis, the rotation and composition views, and the extra exercises."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion, i, j, k
from quatlesson.composition import (
    axis_from_matrix,
    count_multiplications,
    hamilton_products,
    multiplication_count,
    rotate_with_products,
)
from quatlesson.exercises import all_exercises, check
from quatlesson.exercises.composing import QUARTER_X, QUARTER_Y, QUARTER_Z
from quatlesson.exercises.reading import QUIZ, quiz_ids
from quatlesson.exercises.rotating import CYCLIC

RNG_SEED = 0


def random_unit_quaternions(count: int) -> list[Quaternion]:
    rng = np.random.default_rng(RNG_SEED)
    rows = rng.normal(size=(count, 4))
    return [Quaternion(*row).normalized() for row in rows]


# ----- hamilton_products and rotate_with_products -------------------------------------


def test_hamilton_products_follow_the_rules_ij_k():
    units = {"1": (1, 0, 0, 0), "i": (0, 1, 0, 0), "j": (0, 0, 1, 0), "k": (0, 0, 0, 1)}
    for left in (i, j, k):
        for right in (i, j, k):
            expected = (left * right).to_array()
            got = hamilton_products(left.to_array(), right.to_array())
            assert np.array_equal(got, expected)
    assert np.array_equal(hamilton_products(units["i"], units["j"]), units["k"])


def test_hamilton_products_row_by_row_match_the_class():
    qs = random_unit_quaternions(20)
    left = np.array([q.to_array() for q in qs[:10]])
    right = np.array([q.to_array() for q in qs[10:]])
    got = hamilton_products(left, right)
    for row, p, q in zip(got, qs[:10], qs[10:]):
        assert np.allclose(row, (p * q).to_array())


def test_rotate_with_products_agrees_with_rotate_and_scipy():
    rng = np.random.default_rng(1)
    points = rng.normal(size=(50, 3))
    for q in random_unit_quaternions(10):
        expected = Rotation.from_quat([q.x, q.y, q.z, q.w]).apply(points)
        assert np.allclose(rotate_with_products(q, points), expected)
        assert np.allclose(rotate_with_products(q, points), q.rotate(points))


def test_rotate_with_products_one_point_keeps_its_shape():
    q = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    assert np.allclose(rotate_with_products(q, (1, 0, 2)), (2, 0, -1))
    assert rotate_with_products(q, (1, 0, 2)).shape == (3,)


def test_rotate_with_products_scales_by_norm_squared_for_a_non_unit_q():
    q = 2 * Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    assert np.allclose(rotate_with_products(q, (1, 0, 2)), (8, 0, -4))


def test_rotate_with_products_refuses_bad_input():
    with pytest.raises(TypeError, match="Quaternion"):
        rotate_with_products((1, 0, 0, 0), (1, 0, 0))
    with pytest.raises(ValueError, match="shape"):
        rotate_with_products(Quaternion(1, 0, 0, 0), (1, 2))


# ----- multiplication counts ------------------------------------------------------------


def test_multiplication_count_formulas():
    assert multiplication_count(1, 1) == 32
    assert multiplication_count(100_000, 2) == 6_400_000
    assert multiplication_count(100_000, 2, compose_first=True) == 3_200_016
    assert multiplication_count(5, 3, compose_first=True) == 2 * 16 + 5 * 32
    assert multiplication_count(5, 0) == 0
    assert multiplication_count(5, 0, compose_first=True) == 0


@pytest.mark.parametrize("bad", [-1, 1.5, "3", None, True])
def test_multiplication_count_refuses_non_counts(bad):
    with pytest.raises(ValueError, match="whole number"):
        multiplication_count(bad)
    with pytest.raises(ValueError, match="whole number"):
        multiplication_count(3, bad)


@pytest.mark.parametrize("n_rotations", [1, 2, 3])
@pytest.mark.parametrize("compose_first", [False, True])
def test_counted_multiplications_match_the_formula(n_rotations, compose_first):
    rotations = random_unit_quaternions(n_rotations)
    points = np.arange(21.0).reshape(7, 3)
    counted = count_multiplications(rotations, points, compose_first=compose_first)
    assert counted == multiplication_count(7, n_rotations, compose_first=compose_first)


def test_composing_first_roughly_halves_the_work_for_two_rotations():
    separate = multiplication_count(100_000, 2)
    composed = multiplication_count(100_000, 2, compose_first=True)
    assert 1.99 < separate / composed < 2.0


# ----- axis_from_matrix -----------------------------------------------------------------


def test_axis_from_matrix_matches_to_axis_angle_on_random_rotations():
    for q in random_unit_quaternions(50):
        axis, angle = axis_from_matrix(q.to_matrix())
        expected_axis, expected_angle = q.to_axis_angle()
        assert math.isclose(angle, expected_angle, abs_tol=1e-9)
        assert np.allclose(axis, expected_axis, atol=1e-9)
        assert math.isclose(np.linalg.norm(axis), 1.0)


def test_axis_from_matrix_on_the_composition_of_x_then_y():
    qx = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    qy = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    axis, angle = axis_from_matrix((qy * qx).to_matrix(), degrees=True)
    assert math.isclose(angle, 120.0, abs_tol=1e-9)
    assert np.allclose(axis, np.array([1, 1, -1]) / math.sqrt(3))


def test_axis_from_matrix_edge_cases():
    axis, angle = axis_from_matrix(np.eye(3))
    assert angle == 0.0 and np.array_equal(axis, (1.0, 0.0, 0.0))
    half_turn = np.diag([-1.0, 1.0, -1.0])  # 180 degrees about y
    axis, angle = axis_from_matrix(half_turn, degrees=True)
    assert math.isclose(angle, 180.0) and np.allclose(axis, (0, 1, 0))
    q = Quaternion.from_axis_angle((-1, 2, -2), 180, degrees=True)
    axis, angle = axis_from_matrix(q.to_matrix())
    assert math.isclose(angle, math.pi, abs_tol=1e-7)
    assert np.allclose(axis, np.array([1, -2, 2]) / 3, atol=1e-7)


def test_axis_from_matrix_refuses_a_non_rotation():
    with pytest.raises(ValueError, match="not a rotation matrix"):
        axis_from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="shape"):
        axis_from_matrix(np.eye(2))


# ----- the extra exercises of notebooks 03-05 ---------------------------------------------

S = 1 / math.sqrt(3)
OWN_EXERCISES = [
    "half-turn-x",
    "other-quaternion",
    "rotate-diagonal",
    "composed-axis-angle",
    "undo-composition",
    *quiz_ids(),
]
ODD_ANSWERS = [
    None,
    "",
    "not an answer",
    float("nan"),
    math.inf,
    1j,
    True,
    [],
    [[1, 2], [3, 4]],
    (1, 2),
    np.zeros((2, 2)),
    {"a": 1},
    object(),
]


def test_own_exercises_are_registered_with_their_descriptions():
    registered = {e.id: e for e in all_exercises()}
    for exercise_id in OWN_EXERCISES:
        found = registered[exercise_id]
        assert found.task and found.accepts and found.mistakes


@pytest.mark.parametrize("exercise_id", OWN_EXERCISES)
@pytest.mark.parametrize("answer", ODD_ANSWERS, ids=repr)
def test_odd_answers_get_a_not_yet_that_says_what_is_expected(exercise_id, answer):
    feedback = check(exercise_id, answer)
    assert not feedback.correct
    assert "could not read" not in feedback.message  # the judge handled it itself
    assert "Expected" in feedback.message or "This looks like" in feedback.message


def verdict(exercise_id, answer):
    feedback = check(exercise_id, answer)
    return feedback.correct, feedback.message


@pytest.mark.parametrize("answer", [i, -i, (0, 1, 0, 0), "i", "-i", Quaternion(0.0, 1.0, 0, 0)])
def test_half_turn_x_accepts_i_and_minus_i(answer):
    assert check("half-turn-x", answer).correct


@pytest.mark.parametrize(
    "answer, named",
    [
        (-1, "full angle"),
        (Quaternion(math.cos(90), math.sin(90), 0, 0), "degrees given to cos and sin"),
        (j, "about y"),
        (-k, "about z"),
    ],
)
def test_half_turn_x_names_the_mistakes(answer, named):
    correct, message = verdict("half-turn-x", answer)
    assert not correct and named in message


def test_half_turn_x_says_the_norm_of_a_non_unit_answer():
    correct, message = verdict("half-turn-x", 2 * i)
    assert not correct and "norm is 2" in message


def test_other_quaternion_accepts_only_minus_q():
    assert check("other-quaternion", -CYCLIC).correct
    assert check("other-quaternion", (-0.5, -0.5, -0.5, -0.5)).correct
    assert "q itself" in verdict("other-quaternion", CYCLIC)[1]
    assert "conjugate" in verdict("other-quaternion", CYCLIC.conjugate())[1]
    assert "multiple of q" in verdict("other-quaternion", 2 * CYCLIC)[1]
    assert not check("other-quaternion", i).correct


def test_rotate_diagonal_answer_is_the_cyclic_permutation():
    assert check("rotate-diagonal", (3, 1, 2)).correct
    feedback = check("rotate-diagonal", 3 * i + j + 2 * k)
    assert feedback.correct and "pure quaternion" in feedback.message


def test_rotate_diagonal_names_the_mistakes():
    q_unit = Quaternion.from_axis_angle((1, 1, 1), 120, degrees=True)
    p = Quaternion.from_point((1, 2, 3))
    inverse = (q_unit.conjugate() * p * q_unit).vector
    assert "other way" in verdict("rotate-diagonal", inverse)[1]
    full = Quaternion.from_axis_angle((1, 1, 1), 240, degrees=True).rotate((1, 2, 3))
    assert "other way" in verdict("rotate-diagonal", full)[1]
    half = math.radians(60)
    q_raw = Quaternion(math.cos(half), math.sin(half), math.sin(half), math.sin(half))
    assert "not normalised" in verdict("rotate-diagonal", (q_raw * p * q_raw.conjugate()).vector)[1]
    q_deg = Quaternion(math.cos(60), *(math.sin(60) * S for _ in range(3)))
    assert "degrees" in verdict("rotate-diagonal", (q_deg * p * q_deg.conjugate()).vector)[1]
    assert "not rotated" in verdict("rotate-diagonal", (1, 2, 3))[1]
    assert "keeps lengths" in verdict("rotate-diagonal", (6, 2, 4))[1]
    assert "wrong direction" in verdict("rotate-diagonal", (3, 2, 1))[1]
    assert "scalar part" in verdict("rotate-diagonal", Quaternion(1, 3, 1, 2))[1]


@pytest.mark.parametrize(
    "answer",
    [((S, -S, S), 120), ((-S, S, -S), 240), ((S, -S, S), "2*pi/3"), ((S, -S, S), 2.0944),
     ((-S, S, -S), -120), {"axis": (S, -S, S), "angle": 120}],
)
def test_composed_axis_angle_accepts_every_way_of_saying_it(answer):
    assert check("composed-axis-angle", answer).correct


def test_composed_axis_angle_agrees_with_the_quaternion():
    axis, angle = (QUARTER_X * QUARTER_Z).to_axis_angle(degrees=True)
    assert check("composed-axis-angle", (tuple(axis), angle)).correct
    assert np.allclose(axis, (S, -S, S)) and math.isclose(angle, 120)


@pytest.mark.parametrize(
    "answer, named",
    [
        (((S, S, S), 120), "order reversed"),
        (((S, -S, S), 60), "factor 2 forgotten"),
        (((1, -1, 1), 120), "not normalised"),
        (((0, 0, 0, 1), 120), "4 numbers"),
    ],
)
def test_composed_axis_angle_names_the_mistakes(answer, named):
    correct, message = verdict("composed-axis-angle", answer)
    assert not correct and named in message


def test_undo_composition():
    undo = QUARTER_X.conjugate() * QUARTER_Y.conjugate()
    assert check("undo-composition", undo).correct
    assert check("undo-composition", -undo).correct
    # it really undoes: first q1, then q2, then the answer gives every point back
    p = np.array([0.3, -1.2, 2.0])
    assert np.allclose(undo.rotate(QUARTER_Y.rotate(QUARTER_X.rotate(p))), p)
    wrong = QUARTER_Y.conjugate() * QUARTER_X.conjugate()
    assert "q2* q1*" in verdict("undo-composition", wrong)[1]
    assert "itself" in verdict("undo-composition", QUARTER_Y * QUARTER_X)[1]
    assert "q1 q2" in verdict("undo-composition", QUARTER_X * QUARTER_Y)[1]


@pytest.mark.parametrize(
    "exercise_id, answers",
    [
        ("read-half-turn", [((0, 0, 1), 180), ((0, 0, -1), 180), ((0, 0, 1), "pi")]),
        ("read-minus-q", [((1, 0, 0), 90), ((-1, 0, 0), 270), ((1, 0, 0), "90°")]),
        ("read-third-turn", [((S, S, S), 120), ((-S, -S, -S), 240)]),
        ("read-not-unit", [((0, 0, 1), 90), ((0, 0, 1), math.pi / 2)]),
        ("read-identity", [(None, 0), ((0, 0, 0), 0), ((1, 0, 0), 0), ((0, 1, 0), 360)]),
    ],
)
def test_reading_quiz_accepts_equivalent_answers(exercise_id, answers):
    for answer in answers:
        assert check(exercise_id, answer).correct, answer


def test_reading_quiz_answers_match_to_axis_angle():
    for exercise_id, (q, _) in QUIZ.items():
        axis, angle = q.to_axis_angle(degrees=True)
        assert check(exercise_id, (tuple(axis), angle)).correct, exercise_id


@pytest.mark.parametrize(
    "exercise_id, answer, named",
    [
        ("read-half-turn", ((0, 0, 1), 90), "factor 2 forgotten"),
        ("read-third-turn", ((S, S, S), 60), "factor 2 forgotten"),
        ("read-third-turn", ((1, 1, 1), 120), "not normalised"),
        ("read-third-turn", ((-S, -S, -S), 120), "other way"),
        ("read-minus-q", ((-1, 0, 0), 90), "other way"),
        ("read-not-unit", ((0, 0, 1), 0), "not normalised"),
        ("read-identity", ((0, 0, 1), 90), "a turn by something"),
    ],
)
def test_reading_quiz_names_the_mistakes(exercise_id, answer, named):
    correct, message = verdict(exercise_id, answer)
    assert not correct and named in message
