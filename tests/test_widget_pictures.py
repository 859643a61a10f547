"""A picture before the kernel runs (issue 23): each widget view's stored output carries
its frame as a still picture beside the widget.

A notebook just opened (untrusted: JupyterLab does not use the widget renderer), a static
deck or solutions page, or GitHub shows a widget's output without a kernel. Each view
made by ``interactive_view`` is therefore displayed with, in the same mime bundle as the
widget view, a PNG of its frame, an ``<img>`` whose alt is the view's description, and a
``text/plain`` saying in words what it shows (description and readout), not
``VBox(children=...)``.

The stored notebooks are read in every edition: ``notebooks/`` (or
``$QUATLESSON_NOTEBOOKS``, e.g. a re-executed copy) and the learner's and student's
editions built from it.
"""

from __future__ import annotations

import base64
import html
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import nbformat
import pytest
from IPython.core.formatters import DisplayFormatter

from quatlesson.course.editions import build_learner_edition, write_student_edition
from quatlesson.plotting import figure_png
from quatlesson.widgets import (
    PICTURE_DPI,
    FrameView,
    ViewBox,
    interactive_view,
    number_slider,
    plane_widget,
    products_widget,
)

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

import build_slides  # noqa: E402  (tools/ is a folder of scripts, not a package)
from execute_notebooks import hide_install_paths  # noqa: E402

SOURCE = Path(os.environ.get("QUATLESSON_NOTEBOOKS", ROOT / "notebooks"))
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
IMG = re.compile(r"<img\b[^>]*\bsrc=\"data:image/png;base64,([A-Za-z0-9+/=]+)\"[^>]*>")
ALT = re.compile(r"\balt=\"([^\"]*)\"")
# What an alt text or a text/plain says when nobody described the picture.
PLACEHOLDERS = re.compile(r"^\s*(A plot\.|<Figure size|Figure\(|(V|H)Box\(|$)")


def stored_output(box) -> dict:
    """The output a notebook stores when ``box`` is a cell's last expression."""
    data, metadata = DisplayFormatter().format(box)
    return nbformat.v4.new_output("display_data", data=data, metadata=metadata)


def alt_texts(page: str) -> list[str]:
    """The alt text of every embedded PNG ``<img>`` in an HTML text, unescaped."""
    return [
        html.unescape(found.group(1))
        for img in IMG.finditer(page)
        if (found := ALT.search(img.group(0)))
    ]


def picture_problems(output: dict) -> list[str]:
    """What a widget view's stored output lacks of its picture (empty when complete)."""
    data = output.get("data", {})
    png = "".join(data.get("image/png", ""))
    page = "".join(data.get("text/html", ""))
    words = "".join(data.get("text/plain", ""))
    problems = []
    if not base64.b64decode(png).startswith(PNG_SIGNATURE):
        problems.append("no image/png")
    alts = alt_texts(page)
    if not alts:
        problems.append("no text/html <img> of a PNG with an alt text")
    elif IMG.findall(page) != [png.replace("\n", "")]:
        problems.append("the <img> is not the image/png")
    elif any(PLACEHOLDERS.match(alt) for alt in alts):
        problems.append(f"an alt text that describes nothing: {alts}")
    if PLACEHOLDERS.match(words):
        problems.append(f"a text/plain that is no description: {words[:60]!r}")
    return problems


# ----- a view's mime bundle --------------------------------------------------------------


def test_a_view_is_stored_with_the_picture_of_its_current_frame_its_alt_and_its_words():
    box = plane_widget(angle=30)
    [slider] = box.children[0].children
    slider.value = 120  # a student moved it before the cell's output was made
    output = stored_output(box)
    data = output["data"]
    assert WIDGET_VIEW in data  # the live widget is still what a running notebook shows
    assert picture_problems(output) == []
    png = base64.b64decode(data["image/png"])
    assert png == figure_png(box.view.figure, dpi=PICTURE_DPI)  # the frame at 120°
    [img] = IMG.findall(data["text/html"])
    assert base64.b64decode(img) == png
    description = box.view.description()
    assert "θ = 120°" in description
    assert alt_texts(data["text/html"]) == [description]
    assert data["text/plain"] == description + "\n" + box.view.readout()
    box.view.close()


def test_the_picture_changes_with_the_frame_and_the_box_is_unchanged():
    box = products_widget()
    rows, picture, readout = box.children  # unpacked by position, as the tests do
    first = stored_output(box)["data"]
    rows.children[0].children[0].value += 1  # p's w coefficient
    moved = stored_output(box)["data"]
    assert moved["image/png"] != first["image/png"]
    assert moved["text/plain"] != first["text/plain"]
    assert box.view.readout() in moved["text/plain"]
    assert type(picture).__name__ == "Image" and "p q" in readout.value
    box.view.close()


class Readout(FrameView):
    """A view with no figure: only numbers."""

    def __init__(self, value: float):
        self.update(value)

    def update(self, value: float) -> None:
        self.value = value

    def readout(self) -> str:
        return f"value = {self.value:.2f}"


def test_a_view_without_a_figure_is_stored_with_its_words_only():
    box = interactive_view(Readout(0.5), {"value": number_slider("value", 0.5)})
    data = stored_output(box)["data"]
    assert sorted(data) == [WIDGET_VIEW, "text/plain"]
    assert data["text/plain"] == "value = 0.50"


