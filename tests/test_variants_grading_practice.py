"""Variants for the grader (each student judged on their own numbers; copies found) and
for practice (another(id), the learner's check on it, its solution, variants solved)."""

from __future__ import annotations

import quatlesson.exercises  # noqa: F401  (registers the checkers)
from quatlesson.exercises import practice_variants
from quatlesson.exercises.variants import variant_of
from quatlesson.exercises.variants.copying import (
    Copy,
    copies,
    judge_for_student,
    student_line_flag,
)
from quatlesson.exercises.variants.judging import solve, variant_judges

CLASS = ["alice", "bob", "carol", "dave"]


def right_for(exercise_id: str, student: str) -> object:
    return variant_judges()[exercise_id].right(variant_of(exercise_id, student).numbers)


def test_each_student_is_judged_on_their_own_variant():
    for exercise_id in variant_judges():
        for student in CLASS:
            assert judge_for_student(exercise_id, right_for(exercise_id, student), student)


def test_the_fixed_answer_is_wrong_for_a_student_whose_numbers_differ():
    exercise_id = "ps-composition-order"
    assert variant_of(exercise_id, "alice").numbers != variant_of(exercise_id, None).numbers
    assert not judge_for_student(exercise_id, (2, -3, -1), "alice").correct


def test_a_named_mistake_is_named_on_the_students_variant():
    judge = variant_judges()["ps-inverse"]
    conjugate, name = judge.slips(variant_of("ps-inverse", "carol").numbers)[0]
    assert judge_for_student("ps-inverse", conjugate, "carol").mistake == name


def test_copies_are_found_per_exercise_and_pair():
    answers = {student: {} for student in CLASS}
    for exercise_id in ("ps-inverse", "ps-small-step"):
        for student in CLASS:
            answers[student][exercise_id] = right_for(exercise_id, student)
    answers["carol"]["ps-inverse"] = right_for("ps-inverse", "bob")  # carol copied bob's
    answers["dave"]["ps-small-step"] = right_for("ps-small-step", "alice")
    found = copies(answers)
    assert found == [
        Copy("ps-inverse", "carol", "bob"),
        Copy("ps-small-step", "dave", "alice"),
    ]
    assert str(found[0]) == "ps-inverse: carol's answer matches the answer of bob's variant"


def test_an_honest_wrong_answer_or_no_answer_is_no_copy():
    answers = {
        "alice": {"ps-inverse": (1, 0, 0, 0), "ps-undo-rotation": ...},
        "bob": {"ps-inverse": right_for("ps-inverse", "bob"), "ps-undo-rotation": "?"},
        "carol": {"dot-product": 32},
    }
    assert copies(answers) == []


def test_a_student_line_naming_someone_else_is_flagged():
    assert student_line_flag("alice", None) is None
    assert student_line_flag("alice", "  ALICE") is None
    assert "judged on alice's variant" in student_line_flag("alice", "bob")


def test_another_gives_a_new_variant_that_check_then_judges():
    practice_variants.forget()
    fixed = practice_variants.current_variant("ps-undo-rotation")
    fresh = practice_variants.another("ps-undo-rotation")
    assert fresh.numbers != fixed.numbers and fresh.text != fixed.text
    assert practice_variants.current_variant("ps-undo-rotation") is fresh
    assert not practice_variants.check_current("ps-undo-rotation", solve(fixed)).correct
    assert practice_variants.check_current("ps-undo-rotation", solve(fresh)).correct
    assert "numbers = " in practice_variants.current_solution("ps-undo-rotation")
    assert repr(dict(fresh.numbers)) in practice_variants.current_solution("ps-undo-rotation")
    practice_variants.forget()


def test_progress_counts_variants_solved():
    practice_variants.forget()
    for _ in range(3):
        variant = practice_variants.another("ps-inverse")
        assert practice_variants.check_current("ps-inverse", solve(variant)).correct
    assert practice_variants.variants_solved("ps-inverse") == 3
    assert "ps-inverse 3" in practice_variants.solved_line()
    practice_variants.forget()
    assert practice_variants.solved_line() == ""


def test_exercises_without_variants_are_left_to_check():
    assert practice_variants.check_current("dot-product", 32) is None
    assert practice_variants.current_solution("dot-product") is None
    assert "no variants" in str(practice_variants.another("dot-product"))
    assert "no variants" in str(practice_variants.another(None))


def test_the_student_line_and_jupyterhub():
    assert practice_variants.student_of(None, {"JUPYTERHUB_USER": "erin"}) == "erin"
    assert practice_variants.student_of("frank", {"JUPYTERHUB_USER": "erin"}) == "frank"
    assert practice_variants.student_of(None, {}) is None
    practice_variants.use_student("alice")
    assert practice_variants.current_variant("ps-inverse") == variant_of("ps-inverse", "alice")
    practice_variants.forget()
