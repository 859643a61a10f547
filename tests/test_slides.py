"""The slides: every notebook's slide metadata, and the offline decks of `make slides`.

The live RISE slideshow is tested in a browser in tests/browser/test_rise.py.
"""

from __future__ import annotations

import html
import json
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

import build_slides  # noqa: E402  (tools/ is a folder of scripts, not a package)

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
# One worker runs this module (make test runs pytest-xdist): the course's decks are built
# once, not once on each worker that takes one of the tests that read them.
pytestmark = pytest.mark.xdist_group("test_slides")
# An address on the web for one of the libraries a deck runs on.
WEB_LIBRARY = re.compile(
    r"""https?://[^"'\s)]*(reveal|mathjax|require|jquery|unpkg|jsdelivr|cdnjs)""", re.IGNORECASE
)
LOCAL_LINK = re.compile(r"""<(?:script|link)\b[^>]*\b(?:src|href)="([^"#?]+)""")


def slide_cell(kind: str, slide_type: str, source: str) -> nbformat.NotebookNode:
    make = nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell
    cell = make(source)
    cell.metadata["slideshow"] = {"slide_type": slide_type}
    return cell


def demo_notebook() -> nbformat.NotebookNode:
    """Two slides (the second with a sub-slide), a fragment, a note, a skipped cell, math."""
    printed = slide_cell("code", "fragment", "print(1 + 2)")
    printed.execution_count = 1
    printed.outputs = [nbformat.v4.new_output("stream", name="stdout", text="3\n")]
    slider = slide_cell("code", "-", "widgets.IntSlider(3)")
    slider.execution_count = 2
    slider.outputs = [
        nbformat.v4.new_output(
            "display_data",
            data={
                "text/plain": "IntSlider(value=3)",
                build_slides.WIDGET_VIEW: {"model_id": "0" * 32, "version_major": 2},
            },
        )
    ]
    cells = [
        slide_cell("markdown", "slide", "# Rotations\n\n$q = \\cos\\frac{\\theta}{2} + u$"),
        printed,
        slide_cell("markdown", "slide", "## Rules\n\n$$i^2 = j^2 = k^2 = ijk = -1$$"),
        slide_cell("markdown", "subslide", "More rules"),
        slider,
        slide_cell("markdown", "notes", "Say: Hamilton, 1843"),
        slide_cell("markdown", "skip", "NOT-ON-ANY-SLIDE"),
    ]
    return nbformat.v4.new_notebook(cells=cells, metadata={"rise": {"theme": "white"}})


def expected_sections(notebook: nbformat.NotebookNode) -> int:
    """nbconvert wraps each slide in a <section> holding one <section> per sub-slide."""
    types = [build_slides.slide_type_of(cell) for cell in notebook.cells]
    return 2 * types.count("slide") + types.count("subslide")


# --- the live slideshow: RISE in JupyterLab ------------------------------------------------


def test_rise_extension_is_installed_and_enabled():
    listing = subprocess.run(
        [sys.executable, "-m", "jupyter", "labextension", "list"],
        capture_output=True,
        text=True,
        check=True,
    )
    text = re.sub(r"\x1b\[[0-9;]*m", "", listing.stdout + listing.stderr)  # no colours
    assert re.search(r"jupyterlab-rise v[0-9.]+ enabled OK", text), text


# --- slide metadata of the course's notebooks -------------------------------------------


def test_the_course_has_notebooks():
    assert len(NOTEBOOKS) >= 1, "no notebooks in notebooks/"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[path.name for path in NOTEBOOKS])
def test_slide_metadata_is_valid(path):
    notebook = nbformat.read(path, as_version=4)
    assert build_slides.slide_metadata_problems(notebook) == []


def test_demo_notebook_has_valid_metadata():
    assert build_slides.slide_metadata_problems(demo_notebook()) == []


