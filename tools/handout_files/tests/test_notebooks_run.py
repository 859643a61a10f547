"""Every notebook runs from top to bottom, with no error: an unanswered exercise is no error.

An exercise cell you have not answered yet still reads::

    # YOUR CODE HERE: replace ... by your answer
    answer = ...
    check("some-id", answer)

and its check says "Not answered yet.": a verdict, not an error, so the notebook goes on.
Any error fails the test and names the notebook and the cell, e.g. a cell of yours that
raises a TypeError, or a later cell that needs something an exercise was meant to define.
(An older copy of the course had ``raise NotImplementedError()`` instead of
``answer = ...``: that error, in a ``# YOUR CODE HERE`` cell, is still forgiven.)
Outputs are not compared with stored ones: what your cells print is your own.
"""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))
STUB = "# YOUR CODE HERE"


def unexpected_errors(notebook: nbformat.NotebookNode) -> list[str]:
    """The errors shown by the notebook's cells, but for the older unanswered stub's."""
    found = []
    for index, cell in enumerate(notebook.cells):
        tags = cell.metadata.get("tags", [])
        for output in cell.get("outputs", []):
            if output.output_type != "error" or "raises-exception" in tags:
                continue
            unfinished = output.ename == "NotImplementedError" and STUB in cell.source
            if not unfinished:
                found.append(f"cell {index}: {output.ename}: {output.evalue}")
    return found


def test_there_are_notebooks():
    assert NOTEBOOKS, "no notebooks in notebooks/"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[path.name for path in NOTEBOOKS])
def test_notebook_runs_up_to_unfinished_exercises(path):
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(
        notebook,
        timeout=300,
        kernel_name="python3",
        allow_errors=True,
        resources={"metadata": {"path": str(path.parent)}},
    )
    client.execute()
    assert unexpected_errors(notebook) == []
