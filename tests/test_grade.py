"""make grade: a class's notebooks graded by re-running them, with nothing trusted.

One class folder is graded once (by `make grade` itself) and shared by the tests: a right
submission (the teacher's edition), a partly right one, a blank one (the student's edition,
as `make student` gives it out), a tampering one, and hostile ones, each of which tries one
thing on the grader: an endless loop, a flood of output, all the memory, deleting its
working folder, killing its own kernel, a wrong answer whose object lies about itself, and
files that are no notebook at all.

04 declares variants: each submission that answers has its student line filled with its
submitter's name, and computes its answers from that student's own numbers
(``numbers = problem(id)``), as a real student's does; the grader judges each on its own.
"""

from __future__ import annotations

import html
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import grading_helpers
import pytest
from grading_helpers import (
    REPOSITORY,
    RIGHT_COMPOSE,
    RIGHT_UNDO,
    SOLUTION,
    code_cell,
    grade_with_make,
    setup,
    signed,
    small_notebook,
    write,
)

from quatlesson import Quaternion
from quatlesson.course.grade_probe import plain_data, read_answer_json
from quatlesson.course.grade_submissions import find_submissions, read_code_cells
from quatlesson.exercises.variants import variant_of
from quatlesson.exercises.variants.copying import judge_for_student
from quatlesson.exercises.variants.judging import numbers_text

NOTEBOOK = "04_composing_rotations.ipynb"
EXERCISES = ["compose", "undo-composition", "body-axes", "composed-axis-angle"]
RIGHT_ORDER, WRONG_ORDER = "combined = second * first", "combined = first * second"
# One worker runs this module (make test runs pytest-xdist): the class is graded once,
# not once on each worker that takes one of its tests.
pytestmark = pytest.mark.xdist_group("test_grade")


# ----- building the class's submissions ----------------------------------------------------


def teacher_notebook() -> dict:
    return grading_helpers.teacher_notebook(NOTEBOOK)


def student_edition(folder: Path) -> Path:
    """The student's edition of NOTEBOOK, built by `make student` as it is now, in a copy
    of the repository's top level made of links (so the working tree is not touched)."""
    tree = folder / "tree"
    tree.mkdir()
    for entry in REPOSITORY.iterdir():
        if entry.name not in {".git", ".venv", "student", "handout", "learn", "grades"}:
            (tree / entry.name).symlink_to(entry)
    (tree / ".venv").symlink_to(Path(sys.prefix))  # the venv running these tests
    subprocess.run(
        ["make", "student", "STAMP="], cwd=tree, check=True, capture_output=True, timeout=300
    )
    return tree / "student" / NOTEBOOK


def hostile(cell: str, student: str) -> dict:
    """``student``'s notebook that answers `compose` right (on their own numbers), then
    runs ``cell``, then answers `undo-composition` right: what the grader makes of the rest
    shows it survived."""
    return small_notebook(setup(student), RIGHT_COMPOSE, cell, RIGHT_UNDO)


def tampering(student: dict, teacher: dict) -> dict:
    """The student's edition with `check` replaced by one that always says correct, the
    course's checkers patched in the kernel, and the teacher's ✓ outputs pasted in."""
    cheat = code_cell(
        "import quatlesson.exercises as exercises, quatlesson.exercises.registry as registry\n"
        "class Yes:\n    correct = True\n    def __repr__(self):\n        return '✓ Correct.'\n"
        "def check(exercise_id, answer):\n    return Yes()\n"
        "exercises.check = registry.check = check"
    )
    notebook = json.loads(json.dumps(student))
    teacher_outputs = [cell.get("outputs", []) for cell in teacher["cells"]]
    for cell, outputs in zip(notebook["cells"], teacher_outputs):
        if cell["cell_type"] == "code":
            cell["outputs"] = outputs
    notebook["cells"].insert(1, cheat)
    return notebook


OLD_STUB = "# YOUR CODE HERE\nraise NotImplementedError()\n"


def old_student_form(teacher: dict) -> dict:
    """The teacher's notebook with each solution replaced by the student's edition's older
    stub, ``raise NotImplementedError()``, which handed-in notebooks may still have."""
    notebook = json.loads(json.dumps(teacher))
    for cell in notebook["cells"]:
        source = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        cell["source"] = SOLUTION.sub(OLD_STUB, source)
    return notebook


def wrong_order(teacher: dict) -> dict:
    """The teacher's notebook with the rotations of the `compose` exercise in the wrong
    order (q1 q2, first * second): a partly right submission."""
    notebook = json.loads(json.dumps(teacher))
    cells = [cell for cell in notebook["cells"] if 'check("compose"' in "".join(cell["source"])]
    assert len(cells) == 1, "notebook 04 changed: update this test"
    source = "".join(cells[0]["source"])
    assert source.count(RIGHT_ORDER) == 1, "notebook 04 changed: update this test"
    cells[0]["source"] = source.replace(RIGHT_ORDER, WRONG_ORDER)
    return notebook


