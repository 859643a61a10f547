"""Tests of the extra exercises of notebooks 01 and 02: right answers in every form,
each named mistake recognised, and answers of the wrong kind explained."""

import cmath
import math
from fractions import Fraction

import numpy as np
import pytest

from quatlesson import Quaternion, i, j, k
from quatlesson.exercises import check

WRONG_KINDS = [None, "abc", float("nan"), [1, 2, 3], [[1, 2], [3, 4]], {"a": 1}]


@pytest.mark.parametrize(
    "answer",
    [
        cmath.exp(1j * math.pi / 4),
        0.7071 + 0.7071j,
        (0.7071, 0.7071),
        np.array([0.7071, 0.7071]),
        "0.7071 + 0.7071i",
    ],
)
def test_turn_by_45_accepts_e_to_the_i_pi_over_4_in_every_form(answer):
    assert check("turn-by-45", answer).correct


@pytest.mark.parametrize(
    "answer, named",
    [
        (1 + 1j, "length is √2"),
        (cmath.exp(45j), "45 used as radians"),
        (cmath.exp(-1j * math.pi / 4), "clockwise"),
        (cmath.exp(1j * math.pi / 8), "half the angle"),
        (1j, "quarter turn"),
    ],
)
def test_turn_by_45_names_the_classic_mistakes(answer, named):
    feedback = check("turn-by-45", answer)
    assert not feedback.correct and named in feedback.message


@pytest.mark.parametrize("answer", [-1j, (0, -1), "-i", 1 / 1j, (1j).conjugate()])
def test_undo_quarter_turn_accepts_minus_i(answer):
    assert check("undo-quarter-turn", answer).correct


@pytest.mark.parametrize(
    "answer, named", [(1j, "same quarter turn"), (-1, "half turn"), (1, "no turn")]
)
def test_undo_quarter_turn_names_the_classic_mistakes(answer, named):
    feedback = check("undo-quarter-turn", answer)
    assert not feedback.correct and named in feedback.message


@pytest.mark.parametrize("answer", [-1, -1.0, i * j * k, Quaternion(-1, 0, 0, 0), "-1"])
def test_ijk_product_accepts_minus_one(answer):
    assert check("ijk-product", answer).correct


@pytest.mark.parametrize("answer, named", [(1, "+1"), (k, "i j alone"), (-k, "j i"), (0, "zero")])
def test_ijk_product_names_the_classic_mistakes(answer, named):
    feedback = check("ijk-product", answer)
    assert not feedback.correct and named in feedback.message


def test_ijk_product_explains_that_python_j_is_not_the_quaternion_j():
    feedback = check("ijk-product", -1 + 0j)
    assert not feedback.correct and "Python's j is the complex unit" in feedback.message


@pytest.mark.parametrize(
    "answer",
    [
        (0.2, -0.4, 0, 0),
        Quaternion(1, 2, 0, 0).inverse(),
        Quaternion(Fraction(1, 5), Fraction(-2, 5), 0, 0),
        "0.2 - 0.4i",
        "1/5 - 2/5 i",
    ],
)
def test_inverse_q1_accepts_the_conjugate_over_the_norm_squared(answer):
    assert check("inverse-q1", answer).correct


@pytest.mark.parametrize(
    "answer, named",
    [
        ((1, -2, 0, 0), "the conjugate q1*"),
        ((1 / math.sqrt(5), -2 / math.sqrt(5), 0, 0), "divided by |q1|"),
        ((0.2, 0.4, 0, 0), "q1 divided by |q1|²"),
        ((1, 0.5, 0, 0), "one over each component"),
        ((-1, -2, 0, 0), "-q1"),
    ],
)
def test_inverse_q1_names_the_classic_mistakes(answer, named):
    feedback = check("inverse-q1", answer)
    assert not feedback.correct and named in feedback.message


@pytest.mark.parametrize(
    "exercise_id", ["turn-by-45", "undo-quarter-turn", "ijk-product", "inverse-q1"]
)
@pytest.mark.parametrize("answer", WRONG_KINDS)
def test_answers_of_the_wrong_kind_are_explained_not_crashed_on(exercise_id, answer):
    feedback = check(exercise_id, answer)
    assert not feedback.correct
    assert feedback.message.startswith("Expected")