def test_metadata_problems_are_named():
    notebook = demo_notebook()
    notebook.cells[0].metadata["slideshow"]["slide_type"] = "fragment"
    notebook.cells[2].metadata["slideshow"]["slide_type"] = "Slide"
    del notebook.cells[3].metadata["slideshow"]  # fine: it stays on the slide before
    notebook.metadata["rise"] = {"theme": "simple"}
    assert build_slides.slide_metadata_problems(notebook) == [
        "cell 0 has slide_type 'fragment': a notebook starts a slide",
        "cell 2 has slide_type 'Slide', not one of "
        "('slide', 'subslide', 'fragment', '-', 'skip', 'notes')",
        "metadata.rise.theme is 'simple', expected 'white'",
    ]
    del notebook.cells[0].metadata["slideshow"]
    assert build_slides.slide_metadata_problems(notebook)[0] == (
        "cell 0 has no slide_type: give it 'slide', a notebook starts a slide"
    )


def test_a_cell_with_no_slide_type_stays_on_the_slide_before(tmp_path):
    """What make notebooks stores instead of "-" (jupyterlab-slideshow hides a "-" cell)."""
    notebook = demo_notebook()
    for cell in notebook.cells:
        if cell.metadata["slideshow"]["slide_type"] == "-":
            del cell.metadata["slideshow"]
    assert build_slides.slide_metadata_problems(notebook) == []
    nbformat.write(notebook, tmp_path / "demo.ipynb")
    [deck] = build_slides.build_all([tmp_path / "demo.ipynb"], tmp_path / "slides")
    page = deck.read_text(encoding="utf-8")
    assert page.count("<section") == expected_sections(demo_notebook())
    # The slider cell (no slide type) is on the sub-slide "More rules", before the notes.
    more_rules = page[page.index("More rules") : page.index('<aside class="notes">')]
    assert build_slides.WIDGET_NOTE in more_rules


# --- the decks ---------------------------------------------------------------------------


def assert_offline_deck(deck: Path, notebook: nbformat.NotebookNode) -> None:
    page = deck.read_text(encoding="utf-8")
    assert page.count("<section") == expected_sections(notebook)
    assert WEB_LIBRARY.findall(page) == []
    links = LOCAL_LINK.findall(page)
    assert any(link.endswith("reveal.js/dist/reveal.js") for link in links)
    assert any(link.endswith("mathjax/MathJax.js") for link in links)
    for link in links:
        assert (deck.parent / link).is_file(), f"{deck.name} links to missing {link}"


def test_demo_deck_is_offline_and_has_its_slides(tmp_path):
    path = tmp_path / "demo.ipynb"
    nbformat.write(demo_notebook(), path)
    [deck] = build_slides.build_all([path], tmp_path / "slides")
    assert deck == tmp_path / "slides" / "demo.slides.html"
    assert_offline_deck(deck, demo_notebook())
    page = deck.read_text(encoding="utf-8")
    assert "NOT-ON-ANY-SLIDE" not in page
    assert '<aside class="notes">' in page
    assert 'class="fragment"' in page
    assert "_assets/reveal.js/dist/theme/white.css" in page
    assert build_slides.WIDGET_NOTE in page
    assert build_slides.WIDGET_VIEW not in page and "IntSlider(value=3)" not in page


@pytest.fixture(scope="module")
def course_decks(tmp_path_factory):
    output = tmp_path_factory.mktemp("slides")
    return build_slides.build_all([ROOT / "notebooks"], output)


def test_every_notebook_gets_an_offline_deck(course_decks):
    assert [deck.name for deck in course_decks] == [f"{p.stem}.slides.html" for p in NOTEBOOKS]
    for deck, path in zip(course_decks, NOTEBOOKS):
        assert_offline_deck(deck, nbformat.read(path, as_version=4))


def test_decks_keep_the_stored_outputs(course_decks):
    for deck, path in zip(course_decks, NOTEBOOKS):
        notebook = json.loads(path.read_text(encoding="utf-8"))
        shown = [cell for cell in notebook["cells"] if build_slides.slide_type_of(cell) != "skip"]
        stdout = [
            line
            for cell in shown
            for output in cell.get("outputs", [])
            if output.get("name") == "stdout"
            for line in "".join(output["text"]).splitlines()
            if line.strip()
        ]
        text = html.unescape(deck.read_text(encoding="utf-8"))
        if stdout:
            assert stdout[0] in text, f"{deck.name} lacks the printed line {stdout[0]!r}"


