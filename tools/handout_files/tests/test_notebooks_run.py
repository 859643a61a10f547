"""Each of your notebooks in learn/ runs from top to bottom: an unanswered exercise is fine.

These are your own notebooks, the ones you work in and hand in (``make lab`` makes them
from ``notebooks/`` the first time; ``make test`` too). An exercise you have not answered
yet still reads::

    # YOUR CODE HERE: replace ... by your answer
    answer = ...
    check("some-id", answer)

and its check says "Not answered yet.": a verdict, not an error, so the notebook goes on.
Any error fails the test and says where, e.g.::

    notebook 03_rotating_a_point.ipynb, cell 14 (it starts `q = rotation(...)`) raised
    NameError: name 'rotation' is not defined

Cells are counted from 1 at the top of the notebook, text cells too. (An older copy of the
course had ``raise NotImplementedError()`` instead of ``answer = ...``: that error, in a
``# YOUR CODE HERE`` cell, is still forgiven.) Outputs are not compared with any stored
ones: what your cells print is your own. Your notebook files are read, never written.
"""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

from quatlesson.course.editions import UNREADABLE_MARK, UPDATE_MARK
from quatlesson.course.kernels import UnixSocketKernelManager

LEARN = Path(__file__).resolve().parents[1] / "learn"
STUB = "# YOUR CODE HERE"


def your_notebooks(folder: Path = LEARN) -> list[Path]:
    """The notebooks in ``folder`` you hand in: not the course's updates written beside
    them (``NAME.course-update.ipynb``) nor a file kept aside as unreadable.

    Example
    -------
    >>> your_notebooks(Path("no-such-folder"))
    []
    """
    return [
        path
        for path in sorted(folder.glob("*.ipynb"))
        if UPDATE_MARK not in path.name and UNREADABLE_MARK not in path.name
    ]


def first_line(source: str) -> str:
    """The first line of a cell that is not blank, cut to 60 characters.

    Example
    -------
    >>> first_line("\\nanswer = (1 + 2j) * 1j\\ncheck('rotate-2d', answer)")
    'answer = (1 + 2j) * 1j'
    """
    line = next((line.strip() for line in source.splitlines() if line.strip()), "")
    return line if len(line) <= 60 else line[:57] + "..."


def unexpected_errors(notebook: nbformat.NotebookNode, name: str = "the notebook") -> list[str]:
    """Each error the notebook's cells show, in plain words, but the older unanswered stub's.

    Example
    -------
    >>> cell = nbformat.v4.new_code_cell("print(q)")
    >>> cell.outputs = [nbformat.v4.new_output(
    ...     "error", ename="NameError", evalue="name 'q' is not defined", traceback=[])]
    >>> unexpected_errors(nbformat.v4.new_notebook(cells=[cell]), "mine.ipynb")
    ["notebook mine.ipynb, cell 1 (it starts `print(q)`) raised NameError: name 'q' is not defined"]
    """
    found = []
    for number, cell in enumerate(notebook.cells, start=1):
        tags = cell.metadata.get("tags", [])
        for output in cell.get("outputs", []):
            if output.output_type != "error" or "raises-exception" in tags:
                continue
            if output.ename == "NotImplementedError" and STUB in cell.source:
                continue  # the older stub of an exercise not answered yet
            found.append(
                f"notebook {name}, cell {number} (it starts `{first_line(cell.source)}`) "
                f"raised {output.ename}: {output.evalue}"
            )
    return found


NOTEBOOKS = your_notebooks()


def test_there_are_notebooks():
    if not NOTEBOOKS:
        pytest.fail(
            f"no notebooks of yours in {LEARN}: `make test` (or `make lab`) makes them",
            pytrace=False,
        )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[path.name for path in NOTEBOOKS])
def test_your_notebook_runs_up_to_unanswered_exercises(path):
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(
        notebook,
        timeout=300,
        kernel_name="python3",
        kernel_manager_class=UnixSocketKernelManager,
        allow_errors=True,
        resources={"metadata": {"path": str(path.parent)}},
    )
    client.execute()
    errors = unexpected_errors(notebook, path.name)
    if errors:
        pytest.fail("\n".join(errors), pytrace=False)
