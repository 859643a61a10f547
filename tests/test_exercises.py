"""The checkers: right answers in every accepted form, each named mistake, odd answers,
the shared answer readers, and the table of exercises in docs/exercises.md."""

from __future__ import annotations

import cmath
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from stable_ids import answer_id

from quatlesson import Quaternion, i, j, k
from quatlesson.exercises import Feedback, all_exercises, check
from quatlesson.exercises.answers import (
    Angle,
    close,
    describe,
    is_unit,
    looks_like_quaternion,
    parse_quaternion,
    read_angle,
    read_axis_angle,
    read_point2d,
    read_quaternion,
    read_vector3,
    same_up_to_sign,
)
from quatlesson.exercises.registry import TABLE_COMMAND, exercise_table

ROOT = Path(__file__).resolve().parent.parent
HALF = math.sqrt(2) / 2


def axis_angle(axis, degrees: float) -> Quaternion:
    return Quaternion.from_axis_angle(axis, degrees, degrees=True)


def raw_q(axis, radians: float) -> Quaternion:
    """cos(θ/2) + sin(θ/2)(axis), the axis used as given: what a student types."""
    s = math.sin(radians / 2)
    return Quaternion(math.cos(radians / 2), *(s * a for a in axis))


Q_Z = axis_angle((0, 0, 1), 90)
Q_X = axis_angle((1, 0, 0), 90)
Q_Y = axis_angle((0, 1, 0), 90)
ROUNDED_Z = Quaternion(0.707, 0, 0, 0.707)  # the seed's rounding, not quite unit
P = Quaternion.from_point((1, 0, 2))

RIGHT_ANSWERS = {
    "rotate-2d": [
        -2 + 1j,
        (-2, 1),
        [-2.0, 1.0],
        np.array([-2, 1]),
        (1 + 2j) * 1j,
        (1 + 2j) * cmath.exp(1j * math.pi / 2),
        (1 + 2j) * np.exp(1j * np.radians(90)),
        np.complex128(-2 + 1j),
        "-2+1j",
        "-2 + i",
        (-2.0004, 1.0004),
    ],
    "q1-plus-q2": [
        Quaternion(1, 2, 0, 0) + Quaternion(3, 0, 4, 0),
        (4, 2, 4, 0),
        [4.0, 2.0, 4.0, 0.0],
        np.array([4, 2, 4, 0]),
        4 + 2 * i + 4 * j,
        "4 + 2i + 4j",
        "4+2i+4j+0k",
        (Fraction(4), 2, 4, 0),
    ],
    "ij-products": [
        {"ij": i * j, "ji": j * i, "jk": j * k, "kj": k * j, "ki": k * i, "ik": i * k},
        ["k", "-k", "i", "-i", "j", "-j"],
        [k, -k, i, -i, j, -j],
        ((0, 0, 0, 1), (0, 0, 0, -1), (0, 1, 0, 0), (0, -1, 0, 0), (0, 0, 1, 0), (0, 0, -1, 0)),
        {"i*j": "k", "j*i": "-k", "j*k": "i", "k*j": "-i", "k*i": "j", "i*k": "-j"},
        {"ij": "k", "ji": "−k", "jk": "i", "kj": "−i", "ki": "j", "ik": "−j"},
    ],
    "axis-angle-quaternion": [
        Q_Z,
        -Q_Z,
        axis_angle((0, 0, 2), 90),
        ROUNDED_Z,
        -ROUNDED_Z,
        (0.707, 0, 0, 0.707),
        np.array([HALF, 0, 0, HALF]),
        "0.707 + 0.707k",
        raw_q((0, 0, 1), math.radians(90)),
    ],
    "rotate-point": [
        (0, 1, 2),
        [0.0, 1.0, 2.0],
        np.array([0, 1, 2]),
        (Q_Z * P * Q_Z.conjugate()).vector,
        Q_Z * P * Q_Z.conjugate(),
        j + 2 * k,
        (0, 0, 1, 2),
        "j + 2k",
        ROUNDED_Z * P * ROUNDED_Z.conjugate(),
        Q_Z.rotate((1, 0, 2)),
    ],
    "compose": [
        Q_Y * Q_X,
        -(Q_Y * Q_X),
        (0.5, 0.5, 0.5, -0.5),
        (-0.5, -0.5, -0.5, 0.5),
        Quaternion(0.707, 0, 0.707, 0) * Quaternion(0.707, 0.707, 0, 0),
        "0.5 + 0.5i + 0.5j - 0.5k",
    ],
    "sample-question": [
        ((0, 1, 0), 90),
        ((0, 1, 0), math.pi / 2),
        ((0, 1, 0), "90°"),
        ((0, 1, 0), "90 degrees"),
        ((0, 1, 0), "pi/2"),
        [[0, 1, 0], 90.0],
        (np.array([0.0, 1.0, 0.0]), 90),
        {"axis": (0, 1, 0), "angle": 90},
        Quaternion(0.707, 0, 0.707, 0).to_axis_angle(),
        Quaternion(0.707, 0, 0.707, 0).to_axis_angle(degrees=True),
        ((0, -1, 0), -90),
        ((0, 1, 0), 2 * math.degrees(math.acos(0.707))),
        ((0, 1, 0), 2 * math.acos(0.707)),
        ((0, 1, 0), 2 * math.atan2(0.707, 0.707)),
    ],
}


