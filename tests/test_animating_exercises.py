"""Tests of the exercises on notebooks 06 and 07's new material (quatlesson.exercises.
animating) and of the four problems on it in 09: right answers pass in their forms, each
named mistake is named, strange answers never raise, and every right value is derived
here independently (scipy's Slerp, the projection formula, the gimbal view)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from quatlesson import Quaternion
from quatlesson.animation import align_signs
from quatlesson.exercises import all_exercises, check
from quatlesson.exercises import animating as anim
from quatlesson.exercises import problem_set as ps
from quatlesson.exercises.hints import HINTS
from quatlesson.widgets.gimbal_rings import gimbal_rings_frame

NAMED = {
    "anim-sphere-point": anim.SPHERE_POINT_MISTAKES,
    "anim-nlerp-angle": anim.NLERP_MISTAKES,
    "alt-ring-axes": anim.RING_MISTAKES,
    "ps-slerp-closed-form": ps.CLOSED_FORM_MISTAKES,
    "ps-sphere-opposite": ps.OPPOSITE_MISTAKES,
    "ps-gimbal-axes-angle": ps.GIMBAL_AXES_MISTAKES,
}
RIGHT = {
    "anim-sphere-point": [(0, 0, 0.577), (0, 0, math.tan(math.pi / 6)), Quaternion(0, 0, 0, 0.577)],
    "anim-nlerp-angle": [27.8, "27.8°", 27.796],
    "alt-ring-axes": [35, "35°", "7pi/36"],
    "ps-slerp-closed-form": [(0.965926, 0.258819, 0, 0), (-0.965926, -0.258819, 0, 0)],
    "ps-sphere-opposite": [(0, -2, 0), [0.0, -2.0, 0.0]],
    "ps-keyframe-sign": [(-0.5, 0, 0, 0.866), "-0.5 + 0.866k"],
    "ps-gimbal-axes-angle": [65, "65°"],
}
IDS = sorted(RIGHT)
STRANGE = [
    None,
    "",
    "abc",
    float("nan"),
    math.inf,
    True,
    [1, 2],
    np.eye(3),
    object(),
    (1, 2, 3, 4, 5),
]


def test_the_new_exercises_are_registered_with_hints():
    registered = {e.id for e in all_exercises()}
    assert set(IDS) <= registered
    for exercise_id in IDS:
        assert 2 <= len(HINTS[exercise_id]) <= 3


@pytest.mark.parametrize("exercise_id", IDS)
def test_right_answers_pass_in_their_forms(exercise_id):
    for answer in RIGHT[exercise_id]:
        assert check(exercise_id, answer).correct, (exercise_id, answer)


@pytest.mark.parametrize("exercise_id", sorted(NAMED))
def test_each_named_mistake_is_named(exercise_id):
    for value, looks_like, _ in NAMED[exercise_id]:
        feedback = check(exercise_id, value)
        assert not feedback.correct and feedback.mistake == looks_like, (value, feedback)


@pytest.mark.parametrize("exercise_id", IDS)
@pytest.mark.parametrize("answer", STRANGE, ids=lambda a: type(a).__name__)
def test_strange_answers_never_raise(exercise_id, answer):
    judge = next(e.judge for e in all_exercises() if e.id == exercise_id)
    feedback = judge(answer)
    assert not feedback.correct and feedback.message


@pytest.mark.parametrize(
    "exercise_id", ["anim-nlerp-angle", "alt-ring-axes", "ps-gimbal-axes-angle"]
)
def test_no_wrong_angle_in_degrees_passes(exercise_id):
    right = {
        "anim-nlerp-angle": anim.NLERP_ANSWER_DEGREES,
        "alt-ring-axes": 35,
        "ps-gimbal-axes-angle": 65,
    }
    for degrees in np.arange(-360, 360.01, 0.25):
        if abs(degrees - right[exercise_id]) > 0.1:
            assert not check(exercise_id, float(degrees)).correct, degrees


def test_the_keyframe_sign_matters():
    assert not check("ps-keyframe-sign", (0.5, 0, 0, -0.866)).correct  # -q is not accepted here
    aligned = align_signs([Quaternion(1.0), ps.KEY_PREVIOUS, ps.KEY_STORED])
    assert np.allclose(aligned[2].to_array(), ps.KEY_ANSWER.to_array())


def test_sphere_point_from_the_formula():
    w, z = math.cos(math.radians(60)), math.sin(math.radians(60))
    assert np.allclose(anim.SPHERE_POINT_ANSWER, (0, 0, z / (1 + w)))


def test_nlerp_angle_from_the_formula():
    m = 0.75 * np.array([1, 0, 0, 0]) + 0.25 * np.array([0.5, 0, 0, math.sqrt(3) / 2])
    assert anim.NLERP_ANSWER_DEGREES == pytest.approx(math.degrees(2 * math.atan2(m[3], m[0])))


def test_closed_form_answer_against_scipys_slerp():
    ends = Rotation.from_quat([[0, 0, 0, 1], [*ps.CLOSED_FORM_END.vector, ps.CLOSED_FORM_END.w]])
    x, y, z, w = Slerp([0, 1], ends)([1 / 3]).as_quat()[0]
    assert np.allclose(abs(np.dot([w, x, y, z], ps.CLOSED_FORM_ANSWER.to_array())), 1)


@pytest.mark.parametrize(
    "exercise_id, angles", [("alt-ring-axes", (0, 55, 0)), ("ps-gimbal-axes-angle", (50, 25, 10))]
)
def test_ring_answers_from_the_gimbal_view(exercise_id, angles):
    view = gimbal_rings_frame(*angles)
    assert check(exercise_id, round(view.outer_inner_degrees, 2)).correct
    view.close()
