"""The same picture is not shown twice in a row below a widget.

Each widget view's stored output carries its frame as a still picture (see
``tests/test_widget_pictures.py``): JupyterLab shows it before the kernel runs, and the
static decks and solution pages keep it above their "Live widget" note. The plain code
cell after a widget (its nbval-checked cover) prints the numbers of a frame; when that
frame is the one the widget starts on, drawing its figure again would show the learner,
the deck and the presenter's copy the identical picture twice. Such a cell prints the
readout only. A cover that draws another state (a different angle, another frame of an
animation) teaches something new and keeps its picture.

Two stored pictures are "the same" when their PNG data is identical or when their
``<img>`` alt texts are: a figure shown inline is cropped to its drawing (matplotlib's
``bbox_inches="tight"``) while a widget's picture is the whole figure, so the same frame
is stored as two different PNGs. The alt text is the frame's description, made by the
code that draws it from the frame's numbers (the angle, the axis, where the F points).
"""

from __future__ import annotations

import html
import json
import os
import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCE = Path(os.environ.get("QUATLESSON_NOTEBOOKS", ROOT / "notebooks"))
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
ALT = re.compile(r'<img\b[^>]*\balt="([^"]*)"')


def pictures(cell: dict) -> set[str]:
    """What identifies each picture a code cell stores: its PNG data and its alt texts."""
    found = set()
    for output in cell.get("outputs", []):
        data = output.get("data", {})
        if "image/png" in data:
            found.add("png " + "".join(data["image/png"]).replace("\n", ""))
        page = "".join(data.get("text/html", ""))
        found |= {"alt " + html.unescape(alt) for alt in ALT.findall(page) if alt.strip()}
    return found


def is_widget_cell(cell: dict) -> bool:
    """True for a code cell whose stored outputs hold a widget view."""
    return any(WIDGET_VIEW in output.get("data", {}) for output in cell.get("outputs", []))


def pictures_shown_twice(cells: list[dict]) -> list[str]:
    """Each widget cell whose next code cell stores the same picture again, in words."""
    code = [(index, cell) for index, cell in enumerate(cells) if cell["cell_type"] == "code"]
    problems = []
    for (index, cell), (next_index, next_cell) in zip(code, code[1:]):
        if is_widget_cell(cell) and pictures(cell) & pictures(next_cell):
            problems.append(
                f"cell {next_index} draws again the picture of widget cell {index}: "
                f"{next_cell['source'][:80]!r}"
            )
    return problems


# ----- the rule, on cells made here ------------------------------------------------------


def stored_cell(source: str, png: str, alt: str, widget: bool = False) -> dict:
    """A code cell as a kernel stores it, showing one picture (a widget's or a figure's)."""
    data = {"image/png": png, "text/html": f'<img src="data:image/png;base64,{png}" alt="{alt}">'}
    if widget:
        data[WIDGET_VIEW] = {"model_id": "0", "version_major": 2, "version_minor": 0}
    cell = nbformat.v4.new_code_cell(source, execution_count=1)
    cell.outputs = [nbformat.v4.new_output("display_data", data=data)]
    return cell


def readout_cell(text: str) -> dict:
    """A code cell that only printed ``text``."""
    cell = nbformat.v4.new_code_cell("print(frame.readout())", execution_count=2)
    cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text=text)]
    return cell


def test_the_same_png_or_the_same_description_after_a_widget_is_caught():
    widget = stored_cell("turn_widget()", "iVBORw0A", "The F turned 90°.", widget=True)
    same_png = stored_cell("show_figure(turn_frame(90).figure)", "iVBORw0A", "")
    same_frame = stored_cell("show_figure(turn_frame(90).figure)", "iVBORw0B", "The F turned 90°.")
    text = nbformat.v4.new_markdown_cell("The frame the widget starts on:")
    undescribed = stored_cell("turn_widget()", "iVBORw0D", "", widget=True)
    assert pictures_shown_twice([undescribed, same_png]) == []  # no alt text: nothing shared
    assert len(pictures_shown_twice([widget, text, same_png])) == 1
    [problem] = pictures_shown_twice([widget, text, same_frame])
    assert problem.startswith("cell 2 draws again the picture of widget cell 0")


def test_a_readout_or_another_frame_after_a_widget_passes():
    widget = stored_cell("turn_widget()", "iVBORw0A", "The F turned 90°.", widget=True)
    other_frame = stored_cell(
        "show_figure(turn_frame(300).figure)", "iVBORw0C", "The F turned 300°."
    )
    assert pictures_shown_twice([widget, readout_cell("θ = 90°\n")]) == []
    assert pictures_shown_twice([widget, other_frame]) == []
    # Only the code cell right after the widget is its cover.
    assert pictures_shown_twice([widget, readout_cell("θ = 90°\n"), widget]) == []
    # Two figures, not widgets, may well show one picture in turn (say, before and after).
    figure = stored_cell("show_figure(turn_frame(90).figure)", "iVBORw0A", "The F turned 90°.")
    assert pictures_shown_twice([figure, figure]) == []


# ----- the stored notebooks ---------------------------------------------------------------


def notebook_cases() -> list:
    """Each stored notebook, by its name."""
    return [pytest.param(path, id=path.stem) for path in sorted(SOURCE.glob("*.ipynb"))]


@pytest.mark.parametrize("path", notebook_cases())
def test_no_widget_is_followed_by_its_own_picture_again(path):
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    assert pictures_shown_twice(cells) == [], path.name


def test_the_notebooks_show_widgets_with_their_pictures():
    """The check above looks at something: the course's widget cells store pictures."""
    cells = [
        cell
        for path in sorted(SOURCE.glob("*.ipynb"))
        for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]
    ]
    with_picture = [cell for cell in cells if is_widget_cell(cell) and pictures(cell)]
    assert len(with_picture) >= 10