@pytest.mark.parametrize(
    "exercise_id, answer",
    [(name, answer) for name, answers in RIGHT_ANSWERS.items() for answer in answers],
)
def test_right_answers_are_accepted(exercise_id, answer):
    feedback = check(exercise_id, answer)
    assert feedback.correct, f"{exercise_id}: {answer!r} refused: {feedback.message}"
    assert str(feedback).startswith("✓ Correct.")


def test_a_pure_quaternion_answer_gets_a_note_that_the_point_is_its_vector_part():
    assert "vector part" in check("rotate-point", j + 2 * k).message
    assert "vector part" not in check("rotate-point", (0, 1, 2)).message


def test_minus_q_is_accepted_and_said_to_be_the_same_rotation():
    assert "same rotation" in check("axis-angle-quaternion", -Q_Z).message
    assert "same rotation" in check("compose", -(Q_Y * Q_X)).message


# ----- named mistakes ----------------------------------------------------------------------

# What each exercise's answer looks like written out: no "not yet" message may contain it.
ANSWER_TEXTS = {
    "rotate-2d": ["-2 + i", "-2+1j", "-2 + 1j", "(-2, 1)", "-2+i"],
    "q1-plus-q2": ["(4, 2, 4, 0)", "4 + 2i + 4j", "4, 2, 4"],
    "ij-products": ["ij = k", "ji = -k", "jk = i", "kj = -i", "ki = j", "ik = -j"],
    "axis-angle-quaternion": ["0.707", "√2", "sqrt", "45"],
    "rotate-point": ["(0, 1, 2)", "j + 2k", "0, 1, 2"],
    "compose": ["0.5", "q_y q_x", "q_y * q_x", "q2 q1"],
    "sample-question": ["90", "(0, 1, 0)", "y axis", "pi/2", "1.57"],
}

Q_Z_FULL = raw_q((0, 0, 1), math.pi)
Q_Z_DEGREES = raw_q((0, 0, 1), 90)  # cos(45) and sin(45) taken in radians

