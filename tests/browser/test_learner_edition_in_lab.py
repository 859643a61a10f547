"""The learner's edition (what `make lab` opens) in JupyterLab, in headless Chromium.

For each notebook of the course, in the learner's edition the browser tests' server
serves in ``learn/`` (built as `make lab` builds it, see conftest.py): Restart and Run All
reaches the last cell (an unanswered exercise does not stop it), each exercise cell says
"not answered yet", no cell shows an error, and every slider still redraws what it drives
when its handle is moved with the keyboard (test_notebooks_in_lab.py drags the same
widgets with the mouse, in the teacher's edition). A failing notebook is pictured in
``/tmp/quatlesson-browser-artifacts/learn-<notebook>.png`` (every one with
``QUATLESSON_SCREENSHOTS=all``).

Run one notebook: ``pytest tests/browser/test_learner_edition_in_lab.py -k 03_``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from quatlesson.course.editions import exercise_cells

from .helpers import (
    LEARNER_FOLDER,
    REPOSITORY,
    SCREENSHOTS_OF_PASSING_TESTS,
    NotebookInLab,
    cell_tags,
)
from .test_notebooks_in_lab import check_no_errors, check_sliders

pytestmark = pytest.mark.browser

COURSE = REPOSITORY / "notebooks"
NAMES = sorted(path.name for path in COURSE.glob("*.ipynb"))
NOT_ANSWERED = "… Not answered yet."


def output_text(notebook: NotebookInLab, cell: int) -> str:
    """What a cell's output area shows, as text."""
    found = notebook.page.locator(f"#{notebook.panel_id} .jp-Cell").nth(cell)
    return found.locator(".jp-Cell-outputArea").inner_text()


@pytest.mark.parametrize("name", NAMES, ids=[Path(n).stem for n in NAMES])
def test_learners_edition_runs_all_to_the_last_cell_and_its_sliders_respond(
    name, open_notebook, lab_root, artifacts_dir
):
    learn = lab_root / LEARNER_FOLDER
    expected_errors = {
        n for n, tags in enumerate(cell_tags(learn / name)) if "raises-exception" in tags
    }
    notebook = open_notebook(f"{LEARNER_FOLDER}/{name}")
    passed = False
    try:
        problems = check_learners_run(notebook, learn / name, expected_errors)
        passed = not problems
    finally:
        if not passed or SCREENSHOTS_OF_PASSING_TESTS:  # the page as it was when it went wrong
            notebook.screenshot(artifacts_dir / f"learn-{Path(name).stem}.png")
    assert not problems, f"learn/{name} in JupyterLab:\n" + "\n".join(problems)


def check_learners_run(notebook: NotebookInLab, path: Path, expected_errors: set[int]) -> list[str]:
    """Run All, then what failed: cells never run, errors, exercises, sliders (by key)."""
    notebook.run_all()  # in a fresh kernel; fails, naming the cells never run, if it stops
    prompts = [prompt for prompt in notebook.prompts() if prompt is not None]
    assert prompts and prompts[-1][1:-2].isdigit(), f"{path.name}: last cell not run: {prompts}"
    notebook.scroll_through()
    problems = check_no_errors(notebook, expected_errors, "after Run All")
    exercises = exercise_cells(json.loads(path.read_text(encoding="utf-8")))
    problems += [
        f"exercise {exercise} (cell {cell}) does not say {NOT_ANSWERED!r}"
        for exercise, cell in exercises.items()
        if NOT_ANSWERED not in output_text(notebook, cell)
    ]
    if not problems:
        problems += check_sliders(notebook, quiet_cells=expected_errors, ways=("key",))
    return problems
