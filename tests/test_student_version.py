"""The student's edition: solutions become `answer = ...`, nothing else changes, and the
student's notebooks run to the end with every exercise "not answered yet". Also checks every
notebook of the course. (The learner's edition: tests/test_editions.py.)"""

from __future__ import annotations

import copy
import json
import subprocess
import sys
from pathlib import Path

import pytest
from notebook_runs import (
    CORRECT,
    NOT_ANSWERED,
    NOTEBOOKS,
    ROOT,
    START_HERE,
    errors_by_cell,
    run_notebook,
    shown_text,
    tagged,
)

from quatlesson.course.editions import (
    SolutionMarkerError,
    exercise_cells,
    has_solution,
    make_edition_notebook,
    remove_solutions,
    solution_cells,
    write_student_edition,
)
from quatlesson.course.editions import edition_text as _edition_text
from quatlesson.student_version import make_student_notebook

SAMPLE = ROOT / "tests" / "data" / "sample_exercises.ipynb"
STUB = "# YOUR CODE HERE: replace ... by your answer\nanswer = ...\n"
EDITIONS = [sys.executable, "-m", "quatlesson.course.editions", "student"]


def student_version_text(text: str) -> str:
    return _edition_text(text)[0]


# ----- one cell ----------------------------------------------------------------------------


def test_a_solution_region_becomes_the_stub_and_the_rest_of_the_cell_stays():
    code = 'x = 1\n### BEGIN SOLUTION\nanswer = x + 1\n### END SOLUTION\ncheck("a", answer)\n'
    assert remove_solutions(code) == "x = 1\n" + STUB + 'check("a", answer)\n'


def test_the_stub_keeps_the_indentation_of_the_region():
    code = (
        "def f(x):\n    if x:\n        ### BEGIN SOLUTION\n        return 2\n"
        "        ### END SOLUTION\n    return 0"
    )
    assert remove_solutions(code) == (
        "def f(x):\n    if x:\n        # YOUR CODE HERE: replace ... by your answer\n"
        "        answer = ...\n    return 0"
    )


def test_several_regions_in_one_cell_and_a_cell_that_ends_with_the_marker():
    code = (
        "### BEGIN SOLUTION\na = 1\n### END SOLUTION\nb = 2\n"
        "### BEGIN SOLUTION\nc = 3\n### END SOLUTION"
    )
    assert remove_solutions(code) == STUB + "b = 2\n" + STUB.rstrip("\n")


def test_code_without_markers_is_unchanged_and_a_marker_inside_a_string_is_not_one():
    code = 'print("### BEGIN SOLUTION")\nx = 1  # BEGIN SOLUTION is not alone on its line\n'
    assert not has_solution(code)
    assert remove_solutions(code) == code


@pytest.mark.parametrize(
    "code, problem",
    [
        ("### BEGIN SOLUTION\nx = 1\n", "line 1 is never closed"),
        ("x = 1\n### END SOLUTION\n", "line 2 has no ### BEGIN SOLUTION"),
        (
            "### BEGIN SOLUTION\n### BEGIN SOLUTION\nx\n### END SOLUTION\n### END SOLUTION\n",
            "line 2 is inside the solution opened at line 1",
        ),
    ],
)
def test_markers_that_do_not_pair_up_are_a_clear_error(code, problem):
    with pytest.raises(SolutionMarkerError, match=problem):
        remove_solutions(code)


def test_a_marker_error_names_the_notebook_the_cell_and_its_first_line():
    notebook = {
        "cells": [
            {"cell_type": "markdown", "metadata": {}, "source": "# Title"},
            {
                "cell_type": "code",
                "metadata": {},
                "outputs": [],
                "execution_count": 1,
                "source": "answer = 1\n### END SOLUTION\n",
            },
        ]
    }
    with pytest.raises(SolutionMarkerError) as caught:
        make_edition_notebook(notebook, "notebooks/03_x.ipynb")
    message = str(caught.value)
    assert "notebooks/03_x.ipynb" in message and "cell 1" in message
    assert "'answer = 1'" in message and "no ### BEGIN SOLUTION" in message


