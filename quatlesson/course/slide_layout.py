"""Slide metadata the course's decks set at build time, whatever the notebooks store.

Both kinds of deck read each cell's ``metadata.slideshow.slide_type``: the static decks
posted for students (``make slides``, tools/build_slides.py) and the live deck of the
presenter's copy (``make present``, :mod:`quatlesson.course.presenting`). A few rules hold
for every notebook, so they are applied here rather than stored in each one:

- a set-up cell (``%matplotlib inline`` and the imports, or a cell tagged ``set-up``) is
  not a slide: its type becomes ``skip`` (it still runs with Run All);
- a slide type ``"-"`` is dropped: jupyterlab-slideshow leaves such a cell out of the
  slides, while every tool reads a cell with no type as "on the slide before".

The notebooks' own slide types are kept otherwise.
"""

from __future__ import annotations

import ast

SET_UP_TAG = "set-up"
SKIP = "skip"
STARTS = ("slide", "subslide")  # the slide types that start a slide


def slide_type_of(cell: dict) -> str | None:
    """The cell's ``metadata.slideshow.slide_type``, or None when it has none.

    Example
    -------
    >>> slide_type_of({"metadata": {"slideshow": {"slide_type": "fragment"}}})
    'fragment'
    """
    return cell.get("metadata", {}).get("slideshow", {}).get("slide_type")


def _code_text(cell: dict) -> str:
    source = cell.get("source", "")
    return source if isinstance(source, str) else "".join(source)


def is_student_line(statement: ast.stmt) -> bool:
    """Is this the student's edition's own set-up: ``student = ...`` or ``use_student(student)``?

    Example
    -------
    >>> [is_student_line(ast.parse(code).body[0])
    ...  for code in ("student = None", "use_student(student)", "x = 1")]
    [True, True, False]
    """
    if isinstance(statement, ast.Assign):
        return [ast.unparse(target) for target in statement.targets] == ["student"]
    return isinstance(statement, ast.Expr) and ast.unparse(statement) == "use_student(student)"


def is_set_up_cell(cell: dict) -> bool:
    """Is this a set-up cell: tagged ``set-up``, or code of nothing but imports and magics
    (and, in the student's edition, the line naming the student)?

    Example
    -------
    >>> is_set_up_cell({"cell_type": "code", "metadata": {},
    ...                 "source": "%matplotlib inline\\nimport numpy as np\\n"})
    True
    >>> is_set_up_cell({"cell_type": "code", "metadata": {},
    ...                 "source": "import numpy as np\\nstudent = None\\nuse_student(student)"})
    True
    >>> is_set_up_cell({"cell_type": "code", "metadata": {}, "source": "print(1)"})
    False
    """
    if SET_UP_TAG in cell.get("metadata", {}).get("tags", []):
        return True
    if cell.get("cell_type") != "code":
        return False
    python = "\n".join(
        line for line in _code_text(cell).splitlines() if not line.lstrip().startswith(("%", "!"))
    )
    try:
        statements = ast.parse(python).body
    except SyntaxError:
        return False
    return any(
        isinstance(statement, (ast.Import, ast.ImportFrom)) for statement in statements
    ) and all(
        isinstance(statement, (ast.Import, ast.ImportFrom)) or is_student_line(statement)
        for statement in statements
    )


def set_slide_type(cell: dict, slide_type: str | None) -> None:
    """Give ``cell`` this slide type (None: no type, "on the slide before").

    Example
    -------
    >>> cell = {"metadata": {"slideshow": {"slide_type": "-"}}}
    >>> set_slide_type(cell, None); cell
    {'metadata': {}}
    """
    metadata = cell.setdefault("metadata", {})
    slideshow = metadata.setdefault("slideshow", {})
    if slide_type is None:
        slideshow.pop("slide_type", None)
    else:
        slideshow["slide_type"] = slide_type
    if not slideshow:
        del metadata["slideshow"]


def skip_set_up_cells(notebook: dict) -> int:
    """Make each set-up cell (:func:`is_set_up_cell`) ``skip``, and drop each ``"-"``.

    Returns how many cells became ``skip``. The first cell of a notebook stays as it is: a
    deck starts on it. A set-up cell that started a slide hands its type on to the next
    cell, when that one has none.

    Example
    -------
    >>> notebook = {"cells": [
    ...     {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "slide"}},
    ...      "source": "# Title"},
    ...     {"cell_type": "code", "metadata": {}, "source": "import math"},
    ...     {"cell_type": "code", "metadata": {"slideshow": {"slide_type": "-"}},
    ...      "source": "math.pi"}]}
    >>> skip_set_up_cells(notebook)
    1
    >>> [cell["metadata"] for cell in notebook["cells"][1:]]
    [{'slideshow': {'slide_type': 'skip'}}, {}]
    """
    skipped = 0
    cells = notebook.get("cells", [])
    for index, cell in enumerate(cells):
        if slide_type_of(cell) == "-":
            set_slide_type(cell, None)
        if index == 0 or not is_set_up_cell(cell):
            continue
        following = cells[index + 1] if index + 1 < len(cells) else None
        if slide_type_of(cell) in STARTS and following and slide_type_of(following) in ("-", None):
            set_slide_type(following, slide_type_of(cell))
        set_slide_type(cell, SKIP)
        skipped += 1
    return skipped