def test_a_box_made_without_a_view_is_displayed_as_a_plain_vbox():
    data = stored_output(ViewBox([number_slider("value", 0.5)]))["data"]
    assert sorted(data) == [WIDGET_VIEW, "text/plain"]
    assert data["text/plain"].startswith("ViewBox(children=(FloatSlider(")


def test_under_ipympl_the_picture_is_still_a_png_drawn_with_agg():
    code = (
        "import matplotlib; matplotlib.use('module://ipympl.backend_nbagg')\n"
        "import base64\n"
        "from IPython.core.formatters import DisplayFormatter\n"
        "from quatlesson.widgets import plane_widget\n"
        "box = plane_widget(0)\n"
        "data, _ = DisplayFormatter().format(box)\n"
        "png = base64.b64decode(data['image/png'])\n"
        "print(type(box.children[1]).__name__, png[:4], 'alt=\"The F' in data['text/html'])\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.split() == ["Canvas", "b'\\x89PNG'", "True"], result.stderr


# ----- the stored notebooks of every edition ----------------------------------------------


@pytest.fixture(scope="module")
def edition_folders(tmp_path_factory) -> dict[str, Path]:
    """The teacher's notebooks, and the learner's and student's editions built from them."""
    built = tmp_path_factory.mktemp("editions")
    build_learner_edition(SOURCE, built / "learn")
    write_student_edition(SOURCE, built / "student")
    return {"teacher": SOURCE, "learner": built / "learn", "student": built / "student"}


@pytest.mark.parametrize("edition", ["teacher", "learner", "student"])
def test_every_stored_widget_view_holds_its_picture_and_alt_text(edition, edition_folders):
    """Fails until the notebooks are re-executed (tools/execute_notebooks.py) with a
    ViewBox that carries its picture."""
    views, problems = 0, []
    for path in sorted(edition_folders[edition].glob("*.ipynb")):
        notebook = json.loads(path.read_text(encoding="utf-8"))
        for index, cell in enumerate(notebook["cells"]):
            for output in cell.get("outputs", []):
                if WIDGET_VIEW in output.get("data", {}):
                    views += 1
                    problems += [f"{path.name} cell {index}: {p}" for p in picture_problems(output)]
    assert views >= 10, f"the {edition}'s edition should show the course's widget views"
    assert problems == [], f"the {edition}'s edition:\n" + "\n".join(problems)


def test_an_output_without_its_picture_is_caught():
    bare = nbformat.v4.new_output(
        "display_data", data={WIDGET_VIEW: {}, "text/plain": "VBox(children=(VBox(..."}
    )
    assert picture_problems(bare) == [
        "no image/png",
        "no text/html <img> of a PNG with an alt text",
        "a text/plain that is no description: 'VBox(children=(VBox(...'",
    ]
    placeholder = stored_output(plane_widget(0))
    placeholder["data"]["text/html"] = re.sub(
        r'alt="[^"]*"', 'alt="A plot."', placeholder.data["text/html"]
    )
    assert picture_problems(placeholder) == ["an alt text that describes nothing: ['A plot.']"]
    plt.close("all")


def test_hiding_install_paths_leaves_an_embedded_picture_whole():
    """Stored outputs have their file paths cut (tools/execute_notebooks.py); a picture's
    base64 data may hold "/usr/..." by chance, and must stay as it is."""
    picture = '<img src="data:image/png;base64,iVBO/usr/lib/x/yZ==" alt="The F.">'
    cell = nbformat.v4.new_code_cell("plane_widget()")
    html_text = picture + " drawn by /usr/lib/python3/site-packages/quatlesson/plane.py"
    cell.outputs = [nbformat.v4.new_output("display_data", data={"text/html": html_text})]
    assert hide_install_paths(nbformat.v4.new_notebook(cells=[cell])) == 1
    assert cell.outputs[0].data["text/html"] == picture + " drawn by plane.py"


# ----- static decks and solutions pages ---------------------------------------------------


@pytest.fixture(scope="module")
def widget_notebook(tmp_path_factory) -> Path:
    """A notebook whose one code cell shows a course view, stored as a kernel stores it."""
    box = plane_widget(angle=60)
    cell = nbformat.v4.new_code_cell("plane_widget(angle=60)", execution_count=1)
    cell.outputs = [stored_output(box)]
    box.view.close()
    cell.metadata["slideshow"] = {"slide_type": "slide"}
    heading = nbformat.v4.new_markdown_cell("# Turn the F")
    heading.metadata["slideshow"] = {"slide_type": "slide"}
    path = tmp_path_factory.mktemp("widget") / "notebooks" / "01_widget.ipynb"
    path.parent.mkdir()
    nbformat.write(nbformat.v4.new_notebook(cells=[heading, cell]), path)
    return path


@pytest.mark.parametrize("build", ["build_all", "build_solution_pages"])
def test_a_deck_and_a_solutions_page_keep_the_picture_its_alt_and_the_note(
    build, widget_notebook, tmp_path
):
    [page] = getattr(build_slides, build)([widget_notebook], tmp_path / "out")
    text = page.read_text(encoding="utf-8")
    stored = nbformat.read(widget_notebook, as_version=4).cells[1].outputs[0].data
    [alt] = alt_texts(stored["text/html"])
    assert "θ = 60°" in alt
    assert alt in alt_texts(text)
    assert stored["image/png"] in text  # the picture itself, embedded
    assert build_slides.WIDGET_NOTE in text
    assert text.index(stored["image/png"]) < text.index(build_slides.WIDGET_NOTE)
    assert "VBox(children" not in text