MISTAKES = [
    # rotate-2d
    ("rotate-2d", (2, -1), "wrong way"),
    ("rotate-2d", (1 + 2j) * -1j, "wrong way"),
    ("rotate-2d", (1 + 2j) * cmath.exp(1j * 90), "radians"),
    ("rotate-2d", (1 + 2j) * complex(math.cos(90), math.sin(90)), "radians"),
    ("rotate-2d", (1, 2), "not rotated"),
    ("rotate-2d", (1 + 2j) * 1j * 1j, "half turn"),
    ("rotate-2d", (2, 1), "swapped"),
    # q1-plus-q2
    ("q1-plus-q2", (4, 0, 4, 0), "i-component dropped"),
    ("q1-plus-q2", Quaternion(1, 2, 0, 0) * Quaternion(3, 0, 4, 0), "product"),
    ("q1-plus-q2", Quaternion(3, 0, 4, 0) * Quaternion(1, 2, 0, 0), "product"),
    ("q1-plus-q2", Quaternion(1, 2, 0, 0) - Quaternion(3, 0, 4, 0), "difference"),
    # ij-products
    ("ij-products", ["k", "k", "i", "i", "j", "j"], "ij = ji assumed"),
    ("ij-products", {"ij": k, "ji": k, "jk": i, "kj": -i, "ki": j, "ik": -j}, "ij = ji assumed"),
    ("ij-products", ["-k", "k", "-i", "i", "-j", "j"], "signs reversed for every product"),
    ("ij-products", ["k", "-k", "i", "-i", "-j", "j"], "signs reversed for ki and ik"),
    # axis-angle-quaternion
    ("axis-angle-quaternion", Q_Z_FULL, "full angle"),
    ("axis-angle-quaternion", (0, 0, 0, 1), "full angle"),
    ("axis-angle-quaternion", (0, 0, 0, -1), "full angle"),
    ("axis-angle-quaternion", raw_q((0, 0, 2), math.pi / 2), "not normalised"),
    ("axis-angle-quaternion", raw_q((0, 0, 2), math.pi / 2).normalized(), "not normalised"),
    ("axis-angle-quaternion", (math.cos(45), 0, 0, math.sin(45)), "degrees used as radians"),
    ("axis-angle-quaternion", Q_Z_DEGREES, "degrees used as radians"),
    ("axis-angle-quaternion", (0, 0, HALF, HALF), "scalar written last"),
    ("axis-angle-quaternion", Q_Z.conjugate(), "other way"),
    ("axis-angle-quaternion", Q_X, "about x"),
    # rotate-point
    ("rotate-point", (Q_Z.conjugate() * P * Q_Z).vector, "inverse rotation"),
    ("rotate-point", (0, -1, 2), "inverse rotation"),
    ("rotate-point", Q_Z * P, "without q*"),
    ("rotate-point", tuple(Q_Z * P), "without q*"),
    ("rotate-point", (Q_Z * P).vector, "without q*"),
    ("rotate-point", (ROUNDED_Z * P).vector, "without q*"),
    ("rotate-point", (1, 0, 2), "not rotated"),
    ("rotate-point", P, "not rotated"),
    ("rotate-point", (Q_Z_FULL * P * Q_Z_FULL.conjugate()).vector, "full angle"),
    ("rotate-point", (Q_Z_DEGREES * P * Q_Z_DEGREES.conjugate()).vector, "radians"),
    # compose
    ("compose", Q_X * Q_Y, "reversed order"),
    ("compose", -(Q_X * Q_Y), "reversed order"),
    ("compose", (0.5, 0.5, 0.5, 0.5), "reversed order"),
    ("compose", Q_X + Q_Y, "added"),
    ("compose", (Q_X + Q_Y).normalized(), "added"),
    ("compose", j * i, "full angles"),
    # sample-question
    ("sample-question", ((0, 1, 0), 45), "factor 2 forgotten"),
    ("sample-question", ((0, 1, 0), math.pi / 4), "factor 2 forgotten"),
    ("sample-question", ((0, 1, 0), "45°"), "factor 2 forgotten"),
    ("sample-question", ((0, 1, 0), math.degrees(math.acos(0.707))), "factor 2 forgotten"),
    ("sample-question", ((0, 1, 0), math.acos(0.707)), "factor 2 forgotten"),
    ("sample-question", ((0, 0.707, 0), 90), "not normalised"),
    ("sample-question", ((0, 0.707, 0), 2 * math.acos(0.707)), "not normalised"),
    ("sample-question", ((0.707, 0, 0.707, 0), 90), "4 numbers"),
    ("sample-question", ((1, 0, 1, 0), 90), "4 numbers"),
]


@pytest.mark.parametrize("exercise_id, answer, named", MISTAKES)
def test_each_classic_mistake_is_named_without_giving_the_answer_away(exercise_id, answer, named):
    feedback = check(exercise_id, answer)
    assert not feedback.correct
    assert named in feedback.message, feedback.message
    for answer_text in ANSWER_TEXTS[exercise_id]:
        assert answer_text not in feedback.message, (answer_text, feedback.message)


def test_every_exercise_here_has_its_mistakes_tested():
    tested = {exercise_id for exercise_id, _, _ in MISTAKES}
    assert tested == set(RIGHT_ANSWERS) == set(ANSWER_TEXTS)


@pytest.mark.parametrize(
    "exercise_id, answer",
    [
        ("rotate-2d", (5, 5)),
        ("q1-plus-q2", (1, 1, 1, 1)),
        ("ij-products", ["k", "-k", "i", "-i", "k", "-j"]),
        ("axis-angle-quaternion", (1, 1, 1, 1)),
        ("rotate-point", (5, 5, 5)),
        ("compose", (1, 0, 0, 0)),
        ("sample-question", ((1, 0, 0), 90)),
    ],
)
def test_other_wrong_answers_get_a_hint_that_does_not_give_the_answer(exercise_id, answer):
    feedback = check(exercise_id, answer)
    assert not feedback.correct
    assert len(feedback.message) > 30
    for answer_text in ANSWER_TEXTS[exercise_id]:
        assert answer_text not in feedback.message, (answer_text, feedback.message)


