"""The presenter's copy: the learner's edition, set up for live slides (``make present``).

In a lecture the teacher presents the notebooks as live slides (jupyterlab-slideshow,
inside JupyterLab, so the sliders work) and poses each exercise to the room. The deck is
therefore the *learner's* edition: each exercise reads ``answer = ...``, and the worked
solution shows only when the teacher asks for it with ``solution("id")``. The teacher's
edition (``make teach``) is for preparing, never for the projector: its every exercise
slide shows the solution and its "✓ Correct".

The copy is built in its own folder (``present/``) by the learner's edition's own builder
(:func:`quatlesson.course.editions.build_learner_edition`), so what the teacher types in a
lecture is kept as a learner's work is, and the solutions are read from
``present/.quatlesson/solutions.json``. Then each notebook's slide metadata is set for a
1280x720 projector, from the cells' content (so it stays right as the notebooks change;
nothing in ``notebooks/`` is touched):

- set-up cells (the imports) are not slides
  (:func:`quatlesson.course.slide_layout.skip_set_up_cells`);
- each widget cell starts a sub-slide of its own, its controls and readout in a column on
  the left and its picture on the right, as wide as that column allows and never taller
  than the screen less its code (:func:`widget_styles`, applied by jupyterlab-fonts, which
  jupyterlab-slideshow installs);
- long code lines wrap instead of running off the slide, and no picture is taller than
  the screen (:data:`CODE_STYLES`);
- a step (a fragment) is a sub-slide of its own, and a code cell that would make its slide
  taller than the screen (:func:`estimated_lines`) starts one;
- a markdown cell taller than the screen is cut at paragraph breaks, or between a list's
  items, until each part fits;
- a code cell whose code, beside its picture, is taller than the screen
  (:func:`code_too_tall`) is cut between top-level statements until each part fits, its
  outputs with the last part (:func:`code_parts`);
- a code cell too tall with its outputs (:func:`output_too_tall`) is cut between top-level
  statements, a picture drawn last on a sub-slide of its own (:func:`output_parts`), and
  code alone taller than the screen is set at 18 px (:func:`code_alone_too_tall`);
- an error shows its last line only (``%xmode Minimal`` in the set-up cell), as the
  stored notebooks do: a lecture's slide has no room for a traceback.

Usage::

    python -m quatlesson.course.presenting notebooks present
"""

from __future__ import annotations

import ast
import json
import sys
import tempfile
import textwrap
from pathlib import Path

from quatlesson.course.editions import build_learner_edition, exercise_of, has_solution
from quatlesson.course.slide_layout import (
    STARTS,
    is_set_up_cell,
    set_slide_type,
    skip_set_up_cells,
    slide_type_of,
)

PRESENTER_FOLDER = "present"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
STYLES_KEY = "@deathbeds/jupyterlab-fonts"  # jupyterlab-fonts reads a cell's styles here