# ----- one notebook ------------------------------------------------------------------------


def sample_notebook() -> dict:
    return json.loads(SAMPLE.read_text(encoding="utf-8"))


def test_only_the_solution_cells_change_and_they_lose_their_outputs():
    original = sample_notebook()
    student = copy.deepcopy(original)
    make_edition_notebook(student)
    changed = [n for n, (a, b) in enumerate(zip(original["cells"], student["cells"])) if a != b]
    assert changed == solution_cells(original) == [3, 7, 11]
    for index in changed:
        cell = student["cells"][index]
        assert cell["outputs"] == [] and cell["execution_count"] is None
        assert "answer = ...\n" in cell["source"] and "SOLUTION" not in cell["source"]
        assert cell["metadata"] == original["cells"][index]["metadata"]
    assert student["metadata"] == original["metadata"]


def test_markdown_that_shows_the_markers_is_left_alone():
    student = sample_notebook()
    make_edition_notebook(student)
    assert "### BEGIN SOLUTION" in student["cells"][-1]["source"]


def test_the_file_is_rewritten_in_its_own_layout():
    text = SAMPLE.read_text(encoding="utf-8")
    # Unchanged cells come back byte for byte: the JSON layout of the file is kept.
    assert json.dumps(json.loads(text), indent=1, ensure_ascii=False) + "\n" == text
    student = student_version_text(text)
    assert student != text and student_version_text(student) == student
    # and what changed is the solution cells and nothing else:
    expected = json.loads(text)
    for index in solution_cells(expected):
        expected["cells"][index] = json.loads(student)["cells"][index]
    assert json.dumps(expected, indent=1, ensure_ascii=False) + "\n" == student


def test_a_list_of_lines_source_stays_a_list_of_lines():
    cell = {
        "cell_type": "code",
        "metadata": {},
        "outputs": [],
        "execution_count": None,
        "source": ["### BEGIN SOLUTION\n", "x = 1\n", "### END SOLUTION\n", 'check("a", x)'],
    }
    student = {"cells": [cell]}
    make_edition_notebook(student)
    assert student["cells"][0]["source"] == [
        "# YOUR CODE HERE: replace ... by your answer\n",
        "answer = ...\n",
        'check("a", x)',
    ]


# ----- a folder, from the command line ---------------------------------------------------


def test_the_command_writes_a_folder_of_its_own_and_twice_gives_the_same_files(tmp_path):
    source = tmp_path / "notebooks"
    source.mkdir()
    (source / "sample.ipynb").write_bytes(SAMPLE.read_bytes())
    plain = '{\n "cells": [],\n "metadata": {},\n "nbformat": 4,\n "nbformat_minor": 5\n}\n'
    (source / "plain.ipynb").write_text(plain, encoding="utf-8")
    command = [*EDITIONS, str(source), str(tmp_path / "s")]
    first = subprocess.run(command, capture_output=True, text=True, check=True)
    assert f"{tmp_path / 's'}: the student's edition, 2 notebooks" in first.stdout
    files = {path.name: path.read_bytes() for path in (tmp_path / "s").glob("*.ipynb")}
    assert sorted(files) == ["plain.ipynb", "sample.ipynb"]
    assert files["plain.ipynb"] == plain.encode()
    subprocess.run(command, capture_output=True, text=True, check=True)
    assert {path.name: path.read_bytes() for path in (tmp_path / "s").glob("*.ipynb")} == files
    assert (source / "sample.ipynb").read_bytes() == SAMPLE.read_bytes()


def test_the_command_refuses_to_write_over_the_solutions(tmp_path):
    with pytest.raises(ValueError, match="folder of its own"):
        write_student_edition(tmp_path, tmp_path)