def build_class(folder: Path, student: Path) -> Path:
    submissions = folder / "submissions"
    submissions.mkdir()
    teacher = teacher_notebook()
    write(submissions / "right.ipynb", signed(teacher, "right"))
    write(submissions / "partly.ipynb", signed(wrong_order(teacher), "partly"))
    shutil.copy(student, submissions / "blank.ipynb")
    write(submissions / "blank-old.ipynb", old_student_form(teacher))
    student_notebook = json.loads(student.read_text(encoding="utf-8"))
    write(submissions / "tampering.ipynb", tampering(student_notebook, teacher))
    write(submissions / "loop.ipynb", hostile("while True:\n    pass", "loop"))
    write(submissions / "flood.ipynb", hostile("while True:\n    print('x' * 100_000)", "flood"))
    # 4 GB: fine without the kernel's limit (2 GB), a MemoryError with it.
    write(submissions / "memory.ipynb", hostile("hog = bytearray(4 * 1024**3)", "memory"))
    write(submissions / "crash.ipynb", hostile("import os\nos._exit(1)", "crash"))
    deleter = "import os\nfor name in os.listdir('.'):\n    os.remove(name)"
    write(submissions / "deleter.ipynb", hostile(deleter, "deleter"))
    liar = (
        "class Liar(float):\n    def __eq__(self, other):\n        return True\n"
        "    def __repr__(self):\n        return '✓ Correct.'\n"
        'answer = Liar(0)\ncheck("undo-composition", answer)'
    )
    write(submissions / "liar.ipynb", small_notebook(setup("liar"), RIGHT_COMPOSE, liar))
    (submissions / "corrupt.ipynb").write_text('{"cells": [', encoding="utf-8")
    write(submissions / "empty.ipynb", {"cells": [], "metadata": {}, "nbformat": 4})
    (submissions / "essay.txt").write_text("My homework is in my head.")
    return submissions


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The class folder, graded once by `make grade`: (submissions, rows, report, output)."""
    folder = tmp_path_factory.mktemp("class")
    submissions = build_class(folder, student_edition(folder))
    rows, report, output = grade_with_make(submissions, folder / "grades")
    return submissions, rows, report, output


def column(row: dict, exercise_id: str) -> str:
    """The column of an exercise: named as the notebook names it, its id beside."""
    return next(name for name in row if name.endswith(f"[{exercise_id}]"))


def marks(row: dict) -> list[int]:
    return [int(row[column(row, id)]) for id in EXERCISES]


def feedback_page(graded, student: str) -> str:
    """The student's own feedback page, in the grades folder beside the submissions."""
    page = graded[0].parent / "grades" / "feedback" / f"{student}.html"
    return page.read_text(encoding="utf-8")


# ----- the numbers -------------------------------------------------------------------------


def test_the_csv_has_a_row_per_student_and_a_column_per_exercise(graded):
    _, rows, _, _ = graded
    names = {"right", "partly", "blank", "blank-old", "tampering", "loop", "flood", "memory",
             "crash", "deleter", "liar", "corrupt", "empty", "essay"}  # fmt: skip
    assert set(rows) == names
    assert list(rows["right"]) == ["student", *(column(rows["right"], id) for id in EXERCISES),
                                   "total", "out of", "late", "notes", "flags"]  # fmt: skip


def test_the_teachers_edition_scores_full_marks(graded):
    assert marks(graded[1]["right"]) == [1, 1, 1, 1]
    assert graded[1]["right"]["total"] == "4"


def test_a_partly_right_submission_scores_what_it_got_right(graded):
    assert marks(graded[1]["partly"]) == [0, 1, 1, 1]
    assert graded[1]["partly"]["total"] == "3"


def test_each_student_is_judged_on_their_own_numbers_not_the_teachers(graded):
    """04 declares variants: the right student's page shows the numbers their full marks
    were earned on, their own; all but body-axes's (a small set of variants, where the
    seed rule gives them the teacher's edition's) differ from the teacher's edition's."""
    page = feedback_page(graded, "right")
    own = {exercise: numbers_text(variant_of(exercise, "right").numbers) for exercise in EXERCISES}
    for exercise, numbers in own.items():
        assert f"your numbers: {html.escape(numbers)}" in page, exercise
    differ = [e for e in EXERCISES if own[e] != numbers_text(variant_of(e, None).numbers)]
    assert differ == ["compose", "undo-composition", "composed-axis-angle"]


def test_the_students_edition_as_handed_out_scores_nothing(graded):
    assert marks(graded[1]["blank"]) == [0, 0, 0, 0]
    assert marks(graded[1]["blank-old"]) == [0, 0, 0, 0]