def test_a_missing_asset_package_is_explained():
    with pytest.raises(RuntimeError, match="pip install no-such-package"):
        build_slides.package_folder("no_such_package_here", "static", "no-such-package")


def test_command_line_wants_sources_and_output(capsys):
    assert build_slides.main(["notebooks"]) == 2
    assert "python tools/build_slides.py student slides" in capsys.readouterr().err


def test_a_wrong_source_is_refused(tmp_path):
    with pytest.raises(ValueError, match="expected a notebook or a folder of notebooks"):
        build_slides.notebooks_in([tmp_path / "notes.txt"])


# --- what a deck must not show: install paths, whole tracebacks ------------------------

INSTALL_PATH_TEXT = re.compile(r"/work/|/root/|/home/|site-packages")


def test_no_deck_names_an_install_path(course_decks):
    for deck in course_decks:
        found = INSTALL_PATH_TEXT.findall(html.unescape(deck.read_text(encoding="utf-8")))
        assert found == [], deck.name


def test_a_traceback_shown_on_purpose_is_cut_to_its_error_line(tmp_path):
    failing = slide_cell("code", "slide", "import nowhere")
    failing.metadata["tags"] = ["raises-exception"]
    failing.execution_count = 1
    frame = '  File "/home/ann/.venv/lib/python3.11/site-packages/x.py", line 3, in <module>'
    failing.outputs = [
        nbformat.v4.new_output(
            "error",
            ename="ModuleNotFoundError",
            evalue="No module named 'nowhere'",
            traceback=["Traceback (most recent call last):", frame, "ModuleNotFoundError: ..."],
        ),
        nbformat.v4.new_output(
            "stream", name="stderr", text="/root/.venv/lib/site-packages/np/core.py:7: Warning"
        ),
    ]
    notebook = nbformat.v4.new_notebook(cells=[failing], metadata={"rise": {"theme": "white"}})
    nbformat.write(notebook, tmp_path / "error.ipynb")
    [deck] = build_slides.build_all([tmp_path / "error.ipynb"], tmp_path / "slides")
    text = html.unescape(re.sub(r"<[^>]+>", "", deck.read_text(encoding="utf-8")))
    assert "ModuleNotFoundError: No module named 'nowhere'" in text
    assert "Traceback" not in text and "line 3" not in text
    assert "core.py:7: Warning" in text
    assert INSTALL_PATH_TEXT.findall(text) == []


@pytest.mark.parametrize("edition", ["student", "learner"])
def test_the_editions_keep_each_cells_slide_metadata(edition, tmp_path):
    """A cell with no slide type stays without one (and "-" stays "-") in every edition."""
    from quatlesson.course import editions

    exercise = slide_cell(
        "code", "fragment", '### BEGIN SOLUTION\nanswer = 3\n### END SOLUTION\ncheck("x", answer)'
    )
    plain = nbformat.v4.new_code_cell("print(1)")  # no slideshow entry at all
    cells = [slide_cell("markdown", "slide", "# Title"), plain, exercise]
    cells.append(slide_cell("markdown", "-", "Older: typed '-'"))
    source = tmp_path / "notebooks"
    source.mkdir()
    nbformat.write(nbformat.v4.new_notebook(cells=cells), source / "demo.ipynb")
    build = {"student": editions.write_student_edition, "learner": editions.build_learner_edition}
    build[edition](source, tmp_path / edition)
    built = json.loads((tmp_path / edition / "demo.ipynb").read_text(encoding="utf-8"))
    assert [cell["metadata"] for cell in built["cells"]] == [cell.metadata for cell in cells]
    assert "answer = ..." in "".join(built["cells"][2]["source"])


def test_a_posted_deck_has_no_import_block_on_a_slide(tmp_path):
    """06's second slide was its 30-line import block: set-up cells are skipped in decks."""
    notebook = ROOT / "notebooks" / "06_animating_rotations.ipynb"
    deck = build_slides.build_deck(notebook, tmp_path).read_text(encoding="utf-8")
    text = html.unescape(re.sub(r"<[^>]+>", "", deck))
    assert "from quatlesson.animation import" not in text
    assert "%matplotlib inline" not in text
