"""The second truth pass (issue 23): answers in the forms numpy code and students produce
are read as what they are, a rounded answer is told it is rounded, a whole-number task
wants a whole number, a pure quaternion is an axis, and text with √, ½, π is read.

Each class of fault has its table here; every case of it failed before the fix. The
values are derived in this file, not taken from the checkers.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from quatlesson import Quaternion
from quatlesson.exercises import check

H = math.sqrt(2) / 2

# ----- 1. what numpy code produces for a number, a point, a vector, a quaternion ---------

#: (exercise, answer in a numpy form): each is the right answer.
NUMPY_FORMS = [
    ("dot-product", np.array(32)),
    ("dot-product", np.array([32])),
    ("dot-product", np.array([[32.0]])),  # u[None] @ v[:, None]
    ("ijk-product", np.array(-1)),
    ("ijk-product", np.array([-1.0])),
    ("ps-gimbal-lock", np.array(-40)),
    ("ps-gimbal-lock", np.array([-40.0])),
    ("cross-product", np.array([[-3, 6, -3]])),
    ("cross-product", np.array([[-3], [6], [-3]])),
    ("cross-product", (np.array(-3), 6, -3)),
    ("cross-product", [[-3, 6, -3]]),
    ("rotate-point", np.array([[0.0, 1.0, 2.0]])),
    ("rotate-point", np.array([0, 1, 2], dtype=object)[:, None]),
    ("rotate-2d", np.array([[-2, 1]])),
    ("rotate-2d", np.array(-2 + 1j)),
    ("axis-angle-quaternion", np.array([[H, 0, 0, H]])),
    ("axis-angle-quaternion", np.array([[H], [0], [0], [H]], dtype=object)),
    ("axis-angle-quaternion", (np.float64(H), np.array(0.0), 0, np.array(H))),
    ("sample-question", (np.array([0, 1, 0]), np.array(90))),
    ("sample-question", (np.array([[0, 1, 0]]), np.float64(90))),
    ("sample-question", np.array([(0, 1, 0), 90], dtype=object)),
    (
        "ij-products",
        np.array(
            [[0, 0, 0, 1], [0, 0, 0, -1], [0, 1, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, -1, 0]]
        ),
    ),  # ij, ji, jk, kj, ki, ik
]


@pytest.mark.parametrize("exercise_id, answer", NUMPY_FORMS)
def test_numpy_forms_of_the_right_answer_pass(exercise_id, answer):
    assert check(exercise_id, answer).correct, (exercise_id, answer)


#: (exercise, answer of a wrong shape, the shape found, the shape expected).
WRONG_SHAPES = [
    ("cross-product", np.zeros((2, 3)), "(2, 3)", "(3,)"),
    ("cross-product", np.zeros(4), "(4,)", "(3,)"),
    ("rotate-point", np.zeros((3, 3)), "(3, 3)", "(3,)"),
    ("axis-angle-quaternion", np.zeros((2, 2)), "(2, 2)", "(4,)"),
    ("dot-product", np.zeros((2, 2)), "(2, 2)", "()"),
    ("ps-gimbal-lock", np.zeros(2), "(2,)", "()"),
]


@pytest.mark.parametrize("exercise_id, answer, found, wanted", WRONG_SHAPES)
def test_a_wrong_shape_is_named_with_the_shape_expected(exercise_id, answer, found, wanted):
    feedback = check(exercise_id, answer)
    assert not feedback.correct
    assert f"shape {found}" in feedback.message and f"shape {wanted}" in feedback.message


# ----- 2. a rounded answer is told it is rounded, not to divide by its norm ------------

#: (exercise, the right answer rounded to 2 decimals): refused, as rounded.
ROUNDED_TOO_FAR = [
    ("axis-angle-quaternion", (0.71, 0, 0, 0.71)),
    ("axis-angle-quaternion", "0.71 + 0.71k"),
    ("ps-sequence-of-turns", (0.71, 0, 0.71, 0)),
    ("ps-slerp-halfway", (0.82, 0.41, 0.41, 0)),
    ("turn-by-45", 0.71 + 0.71j),
    ("practice-antiparallel", (0, 0.71, 0.71, 0)),
    ("ps-keyframe-sign", (-0.5, 0, 0, 0.87)),
]


@pytest.mark.parametrize("exercise_id, answer", ROUNDED_TOO_FAR)
def test_an_answer_rounded_to_two_decimals_is_told_it_is_rounded(exercise_id, answer):
    feedback = check(exercise_id, answer)
    assert not feedback.correct
    assert "rounded" in feedback.message and "0.001" in feedback.message
    assert "divide by its norm" not in feedback.message


#: (exercise, the right answer rounded to 3 decimals): accepted, saying it was rounded.
ROUNDED_ACCEPTED = [
    ("axis-angle-quaternion", (0.707, 0, 0, 0.707)),
    ("ps-sequence-of-turns", "0.707 + 0.707j"),
    ("turn-by-45", 0.707 + 0.707j),
]


@pytest.mark.parametrize("exercise_id, answer", ROUNDED_ACCEPTED)
def test_a_rounded_answer_accepted_says_it_was_rounded(exercise_id, answer):
    feedback = check(exercise_id, answer)
    assert feedback.correct
    assert "Rounded" in feedback.message and "accepted" in feedback.message


def test_a_quaternion_genuinely_not_unit_still_gets_the_normalise_advice():
    for answer in [(0.7, 0, 0, 0.7), (2, 0, 0, 2)]:
        feedback = check("axis-angle-quaternion", answer)
        assert feedback.mistake == "the right rotation, but not of norm 1"
        assert "divide by its norm" in feedback.message


# ----- 3. a task whose answer is a whole number wants a whole number --------------------

WHOLE_NUMBER_TASKS = {"practice-vertex-cost": 9009, "dot-product": 32}


@pytest.mark.parametrize("exercise_id", WHOLE_NUMBER_TASKS)
def test_a_whole_number_task_refuses_a_fraction(exercise_id):
    right = WHOLE_NUMBER_TASKS[exercise_id]
    for answer in (right, float(right), np.int64(right), str(right)):
        assert check(exercise_id, answer).correct, answer
    for answer in (right + 0.4, right - 0.3, f"{right}.4"):
        feedback = check(exercise_id, answer)
        assert not feedback.correct and "not a whole number" in feedback.message, answer


# ----- 4. a pure quaternion given as an axis is that axis ------------------------------

PURE_QUATERNION_AXES = [
    ("sample-question", (Quaternion(0, 0, 1, 0), 90)),
    ("sample-question", ((0, 0, 1, 0), 90)),
    ("sample-question", ("j", 90)),
    ("read-half-turn", (Quaternion(0, 0, 0, 1), 180)),
    ("read-minus-q", (np.array([0.0, 1, 0, 0]), 90)),
    ("composed-axis-angle", (Quaternion(0, 1, -1, 1) / math.sqrt(3), 120)),
]


@pytest.mark.parametrize("exercise_id, answer", PURE_QUATERNION_AXES)
def test_a_pure_quaternion_is_read_as_its_axis(exercise_id, answer):
    assert check(exercise_id, answer).correct, answer


def test_four_numbers_that_are_not_a_pure_quaternion_are_still_no_axis():
    feedback = check("sample-question", ((0.707, 0, 0.707, 0), 90))
    assert feedback.mistake == "an axis given as 4 numbers"


# ----- 5. text as a student types it: √, ½, π, sqrt(), cos(30°), units -----------------

TYPED_TEXT = [
    ("axis-angle-quaternion", "√2/2 + √2/2 k"),
    ("axis-angle-quaternion", "sqrt(2)/2 + sqrt(2)/2 k"),
    ("axis-angle-quaternion", "1/√2 + 1/√2 k"),
    ("axis-angle-quaternion", "(√2/2, 0, 0, √2/2)"),
    ("axis-angle-quaternion", "cos(45°) + sin(45°)k"),
    ("compose", "½ + ½i + ½j − ½k"),
    ("compose", "(½, ½, ½, -½)"),
    ("practice-log", "π/6 j"),
    ("practice-log", "pi/6 j"),
    ("turn-by-45", "√2/2 + √2/2 j"),
    ("turn-by-45", "(√2/2, √2/2)"),
    ("turn-by-45", "1/√2 + (1/√2)i"),
    ("rotate-point", "(0, 1, 4/2)".replace("4/2", "2·1")),
    ("ps-gimbal-lock", "-(2/9)π"),
    ("dot-product", "4 + 10 + 18"),
    ("ps-complex-2d", "(-3/2 - √3/2, 3√3/2 - ½)"),
]


@pytest.mark.parametrize("exercise_id, text", TYPED_TEXT)
def test_text_a_student_types_is_read(exercise_id, text):
    assert check(exercise_id, text).correct, (exercise_id, text)


def test_typed_text_still_refuses_what_is_not_a_number():
    for text in ["√", "½½", "2 3", "pi pi pi i j", "sqrt(-1)", "1/0", "cos(30"]:
        assert not check("dot-product", text).correct
        assert not check("axis-angle-quaternion", text).correct
