"""Endless practice in the learner's edition: ``another(id)``, then ``check``, ``solution``
and ``progress`` serve the variant in front of the learner (issue 24).

In-process calls, in a folder holding the sample course's edition (as test_self_study.py
does): no kernel is started.
"""

from __future__ import annotations

import dataclasses
import json
import random

import pytest

from quatlesson.exercises import (
    another,
    check,
    hint,
    practice_variants,
    progress,
    registry,
    self_study,
    solution,
)
from quatlesson.exercises.graded import form_judge
from quatlesson.exercises.hints import HINTS
from quatlesson.exercises.variants.judging import solve
from quatlesson.exercises.variants.lessons import LESSON_IDS
from tests.test_self_study import edition_folder

FIXED_INVERSE = (0.04, -0.08, -0.08, -0.16)  # the right answer of the notebook's own numbers


@pytest.fixture(autouse=True)
def fresh_kernel(monkeypatch, tmp_path):
    """A kernel that has checked nothing and has the fixed variants in front."""
    monkeypatch.setattr(self_study, "_done_this_session", {})
    monkeypatch.setattr(self_study, "_said", set())
    monkeypatch.setattr(self_study, "_hints_given", {})  # hint() counts per kernel
    monkeypatch.chdir(tmp_path)
    practice_variants.forget()
    yield
    practice_variants.forget()


def test_another_variant_is_judged_shown_and_counted_in_the_learners_edition(tmp_path, monkeypatch):
    learn = edition_folder(tmp_path, "learner")
    monkeypatch.chdir(learn)
    variant = another("ps-inverse")
    assert variant.seed != 0 and "Give its inverse" in str(variant)
    assert not check("ps-inverse", FIXED_INVERSE).correct  # another() never repeats the numbers
    assert check("ps-inverse", solve(variant)).correct
    shown = str(solution("ps-inverse"))
    assert shown.startswith("Worked solution of your variant of 'ps-inverse'.")
    assert f"numbers = {dict(variant.numbers)!r}" in shown
    assert "ps-inverse 1" in str(progress())
    recorded = json.loads((learn / "progress.json").read_text(encoding="utf-8"))
    assert recorded == {"done": ["ps-inverse"], "variants": {"ps-inverse": [variant.seed]}}


def test_the_variants_solved_are_counted_again_in_a_new_kernel(tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "learner"))
    for _ in range(2):
        assert check("ps-inverse", solve(another("ps-inverse"))).correct
    practice_variants.forget()  # a new kernel: only the progress file remembers
    monkeypatch.setattr(self_study, "_done_this_session", {})
    assert "Variants solved (another(id) gives a new one): ps-inverse 2" in str(progress())


def test_the_notebooks_own_numbers_keep_the_notebooks_checker_and_solution(tmp_path, monkeypatch):
    learn = edition_folder(tmp_path, "learner")
    monkeypatch.chdir(learn)
    assert check("ps-inverse", FIXED_INVERSE) == registry.check("ps-inverse", FIXED_INVERSE)
    assert json.loads((learn / "progress.json").read_text()) == {"done": ["ps-inverse"]}
    assert "Variants solved" not in str(progress())
    assert str(another("dot-product")).startswith("'dot-product' has no variants")


def test_in_homework_another_changes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "student"))
    said = str(another("ps-inverse"))
    assert "is for practice, in the learner's edition" in said
    assert practice_variants.in_front("ps-inverse") is None
    assert check("ps-inverse", FIXED_INVERSE).correct


def test_a_graded_hand_out_judges_no_variant_in_the_students_kernel(monkeypatch):
    graded = dataclasses.replace(
        {one.id: one for one in registry.all_exercises()}["ps-inverse"],
        judge=form_judge("quaternion"),
    )
    monkeypatch.setitem(registry._EXERCISES, "ps-inverse", graded)
    practice_variants.use_student("alice")
    alices = practice_variants.current_variant("ps-inverse")
    assert not check("ps-inverse", solve(alices)).correct  # received, graded later
    assert "graded after the deadline" in str(check("ps-inverse", solve(alices)))


@pytest.mark.parametrize("exercise_id", LESSON_IDS)
def test_another_works_on_the_lessons_exercises(tmp_path, monkeypatch, exercise_id):
    """01-05's and 07's exercises with variants: a new one, judged, with its hints, worked
    solution and the count of variants solved. The new variant is drawn from a seeded
    generator (not the system's): some variants share the fixed one's answer (j k i = i j k)."""
    monkeypatch.chdir(edition_folder(tmp_path, "learner"))
    monkeypatch.setattr(practice_variants, "_draw", random.Random(f"{exercise_id}:1"))
    fixed = practice_variants.current_variant(exercise_id)
    variant = another(exercise_id)
    assert variant.seed != 0 and variant.numbers != fixed.numbers
    assert str(hint(exercise_id))
    for line in HINTS[exercise_id]:  # no hint gives this variant's answer away
        assert not check(exercise_id, line).correct, line
    assert check(exercise_id, solve(variant)).correct
    assert not check(exercise_id, solve(fixed)).correct or exercise_id == "read-identity"
    shown = str(solution(exercise_id))
    assert shown.startswith(f"Worked solution of your variant of {exercise_id!r}.")
    assert f"numbers = {dict(variant.numbers)!r}" in shown
    assert f"{exercise_id} 1" in str(progress())
