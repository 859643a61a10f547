"""Tests of the checkers of notebooks 06, 07 and 09 (quatlesson.exercises.alternatives and
quatlesson.exercises.problem_set): right answers pass, every named mistake is named,
and no answer of any type makes a checker raise.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion, same_rotation
from quatlesson.exercises import all_exercises, check
from quatlesson.exercises import alternatives as alt
from quatlesson.exercises import problem_set as ps

ROTATION_PROBLEMS = {
    "ps-vector-to-vector": (ps.VECTOR_ANSWER, ps.VECTOR_MISTAKES),
    "ps-sequence-of-turns": (ps.SEQUENCE_ANSWER, ps.SEQUENCE_MISTAKES),
    "ps-slerp-halfway": (ps.SLERP_ANSWER, ps.SLERP_MISTAKES),
    "ps-small-step": (ps.STEP_ANSWER, ps.STEP_MISTAKES),
    "alt-euler-to-quaternion": (alt.EULER_ANSWER, alt.EULER_MISTAKES),
    "alt-repair-quaternion": (alt.REPAIRED, alt.REPAIR_MISTAKES),
}
POINT_PROBLEMS = {
    "ps-composition-order": (ps.ORDER_ANSWER, ps.ORDER_MISTAKES),
    "ps-undo-rotation": (ps.UNDO_ANSWER, ps.UNDO_MISTAKES),
}
OTHER_PROBLEMS = {
    "ps-complex-2d": (ps.COMPLEX_ANSWER, ps.COMPLEX_MISTAKES),
    "ps-inverse": (ps.INVERSE_ANSWER, ps.INVERSE_MISTAKES),
    "alt-constant-speed": (alt.SPEED_ANSWER_DEGREES, alt.SPEED_MISTAKES),
}
ALL_PROBLEMS = {**ROTATION_PROBLEMS, **POINT_PROBLEMS, **OTHER_PROBLEMS}
NEW_PROBLEMS = ["ps-slerp-closed-form", "ps-sphere-opposite", "ps-keyframe-sign"]
NEW_PROBLEMS += ["ps-gimbal-axes-angle"]  # on 06 and 07; tested in test_animating_exercises.py
ALL_IDS = sorted([*ALL_PROBLEMS, "ps-read-rotation", "ps-gimbal-lock", *NEW_PROBLEMS])

STRANGE_ANSWERS = [
    None,
    "",
    "abc",
    "1 + 2i",
    float("nan"),
    math.inf,
    0,
    -7,
    1 + 2j,
    True,
    [1, 2],
    [1, 2, 3],
    [[1, 2], [3, 4]],
    (1, 2, 3, 4),
    np.array([1.0, 2.0, 3.0, 4.0]),
    np.eye(3),
    Quaternion(0, 0, 0, 0),
    Quaternion(1, 2, 3, 4),
    {"axis": (0, 0, 1), "angle": 90},
    ((0, 0, 1), 90),
    Fraction(1, 2),
    object(),
]


def test_there_are_at_least_eight_problem_set_checkers():
    ids = [e.id for e in all_exercises() if e.id.startswith("ps-")]
    assert len(ids) >= 8
    assert set(ids) == {i for i in ALL_IDS if i.startswith("ps-")}


@pytest.mark.parametrize("exercise_id", ALL_IDS)
@pytest.mark.parametrize("answer", STRANGE_ANSWERS, ids=lambda a: type(a).__name__)
def test_judges_never_raise_and_reject_strange_answers(exercise_id, answer):
    judge = next(e.judge for e in all_exercises() if e.id == exercise_id)
    feedback = judge(answer)  # called directly: check() would hide an exception
    assert isinstance(feedback.message, str) and feedback.message
    assert not feedback.correct


@pytest.mark.parametrize("exercise_id", sorted(ROTATION_PROBLEMS))
def test_rotation_answers_accept_q_and_minus_q(exercise_id):
    right, _ = ROTATION_PROBLEMS[exercise_id]
    for answer in (right, -right, tuple(right), list(-right), right.to_array(), str(right)):
        feedback = check(exercise_id, answer)
        assert feedback.correct, (answer, feedback)


@pytest.mark.parametrize("exercise_id", sorted(ALL_PROBLEMS))
def test_each_named_mistake_is_named(exercise_id):
    right, mistakes = ALL_PROBLEMS[exercise_id]
    assert mistakes
    for value, looks_like, _ in mistakes:
        feedback = check(exercise_id, value)
        assert not feedback.correct, (exercise_id, looks_like)
        assert looks_like in feedback.message, (looks_like, feedback.message)


def test_point_answers_as_tuple_array_and_pure_quaternion():
    for exercise_id, (right, _) in POINT_PROBLEMS.items():
        for answer in (tuple(right), np.asarray(right), Quaternion.from_point(right)):
            assert check(exercise_id, answer).correct


def test_point_of_wrong_length_is_told_lengths_are_kept():
    feedback = check("ps-composition-order", (20, 30, 10))
    assert not feedback.correct and "length" in feedback.message


# ----- the values themselves, derived independently -----------------------------------


def test_complex_2d_answer_and_forms():
    expected = complex(
        3 * math.cos(2 * math.pi / 3) - math.sin(2 * math.pi / 3),
        3 * math.sin(2 * math.pi / 3) + math.cos(2 * math.pi / 3),
    )
    assert ps.COMPLEX_ANSWER == pytest.approx(expected)
    assert check("ps-complex-2d", expected).correct
    assert check("ps-complex-2d", (expected.real, expected.imag)).correct
    assert "distance" in check("ps-complex-2d", (10, 0)).message


def test_inverse_sign_matters_and_product_is_one():
    assert ps.INVERSE_Q * ps.INVERSE_ANSWER == 1
    assert check("ps-inverse", (0.04, -0.08, -0.08, -0.16)).correct
    assert check("ps-inverse", "0.04 - 0.08i - 0.08j - 0.16k").correct
    assert "not 1" in check("ps-inverse", (1, 0, 0, 0)).message


def test_vector_to_vector_takes_u_to_v_by_the_smallest_angle():
    q = ps.VECTOR_ANSWER
    u, v = ps.VECTOR_FROM, ps.VECTOR_TO
    assert np.allclose(q.rotate(u), v)
    reference = Rotation.align_vectors([v], [u])[0]
    assert reference.magnitude() == pytest.approx(math.radians(60))
    assert np.allclose(reference.apply(u), v)
    x, y, z, w = reference.as_quat()
    assert same_rotation(q, Quaternion(w, x, y, z), tol=1e-9)


def test_vector_to_vector_longer_turn_is_told_it_turns_further():
    # first the smallest turn, then a quarter turn about v: still takes u to v
    longer = Quaternion.from_axis_angle(ps.VECTOR_TO, 90, degrees=True) * ps.VECTOR_ANSWER
    assert np.allclose(longer.rotate(ps.VECTOR_FROM), ps.VECTOR_TO)
    feedback = check("ps-vector-to-vector", longer)
    assert not feedback.correct and "does take u to v" in feedback.message


def test_composition_order_against_scipy():
    turns = Rotation.from_euler("xy", [90, 90], degrees=True)  # lower case: fixed axes
    assert np.allclose(turns.apply(ps.ORDER_POINT), [2, -3, -1])
    assert np.allclose(ps.ORDER_ANSWER, [2, -3, -1])


def test_sequence_of_turns_is_a_quarter_turn_about_y_against_scipy():
    turns = Rotation.from_euler("xyz", [90, 90, 90], degrees=True)
    x, y, z, w = turns.as_quat()
    assert same_rotation(ps.SEQUENCE_ANSWER, Quaternion(w, x, y, z), tol=1e-12)
    axis, angle = ps.SEQUENCE_ANSWER.to_axis_angle(degrees=True)
    assert np.allclose(axis, [0, 1, 0]) and angle == pytest.approx(90)


def test_sequence_wrong_sum_not_normalised_is_told_to_normalise_as_well():
    total = ps.QUARTER_X + ps.QUARTER_Y + ps.QUARTER_Z
    feedback = check("ps-sequence-of-turns", total)
    assert "adding the quaternions" in feedback.message and "norm" in feedback.message


def test_read_rotation_equivalent_answers_and_mistakes():
    s = 1 / math.sqrt(3)
    assert check("ps-read-rotation", ((s, s, s), 240)).correct
    assert check("ps-read-rotation", ((-s, -s, -s), 120)).correct
    assert check("ps-read-rotation", ((-s, -s, -s), "2*pi/3")).correct
    assert not check("ps-read-rotation", ((s, s, s), 120)).correct
    assert "half the angle" in check("ps-read-rotation", ((-s, -s, -s), 60)).message
    assert "normalised" in check("ps-read-rotation", ((-1, -1, -1), 120)).message


def test_undo_rotation_turns_back():
    assert np.allclose(ps.UNDO_ANSWER, [2, 3, 1])
    assert np.allclose(ps.UNDO_Q.rotate(ps.UNDO_ANSWER), ps.UNDO_SEEN)


def test_slerp_halfway_is_sixty_degrees_from_each_end():
    from quatlesson.animation import angle_between

    half = ps.SLERP_ANSWER
    assert angle_between(ps.SLERP_FROM, half, degrees=True) == pytest.approx(60)
    assert angle_between(half, ps.SLERP_TO, degrees=True) == pytest.approx(60)
    assert same_rotation(half, Quaternion(2, 1, 1, 0).normalized(), tol=1e-12)


def test_slerp_halfway_plain_average_with_sign_as_given_is_the_long_way_unnormalised():
    average = (ps.SLERP_FROM + ps.SLERP_TO) / 2
    feedback = check("ps-slerp-halfway", average)
    assert "long way" in feedback.message and "norm" in feedback.message


def test_slerp_halfway_average_after_flipping_is_right_once_normalised():
    average = (ps.SLERP_FROM - ps.SLERP_TO) / 2
    feedback = check("ps-slerp-halfway", average)
    assert not feedback.correct and "norm 1" in feedback.message
    assert check("ps-slerp-halfway", average.normalized()).correct


@pytest.mark.parametrize("answer", [-40, "-40°", "-40 degrees", 320, math.radians(-40), "-2*pi/9"])
def test_gimbal_lock_right_rolls(answer):
    assert check("ps-gimbal-lock", answer).correct


def test_gimbal_lock_right_roll_checked_against_scipy():
    by_yaw = Rotation.from_euler("ZYX", [40, 90, 0], degrees=True)
    by_roll = Rotation.from_euler("ZYX", [0, 90, -40], degrees=True)
    assert np.allclose(by_yaw.as_matrix(), by_roll.as_matrix())


@pytest.mark.parametrize(
    "answer, looks_like", [(40, "wrong sign"), ("40°", "wrong sign"), (0, "no roll at all")]
)
def test_gimbal_lock_mistakes(answer, looks_like):
    feedback = check("ps-gimbal-lock", answer)
    assert not feedback.correct and looks_like in feedback.message


def test_gimbal_lock_other_roll():
    feedback = check("ps-gimbal-lock", 10)
    assert not feedback.correct and "different orientation" in feedback.message


def test_small_step_done_sixty_times_is_the_turn():
    step = ps.STEP_ANSWER
    total = Quaternion(1.0, 0.0, 0.0, 0.0)
    for _ in range(60):
        total = step * total
    assert same_rotation(total, ps.STEP_TURN, tol=1e-12)
    assert check("ps-small-step", Quaternion.from_axis_angle((0, 0, 1), 2, degrees=True)).correct


def test_constant_speed_in_degrees_and_radians():
    assert alt.SPEED_ANSWER_DEGREES == pytest.approx(4.0)
    assert check("alt-constant-speed", 4).correct
    assert check("alt-constant-speed", math.radians(4)).correct
    assert check("alt-constant-speed", "4°").correct
    assert not check("alt-constant-speed", 5).correct


def test_euler_to_quaternion_against_scipy():
    x, y, z, w = Rotation.from_euler("ZYX", [90, 0, 90], degrees=True).as_quat()
    assert same_rotation(alt.EULER_ANSWER, Quaternion(w, x, y, z), tol=1e-12)
    assert check("alt-euler-to-quaternion", "0.5 + 0.5i + 0.5j + 0.5k").correct


def test_repair_quaternion_refuses_q_as_it_is():
    feedback = check("alt-repair-quaternion", alt.DRIFTED)
    # The one message of every rotation checker for the right rotation not of norm 1.
    assert not feedback.correct and feedback.mistake == "the right rotation, but not of norm 1"
    assert "|q| = 1.01" in feedback.message and "divide by its norm" in feedback.message
    assert alt.DRIFTED.norm() == pytest.approx(1.01)
