"""Notebooks 01-05 and 07 with variants (issue 24), without a kernel: each exercise
that has a generator prints its numbers in the cell above its answer cell (``numbers =
problem(id)``), the teacher's edition stores the fixed variant there, the student's edition
gets the student line and shows two students different numbers in most exercises, and the
teacher's solution code, which computes from ``numbers``, is right for any student's.

The notebooks' own runs are nbval's; here the first code cell of each notebook (its
imports) and each solution region run in-process, as the grader's kernel would run them.
"""

from __future__ import annotations

import contextlib
import io
import json
import shutil
import warnings
from pathlib import Path

import pytest

from quatlesson.course.editions import (
    STUDENT_LINES,
    declares_variants,
    exercise_cells,
    exercise_of,
    has_solution,
    solution_code,
    write_student_edition,
)
from quatlesson.exercises import practice_variants
from quatlesson.exercises.variants import has_variants, variant_of
from quatlesson.exercises.variants.copying import judge_for_student
from quatlesson.exercises.variants.lessons import LESSON_IDS

ROOT = Path(__file__).resolve().parent.parent
LESSONS = [
    "01_complex_numbers.ipynb",
    "02_ijk_rules.ipynb",
    "03_rotating_a_point.ipynb",
    "04_composing_rotations.ipynb",
    "05_sample_question.ipynb",
    "07_the_alternatives.ipynb",
]
ROTATING = "03_rotating_a_point.ipynb"


def read(name: str) -> dict:
    return json.loads((ROOT / "notebooks" / name).read_text(encoding="utf-8"))


def source(cell: dict) -> str:
    return "".join(cell["source"])


def shown(cell: dict) -> str:
    return "".join("".join(output.get("text", "")) for output in cell.get("outputs", []))


def code_cells(notebook: dict) -> list[dict]:
    return [cell for cell in notebook["cells"] if cell["cell_type"] == "code"]


def test_the_lessons_declare_variants_and_pose_every_generated_exercise():
    posed = []
    for name in LESSONS:
        notebook = read(name)
        assert declares_variants(notebook), name
        exercises = [exercise for exercise in exercise_cells(notebook) if has_variants(exercise)]
        posed += exercises
        code = code_cells(notebook)
        for above, cell in zip(code, code[1:]):
            exercise = exercise_of(source(cell))
            if has_solution(source(cell)) and has_variants(exercise):
                assert source(above) == f'numbers = problem("{exercise}")', exercise
                assert shown(above).strip() == variant_of(exercise, None).text
                assert 'numbers["' in solution_code(source(cell)), f"{exercise} types its numbers"
    assert sorted(posed) == sorted(LESSON_IDS)


def test_the_students_edition_has_the_student_line(tmp_path):
    (tmp_path / "notebooks").mkdir()
    for name in LESSONS:
        shutil.copy(ROOT / "notebooks" / name, tmp_path / "notebooks" / name)
    write_student_edition(tmp_path / "notebooks", tmp_path / "student")
    for name in LESSONS:
        students = json.loads((tmp_path / "student" / name).read_text(encoding="utf-8"))
        first = source(code_cells(students)[0])
        assert first.endswith("\n".join(STUDENT_LINES)), name
        assert "use_student" in first and "problem" in first


def printed_numbers(student: str) -> dict[str, str]:
    """What each ``numbers = problem(id)`` cell prints once ``use_student(student)`` ran."""
    practice_variants.forget()
    practice_variants.use_student(student)
    printed = {}
    for exercise in LESSON_IDS:
        with contextlib.redirect_stdout(io.StringIO()) as out:
            practice_variants.problem(exercise)
        printed[exercise] = out.getvalue()
    practice_variants.forget()
    return printed


def test_two_students_see_different_numbers_in_most_exercises():
    alice, bob = printed_numbers("alice"), printed_numbers("bob")
    for exercise in LESSON_IDS:
        assert alice[exercise].strip() == variant_of(exercise, "alice").text
    differ = [exercise for exercise in LESSON_IDS if alice[exercise] != bob[exercise]]
    assert len(differ) >= 16, differ


def teachers_solutions() -> list[tuple[str, str, str]]:
    """(notebook, exercise, solution code) of each generated exercise of the lessons."""
    found = []
    for name in LESSONS:
        for cell in code_cells(read(name)):
            exercise = exercise_of(source(cell))
            if has_solution(source(cell)) and has_variants(exercise):
                found.append((name, exercise, solution_code(source(cell))))
    return found


def run_solution(name: str, code: str, numbers: dict) -> object:
    """The ``answer`` that a solution region of notebook ``name`` computes from
    ``numbers``, after the notebook's first code cell (its imports)."""
    imports = source(code_cells(read(name))[0]).replace("%matplotlib inline", "")
    names = {"numbers": dict(numbers)}
    with contextlib.redirect_stdout(io.StringIO()), warnings.catch_warnings():
        warnings.simplefilter("error")
        exec(imports, names)  # noqa: S102 (the course's own notebook)
        exec(code, names)  # noqa: S102
    return names["answer"]


@pytest.mark.parametrize(("name", "exercise", "code"), teachers_solutions())
def test_the_teachers_solution_is_right_for_a_hundred_students(name, exercise, code):
    for number in range(100):
        student = f"student {number}"
        answer = run_solution(name, code, variant_of(exercise, student).numbers)
        verdict = judge_for_student(exercise, answer, student)
        assert verdict.correct, f"{student}, {variant_of(exercise, student).text}: {verdict}"


def test_make_grade_gives_full_marks_on_03_and_flags_a_copy(tmp_path):
    """One `make grade` run (two kernels): bob hands in the student's edition of 03 with
    the teacher's solutions, which compute from his numbers; carol hands in bob's notebook
    as it is (its student line says bob), judged on her own numbers."""
    import grading_helpers

    (tmp_path / "notebooks").mkdir()
    shutil.copy(ROOT / "notebooks" / ROTATING, tmp_path / "notebooks" / ROTATING)
    write_student_edition(tmp_path / "notebooks", tmp_path / "student")
    bobs = json.loads((tmp_path / "student" / ROTATING).read_text(encoding="utf-8"))
    first = code_cells(bobs)[0]
    first["source"] = source(first).replace("student = None", 'student = "bob"', 1)
    solved = dict((exercise, code) for _, exercise, code in teachers_solutions())
    for exercise, index in exercise_cells(bobs).items():
        cell = bobs["cells"][index]
        cell["source"] = source(cell).replace("answer = ...", solved[exercise], 1)
    (tmp_path / "submissions").mkdir()
    for student in ("bob", "carol"):
        grading_helpers.write(tmp_path / "submissions" / f"{student}.ipynb", bobs)
    rows, _, _ = grading_helpers.grade_with_make(tmp_path / "submissions", tmp_path / "grades")
    assert (rows["bob"]["total"], rows["bob"]["out of"], rows["bob"]["flags"]) == ("5", "5", "")
    assert int(rows["carol"]["total"]) <= 1
    assert "student line says 'bob', not carol" in rows["carol"]["flags"]
