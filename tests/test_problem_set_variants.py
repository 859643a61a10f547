"""Notebook 09 with variants, end to end (issue 24): each problem's numbers are printed by
the cell above its answer cell (``numbers = problem(id)``), the teacher's edition shows the
fixed variant, the student's edition shows each student their own numbers, and the
teacher's solution code, which computes from ``numbers``, is right for any student.

Two runs of the student's edition (two kernels): alice's as handed out (no answers), and
bob's with the teacher's solution regions put back in; `make grade` on a class of two whose
notebooks are the student's edition with the teacher's solutions and their own student
line; and, without a kernel, the teacher's solution code on two hundred students' variants.
"""

from __future__ import annotations

import contextlib
import io
import json
import shutil
import warnings
from pathlib import Path

import grading_helpers
import nbformat
import pytest
from notebook_runs import run_every_cell

from quatlesson.course.editions import (
    declares_variants,
    exercise_cells,
    exercise_of,
    has_solution,
    solution_code,
    write_student_edition,
)
from quatlesson.exercises.variants import has_variants, variant_of
from quatlesson.exercises.variants.copying import judge_for_student
from quatlesson.exercises.variants.judging import SOLUTION_NAMES

ROOT = Path(__file__).resolve().parent.parent
NAME = "09_problem_set.ipynb"
TEACHERS = ROOT / "notebooks" / NAME
#: What the last cell of bob's run prints: each answer judged on bob's own variant.
JUDGED = (
    "import json\n"
    "from quatlesson.exercises.variants.copying import judge_for_student\n"
    "print(json.dumps({exercise: judge_for_student(exercise, given, student).correct\n"
    "                  for exercise, given in answers_given.items()}))"
)


def read(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def source(cell: dict) -> str:
    return "".join(cell["source"])


def shown(cell: dict) -> str:
    return "".join(
        "".join(output.get("data", {}).get("text/plain", "")) + "".join(output.get("text", ""))
        for output in cell.get("outputs", [])
    )


def numbers_shown(notebook: dict) -> dict[str, str]:
    """{exercise id: what the cell ``numbers = problem(id)`` (that line alone) printed}."""
    found = {}
    for cell in notebook["cells"]:
        text = source(cell).strip()
        if (
            cell["cell_type"] == "code"
            and text.startswith("numbers = problem(")
            and "\n" not in text
        ):
            found[text.split('"')[1]] = shown(cell)
    return found


def for_student(notebook: dict, student: str) -> dict:
    """The student's edition with its student line naming ``student``."""
    notebook = json.loads(json.dumps(notebook))
    first = next(cell for cell in notebook["cells"] if cell["cell_type"] == "code")
    assert "student = None" in source(first)
    first["source"] = source(first).replace("student = None", f"student = {student!r}", 1)
    first["source"] += "\nanswers_given = {}"
    return notebook


def run(notebook: dict, folder: Path) -> dict:
    node = nbformat.reads(json.dumps(notebook), as_version=4)
    run_every_cell(node, folder)
    return json.loads(nbformat.writes(node))


def errors(notebook: dict) -> dict[int, str]:
    return {
        index: output["ename"]
        for index, cell in enumerate(notebook["cells"])
        for output in cell.get("outputs", [])
        if output.get("output_type") == "error"
    }


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, dict]:
    """The student's edition of 09 run for alice (as handed out) and for bob (with the
    teacher's solutions put back in, each answer recorded)."""
    folder = tmp_path_factory.mktemp("problem-set")
    (folder / "notebooks").mkdir()
    shutil.copy(TEACHERS, folder / "notebooks" / NAME)
    write_student_edition(folder / "notebooks", folder / "student")
    students = read(folder / "student" / NAME)
    teachers = read(TEACHERS)
    solved = {exercise_of(source(cell)): source(cell) for cell in teachers["cells"]
              if cell["cell_type"] == "code" and has_solution(source(cell))}  # fmt: skip
    bob = for_student(students, "bob")
    for exercise, index in exercise_cells(bob).items():
        line = f'check("{exercise}", answer)'
        bob["cells"][index]["source"] = solved[exercise].replace(
            line, f'answers_given["{exercise}"] = answer\n{line}'
        )
    bob["cells"].append(nbformat.v4.new_code_cell(JUDGED))
    return {
        "folder": folder,
        "solved": solved,
        "students": students,
        "alice": run(for_student(students, "alice"), folder / "student"),
        "bob": run(bob, folder / "student"),
    }