# Each code cell: code wraps at the slide's edge, outputs too, pictures fit the screen.
CODE_STYLES = {
    # As CodeMirror's own line wrapping does: its content otherwise never shrinks.
    ".jp-InputArea .cm-content": {
        "white-space": "pre-wrap",
        "overflow-wrap": "anywhere",
        "flex-shrink": "1",
    },
    ".jp-InputArea .cm-line": {"white-space": "pre-wrap"},
    ".jp-OutputArea-output pre": {"white-space": "pre-wrap", "word-break": "break-word"},
}
PICTURE = ".jp-OutputArea-output img"
SCREEN_PX = 720
SMALLEST_PICTURE_PX = 240
# A cell with much code and a picture: the cell as two columns, its code beside its output.
BESIDE = {
    ":root": {
        "display": "grid",
        "grid-template-columns": "minmax(0, 3fr) minmax(0, 2fr)",
        "align-items": "start",
    },
    ".jp-Cell-inputWrapper": {"grid-column": "1"},
    # 18 px, the least a hall can read, is the floor; the deck's code is 20 px elsewhere.
    ".jp-InputArea .cm-content": {"font-size": "18px"},
    ".jp-Cell-outputWrapper": {"grid-column": "2", "grid-row": "1 / span 3"},
    PICTURE: {"max-height": "calc(100vh - 40px)", "width": "auto", "max-width": "100%"},
}
LINE_PX = 32  # a line of code or printed text on a live slide, in CSS pixels
# A widget's box (controls, picture, readout: see quatlesson.widgets._frame.interactive_view)
# as two columns: the controls and the readout on the left, the picture on the right.
WIDGET_BOX = ".jp-OutputArea-output > .widget-vbox"
WIDGET_STYLES = {
    WIDGET_BOX: {
        "display": "grid",
        "grid-template-columns": "minmax(0, 2fr) minmax(0, 3fr)",
        "grid-auto-rows": "min-content",
        "column-gap": "24px",
        "align-items": "start",
        "width": "100%",
    },
    f"{WIDGET_BOX} > *": {"grid-column": "1"},
    f"{WIDGET_BOX} > :nth-child(2):not(:last-child)": {
        "grid-column": "2",
        "grid-row": "1 / span 3",
    },
    f"{WIDGET_BOX} > .widget-image": {
        "width": "100% !important",
        "height": "auto",
        "max-height": "calc(100vh - 80px)",
        "object-fit": "contain",
    },
    f"{WIDGET_BOX} .widget-slider, {WIDGET_BOX} .widget-hbox": {"max-width": "100%"},
}


WIDGET_MARGIN_PX = 48  # the slide's and the cell's padding around a widget and its code


def widget_styles(cell: dict) -> dict:
    """:data:`WIDGET_STYLES`, the picture never taller than the screen less the cell's code
    above it (:data:`LINE_PX` a line: 80 px for a one-line call like ``sphere_widget()``).

    Example
    -------
    >>> cell = {"cell_type": "code", "source": "from a import w\\n\\nw()", "outputs": []}
    >>> widget_styles(cell)[f"{WIDGET_BOX} > .widget-image"]["max-height"]
    'calc(100vh - 144px)'
    """
    code_px = estimated_lines({**cell, "outputs": []}) * LINE_PX
    picture = f"{WIDGET_BOX} > .widget-image"
    room = {"max-height": f"calc(100vh - {WIDGET_MARGIN_PX + code_px}px)"}
    return {**WIDGET_STYLES, picture: {**WIDGET_STYLES[picture], **room}}


def shows_a_widget(cell: dict) -> bool:
    """Does the cell's stored output display a widget?

    Example
    -------
    >>> shows_a_widget({"cell_type": "code", "outputs": [{"data": {WIDGET_VIEW: {}}}]})
    True
    """
    return any(WIDGET_VIEW in output.get("data", {}) for output in cell.get("outputs", []))


def add_styles(metadata: dict, styles: dict) -> None:
    """Add CSS ``styles`` (selector: properties) to what jupyterlab-fonts applies there.

    Example
    -------
    >>> metadata = {}
    >>> add_styles(metadata, {"pre": {"color": "black"}})
    >>> metadata
    {'@deathbeds/jupyterlab-fonts': {'styles': {'pre': {'color': 'black'}}}}
    """
    known = metadata.setdefault(STYLES_KEY, {}).setdefault("styles", {})
    for selector, properties in styles.items():
        known[selector] = {**known.get(selector, {}), **properties}


LINES_ON_A_SLIDE = 16  # lines of 24 px text, with the cells' padding, in 720 px
CHARACTERS_ON_A_LINE = 80
PICTURE_LINES = 12  # a figure on a slide, in lines of text


