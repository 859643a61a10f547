"""How long ``make grade`` takes for a class: 60 submissions of one notebook.

Makes 60 copies of a teacher's notebook with varied answers (each exercise, at random but
seeded: the solution kept, left blank as ``answer = ...``, or a wrong number), grades
them as ``make grade`` does (each in a fresh kernel, ``--jobs`` at a time) and prints the
wall-clock time, per submission and in all, and the class's average.

Each submission runs in the sandbox, as ``make grade`` runs it (``--unsafe-no-sandbox``:
without it, to see what the sandbox costs).

Usage: python benchmarks/bench_grade.py [NOTEBOOK] [--students 60] [--jobs 2]
(NOTEBOOK defaults to notebooks/09_problem_set.ipynb, the homework notebook.)
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
import tempfile
import time
from pathlib import Path

from quatlesson.course.grade import grade_all
from quatlesson.course.grade_kernel import Limits
from quatlesson.course.grade_report import by_student, total
from quatlesson.course.grade_submissions import REPOSITORY_NOTEBOOKS, find_submissions
from quatlesson.course.grade_submissions import teacher_exercises as expected_exercises

# The tests' helper that signs a notebook with its student's name (the repository's root
# is not on the path of a script run from benchmarks/).
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.grading_helpers import signed  # noqa: E402

SOLUTION = re.compile(r"### BEGIN SOLUTION\n.*?### END SOLUTION\n", re.DOTALL)


def varied_copy(teacher: dict, chance: random.Random) -> dict:
    """A copy of the teacher's notebook where each solution is kept, blanked or wrong."""
    notebook = json.loads(json.dumps(teacher))
    for cell in notebook["cells"]:
        source = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        if cell["cell_type"] != "code" or "### BEGIN SOLUTION" not in source:
            continue
        choice = chance.choices(["right", "blank", "wrong"], weights=[6, 2, 2])[0]
        replacement = {"blank": "answer = ...\n", "wrong": "answer = 0\n"}.get(choice)
        if replacement:
            cell["source"] = SOLUTION.sub(replacement, source)
        cell["outputs"] = []
    return notebook


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "notebook", nargs="?", default=REPOSITORY_NOTEBOOKS / "09_problem_set.ipynb"
    )
    parser.add_argument("--students", type=int, default=60)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--unsafe-no-sandbox", action="store_true")
    options = parser.parse_args()
    teacher = json.loads(Path(options.notebook).read_text(encoding="utf-8"))
    chance = random.Random(2026)
    with tempfile.TemporaryDirectory() as folder:
        for number in range(options.students):
            path = Path(folder) / f"student{number:02d}.ipynb"
            # Signed by its student: a notebook with variants computes their own numbers.
            copy = signed(varied_copy(teacher, chance), path.stem)
            path.write_text(json.dumps(copy), encoding="utf-8")
        expected = expected_exercises(REPOSITORY_NOTEBOOKS)
        started = time.perf_counter()
        sandboxed = not options.unsafe_no_sandbox
        graded = grade_all(
            find_submissions(Path(folder)), expected, Limits(), options.jobs, sandboxed=sandboxed
        )
        seconds = time.perf_counter() - started
    students = by_student(graded, expected)
    average = sum(map(total, students.values())) / len(students)
    problems = sum(bool(student.notes) for student in students.values())
    print(
        f"{Path(options.notebook).name}: {options.students} submissions graded in {seconds:.0f} s "
        f"with {options.jobs} kernels at a time ({seconds / options.students:.1f} s each), "
        f"{'each in the sandbox' if sandboxed else 'WITHOUT the sandbox'}; "
        f"average {average:.1f} exercises right; {problems} with notes"
    )


if __name__ == "__main__":
    main()
