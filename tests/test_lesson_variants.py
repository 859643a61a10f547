"""Variants of the lesson notebooks' exercises (issue 24): 01-05 and 07.

At least half of the exercises of notebooks 01-08 whose task is numbers have generators;
seed 0 is each notebook's own problem (its text is the registered task, and its judge
agrees with the notebook's checker on the right answer and on every named mistake); and
every drawn variant is fair, for 1,000 seeds: the right answer and the worked solution's
are judged correct, each named mistake's answer is named as that mistake, and the variant
avoids the degenerate cases its exercise is not about (checked here from the numbers).
The right answers are checked against scipy's Rotation where they are rotations.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import quatlesson.exercises  # noqa: F401  (registers the checkers)
from quatlesson.exercises.answers import close
from quatlesson.exercises.hints import HINTS
from quatlesson.exercises.registry import all_exercises
from quatlesson.exercises.variants import generators, variant_from_seed, variant_of
from quatlesson.exercises.variants.judging import check_variant, variant_judges
from quatlesson.exercises.variants.lessons import LESSON_IDS
from quatlesson.quaternion import Quaternion
from tests.variant_fairness import (
    assert_fair,
    assert_seed_0_is_the_notebooks_problem,
    turn_degrees,
    unfair,
)

SEEDS = range(1, 1001)

#: The exercises of notebooks 01-08 whose task is numbers (a point, an angle, an axis, a
#: quaternion, a count), by notebook. Left out: 02's ij-products (the six products of the
#: units, a table with no numbers in it).
NUMBER_TASKS = {
    "01": ["rotate-2d", "turn-by-45", "undo-quarter-turn"],
    "02": ["ijk-product", "q1-plus-q2", "inverse-q1"],
    "03": ["axis-angle-quaternion", "rotate-point", "half-turn-x", "rotate-diagonal",
           "other-quaternion"],
    "04": ["compose", "undo-composition", "body-axes", "composed-axis-angle"],
    "05": ["sample-question", "read-identity", "read-half-turn", "read-minus-q",
           "read-third-turn", "read-not-unit"],
    "06": ["anim-sphere-point", "anim-nlerp-angle", "alt-constant-speed"],
    "07": ["alt-ring-axes", "alt-euler-to-quaternion", "alt-repair-quaternion"],
    "08": ["practice-to-xyzw", "practice-from-scipy", "practice-antiparallel",
           "practice-body-rate", "practice-log", "practice-vertex-cost"],
}  # fmt: skip


def test_half_of_the_lessons_number_exercises_have_generators():
    every = [exercise for ids in NUMBER_TASKS.values() for exercise in ids]
    registered = {found.id for found in all_exercises()}
    assert len(every) == 33 and set(every) <= registered
    with_variants = [exercise for exercise in every if exercise in generators()]
    assert with_variants == LESSON_IDS
    assert len(with_variants) == 22 and 3 * len(with_variants) >= 2 * len(every)
    assert set(LESSON_IDS) <= set(variant_judges())
    assert "sample-question" not in generators()  # the lesson's own example stays fixed


@pytest.mark.parametrize("exercise_id", LESSON_IDS)
def test_seed_0_is_the_notebooks_problem(exercise_id):
    assert_seed_0_is_the_notebooks_problem(exercise_id)


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


#: For each exercise: the degenerate cases it is not about, as (what, is it so?).
DEGENERATE = {
    "rotate-2d": lambda n: [
        ("a coordinate 0", 0 in n["point"]),
        ("|x| = |y| (swapping is a turn or no change)", abs(n["point"][0]) == abs(n["point"][1])),
        ("no quarter turn", n["degrees"] % 90 != 0 or n["degrees"] % 180 == 0),
    ],
    "turn-by-45": lambda n: [("a multiple of 90°", n["degrees"] % 90 == 0)],
    "undo-quarter-turn": lambda n: [("a half turn or none", n["degrees"] % 180 == 0)],
    "ijk-product": lambda n: [("a unit twice", len(set(n["units"])) < 3)],
    "q1-plus-q2": lambda n: [
        ("q1 or q2 zero", not any(n["q1"]) or not any(n["q2"])),
        ("no part of q1 alone", not any(a and not b for a, b in zip(n["q1"], n["q2"]))),
    ],
    "inverse-q1": lambda n: [
        ("|q1| = 1 (then q1⁻¹ = q1*)", sum(c * c for c in n["q"]) == 1),
        ("w = 0 (then q1* = -q1)", n["q"][0] == 0),
        ("a real q1", not any(n["q"][1:])),
    ],
    "axis-angle-quaternion": lambda n: [
        ("a unit axis (normalising changes nothing)", np.dot(n["axis"], n["axis"]) == 1),
        ("0° or 180°", n["degrees"] % 180 == 0),
        ("120° (the full angle is q* turned round)", n["degrees"] == 120),
    ],
    "rotate-point": lambda n: [
        ("the point on the axis", np.linalg.norm(np.cross(n["point"], n["axis"])) < 1e-9),
        ("a half turn or none", n["degrees"] % 180 == 0),
    ],
    "half-turn-x": lambda n: [("not a coordinate axis", sorted(map(abs, n["axis"])) != [0, 0, 1])],
    "rotate-diagonal": lambda n: [
        ("the point on the axis", np.linalg.norm(np.cross(n["point"], n["axis"])) < 1e-9),
        ("not a diagonal", sorted(map(abs, n["axis"])) != [1, 1, 1]),
        ("a half turn or none", n["degrees"] % 180 == 0),
    ],
    "other-quaternion": lambda n: [
        ("not of norm 1", abs(np.linalg.norm(n["q"]) - 1) > 1e-9),
        ("w = 0 (then q* = -q)", abs(n["q"][0]) < 1e-9),
        ("no turn", abs(abs(n["q"][0]) - 1) < 1e-9),
    ],
    "read-identity": lambda n: [("not a real number", not isinstance(n["q"], (int, float)))],
    "read-half-turn": lambda n: [("not a half turn", abs(turn_degrees(n["q"]) - 180) > 1e-6)],
    "read-minus-q": lambda n: [
        ("w ≥ 0 (nothing to mind about its sign)", n["q"][0] >= 0),
        ("a half turn or none", turn_degrees(n["q"]) in (0, 180)),
    ],
    "read-third-turn": lambda n: [("not a third of a turn", abs(turn_degrees(n["q"]) - 120) > 0.1)],
    "read-not-unit": lambda n: [
        ("of norm 1", abs(np.linalg.norm(n["q"]) - 1) < 1e-3),
        ("no vector part", not any(n["q"][1:])),
    ],
    "compose": lambda n: _two_turns_degenerate(n),
    "undo-composition": lambda n: _two_turns_degenerate(n),
    "composed-axis-angle": lambda n: [
        *_two_turns_degenerate(n),
        ("not two quarter turns", tuple(n["degrees"]) != (90, 90)),
    ],
    "body-axes": lambda n: [
        ("a turn by 0° or 180°", n["yaw"] % 180 == 0 or n["pitch"] % 180 == 0),
    ],
    "alt-euler-to-quaternion": lambda n: [
        ("a pitch (more than two turns)", n["pitch"] != 0),
        ("a yaw or roll of 0° or 180°", n["yaw"] % 180 == 0 or n["roll"] % 180 == 0),
    ],
    "alt-repair-quaternion": lambda n: [
        ("not drifted (of norm 1)", abs(np.linalg.norm(n["q"]) - 1) < 5e-3),
        ("no vector part", not any(n["q"][1:])),
        ("w ≤ 0", n["q"][0] <= 0),
    ],
}


def _two_turns_degenerate(n) -> list[tuple[str, bool]]:
    first, second = n["axes"]
    return [
        ("the two axes along one line (the turns commute)",
         np.linalg.norm(np.cross(first, second)) < 1e-9),
        ("a turn by 0° or 180°", any(d % 180 == 0 for d in n["degrees"])),
    ]  # fmt: skip


def test_every_lesson_generator_has_its_degenerate_cases_listed():
    assert sorted(DEGENERATE) == sorted(LESSON_IDS)


@pytest.mark.parametrize("exercise_id", LESSON_IDS)
def test_a_thousand_variants_are_fair(exercise_id):
    assert_fair(exercise_id, SEEDS, lambda variant: unfair(variant, DEGENERATE[exercise_id]))


def _scipy_rotation(q: Quaternion) -> Rotation:
    w, x, y, z = q.normalized()
    return Rotation.from_quat([x, y, z, w])


#: The right answer of each rotation exercise, worked out by scipy from the numbers.
BY_SCIPY = {
    "axis-angle-quaternion": lambda n: Rotation.from_rotvec(
        math.radians(n["degrees"]) * _unit(n["axis"])
    ),
    "half-turn-x": lambda n: Rotation.from_rotvec(math.pi * _unit(n["axis"])),
    "other-quaternion": lambda n: _scipy_rotation(Quaternion(*n["q"])),
    # "first q1, then q2" about fixed axes: scipy's r2 * r1
    "compose": lambda n: (
        _scipy_turn(n["axes"][1], n["degrees"][1]) * _scipy_turn(n["axes"][0], n["degrees"][0])
    ),
    "undo-composition": lambda n: (
        _scipy_turn(n["axes"][1], n["degrees"][1]) * _scipy_turn(n["axes"][0], n["degrees"][0])
    ).inv(),
    # scipy's upper-case axes turn about the body's own axes
    "body-axes": lambda n: Rotation.from_euler("ZY", [n["yaw"], n["pitch"]], degrees=True),
    "alt-euler-to-quaternion": lambda n: Rotation.from_euler(
        "ZYX", [n["yaw"], n["pitch"], n["roll"]], degrees=True
    ),
    "alt-repair-quaternion": lambda n: _scipy_rotation(Quaternion(*n["q"])),
}
POINTS_BY_SCIPY = {
    "rotate-point": lambda n: Rotation.from_rotvec(
        math.radians(n["degrees"]) * _unit(n["axis"])
    ).apply(n["point"]),
    "rotate-diagonal": lambda n: Rotation.from_rotvec(
        math.radians(n["degrees"]) * _unit(n["axis"])
    ).apply(n["point"]),
}
READINGS = ["read-half-turn", "read-minus-q", "read-third-turn", "read-not-unit"]
#: The (axis, degrees) answers, worked out by scipy from the numbers.
AXIS_ANGLES_BY_SCIPY = {"composed-axis-angle": BY_SCIPY["compose"]}


def _scipy_turn(axis, degrees) -> Rotation:
    return Rotation.from_rotvec(math.radians(degrees) * _unit(axis))


@pytest.mark.parametrize(
    "exercise_id", [*BY_SCIPY, *POINTS_BY_SCIPY, *READINGS, *AXIS_ANGLES_BY_SCIPY]
)
def test_the_right_answers_agree_with_scipy(exercise_id):
    judge = variant_judges()[exercise_id]
    for seed in range(0, 200):
        numbers = variant_from_seed(exercise_id, seed).numbers
        right = judge.right(numbers)
        if exercise_id in BY_SCIPY:
            theirs = BY_SCIPY[exercise_id](numbers)
            assert _scipy_rotation(right).approx_equal(theirs, atol=1e-9), numbers
        elif exercise_id in POINTS_BY_SCIPY:
            assert close(right, POINTS_BY_SCIPY[exercise_id](numbers)), numbers
        elif exercise_id in AXIS_ANGLES_BY_SCIPY:
            axis, degrees = right
            read = Rotation.from_rotvec(math.radians(degrees) * np.asarray(axis))
            assert read.approx_equal(AXIS_ANGLES_BY_SCIPY[exercise_id](numbers), atol=1e-9)
        else:
            axis, degrees = right
            read = Rotation.from_rotvec(math.radians(degrees) * np.asarray(axis))
            assert read.approx_equal(_scipy_rotation(Quaternion(*numbers["q"])), atol=1e-9)


@pytest.mark.parametrize("exercise_id", LESSON_IDS)
def test_two_students_mostly_get_different_numbers(exercise_id):
    drawn = {repr(variant_of(exercise_id, f"student{n}").numbers) for n in range(60)}
    assert len(drawn) >= 2
    texts = {variant_of(exercise_id, f"student{n}").text for n in range(60)}
    assert len(texts) == len(drawn)  # the text shows the numbers


def test_the_fixed_answer_is_wrong_for_most_other_variants():
    wrong = 0
    for exercise_id in LESSON_IDS:
        fixed = variant_judges()[exercise_id].right(variant_from_seed(exercise_id, 0).numbers)
        wrong += not check_variant(exercise_id, fixed, variant_of(exercise_id, "alice")).correct
    assert wrong >= 12


#: Numbers a hint may name that every variant's method uses (θ/2 = 90° of a half turn,
#: the √3 of a diagonal, a printed 0.707 as the example of rounding).
LESSON_HINT_NUMBERS = {
    "half-turn-x": {"90"},
    "rotate-diagonal": {"3"},
    "read-minus-q": {"0.707"},
}


@pytest.mark.parametrize("exercise_id", LESSON_IDS)
def test_no_hint_names_a_number_of_one_variant(exercise_id):
    from tests.test_problem_set_one_judge import METHOD_NUMBERS, numbers_in

    tasks = [variant_from_seed(exercise_id, seed).text for seed in range(0, 301)]
    allowed = set.intersection(*(numbers_in(task) for task in tasks)) | METHOD_NUMBERS
    allowed |= LESSON_HINT_NUMBERS.get(exercise_id, set())
    for step in HINTS[exercise_id]:
        assert numbers_in(step) <= allowed, (step, numbers_in(step) - allowed)