def test_a_broken_notebook_is_a_clear_error_and_nothing_is_written(tmp_path):
    source = tmp_path / "notebooks"
    source.mkdir()
    (source / "a.ipynb").write_bytes(SAMPLE.read_bytes())
    broken = sample_notebook()
    broken["cells"][3]["source"] = "answer = 1\n### BEGIN SOLUTION\n"
    (source / "b.ipynb").write_text(json.dumps(broken), encoding="utf-8")
    command = [*EDITIONS, str(source), str(tmp_path / "s")]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    assert result.returncode == 1
    assert "b.ipynb: cell 3 (first line 'answer = 1')" in result.stderr
    assert "never closed" in result.stderr
    assert not (tmp_path / "s").exists()


# ----- the student's edition's own files; the old command ----------------------------------


def test_the_solutions_are_taken_out_by_exercise_and_the_edition_names_its_exercises(tmp_path):
    notebook = sample_notebook()
    solutions = make_edition_notebook(notebook)
    assert solutions == {
        "rotate-2d": "answer = (1 + 2j) * 1j",
        "rotate-point": "    answer = (q * p * q.conjugate()).vector",
        "sample-question": "axis = (0, 1, 0)\nanswer = (axis, angle)",
    }
    assert exercise_cells(notebook) == {"rotate-2d": 3, "rotate-point": 7, "sample-question": 11}
    source = tmp_path / "notebooks"
    source.mkdir()
    (source / "sample.ipynb").write_bytes(SAMPLE.read_bytes())
    write_student_edition(source, tmp_path / "s")
    marker = json.loads((tmp_path / "s" / ".quatlesson" / "edition.json").read_text())
    assert marker == {
        "edition": "student",
        "exercises": {"sample": ["rotate-2d", "rotate-point", "sample-question"]},
    }
    # the student's edition has no solutions, anywhere in its folder
    assert [path.name for path in (tmp_path / "s").rglob("*")] == [
        "sample.ipynb",
        ".quatlesson",
        "edition.json",
    ] or sorted(path.name for path in (tmp_path / "s").rglob("*")) == [
        ".quatlesson",
        "edition.json",
        "sample.ipynb",
    ]


def test_a_solution_cell_without_a_check_call_is_a_clear_error():
    notebook = {
        "cells": [
            {
                "cell_type": "code",
                "metadata": {},
                "outputs": [],
                "execution_count": 1,
                "source": "### BEGIN SOLUTION\nanswer = 1\n### END SOLUTION\nprint(answer)",
            }
        ]
    }
    with pytest.raises(SolutionMarkerError, match=r"cell 0 .*no check\(\"exercise-id\", answer\)"):
        make_edition_notebook(notebook, "03_x.ipynb")


def test_the_outputs_of_a_progress_cell_are_cleared_the_teachers_copy_shows_all_done():
    cell = {
        "cell_type": "code",
        "metadata": {},
        "execution_count": 9,
        "outputs": [{"output_type": "stream", "name": "stdout", "text": "5 of 5 done"}],
        "source": 'progress("03_rotating_a_point")',
    }
    notebook = {"cells": [cell]}
    assert make_edition_notebook(notebook) == {}
    assert notebook["cells"][0]["outputs"] == [] and cell["execution_count"] is None


def test_the_old_command_and_names_still_work(tmp_path):
    source = tmp_path / "notebooks"
    source.mkdir()
    (source / "sample.ipynb").write_bytes(SAMPLE.read_bytes())
    command = [sys.executable, "-m", "quatlesson.student_version", str(source), str(tmp_path / "s")]
    subprocess.run(command, capture_output=True, text=True, check=True)
    made = json.loads((tmp_path / "s" / "sample.ipynb").read_text(encoding="utf-8"))
    assert made == make_student_notebook(sample_notebook())


# ----- running the notebooks -------------------------------------------------------------