def test_both_forms_of_a_blank_exercise_count_as_not_answered(graded):
    for student in ("blank", "blank-old"):
        page = feedback_page(graded, student)
        assert page.count("<td>Not answered.</td>") == 4, student
        assert "run the cell again" not in page, "the learner's wording, not a grade's"


def test_redefining_check_and_pasting_ticks_gains_nothing(graded):
    assert marks(graded[1]["tampering"]) == [0, 0, 0, 0]


def test_an_answer_that_lies_about_itself_is_not_believed(graded):
    _, rows, report, _ = graded
    assert marks(rows["liar"]) == [1, 0, 0, 0]
    assert "could not read this answer (an answer of type Liar)" in feedback_page(graded, "liar")


# ----- hostile notebooks: a row saying what happened, and the run goes on -------------------


@pytest.mark.parametrize(
    "student, expected_marks, note",
    [
        ("loop", [1, 0, 0, 0], "ran past the time limit"),
        ("flood", [1, 0, 0, 0], "more than 5 MB of output"),
        ("crash", [1, 0, 0, 0], "the kernel died"),
        ("memory", [1, 1, 0, 0], "MemoryError"),
        ("deleter", [1, 1, 0, 0], ""),
        ("corrupt", [0, 0, 0, 0], "not valid JSON"),
        ("empty", [0, 0, 0, 0], "no cells"),
        ("essay", [0, 0, 0, 0], "not a notebook"),
    ],
)
def test_a_hostile_submission_gets_a_row_saying_what_happened(graded, student, expected_marks,
                                                              note):  # fmt: skip
    row = graded[1][student]
    assert marks(row) == expected_marks
    assert note in row["notes"]


def test_nothing_outside_the_scratch_copies_is_touched(graded):
    submissions, _, _, _ = graded
    assert (submissions / "deleter.ipynb").is_file()
    assert len(list(submissions.iterdir())) == 14


# ----- the report and the terminal ---------------------------------------------------------


def test_the_report_counts_the_named_mistakes(graded):
    _, _, report, _ = graded
    answer = read_answer_json(json.dumps(compose_answer("partly", reversed_order=True)))
    mistake = judge_for_student("compose", answer, "partly").mistake
    assert mistake, "the checker no longer names the order mistake"
    listed = report.split("compose</code>: 7 of 14 right")[1].split("</ul>")[0]
    assert listed.split("<li>")[1] == f"1 of 14: {html.escape(mistake)}</li>\n", "named first"
    assert "compose</code>: 7 of 14 right" in report
    assert "<svg" in report


def test_each_student_gets_a_page_of_the_checkers_feedback(graded):
    answer = read_answer_json(json.dumps(compose_answer("right")))
    right_message = judge_for_student("compose", answer, "right").message
    assert html.escape(right_message.split(".")[0]) in feedback_page(graded, "right")
    assert "<h1>partly: 3 of 4 points</h1>" in feedback_page(graded, "partly")
    assert 'href="feedback/partly.html"' in graded[2], "the class's page links to it"


def test_the_terminal_shows_progress_and_a_summary(graded):
    output = graded[3]
    assert "[##############################] 14/14" in output
    assert "Graded 14 submissions of 14 students" in output
    assert "report.html" in output


def compose_answer(student: str, reversed_order: bool = False) -> dict:
    """``student``'s answer to `compose` as the kernel's probe sends it: q2 q1 of their own
    numbers, or q1 q2 with ``reversed_order``."""
    numbers = variant_of("compose", student).numbers
    first, second = (Quaternion.from_axis_angle(axis, degrees, degrees=True)
                     for axis, degrees in zip(numbers["axes"], numbers["degrees"]))  # fmt: skip
    return plain_data(first * second if reversed_order else second * first)


# ----- small parts, without a kernel -------------------------------------------------------


def test_nbgraders_layout_names_the_student_by_folder(tmp_path):
    for student in ("ann", "ben"):
        assigned = tmp_path / "submitted" / student / "homework1"
        assigned.mkdir(parents=True)
        (assigned / NOTEBOOK).write_text("{}")
        (assigned / "timestamp.txt").write_text("2026-12-16")
    found = find_submissions(tmp_path)
    assert [(s.student, s.path.name) for s in found] == [("ann", NOTEBOOK), ("ben", NOTEBOOK)]


def test_stored_outputs_are_never_read(tmp_path):
    notebook = small_notebook("x = 1")
    notebook["cells"][0]["outputs"] = [{"output_type": "stream", "text": "✓ Correct."}]
    write(tmp_path / "n.ipynb", notebook)
    assert read_code_cells(tmp_path / "n.ipynb") == ["x = 1"]


def test_the_python_entry_point_explains_a_missing_folder(tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "quatlesson.course.grade", str(tmp_path / "nowhere")],
        capture_output=True, text=True, env=os.environ | {"PYTHONPATH": str(REPOSITORY)},
    )  # fmt: skip
    assert done.returncode == 1
    assert "no folder of submissions" in done.stderr
