"""Building submissions and grading a folder of them with `make grade`: the helpers that
tests/test_grade.py, tests/test_grade_sandbox.py, tests/test_grade_inputs.py and
tests/test_grade_teachers_week.py share."""

from __future__ import annotations

import csv
import json
import re
import shutil
import subprocess
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
# Short, so an endless loop does not hold the tests up.
GRADE_ARGS = "--cell-seconds=10 --notebook-seconds=60 --output-mb=5"
# Where bubblewrap is missing, make grade refuses (tests/test_grade_sandbox.py checks that,
# and its sandbox tests are skipped): the grading itself is then tested without the sandbox.
if shutil.which("bwrap") is None:
    GRADE_ARGS += " --unsafe-no-sandbox"
#: A solution of the teacher's edition, between its markers.
SOLUTION = re.compile(r"### BEGIN SOLUTION\n.*?### END SOLUTION\n", re.DOTALL)


def teacher_notebook(name: str) -> dict:
    return json.loads((REPOSITORY / "notebooks" / name).read_text(encoding="utf-8"))


def signed(notebook: dict, student: str) -> dict:
    """``notebook`` as ``student`` hands it in: the line ``student = "..."`` of the student's
    edition set, so a notebook with variants computes that student's own numbers."""
    signed_copy = json.loads(json.dumps(notebook))
    first = next(cell for cell in signed_copy["cells"] if cell["cell_type"] == "code")
    source = "".join(first["source"]) if isinstance(first["source"], list) else first["source"]
    first["source"] = (
        source + f"\nstudent = {student!r}\n"
        "from quatlesson.exercises import use_student\nuse_student(student)"
    )
    return signed_copy


def setup(student: str) -> str:
    """The first cell of a small submission to 04 (which declares variants) by ``student``:
    the imports and the student line of the student's edition, filled in as a student
    does, so ``problem(id)`` gives that student's own numbers."""
    return (
        "from quatlesson import Quaternion\n"
        "from quatlesson.exercises import check, use_student\n"
        "from quatlesson.exercises.practice_variants import problem\n"
        f"student = {student!r}\nuse_student(student)"
    )


def _two_turns(exercise_id: str) -> str:
    """A student's code for the two turns of ``exercise_id``'s numbers, q1 and q2."""
    return (
        f'numbers = problem("{exercise_id}")\n'
        '(axis_1, axis_2), (degrees_1, degrees_2) = numbers["axes"], numbers["degrees"]\n'
        "first = Quaternion.from_axis_angle(axis_1, degrees_1, degrees=True)\n"
        "second = Quaternion.from_axis_angle(axis_2, degrees_2, degrees=True)\n"
    )


#: 04's `compose` answered from the student's own numbers: right (q2 q1), and in the
#: reversed order (q1 q2); `undo-composition` answered right, (q2 q1)* = q1* q2*.
RIGHT_COMPOSE = _two_turns("compose") + 'answer = second * first\ncheck("compose", answer)'
WRONG_COMPOSE = _two_turns("compose") + 'answer = first * second\ncheck("compose", answer)'
RIGHT_UNDO = (
    _two_turns("undo-composition")
    + 'answer = first.conjugate() * second.conjugate()\ncheck("undo-composition", answer)'
)


def code_cell(source: str) -> dict:
    return {"cell_type": "code", "metadata": {}, "execution_count": None, "outputs": [],
            "source": source}  # fmt: skip


def small_notebook(*sources: str) -> dict:
    return {
        "cells": [code_cell(source) for source in sources],
        "metadata": {},
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def write(path: Path, notebook: dict) -> None:
    path.write_text(json.dumps(notebook, indent=1), encoding="utf-8")


def grade_with_make(submissions: Path, grades: Path) -> tuple[dict, str, str]:
    """Grade ``submissions`` into ``grades`` with `make grade`: (the rows of grades.csv by
    student, report.html, what the command printed)."""
    done = subprocess.run(
        ["make", "-C", str(REPOSITORY), "grade", f"SUBMISSIONS={submissions}",
         f"GRADES={grades}", f"GRADE_ARGS={GRADE_ARGS}", "STAMP="],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-3000:]
    rows = read_sheet(grades / "grades.csv", by_id=False)
    report = (grades / "report.html").read_text(encoding="utf-8")
    return rows, report, done.stdout + done.stderr


def read_sheet(path: Path, by_id: bool = True) -> dict[str, dict[str, str]]:
    """The rows of a grades.csv by student; with ``by_id``, each exercise's column is
    named by its id alone (the sheet names it as the notebook does, "Problem 1 · ... [id]")."""
    with path.open(encoding="utf-8") as file:
        rows = {row["student"]: row for row in csv.DictReader(file)}
    if not by_id:
        return rows
    return {student: {_exercise_id(name): value for name, value in row.items()}
            for student, row in rows.items()}  # fmt: skip


def _exercise_id(column: str) -> str:
    found = re.search(r"\[([\w.-]+)\]$", column)
    return found.group(1) if found else column