def test_09_declares_variants_and_every_problem_has_them():
    teachers = read(TEACHERS)
    assert declares_variants(teachers)
    exercises = list(exercise_cells(teachers))
    assert len(exercises) == 14 and all(has_variants(exercise) for exercise in exercises)


def test_the_teachers_edition_prints_the_fixed_variant_above_each_answer():
    teachers = read(TEACHERS)
    shown_numbers = numbers_shown(teachers)
    assert list(shown_numbers) == list(exercise_cells(teachers))
    for exercise, text in shown_numbers.items():
        assert text.strip() == variant_of(exercise, None).text
    code = [cell for cell in teachers["cells"] if cell["cell_type"] == "code"]
    for above, cell in zip(code, code[1:]):
        if has_solution(source(cell)):
            assert source(above) == f'numbers = problem("{exercise_of(source(cell))}")'
            assert 'numbers["' in source(cell), f"{exercise_of(source(cell))} types its numbers"


def test_two_students_see_different_numbers_in_most_problems(runs):
    alice, bob = numbers_shown(runs["alice"]), numbers_shown(runs["bob"])
    assert len(alice) == len(bob) == 14
    for exercise in alice:
        assert alice[exercise].strip() == variant_of(exercise, "alice").text
        assert bob[exercise].strip() == variant_of(exercise, "bob").text
    assert sum(alice[exercise] != bob[exercise] for exercise in alice) >= 12


def test_alices_edition_runs_and_waits_for_her_answers(runs):
    assert errors(runs["alice"]) == {}
    for index in exercise_cells(runs["students"]).values():
        assert "Not answered yet" in shown(runs["alice"]["cells"][index])


def test_the_teachers_solutions_are_right_for_another_student(runs):
    assert errors(runs["bob"]) == {}
    judged = json.loads(shown(runs["bob"]["cells"][-1]))
    assert judged == dict.fromkeys(exercise_cells(runs["students"]), True)
    for index in exercise_cells(runs["students"]).values():
        assert "✓ Correct" in shown(runs["bob"]["cells"][index])


def teachers_solutions() -> dict[str, str]:
    """{exercise id: the code of the teacher's solution region} of notebook 09."""
    return {
        exercise_of(source(cell)): solution_code(source(cell))
        for cell in read(TEACHERS)["cells"]
        if cell["cell_type"] == "code" and has_solution(source(cell))
    }


@pytest.mark.parametrize("exercise", list(teachers_solutions()))
def test_the_teachers_solution_is_right_for_two_hundred_students(exercise):
    code = compile(teachers_solutions()[exercise], f"<09's solution of {exercise}>", "exec")
    for number in range(200):
        student = f"student {number}"
        names = {**SOLUTION_NAMES, "numbers": dict(variant_of(exercise, student).numbers)}
        with contextlib.redirect_stdout(io.StringIO()), warnings.catch_warnings():
            warnings.simplefilter("error")
            exec(code, names)  # noqa: S102 (the course's own notebook)
        verdict = judge_for_student(exercise, names["answer"], student)
        assert verdict.correct, f"{student}, {variant_of(exercise, student).text}: {verdict}"


def test_make_grade_gives_the_teachers_solutions_full_marks_for_each_student(runs):
    submissions = runs["folder"] / "submissions"
    submissions.mkdir()
    for student in ("ann", "bob"):
        notebook = for_student(runs["students"], student)
        for exercise, index in exercise_cells(notebook).items():
            notebook["cells"][index]["source"] = runs["solved"][exercise]
        grading_helpers.write(submissions / f"{student}.ipynb", notebook)
    rows, _, _ = grading_helpers.grade_with_make(submissions, runs["folder"] / "grades")
    exercises = list(exercise_cells(runs["students"]))
    for student in ("ann", "bob"):
        row = {
            column.rsplit("[", 1)[-1].rstrip("]"): mark for column, mark in rows[student].items()
        }
        assert {exercise: row[exercise] for exercise in exercises} == dict.fromkeys(exercises, "1")
        assert rows[student]["flags"] == "" and rows[student]["notes"] == ""