def test_ij_products_names_the_wrong_products():
    message = check("ij-products", ["k", "-k", "i", "-i", "k", "-j"]).message
    assert "ki" in message and "jk" not in message


def test_a_rotated_point_that_is_not_pure_is_refused_with_a_reason():
    message = check("rotate-point", Quaternion(1, 0, 1, 2)).message
    assert "scalar part" in message


# ----- odd answers, for every exercise registered by anyone ---------------------------------


class Unreadable:
    def __repr__(self) -> str:
        return "<an object>"


def _nan_quaternions() -> list:
    """A quaternion holding NaN, where the core still lets one be made (it may refuse)."""
    try:
        return [Quaternion(float("nan"), 0, 0, 0)]
    except ValueError:
        return []


ODD_ANSWERS = [
    None,
    "",
    "abc",
    float("nan"),
    float("inf"),
    [],
    [1],
    [[1, 2], [3, 4]],
    (1, 2, 3, 4, 5),
    np.array([np.nan] * 4),
    np.array(3.0),
    np.zeros((3, 3)),
    1 + 2j,
    Quaternion(1, 2, 3, 4),
    *_nan_quaternions(),
    {},
    object(),
    Unreadable(),
    True,
    ["a", "b", "c"],
    ((1, 2), (3, 4, 5)),
    (np.array(3.0), 90),
    ((0, 1, 0), None),
    ((0, 1, 0), [90]),
    ({}, {}),
    (90, (0, 1, 0)),
    {"axis": None, "angle": None},
]


@pytest.mark.parametrize("exercise", all_exercises(), ids=lambda found: found.id)
@pytest.mark.parametrize("answer", ODD_ANSWERS, ids=answer_id)
def test_odd_answers_get_a_clear_not_yet_from_every_exercise(exercise, answer):
    feedback = check(exercise.id, answer)
    assert isinstance(feedback, Feedback)
    assert isinstance(feedback.correct, bool)
    assert feedback.message.strip()
    assert not feedback.correct
    # The judge itself handled the answer: check() did not have to catch an exception.
    assert "The checker could not read this answer" not in feedback.message


def test_check_of_an_unknown_id_lists_the_known_ones():
    feedback = check("no-such-exercise", 1)
    assert not feedback.correct and "rotate-2d" in feedback.message


def test_check_survives_a_judge_that_raises():
    from quatlesson.exercises import exercise

    @exercise("test-raising-judge", task="t", accepts="the answer", mistakes="m")
    def judge(answer):
        raise RuntimeError("boom")

    @exercise("test-silent-judge", task="t", accepts="the answer", mistakes="m")
    def silent(answer):
        return None

    try:
        feedback = check("test-raising-judge", 1)
        assert not feedback.correct and "boom" in feedback.message
        assert "the answer" not in feedback.message
        assert not check("test-silent-judge", 1).correct
    finally:
        from quatlesson.exercises import registry

        del registry._EXERCISES["test-raising-judge"]
        del registry._EXERCISES["test-silent-judge"]


# ----- how a Feedback shows --------------------------------------------------------------


def test_feedback_reads_as_a_tick_or_a_cross_in_text_and_in_colour_in_html():
    right, wrong = Feedback(True, "Well done."), Feedback(False, "Look at <this> & that.")
    assert str(right) == "✓ Correct. Well done." and repr(right) == str(right)
    assert str(wrong).startswith("✗ Not yet.")
    assert "#1a7f37" in right._repr_html_() and "#cf222e" in wrong._repr_html_()
    assert "&lt;this&gt; &amp; that" in wrong._repr_html_()
    assert bool(right) and not bool(wrong)


# ----- the answer readers ----------------------------------------------------------------


@pytest.mark.parametrize(
    "text, expected",
    [
        ("-k", (0, 0, 0, -1)),
        ("k", (0, 0, 0, 1)),
        ("1 + 2i + 3j + 4k", (1, 2, 3, 4)),
        ("1+2i-3j-4k", (1, 2, -3, -4)),
        ("0.707 + 0.707j", (0.707, 0, 0.707, 0)),
        ("2*i + 3*i", (0, 5, 0, 0)),
        ("1/30 - (1/15)i", (1 / 30, -1 / 15, 0, 0)),
        ("−j", (0, 0, -1, 0)),
        ("1e-3k", (0, 0, 0, 0.001)),
        ("  5  ", (5, 0, 0, 0)),
    ],
)
def test_parse_quaternion_reads_what_quaternions_print_as(text, expected):
    assert close(parse_quaternion(text), Quaternion(*expected), 1e-12)


