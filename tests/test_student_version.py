"""The student version: solutions become stubs, nothing else changes, and the student
notebooks stop at exactly their exercises. Also checks every notebook of the course."""

from __future__ import annotations

import copy
import json
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

from quatlesson.student_version import (
    SolutionMarkerError,
    has_solution,
    make_student_notebook,
    remove_solutions,
    solution_cells,
    student_version_text,
    write_student_versions,
)

ROOT = Path(__file__).resolve().parent.parent
SAMPLE = ROOT / "tests" / "data" / "sample_exercises.ipynb"
STUB = "# YOUR CODE HERE\nraise NotImplementedError()\n"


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
        "def f(x):\n    if x:\n        # YOUR CODE HERE\n        raise NotImplementedError()\n"
        "    return 0"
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
        make_student_notebook(notebook, "notebooks/03_x.ipynb")
    message = str(caught.value)
    assert "notebooks/03_x.ipynb" in message and "cell 1" in message
    assert "'answer = 1'" in message and "no ### BEGIN SOLUTION" in message


# ----- one notebook ------------------------------------------------------------------------


def sample_notebook() -> dict:
    return json.loads(SAMPLE.read_text(encoding="utf-8"))


def test_only_the_solution_cells_change_and_they_lose_their_outputs():
    original = sample_notebook()
    student = make_student_notebook(copy.deepcopy(original))
    changed = [n for n, (a, b) in enumerate(zip(original["cells"], student["cells"])) if a != b]
    assert changed == solution_cells(original) == [3, 7, 11]
    for index in changed:
        cell = student["cells"][index]
        assert cell["outputs"] == [] and cell["execution_count"] is None
        assert "NotImplementedError" in cell["source"] and "SOLUTION" not in cell["source"]
        assert cell["metadata"] == original["cells"][index]["metadata"]
    assert student["metadata"] == original["metadata"]


def test_markdown_that_shows_the_markers_is_left_alone():
    student = make_student_notebook(sample_notebook())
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
        "source": ["### BEGIN SOLUTION\n", "x = 1\n", "### END SOLUTION\n", "x"],
    }
    student = make_student_notebook({"cells": [cell]})
    assert student["cells"][0]["source"] == [
        "# YOUR CODE HERE\n",
        "raise NotImplementedError()\n",
        "x",
    ]


# ----- a folder, from the command line ---------------------------------------------------


def test_the_command_writes_a_folder_of_its_own_and_twice_gives_the_same_files(tmp_path):
    source = tmp_path / "notebooks"
    source.mkdir()
    (source / "sample.ipynb").write_bytes(SAMPLE.read_bytes())
    plain = '{\n "cells": [],\n "metadata": {},\n "nbformat": 4,\n "nbformat_minor": 5\n}\n'
    (source / "plain.ipynb").write_text(plain, encoding="utf-8")
    command = [sys.executable, "-m", "quatlesson.student_version", str(source), str(tmp_path / "s")]
    first = subprocess.run(command, capture_output=True, text=True, check=True)
    assert "wrote" in first.stdout
    files = {path.name: path.read_bytes() for path in (tmp_path / "s").iterdir()}
    assert sorted(files) == ["plain.ipynb", "sample.ipynb"]
    assert files["plain.ipynb"] == plain.encode()
    subprocess.run(command, capture_output=True, text=True, check=True)
    assert {path.name: path.read_bytes() for path in (tmp_path / "s").iterdir()} == files
    assert (source / "sample.ipynb").read_bytes() == SAMPLE.read_bytes()


def test_the_command_refuses_to_write_over_the_solutions(tmp_path):
    with pytest.raises(ValueError, match="folder of its own"):
        write_student_versions(tmp_path, tmp_path)


def test_a_broken_notebook_is_a_clear_error_and_nothing_is_written(tmp_path):
    source = tmp_path / "notebooks"
    source.mkdir()
    (source / "a.ipynb").write_bytes(SAMPLE.read_bytes())
    broken = sample_notebook()
    broken["cells"][3]["source"] = "answer = 1\n### BEGIN SOLUTION\n"
    (source / "b.ipynb").write_text(json.dumps(broken), encoding="utf-8")
    command = [sys.executable, "-m", "quatlesson.student_version", str(source), str(tmp_path / "s")]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    assert result.returncode == 1
    assert "b.ipynb: cell 3 (first line 'answer = 1')" in result.stderr
    assert "never closed" in result.stderr
    assert not (tmp_path / "s").exists()