def estimated_lines(cell: dict) -> int:
    """Roughly how many lines of text ``cell`` takes on a slide, with its stored outputs.

    Example
    -------
    >>> estimated_lines({"cell_type": "code", "source": "x = 1\\nprint(x)",
    ...     "outputs": [{"output_type": "stream", "text": "1\\n"}]})
    3
    """
    source = cell.get("source", "")
    text = source if isinstance(source, str) else "".join(source)
    lines = sum(1 + len(line) // CHARACTERS_ON_A_LINE for line in text.splitlines())
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        if "image/png" in data or WIDGET_VIEW in data:
            lines += PICTURE_LINES
        elif output.get("output_type") == "error":
            lines += 1
        else:
            shown = output.get("text", data.get("text/plain", ""))
            lines += len((shown if isinstance(shown, str) else "".join(shown)).splitlines())
    return lines


def has_picture(cell: dict) -> bool:
    """Does the cell's stored output hold a picture?"""
    return any("image/png" in output.get("data", {}) for output in cell.get("outputs", []))


def picture_fits(cell: dict) -> dict:
    """The style that keeps a cell's stored picture on the screen beside the cell's text.

    Example
    -------
    >>> picture_fits({"cell_type": "code", "source": "show()", "outputs": []})[PICTURE]
    {'max-height': 'max(240px, calc(100vh - 112px))', 'width': 'auto', 'max-width': '100%'}
    """
    text_lines = estimated_lines(
        {
            **cell,
            "outputs": [o for o in cell.get("outputs", []) if "image/png" not in o.get("data", {})],
        }
    )
    if text_lines * LINE_PX + SMALLEST_PICTURE_PX + 80 > SCREEN_PX and has_picture(cell):
        return BESIDE  # code on the left, its picture on the right, as tall as the screen
    room = f"max({SMALLEST_PICTURE_PX}px, calc(100vh - {text_lines * LINE_PX + 80}px))"
    return {PICTURE: {"max-height": room, "width": "auto", "max-width": "100%"}}


def split_tall_slides(cells: list[dict]) -> int:
    """Make each fragment a sub-slide, and start one where a slide would outgrow the screen.

    Returns how many cells were made to start a sub-slide.
    """
    started, lines = 0, 0
    for cell in cells:
        if slide_type_of(cell) == "skip":
            continue
        if slide_type_of(cell) == "fragment":
            set_slide_type(cell, "subslide")
            started += 1
        height = estimated_lines(cell)
        if slide_type_of(cell) in STARTS:
            lines = height
        elif lines and lines + height > LINES_ON_A_SLIDE and cell.get("cell_type") == "code":
            set_slide_type(cell, "subslide")
            started, lines = started + 1, height
        else:
            lines += height
    return started


def set_for_presenting(notebook: dict) -> dict[str, int]:
    """Set a notebook's slide metadata for the live deck, in place; say what was done.

    Set-up cells become ``skip``; tall slides are split (:func:`split_tall_slides`); each
    widget cell starts a sub-slide laid out by :func:`widget_styles`; every code cell gets
    :data:`CODE_STYLES`.

    Returns
    -------
    dict
        ``{"skipped": n, "split": n, "widgets": n}``: the set-up cells left out, the cells
        made to start a sub-slide, the widget cells laid out.

    Example
    -------
    >>> notebook = {"metadata": {}, "cells": [
    ...     {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "slide"}},
    ...      "source": "# Try it"},
    ...     {"cell_type": "code", "metadata": {}, "source": "import math", "outputs": []},
    ...     {"cell_type": "code", "metadata": {}, "source": "rotation_widget()",
    ...      "outputs": [{"output_type": "display_data", "data": {WIDGET_VIEW: {}}}]}]}
    >>> set_for_presenting(notebook)
    {'skipped': 1, 'split': 0, 'widgets': 1}
    >>> notebook["cells"][2]["metadata"]["slideshow"]
    {'slide_type': 'subslide'}
    """
    skipped = skip_set_up_cells(notebook)
    cells = notebook.get("cells", [])
    split = split_tall_slides(cells)
    widgets = 0
    for cell in cells:
        if cell.get("cell_type") != "code":
            continue
        add_styles(cell.setdefault("metadata", {}), CODE_STYLES)
        add_styles(cell["metadata"], picture_fits(cell))
        if code_alone_too_tall(cell):
            add_styles(cell["metadata"], SMALL_CODE)
        if shows_a_widget(cell):
            if slide_type_of(cell) not in STARTS:
                set_slide_type(cell, "subslide")
            add_styles(cell["metadata"], widget_styles(cell))
            widgets += 1
    return {"skipped": skipped, "split": split, "widgets": widgets}


def set_folder_for_presenting(folder: Path) -> int:
    """Set every notebook in ``folder`` for presenting (:func:`set_for_presenting`).

    Only metadata changes, which the learner's edition builder does not count as a change
    of the notebook (it compares the cells' kind and text): a notebook the teacher changed
    stays theirs, and one they did not is still refreshed when the course changes.
    Returns how many notebooks were set.
    """
    count = 0
    for path in sorted(folder.glob("*.ipynb")):
        notebook = json.loads(path.read_text(encoding="utf-8"))
        set_for_presenting(notebook)
        path.write_text(json.dumps(notebook, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        count += 1
    return count


MINIMAL_ERRORS = "%xmode Minimal\n"


def split_point(text: str) -> int | None:
    """Where to cut a long markdown text in two: the paragraph break nearest its middle.

    A break inside a ``$$`` formula or a code block is no place to cut; None when there is
    no other.

    Example
    -------
    >>> split_point("One.\\n\\nTwo.\\n\\nThree, a longer one.")
    12
    """
    breaks = [
        end
        for end in range(len(text))
        if text.startswith("\n\n", end - 2)
        and end > 2
        and text[:end].count("$$") % 2 == 0
        and text[:end].count("```") % 2 == 0
    ]
    return min(breaks, key=lambda end: abs(len(text) / 2 - end)) if breaks else None


def item_split_point(text: str) -> int | None:
    """Where to cut a long markdown list with no paragraph break: before the top-level item
    nearest its middle (never inside a ``$$`` formula or a code block); None if none.

    Example
    -------
    >>> item_split_point("## Summary\\n\\n- One.\\n- Two.\\n- Three.")
    19
    """
    starts = [
        end
        for end in range(1, len(text))
        if text.startswith("\n- ", end - 1)
        and text[:end].strip()
        and not text[:end].rstrip().splitlines()[-1].startswith("#")
        and text[:end].count("$$") % 2 == 0
        and text[:end].count("```") % 2 == 0
    ]
    return min(starts, key=lambda end: abs(len(text) / 2 - end)) if starts else None


def markdown_parts(cell: dict) -> list[dict]:
    """A markdown cell cut until each part fits a slide (:func:`estimated_lines`), or cannot
    be cut: at a paragraph break (:func:`split_point`), else between a list's items
    (:func:`item_split_point`), never after a heading alone. Each part after the first starts
    a sub-slide. Other cells: themselves."""
    if cell.get("cell_type") != "markdown" or estimated_lines(cell) <= LINES_ON_A_SLIDE:
        return [cell]
    source = cell.get("source", "")
    text = source if isinstance(source, str) else "".join(source)
    end = split_point(text)
    if end is not None and text[:end].strip().startswith("#") and "\n" not in text[:end].strip():
        end = None  # a heading alone on a slide: cut the rest instead
    if end is None:
        end = item_split_point(text)
    if end is None:
        return [cell]
    second = json.loads(json.dumps(cell))
    cell["source"], second["source"] = text[:end].rstrip() + "\n", text[end:].lstrip("\n")
    set_slide_type(second, "subslide")
    return markdown_parts(cell) + markdown_parts(second)


# Code beside its picture (BESIDE): 18 px, line height 1.4, in a column of 60 characters.
BESIDE_CHARACTERS = 60
BESIDE_LINE_PX = 25.2
BESIDE_MARGIN_PX = 40  # the cell's padding, and room for the estimate's error


def wrapped_lines(text: str, width: int) -> int:
    """How many lines ``text`` takes on screen, each line wrapped at spaces to ``width``
    characters (as the slides' code wraps: see :data:`CODE_STYLES`).

    Example
    -------
    >>> wrapped_lines("x = 1\\nvalues = [1, 2, 3, 4]", 12)
    3
    """
    return sum(
        len(textwrap.wrap(line, width, break_on_hyphens=False)) or 1 for line in text.splitlines()
    )


def code_too_tall(cell: dict) -> bool:
    """Is this a code cell with a picture whose code, set beside it (:data:`BESIDE`), is
    taller than the screen?

    Example
    -------
    >>> picture = {"output_type": "display_data", "data": {"image/png": ""}}
    >>> code_too_tall({"cell_type": "code", "source": "x = 1\\n" * 30, "outputs": [picture]})
    True
    >>> code_too_tall({"cell_type": "code", "source": "x = 1\\n" * 30, "outputs": []})
    False
    """
    if cell.get("cell_type") != "code" or not has_picture(cell):
        return False
    lines = wrapped_lines(_text_of(cell), BESIDE_CHARACTERS)
    return lines * BESIDE_LINE_PX + BESIDE_MARGIN_PX > SCREEN_PX


def _text_of(cell: dict) -> str:
    source = cell.get("source", "")
    return source if isinstance(source, str) else "".join(source)


def _shows_a_value(statement: ast.stmt) -> bool:
    """Would a cell ending with ``statement`` show its value? (``print(...)`` shows None: no.)"""
    if not isinstance(statement, ast.Expr):
        return False
    call = statement.value
    return not (
        isinstance(call, ast.Call) and isinstance(call.func, ast.Name) and call.func.id == "print"
    )


def code_cut_points(text: str) -> list[int]:
    """The line numbers after which code can be cut in two cells that run as it did: between
    top-level statements, never after one whose value the cell would then show, nor in code
    Python cannot parse (IPython's ``%`` and ``!`` lines).

    Example
    -------
    >>> code_cut_points("a = 1\\nprint(a)\\nif a:\\n    a += 1\\na\\nb = 2")
    [1, 2, 4]
    """
    try:
        statements = ast.parse(text).body
    except SyntaxError:
        return []
    return [
        statement.end_lineno
        for statement, following in zip(statements, statements[1:])
        if following.lineno > statement.end_lineno and not _shows_a_value(statement)
    ]


def _cut_points_if(cell: dict, too_tall) -> list[int]:
    """The cell's :func:`code_cut_points` if ``too_tall(cell)`` and it is no exercise's (the
    learner's edition rewrites those); else none."""
    text = _text_of(cell)
    if not too_tall(cell) or has_solution(text) or exercise_of(text):
        return []
    return code_cut_points(text)


def code_parts(cell: dict) -> list[dict]:
    """A code cell too tall beside its picture (:func:`code_too_tall`) cut until each part
    fits, or cannot be cut (:func:`code_cut_points`), at the cut that evens the parts'
    heights. Each part after the first starts a sub-slide. Which statement printed what is
    known only by running them, so the stored outputs go with the last part (the picture is
    drawn at the end of such a cell); the teacher runs the deck's cells anyway, for its
    widgets. An exercise's cell is never cut (the learner's edition rewrites it). Other
    cells: themselves.

    Example
    -------
    >>> picture = {"output_type": "display_data", "data": {"image/png": ""}}
    >>> cell = {"cell_type": "code", "metadata": {}, "execution_count": 1,
    ...         "source": "x = 1\\n" * 20 + "show(x)\\n" * 10, "outputs": [picture]}
    >>> [(part["source"].count("\\n"), len(part["outputs"])) for part in code_parts(cell)]
    [(15, 0), (15, 1)]
    """
    cuts = _cut_points_if(cell, code_too_tall)
    if not cuts:
        return [cell]
    text = _text_of(cell)
    lines = text.splitlines(keepends=True)
    cut = min(
        cuts,
        key=lambda end: abs(
            wrapped_lines("".join(lines[:end]), BESIDE_CHARACTERS)
            - wrapped_lines("".join(lines[end:]), BESIDE_CHARACTERS)
        ),
    )
    first, second = json.loads(json.dumps(cell)), json.loads(json.dumps(cell))
    first["source"], first["outputs"], first["execution_count"] = (
        "".join(lines[:cut]).rstrip() + "\n",
        [],
        None,
    )
    second["source"] = "".join(lines[cut:]).lstrip("\n")
    set_slide_type(second, "subslide")
    return code_parts(first) + code_parts(second)


SLIDE_MARGIN_PX = 80  # the slide's and the cell's padding around a code cell
SLIDE_CHARACTERS = 96  # a line of 20 px code or printed text across a 1280 px slide


def _prints(code: str) -> int:
    """How many ``print(...)`` calls ``code`` holds (0 when Python cannot parse it)."""
    try:
        tree = ast.parse(code)
    except SyntaxError:
        return 0
    return sum(
        isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "print"
        for node in ast.walk(tree)
    )


def printed_lines(cell: dict) -> int:
    """How many lines the cell's stored printed output (and text values) takes on a slide,
    each wrapped at :data:`SLIDE_CHARACTERS` (an error: its one line; pictures: none).

    Example
    -------
    >>> printed_lines({"outputs": [{"output_type": "stream", "text": "a\\n" + "b" * 120}]})
    3
    """
    lines = 0
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        if "image/png" in data or WIDGET_VIEW in data:
            continue
        if output.get("output_type") == "error":
            lines += 1
            continue
        shown = output.get("text", data.get("text/plain", ""))
        lines += wrapped_lines(
            shown if isinstance(shown, str) else "".join(shown), SLIDE_CHARACTERS
        )
    return lines


def slide_px(code: str, printed: int, picture: bool) -> float:
    """Roughly how tall a code cell is on a live slide, in px: its code and ``printed`` lines
    of output (:data:`LINE_PX` a line) and a picture at its smallest.

    Example
    -------
    >>> slide_px("x = 1\\nprint(x)", 1, picture=False)
    176
    """
    lines = wrapped_lines(code, SLIDE_CHARACTERS) + printed
    return lines * LINE_PX + (SMALLEST_PICTURE_PX if picture else 0) + SLIDE_MARGIN_PX


def output_too_tall(cell: dict) -> bool:
    """Is this a code cell that, with its stored outputs, is taller than the screen
    (:func:`slide_px`)? A cell whose code is cut beside its picture (:func:`code_too_tall`)
    is :func:`code_parts`'s, a widget's cell has its own layout and a set-up cell is no
    slide: no.

    Example
    -------
    >>> printing = {"output_type": "stream", "text": "a line\\n" * 20}
    >>> output_too_tall({"cell_type": "code", "source": "print(x)", "outputs": [printing]})
    True
    >>> output_too_tall({"cell_type": "code", "source": "print(x)", "outputs": []})
    False
    """
    if cell.get("cell_type") != "code" or code_too_tall(cell) or shows_a_widget(cell):
        return False
    if is_set_up_cell(cell):
        return False  # not on a slide
    return slide_px(_text_of(cell), printed_lines(cell), has_picture(cell)) > SCREEN_PX


# Code that, alone, is taller than the screen at the deck's 20 px: set at 18 px, the least a
# hall can read (as beside a picture, :data:`BESIDE`), where its lines take BESIDE_LINE_PX.
SMALL_CODE = {".jp-InputArea .cm-content": {"font-size": "18px"}}


def code_alone_too_tall(cell: dict) -> bool:
    """Is this a code cell whose code alone is taller than the screen at the deck's 20 px
    (:func:`slide_px`), as a list of a table's rows that no cut between statements shortens?
    Such a cell's code is set at 18 px (:data:`SMALL_CODE`).

    Example
    -------
    >>> rows = "rows = [\\n" + "    [1, 2],\\n" * 22 + "]\\n"
    >>> code_alone_too_tall({"cell_type": "code", "source": rows, "outputs": []})
    True
    >>> code_alone_too_tall({"cell_type": "code", "source": "rows = []", "outputs": []})
    False
    """
    if cell.get("cell_type") != "code" or is_set_up_cell(cell):
        return False
    return slide_px(_text_of(cell), 0, picture=False) > SCREEN_PX


def _is_picture(output: dict) -> bool:
    return "image/png" in output.get("data", {})


def _part(cell: dict, source: str, outputs: list[dict], starts: bool) -> dict:
    part = json.loads(json.dumps(cell))
    part["source"], part["outputs"] = source, outputs
    if not outputs:
        part["execution_count"] = None
    if starts:
        set_slide_type(part, "subslide")
    return part


def _taller_part_px(lines: list[str], cut: int, printed: int) -> float:
    """The taller of the two parts cut after line ``cut``, the printed lines shared between
    them as their ``print(...)`` calls are (all with the second, if it has none)."""
    first, second = "".join(lines[:cut]), "".join(lines[cut:])
    prints = _prints(first) + _prints(second)
    to_first = round(printed * _prints(first) / prints) if prints else 0
    return max(
        slide_px(first, to_first, picture=False), slide_px(second, printed - to_first, False)
    )


def output_parts(cell: dict) -> list[dict]:
    """A code cell too tall with its outputs (:func:`output_too_tall`) cut between top-level
    statements (:func:`code_cut_points`) until each part fits, or cannot be cut. A cell that
    ends by drawing its picture is first cut before that last statement: the picture on the
    next sub-slide, drawn live when the teacher runs it, what was printed before it on the
    first; a cell with a picture is cut nowhere else (its picture shrinks to fit,
    :func:`picture_fits`). Otherwise the cut is the one that leaves the taller part least
    tall, the printed lines shared between the parts as their ``print(...)`` calls are; a
    part's stored outputs are a guess that the live run replaces. Each part after the first
    starts a sub-slide. An exercise's cell is never cut. Other cells: themselves.

    Example
    -------
    >>> printing = {"output_type": "stream", "name": "stdout", "text": "a line\\n" * 14}
    >>> picture = {"output_type": "display_data", "data": {"image/png": ""}}
    >>> cell = {"cell_type": "code", "metadata": {}, "execution_count": 1,
    ...         "source": "print(x)\\nshow(x)", "outputs": [printing, picture]}
    >>> [(part["source"], len(part["outputs"])) for part in output_parts(cell)]
    [('print(x)\\n', 1), ('show(x)', 1)]
    """
    cuts = _cut_points_if(cell, output_too_tall)
    if not cuts:
        return [cell]
    text = _text_of(cell)
    lines = text.splitlines(keepends=True)
    outputs = cell.get("outputs", [])
    last = ast.parse(text).body[-1]
    if has_picture(cell) and _is_picture(outputs[-1]) and last.lineno - 1 in cuts:
        cut, kept = last.lineno - 1, [o for o in outputs if not _is_picture(o)]
        first = _part(cell, "".join(lines[:cut]).rstrip() + "\n", kept, starts=False)
        second = _part(
            cell, "".join(lines[cut:]).lstrip("\n"), [o for o in outputs if _is_picture(o)], True
        )
        return output_parts(first) + output_parts(second)
    if has_picture(cell):
        return [cell]  # its picture shrinks to fit instead (:func:`picture_fits`)
    printed = printed_lines(cell)
    cut = min(cuts, key=lambda end: _taller_part_px(lines, end, printed))
    first_code, second_code = "".join(lines[:cut]), "".join(lines[cut:])
    if _prints(first_code) and not _prints(second_code):
        first_outputs, second_outputs = outputs, []
    else:
        first_outputs, second_outputs = [], outputs
    first = _part(cell, first_code.rstrip() + "\n", first_outputs, starts=False)
    second = _part(cell, second_code.lstrip("\n"), second_outputs, starts=True)
    return output_parts(first) + output_parts(second)


def split_long_markdown(notebook: dict) -> int:
    """Cut each markdown cell taller than a slide (:func:`markdown_parts`), each code cell
    too tall beside its picture (:func:`code_parts`), and each other code cell too tall with
    its outputs (:func:`output_parts`), each part after the first a sub-slide.

    Returns how many cuts were made. A part's id is its cell's, with ``-2``, ``-3``... after
    the first.
    """
    cells, cut = [], 0
    for cell in notebook.get("cells", []):
        if cell.get("cell_type") == "code":
            parts = code_parts(cell)  # cut to fit beside its picture, else cut to fit
            parts = output_parts(cell) if parts == [cell] else parts
        else:
            parts = markdown_parts(cell)
        for number, part in enumerate(parts[1:], start=2):
            if "id" in cell:
                part["id"] = f"{cell['id']}-{number}"
        cells.extend(parts)
        cut += len(parts) - 1
    notebook["cells"] = cells
    return cut


def stage_source(source_dir: Path, staging: Path) -> None:
    """Copy the notebooks of ``source_dir`` into ``staging``, errors shown in one line.

    ``%xmode Minimal`` goes at the top of each notebook's first set-up cell (a skipped
    cell, never on a slide), and a markdown cell taller than a slide is cut in two
    (:func:`split_long_markdown`). The cells' text is the learner's edition's to compare, so it is
    changed here, before the edition is built, and the same way at every build.
    """
    for path in sorted(source_dir.glob("*.ipynb")):
        notebook = json.loads(path.read_text(encoding="utf-8"))
        for cell in notebook.get("cells", [])[1:]:
            if cell.get("cell_type") == "code" and is_set_up_cell(cell):
                source = cell["source"]
                text = source if isinstance(source, str) else "".join(source)
                cell["source"] = MINIMAL_ERRORS + text
                break
        split_long_markdown(notebook)
        text = json.dumps(notebook, indent=1, ensure_ascii=False) + "\n"
        (staging / path.name).write_text(text, encoding="utf-8")


def build_presenters_copy(
    source_dir: Path | str = "notebooks", target_dir: Path | str = PRESENTER_FOLDER
) -> list[str]:
    """Build or update the presenter's copy of the learner's edition in ``target_dir``.

    The learner's edition's own builder writes it (never overwriting a notebook the
    teacher changed there: the course's new version goes beside it), from the notebooks
    with errors shown in one line (:func:`stage_source`); then each notebook's slide
    metadata is set for presenting (:func:`set_for_presenting`).

    Returns
    -------
    list of str
        The learner's edition builder's lines, the last one a summary naming the copy.

    Example
    -------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     print(build_presenters_copy(folder, Path(folder) / "present")[-1].split(": ")[1])
    the presenter's copy of the learner's edition, 0 notebooks (nothing changed)
    """
    source_dir, target_dir = Path(source_dir), Path(target_dir)
    if not source_dir.is_dir():
        raise FileNotFoundError(f"no folder of notebooks {source_dir}")
    with tempfile.TemporaryDirectory(prefix="quatlesson-present-") as staging:
        stage_source(source_dir, Path(staging))
        lines = build_learner_edition(staging, target_dir)
    set_folder_for_presenting(target_dir)
    lines[-1] = lines[-1].replace(
        "the learner's edition", "the presenter's copy of the learner's edition"
    )
    return lines


USAGE = "usage: python -m quatlesson.course.presenting [SOURCE_DIR [TARGET_DIR]]"


def main(arguments: list[str] | None = None) -> int:
    """Command line: ``python -m quatlesson.course.presenting notebooks present``."""
    arguments = sys.argv[1:] if arguments is None else arguments
    if len(arguments) > 2 or any(argument.startswith("-") for argument in arguments):
        print(USAGE, file=sys.stderr)
        return 2
    try:
        lines = build_presenters_copy(*arguments)
    except (ValueError, FileNotFoundError) as error:
        print(f"presenting: {error}", file=sys.stderr)
        return 1
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