@pytest.mark.parametrize("text", ["", "abc", "i j", "1 2", "k -", "+", "2ii", "1 + 2x"])
def test_parse_quaternion_refuses_what_is_not_a_quaternion(text):
    assert parse_quaternion(text) is None


def test_printed_quaternions_read_back_as_themselves():
    rng = np.random.default_rng(0)
    for row in rng.normal(size=(50, 4)):
        q = Quaternion(*row)
        assert close(parse_quaternion(str(q)), q, 1e-5)


def test_read_quaternion_explains_that_python_j_is_not_the_quaternion_j():
    feedback = read_quaternion(0.707 + 0.707j)
    assert isinstance(feedback, Feedback) and "complex unit" in feedback.message


def test_read_vector3_takes_a_pure_quaternion_and_refuses_others():
    assert close(read_vector3(i + 2 * k), (1, 0, 2))
    assert isinstance(read_vector3(1 + i), Feedback)
    assert isinstance(read_vector3((1, 2)), Feedback)


def test_read_point2d_takes_complex_pairs_and_text():
    for answer in (3 - 1j, (3, -1), "3 - i", "3-1j", np.array([3.0, -1.0])):
        assert read_point2d(answer) == 3 - 1j
    assert read_point2d(2) == 2 + 0j
    assert isinstance(read_point2d(complex(math.nan, 0)), Feedback)


@pytest.mark.parametrize(
    "answer, value, unit",
    [
        (90, 90.0, None),
        ("90°", 90.0, "degrees"),
        ("90 deg", 90.0, "degrees"),
        ("pi/2", math.pi / 2, "radians"),
        ("π/2", math.pi / 2, "radians"),
        ("-pi/2", -math.pi / 2, "radians"),
        ("2*pi/3", 2 * math.pi / 3, "radians"),
        ("1.5 rad", 1.5, "radians"),
    ],
)
def test_read_angle_keeps_the_unit_the_student_gave(answer, value, unit):
    angle = read_angle(answer)
    assert math.isclose(angle.value, value) and angle.unit == unit


def test_an_angle_without_a_unit_may_be_degrees_or_radians_but_a_unit_is_kept():
    assert Angle(90, None).means(math.pi / 2) and Angle(math.pi / 2, None).means(math.pi / 2)
    assert not Angle(90, "radians").means(math.pi / 2)
    assert not Angle(math.pi / 2, "degrees").means(math.pi / 2)


def test_read_axis_angle_forms_and_refusals():
    axis, angle = read_axis_angle({"axis": (0, 0, 1), "angle": "30°"})
    assert close(axis, (0, 0, 1)) and angle == Angle(30.0, "degrees")
    assert "other order" in read_axis_angle((90, (0, 1, 0))).message
    assert "4 numbers" in read_axis_angle(((1, 0, 1, 0), 90)).message
    assert "no direction" in read_axis_angle(((0, 0, 0), 90)).message


def test_comparisons_and_small_helpers():
    assert same_up_to_sign(-Q_Z, ROUNDED_Z) and not close(-Q_Z, ROUNDED_Z)
    assert is_unit(ROUNDED_Z) and not is_unit(np.array([0, 0.707, 0]))
    assert looks_like_quaternion(np.zeros(4)) and not looks_like_quaternion("1 + i")
    assert describe(None) == "nothing (None)" and describe([[1], [2]]) == "a list of lists"


# ----- the table of exercises ------------------------------------------------------------


def test_docs_exercises_md_is_the_table_of_the_registered_exercises():
    stored = (ROOT / "docs" / "exercises.md").read_text(encoding="utf-8")
    assert stored == exercise_table(), (
        "docs/exercises.md is out of date with the registered exercises. Regenerate it: "
        f"`.venv/bin/{TABLE_COMMAND}`"
    )


def test_the_table_has_one_row_per_exercise():
    rows = [line for line in exercise_table().splitlines() if line.startswith("| `")]
    assert [row.split("`")[1] for row in rows] == [found.id for found in all_exercises()]


def test_the_table_says_which_exercises_give_each_student_their_own_numbers():
    from quatlesson.exercises.variants import generators

    rows = [line for line in exercise_table().splitlines() if line.startswith("| `")]
    own = {row.split("`")[1] for row in rows if row.split(" | ")[3] == "yes"}
    assert own == set(generators()) and len(own) == 36