# ----- running the notebooks -------------------------------------------------------------


def run_notebook(notebook: dict, folder: Path) -> dict:
    """Run every cell in a fresh kernel, errors recorded instead of stopping the run."""
    node = nbformat.from_dict(copy.deepcopy(notebook))
    NotebookClient(
        node,
        timeout=120,
        kernel_name="python3",
        allow_errors=True,
        record_timing=False,
        resources={"metadata": {"path": str(folder)}},
    ).execute()
    return node


def errors_by_cell(notebook: dict) -> dict[int, str]:
    """{cell index: exception name} for the cells whose run ended in an error."""
    found = {}
    for index, cell in enumerate(notebook["cells"]):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error":
                found[index] = output["ename"]
    return found


def on_purpose(notebook: dict) -> set[int]:
    """The cells tagged raises-exception: they fail in every version, by design."""
    return {
        index for index, cell in enumerate(notebook["cells"]) if tagged(cell, "raises-exception")
    }


def check_cells(notebook: dict) -> list[int]:
    return [
        index
        for index, cell in enumerate(notebook["cells"])
        if cell["cell_type"] == "code" and "check(" in "".join(cell["source"])
    ]


def shows_correct(cell: dict) -> bool:
    texts = [
        "".join(output.get("data", {}).get("text/plain", "")) + "".join(output.get("text", ""))
        for output in cell.get("outputs", [])
    ]
    return any("✓ Correct" in text for text in texts)


def assert_student_version_stops_exactly_at_the_exercises(notebook: dict, folder: Path):
    student = make_student_notebook(copy.deepcopy(notebook))
    exercises = solution_cells(notebook)
    ran = run_notebook(student, folder)
    errors = {n: name for n, name in errors_by_cell(ran).items() if n not in on_purpose(ran)}
    assert errors == dict.fromkeys(exercises, "NotImplementedError"), (
        "the student version must fail at exactly the solution cells, with "
        "NotImplementedError, and nowhere else (a later cell must not use an exercise's "
        f"answer): solution cells {exercises}, errors {errors}"
    )


def test_the_sample_solution_version_passes_every_checker():
    ran = run_notebook(sample_notebook(), SAMPLE.parent)
    assert set(errors_by_cell(ran)) == on_purpose(ran) == {9}
    assert all(shows_correct(ran["cells"][n]) for n in check_cells(ran))
    assert len(check_cells(ran)) == 3


def test_the_sample_student_version_stops_at_exactly_its_exercises():
    assert_student_version_stops_exactly_at_the_exercises(sample_notebook(), SAMPLE.parent)


# The course's notebooks, as they appear. 00_start_here is always expected, so that an
# empty folder fails here instead of passing without testing anything.
START_HERE = ROOT / "notebooks" / "00_start_here.ipynb"
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb")) or [START_HERE]


def test_the_course_starts_with_notebook_00():
    assert START_HERE.exists(), f"{START_HERE.relative_to(ROOT)} is missing"


# A cell that shows the checker's "✗ Not yet" on purpose (to show what feedback looks like)
# carries this tag; every other cell that calls check( must be stored showing "✓ Correct".
NOT_YET_TAG = "shows-not-yet"


def tagged(cell: dict, tag: str) -> bool:
    return tag in cell.get("metadata", {}).get("tags", [])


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
    assert all("✗ Not yet" in str(cells[n].get("outputs")) for n in on_show), (
        f"{path.name}: a cell tagged {NOT_YET_TAG!r} must show ✗ Not yet"
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_the_student_version_of_a_notebook_stops_at_exactly_its_exercises(path):
    notebook = json.loads(path.read_text(encoding="utf-8"))
    student = make_student_notebook(copy.deepcopy(notebook), path.name)
    changed = [n for n, (a, b) in enumerate(zip(notebook["cells"], student["cells"])) if a != b]
    assert changed == solution_cells(notebook)
    assert_student_version_stops_exactly_at_the_exercises(notebook, path.parent)
