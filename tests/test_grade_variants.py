"""The grader where the teacher's notebook declares variants (issue 24): each student judged
on their own numbers, their numbers beside their verdicts, copies reported, a student line
naming someone else flagged. A tiny class graded by direct calls (no kernel).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from quatlesson.course.grade_feedback import feedback_html
from quatlesson.course.grade_journal import graded_as_data, graded_from_data
from quatlesson.course.grade_kernel import Run
from quatlesson.course.grade_report import class_sheet, report_html
from quatlesson.course.grade_submissions import (
    judged_on_variants,
    student_line,
    teacher_exercises,
)
from quatlesson.course.grade_verdicts import Graded, judge, judged_on_own_variants
from quatlesson.exercises.variants import variant_of
from quatlesson.exercises.variants.judging import solve

ROOT = Path(__file__).resolve().parent.parent
SAMPLE = ROOT / "tests" / "data" / "sample_exercises.ipynb"
NOTEBOOK = "09_problem_set.ipynb"
EXERCISES = ["ps-inverse", "dot-product"]


def answer_json(exercise_id: str, student: str) -> str:
    """The right answer to ``student``'s variant, as the kernel's probe sends it."""
    return json.dumps([float(part) for part in solve(variant_of(exercise_id, student))])


def graded(student: str, answers_of: str, line: str = "student = None") -> Graded:
    """``student``'s submission, holding the right answers of ``answers_of``'s variant."""
    run = Run(answers={"ps-inverse": answer_json("ps-inverse", answers_of), "dot-product": "32"})
    one = Graded(student, f"{student}.ipynb", NOTEBOOK)
    one.verdicts = {id: judge(id, run) for id in EXERCISES}
    judged_on_own_variants(one, run, EXERCISES, ["import math", line])
    return one


def test_each_student_is_judged_on_their_own_variant_and_copies_are_reported():
    bob, carol = graded("bob", "bob"), graded("carol", "bob", 'student = "Bob"')
    assert bob.verdicts["ps-inverse"].correct and not carol.verdicts["ps-inverse"].correct
    assert carol.verdicts["dot-product"].correct  # no variants: judged as check does
    assert carol.flags == [
        "the notebook's student line says 'Bob', not carol: judged on carol's variant"
    ]
    sheet = class_sheet([bob, carol], {NOTEBOOK: EXERCISES}, {"ps-inverse": "Problem 4 · Inverse"})
    assert [str(copy) for copy in sheet.copies] == [
        "ps-inverse: carol's answer matches the answer of bob's variant"
    ]
    report = report_html(sheet, {}, {})
    assert '<h2 id="copies">Copies</h2>' in report
    assert "carol&#x27;s answer to Problem 4 matches the answer of bob&#x27;s variant" in report
    assert carol.numbers["ps-inverse"] in report and "dot-product" not in carol.numbers
    page = feedback_html(sheet, "carol")
    assert f"your numbers: {carol.numbers['ps-inverse']}" in page
    assert bob.numbers["ps-inverse"] not in page


def test_the_numbers_and_answers_survive_the_journal():
    carol = graded("carol", "bob")
    assert graded_from_data(json.loads(json.dumps(graded_as_data(carol)))) == carol


def test_without_a_declaration_nothing_changes(tmp_path):
    teacher = {NOTEBOOK: EXERCISES}
    assert not judged_on_variants(teacher, NOTEBOOK)
    one = Graded("bob", "bob.ipynb", NOTEBOOK, {"x": judge("x", Run(answers={"x": "1"}))})
    sheet = class_sheet([one], {NOTEBOOK: ["x"]})
    assert sheet.copies == [] and "Copies" not in report_html(sheet, {}, {})
    assert "your numbers" not in feedback_html(sheet, "bob")


def test_the_teachers_notebooks_say_which_declare_variants(tmp_path):
    notebook = json.loads(SAMPLE.read_text(encoding="utf-8"))
    shutil.copy(SAMPLE, tmp_path / "01_plain.ipynb")
    notebook["metadata"]["quatlesson"] = {"variants": True}
    (tmp_path / "02_declared.ipynb").write_text(json.dumps(notebook), encoding="utf-8")
    teacher = teacher_exercises(tmp_path)
    assert list(teacher) == ["01_plain.ipynb", "02_declared.ipynb"]
    assert judged_on_variants(teacher, "02_declared.ipynb")
    assert not judged_on_variants(teacher, "01_plain.ipynb")


def test_the_student_line_is_read_never_run():
    assert student_line(["student = 'alice'  # your name"]) == "alice"
    assert student_line(["student = open('/etc/passwd').read()"]) is None
    assert student_line(["def f(:", "x = 1"]) is None


def lesson_answers(student: str) -> dict[str, str]:
    """The teacher's solutions of 01-05's and 07's generated exercises run on ``student``'s numbers,
    each answer as the kernel's probe sends it."""
    from quatlesson.course.grade_probe import answer_json as probe_json
    from tests.test_lesson_variants_notebooks import run_solution, teachers_solutions

    return {
        exercise: probe_json(run_solution(name, code, variant_of(exercise, student).numbers))
        for name, exercise, code in teachers_solutions()
    }


def test_the_lessons_teachers_solutions_get_full_marks_and_a_copy_is_reported():
    """The grader's path for 01-05 and 07 (probe JSON, each judged on the submitter's own
    variant): the teacher's solution code is right for ann and for bob; carol hands in
    bob's answers, which are wrong for her numbers and reported as bob's."""
    owners = {"ann": "ann", "bob": "bob", "carol": "bob"}
    answers = {student: lesson_answers(owner) for student, owner in owners.items()}
    exercises = list(answers["ann"])
    assert len(exercises) == 22
    graded_ones = []
    for student, theirs in answers.items():
        one = Graded(student, f"{student}.ipynb", "03_rotating_a_point.ipynb")
        judged_on_own_variants(one, Run(answers=theirs), exercises, ["student = None"])
        graded_ones.append(one)
    ann, bob, carol = graded_ones
    assert all(ann.verdicts[e].correct and bob.verdicts[e].correct for e in exercises)
    wrong = [e for e in exercises if not carol.verdicts[e].correct]
    assert len(wrong) >= 16
    sheet = class_sheet(graded_ones, {"03_rotating_a_point.ipynb": exercises})
    assert {copy.student for copy in sheet.copies} == {"carol"}
    copied = {copy.exercise_id for copy in sheet.copies if copy.matches == "bob"}
    assert copied == set(wrong)