def check_cells(notebook: dict) -> list[int]:
    return [
        index
        for index, cell in enumerate(notebook["cells"])
        if cell["cell_type"] == "code" and "check(" in "".join(cell["source"])
    ]


def shows_correct(cell: dict) -> bool:
    return CORRECT in shown_text(cell)


def assert_runs_with_every_exercise_not_answered(ran: dict, name: str) -> None:
    """No error (outside raises-exception cells), and each exercise says not answered yet."""
    assert errors_by_cell(ran) == {}, (
        f"{name}: this edition must run to the end without an error (a later cell must not "
        f"use what an exercise defines): {errors_by_cell(ran)}"
    )
    silent = [
        exercise
        for exercise, index in exercise_cells(ran).items()
        if NOT_ANSWERED not in shown_text(ran["cells"][index])
    ]
    assert not silent, f"{name}: these exercises do not say {NOT_ANSWERED!r}: {silent}"


def student_edition_of(path: Path, folder: Path) -> tuple[dict, Path]:
    """The student's edition of one notebook, written with its marker into ``folder``."""
    source = folder / "source"
    source.mkdir()
    (source / path.name).write_bytes(path.read_bytes())
    [written] = write_student_edition(source, folder / "student")
    return json.loads(written.read_text(encoding="utf-8")), written.parent


def test_the_sample_teachers_edition_passes_every_checker(tmp_path):
    ran = run_notebook(sample_notebook(), tmp_path)  # its kernel works outside the repository
    assert errors_by_cell(ran) == {}
    assert all(shows_correct(ran["cells"][n]) for n in check_cells(ran))
    assert len(check_cells(ran)) == 3


def test_the_sample_students_edition_runs_to_the_end_not_answered(tmp_path):
    student, folder = student_edition_of(SAMPLE, tmp_path)
    ran = run_notebook(student, folder)
    assert_runs_with_every_exercise_not_answered(ran, SAMPLE.name)
    assert len(exercise_cells(ran)) == 3


def test_the_course_starts_with_notebook_00():
    assert START_HERE.exists(), f"{START_HERE.relative_to(ROOT)} is missing"


# A cell that shows the checker's "✗ Not yet" (or "… Not answered yet") on purpose, to show
# what feedback looks like, carries this tag; every other cell that calls check( must be
# stored showing "✓ Correct".
NOT_YET_TAG = "shows-not-yet"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_every_checker_cell_of_a_notebook_is_stored_showing_correct(path):
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    on_show = [n for n in check_cells({"cells": cells}) if tagged(cells[n], NOT_YET_TAG)]
    not_correct = [
        n for n in check_cells({"cells": cells}) if n not in on_show and not shows_correct(cells[n])
    ]
    assert not not_correct, (
        f"{path.name}: cells {not_correct} call check( but are not stored showing ✓ Correct "
        f"(tag a cell {NOT_YET_TAG!r} if it shows ✗ Not yet on purpose)"
    )
    shows_not_yet = [
        "✗ Not yet" in shown_text(cells[n]) or NOT_ANSWERED in shown_text(cells[n]) for n in on_show
    ]
    assert all(shows_not_yet), (
        f"{path.name}: a cell tagged {NOT_YET_TAG!r} must show ✗ Not yet or {NOT_ANSWERED}"
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_the_students_edition_of_a_notebook_runs_to_the_end_not_answered(path, tmp_path):
    notebook = json.loads(path.read_text(encoding="utf-8"))
    student, folder = student_edition_of(path, tmp_path)
    changed = [n for n, (a, b) in enumerate(zip(notebook["cells"], student["cells"])) if a != b]
    assert set(solution_cells(notebook)) <= set(changed)
    assert solution_cells(student) == []
    ran = run_notebook(student, folder)
    assert_runs_with_every_exercise_not_answered(ran, path.name)
    assert list(exercise_cells(ran)) == list(exercise_cells(notebook))
