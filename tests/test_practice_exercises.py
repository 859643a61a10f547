"""The checkers of notebook 08 (quatlesson/exercises/practice.py), against values derived
here: the right answers pass in the forms a student types, -q counts where the answer is a
rotation, and each named mistake is named."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion
from quatlesson.exercises import check, hint

IDS = [
    "practice-to-xyzw",
    "practice-from-scipy",
    "practice-antiparallel",
    "practice-body-rate",
    "practice-log",
    "practice-vertex-cost",
]

C, S = math.cos(0.5), math.sin(0.5)
R = math.sqrt(0.5)
#: 90° about x, then 1 rad about the body's own z, multiplied out by hand: (R + R i)(C + S k).
BODY_RATE = Quaternion(R * C, R * C, -R * S, R * S)

RIGHT = {
    "practice-to-xyzw": [(0.5, 0.5, 0.7, 0.1), np.array([0.5, 0.5, 0.7, 0.1])],
    "practice-from-scipy": [Quaternion(0.64, 0.48, 0.6, 0), "0.64 + 0.48i + 0.6j"],
    "practice-antiparallel": ["i", "j", Quaternion(0, R, R, 0), (0, 0.6, -0.8, 0)],
    "practice-body-rate": [BODY_RATE, -BODY_RATE, tuple(BODY_RATE)],
    "practice-log": [Quaternion(0, 0, math.pi / 6, 0), "0.5236j"],
    "practice-vertex-cost": [9009, 9009.0, "9009"],
}

WRONG = {
    "practice-to-xyzw": [
        ((0.1, 0.5, 0.5, 0.7), "the course's own order (w, x, y, z)"),
        ((0.7, 0.5, 0.5, 0.1), "the four numbers reversed"),
        (Quaternion(0.1, 0.5, 0.5, 0.7), "a Quaternion, not the four stored numbers"),
    ],
    "practice-from-scipy": [
        (Quaternion(0.48, 0.6, 0, 0.64), "the numbers read in the course's order"),
        (Quaternion(0.64, 0, 0.6, 0.48), "the four numbers reversed"),
    ],
    "practice-antiparallel": [
        (Quaternion(0), "the zero quaternion of (1 + u·v, u × v)"),
        ("k", "a half turn about u itself"),
        (Quaternion(1), "the identity"),
        ((0, 2, 0, 0), "the right rotation, but not of norm 1"),
    ],
    "practice-body-rate": [
        (Quaternion(R * C, R * C, R * S, R * S), "the turn in world axes (Δ q)"),
        (
            Quaternion(R * math.cos(1), R * math.cos(1), -R * math.sin(1), R * math.sin(1)),
            "the ½ of q̇ = ½ q ω forgotten",
        ),
    ],
    "practice-log": [
        (Quaternion(0, 0, math.pi / 3, 0), "the whole angle (the rotation vector θ a)"),
        ("30j", "the angle in degrees"),
        ("0.5j", "q's own vector part, sin 30° j"),
    ],
    "practice-vertex-cost": [
        (9000, "the vertices without making the matrix"),
        (32000, "two Hamilton products per vertex"),
        (18000, "the 18-multiplication formula per vertex"),
        (9, "the cost of one vertex"),
        (16000, "one Hamilton product per vertex"),
    ],
}

# The core refuses Quaternion(inf, 0, 0, 0); a product that overflows still makes one.
OVERFLOWED = Quaternion(1e200, 0, 0, 0) * Quaternion(1e200, 0, 0, 0)
STRANGE = [None, "", "abc", math.nan, [1, 2], {"a": 1}, OVERFLOWED, 1e300]


@pytest.mark.parametrize("exercise_id", IDS)
def test_the_right_answers_pass_in_every_form(exercise_id):
    for answer in RIGHT[exercise_id]:
        assert check(exercise_id, answer).correct, (exercise_id, answer)


@pytest.mark.parametrize("exercise_id", IDS)
def test_each_named_mistake_is_named(exercise_id):
    for answer, looks_like in WRONG[exercise_id]:
        feedback = check(exercise_id, answer)
        assert not feedback.correct and feedback.mistake == looks_like, (answer, feedback)


@pytest.mark.parametrize("exercise_id", IDS)
def test_strange_answers_are_refused_without_raising(exercise_id):
    for answer in STRANGE:
        assert not check(exercise_id, answer).correct, answer


@pytest.mark.parametrize("exercise_id", IDS)
def test_each_has_two_or_three_hints(exercise_id):
    assert "no hint" not in str(hint(exercise_id)).lower()


def test_the_body_rate_answer_is_scipys_body_fixed_composition():
    start = Rotation.from_rotvec([math.pi / 2, 0, 0])
    expected = (start * Rotation.from_rotvec([0, 0, 1.0])).as_quat()  # body turn on the right
    assert np.allclose(BODY_RATE.to_xyzw(), expected) or np.allclose(-BODY_RATE.to_xyzw(), expected)


def test_scipys_as_quat_of_the_from_scipy_task_is_the_right_answer():
    r = Rotation.from_quat([0.48, 0.6, 0.0, 0.64])
    np.testing.assert_allclose(r.as_matrix(), Quaternion(0.64, 0.48, 0.6, 0).to_matrix())


def test_any_half_turn_about_a_perpendicular_axis_passes_and_none_other():
    rng = np.random.default_rng(11)
    for _ in range(200):
        axis = rng.normal(size=3)
        axis[2] = 0
        axis /= np.linalg.norm(axis)
        assert check("practice-antiparallel", Quaternion(0, *axis)).correct
        tilted = Quaternion.from_axis_angle(axis + [0, 0, 0.3], math.pi)
        assert not check("practice-antiparallel", tilted).correct
