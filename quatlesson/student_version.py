"""The student version of the notebooks: every solution removed, everything else kept.

In the teacher's notebooks, solution code sits between nbgrader's markers::

    ### BEGIN SOLUTION
    answer = (1 + 2j) * 1j
    ### END SOLUTION
    check("rotate-2d", answer)

In the student version that region becomes, at the same indentation::

    # YOUR CODE HERE
    raise NotImplementedError()
    check("rotate-2d", answer)

and the outputs and execution count of that cell are cleared, so the answer is not shown.
Every other cell, and every other line of the file, is left as it was: the JSON is written
back in the notebook's own layout, so unchanged parts stay byte for byte the same.
Only code cells are changed: a Markdown cell that shows the markers, to explain them,
is left alone.

Usage (``make student``)::

    python -m quatlesson.student_version notebooks student

Teachers who use nbgrader can import the notebooks as they are: the markers are nbgrader's,
and its ``ClearSolutions`` step does the same as this module.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
STUB = ("# YOUR CODE HERE", "raise NotImplementedError()")

_BEGIN_LINE = re.compile(r"^(?P<indent>\s*)#+\s*BEGIN SOLUTION\s*$")
_END_LINE = re.compile(r"^\s*#+\s*END SOLUTION\s*$")


class SolutionMarkerError(ValueError):
    """The solution markers of a cell do not pair up: BEGIN, then END, never nested."""


# ----- one cell ----------------------------------------------------------------------------


def has_solution(source: str) -> bool:
    """True when the code contains a solution marker (BEGIN or END).

    Examples
    --------
    >>> has_solution("### BEGIN SOLUTION\\nx = 1\\n### END SOLUTION\\n")
    True
    >>> has_solution("print('### BEGIN SOLUTION')")
    False
    """
    return any(_BEGIN_LINE.match(line) or _END_LINE.match(line) for line in source.splitlines())


def remove_solutions(source: str) -> str:
    """Replace each solution region of one cell's code by the stub, keeping its indentation.

    Parameters
    ----------
    source : str
        The code of one cell.

    Returns
    -------
    str
        The code with every region from ``### BEGIN SOLUTION`` to ``### END SOLUTION``
        (markers included) replaced by ``# YOUR CODE HERE`` and ``raise NotImplementedError()``.

    Raises
    ------
    SolutionMarkerError
        For a BEGIN inside a region, a BEGIN never closed, or an END without a BEGIN;
        the message gives the line number within the cell.

    Examples
    --------
    >>> code = "def f(x):\\n    ### BEGIN SOLUTION\\n    return 2 * x\\n    ### END SOLUTION\\n"
    >>> print(remove_solutions(code), end="")
    def f(x):
        # YOUR CODE HERE
        raise NotImplementedError()
    """
    kept: list[str] = []
    opened_at = None  # line number of the BEGIN of the region we are in, if any
    for number, line in enumerate(source.splitlines(keepends=True), start=1):
        begin, end = _BEGIN_LINE.match(line), _END_LINE.match(line)
        if begin and opened_at is not None:
            raise SolutionMarkerError(
                f"{BEGIN} at line {number} is inside the solution opened at line {opened_at}: "
                "regions cannot be nested"
            )
        if begin:
            opened_at = number
            kept.extend(begin["indent"] + stub_line + "\n" for stub_line in STUB)
        elif end and opened_at is None:
            raise SolutionMarkerError(f"{END} at line {number} has no {BEGIN} before it")
        elif end:
            opened_at = None
            if not line.endswith("\n"):  # the cell ended with the marker: end with the stub
                kept[-1] = kept[-1].rstrip("\n")
        elif opened_at is None:
            kept.append(line)
    if opened_at is not None:
        raise SolutionMarkerError(f"{BEGIN} at line {opened_at} is never closed by {END}")
    return "".join(kept)


# ----- one notebook ------------------------------------------------------------------------


def _source_text(cell: dict) -> str:
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


def _set_source(cell: dict, text: str) -> None:
    """Store ``text`` the way the cell stored its source: one string or a list of lines."""
    if isinstance(cell.get("source"), list):
        cell["source"] = text.splitlines(keepends=True)
    else:
        cell["source"] = text


def solution_cells(notebook: dict) -> list[int]:
    """The indices of the code cells that contain solution markers.

    Examples
    --------
    >>> notebook = {"cells": [
    ...     {"cell_type": "markdown", "source": "### BEGIN SOLUTION"},
    ...     {"cell_type": "code", "source": "### BEGIN SOLUTION\\nx = 1\\n### END SOLUTION"},
    ... ]}
    >>> solution_cells(notebook)
    [1]
    """
    return [
        index
        for index, cell in enumerate(notebook.get("cells", []))
        if cell.get("cell_type") == "code" and has_solution(_source_text(cell))
    ]


def make_student_notebook(notebook: dict, name: str = "notebook") -> dict:
    """Remove the solutions from a notebook (a dict as read from its JSON), in place.

    The solution cells get the stub, no outputs and no execution count; all other cells
    are not touched. ``name`` is used in error messages. Returns the same dict.

    Raises
    ------
    SolutionMarkerError
        When the markers of a cell do not pair up; the message names the notebook, the
        cell's index and its first line.

    Examples
    --------
    >>> notebook = {"cells": [{"cell_type": "code", "execution_count": 3, "outputs": ["x"],
    ...     "metadata": {}, "source": "### BEGIN SOLUTION\\nx = 1\\n### END SOLUTION\\nx"}]}
    >>> cell = make_student_notebook(notebook)["cells"][0]
    >>> print(cell["source"])
    # YOUR CODE HERE
    raise NotImplementedError()
    x
    >>> cell["outputs"], cell["execution_count"]
    ([], None)
    """
    for index in solution_cells(notebook):
        cell = notebook["cells"][index]
        source = _source_text(cell)
        try:
            _set_source(cell, remove_solutions(source))
        except SolutionMarkerError as error:
            first_line = source.splitlines()[0] if source.strip() else ""
            raise SolutionMarkerError(
                f"{name}: cell {index} (first line {first_line!r}): {error}"
            ) from None
        cell["outputs"] = []
        cell["execution_count"] = None
    return notebook


def student_version_text(text: str, name: str = "notebook") -> str:
    """The student version of a notebook file's text, in the same JSON layout.

    A notebook without solutions comes back exactly as it was.

    Examples
    --------
    >>> text = '{\\n "cells": [],\\n "nbformat": 4\\n}\\n'
    >>> student_version_text(text) == text
    True
    """
    try:
        notebook = json.loads(text)
    except json.JSONDecodeError as error:
        raise ValueError(f"{name} is not a notebook (not valid JSON: {error})") from None
    if not solution_cells(notebook):
        return text
    make_student_notebook(notebook, name)
    return _dump_like(notebook, text)


def _dump_like(notebook: dict, original: str) -> str:
    """Write ``notebook`` as JSON with the indentation, escaping and final newline of
    ``original`` (key order is the one read, so it is kept too)."""
    second_line = original.split("\n", 2)[1] if original.count("\n") >= 2 else ""
    indent = len(second_line) - len(second_line.lstrip(" ")) or 1
    ascii_only = original.isascii() and "\\u" in original
    text = json.dumps(notebook, indent=indent, ensure_ascii=ascii_only)
    return text + "\n" if original.endswith("\n") else text


# ----- a folder of notebooks ---------------------------------------------------------------


def write_student_versions(source_dir: Path | str, target_dir: Path | str) -> list[Path]:
    """Write the student version of every ``*.ipynb`` in ``source_dir`` into ``target_dir``.

    Every notebook is checked before anything is written, so a marker error leaves the
    target folder as it was. The target must be a folder of its own, never the source.

    Returns
    -------
    list of Path
        The files written, in name order.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     write_student_versions(folder, Path(folder) / "student")
    []
    """
    source_dir, target_dir = Path(source_dir), Path(target_dir)
    if not source_dir.is_dir():
        raise FileNotFoundError(f"no folder of notebooks at {source_dir}")
    if target_dir.resolve() == source_dir.resolve():
        raise ValueError(
            f"the student version must go to a folder of its own, not over the solutions in "
            f"{source_dir}"
        )
    versions = {
        path.name: student_version_text(path.read_text(encoding="utf-8"), str(path))
        for path in sorted(source_dir.glob("*.ipynb"))
    }
    written = []
    for name, text in versions.items():
        target = target_dir / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text, encoding="utf-8")
        written.append(target)
    return written


def main(arguments: list[str] | None = None) -> int:
    """Command line: ``python -m quatlesson.student_version SOURCE_DIR TARGET_DIR``."""
    arguments = sys.argv[1:] if arguments is None else arguments
    if len(arguments) != 2:
        print(
            "usage: python -m quatlesson.student_version SOURCE_DIR TARGET_DIR",
            file=sys.stderr,
        )
        return 2
    try:
        written = write_student_versions(*arguments)
    except (SolutionMarkerError, ValueError, FileNotFoundError) as error:
        print(f"student_version: {error}", file=sys.stderr)
        return 1
    for path in written:
        print(f"wrote {path}")
    print(f"{len(written)} student notebooks in {arguments[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
