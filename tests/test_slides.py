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
        assert_offline_deck(deck, build_slides.deck_notebook(path))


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


# --- decks a hall can read: tall slides split, not shrunk; each edition's own cells --------


def test_a_tall_slide_is_split_into_sub_slides_not_shrunk(tmp_path):
    """At 24 px text a slide holds about 20 lines: longer markdown is cut at a paragraph
    break, a cell that would outgrow its slide starts a sub-slide, and a code cell taller
    than a slide with its output shows the output on a sub-slide of its own."""
    paragraphs = "\n\n".join(f"Paragraph {n}: " + "words " * 60 for n in range(12))
    long_code = slide_cell("code", "-", "\n".join(f"x{n} = {n}" for n in range(18)))
    long_code.outputs = [
        nbformat.v4.new_output("stream", name="stdout", text="".join(f"{n}\n" for n in range(18)))
    ]
    cells = [
        slide_cell("markdown", "slide", "# Long\n\n" + paragraphs),
        slide_cell("markdown", "slide", "# Code"),
        long_code,
        slide_cell("code", "fragment", "\n".join(f"y{n} = {n}" for n in range(16))),
    ]
    notebook = nbformat.v4.new_notebook(cells=cells, metadata={"rise": {"theme": "white"}})
    nbformat.write(notebook, tmp_path / "tall.ipynb")
    shown = build_slides.deck_notebook(tmp_path / "tall.ipynb")
    types = [build_slides.slide_type_of(cell) for cell in shown.cells]
    assert types.count("slide") == 2 and types.count("subslide") >= 4, types
    texts = [cell.source for cell in shown.cells if cell.cell_type == "markdown"]
    assert all(text.rstrip().endswith("words") for text in texts[:-2]), "cut mid-paragraph"
    assert "".join(texts).count("Paragraph") == 12
    code_only = [cell for cell in shown.cells if cell.metadata.get("transient")]
    assert len(code_only) == 1 and code_only[0].outputs and not code_only[0].source
    for cell in shown.cells:
        if build_slides.slide_type_of(cell) in ("slide", "subslide", "-"):
            assert build_slides.cell_height(cell) <= build_slides.SLIDE_PX
    [deck] = build_slides.build_all([tmp_path / "tall.ipynb"], tmp_path / "slides")
    page = deck.read_text(encoding="utf-8")
    assert page.count("<section") == expected_sections(shown)
    assert plain_words(page).count("x17 = 17") == 1  # the code once, its output apart


def test_the_deck_css_sets_text_a_hall_can_read():
    """24 px text, 20 px code and tables, a 1280x720 slide with no margin (scale 1 in a
    1280x720 window), shrunk to 0.9 at most: 18 px. The browser measures it too
    (tests/browser/test_deck_fit.py)."""
    template = (build_slides.TEMPLATES / "offline_reveal" / "index.html.j2").read_text()
    assert "var FIT_FLOOR = 0.9;" in template and "margin: 0," in template
    assert "--jp-code-font-size: 20px;" in template
    assert ".reveal table { font-size: 20px; }" in template
    assert 'scriptminsize = "20px"' in template


def editions_of(cell: dict) -> tuple[str, ...]:
    from quatlesson.course.editions import editions_of as of

    return of(cell)


def edition_notebook() -> nbformat.NotebookNode:
    """A notebook whose cells are for some editions only, and one exercise."""
    teacher = slide_cell("markdown", "-", "TEACHER-ONLY: solution(id) shows it.")
    teacher.metadata["tags"] = ["edition-teacher"]
    learner = slide_cell("markdown", "-", "LEARNER-AND-TEACHER: ask solution(id).")
    learner.metadata["tags"] = ["edition-learner", "edition-teacher"]
    student = slide_cell("markdown", "-", "STUDENT-ONLY: your teacher releases them.")
    student.metadata["tags"] = ["edition-student"]
    exercise = slide_cell(
        "code", "-", '### BEGIN SOLUTION\nanswer = 3\n### END SOLUTION\ncheck("x", answer)'
    )
    cells = [slide_cell("markdown", "slide", "# Editions"), teacher, learner, student, exercise]
    return nbformat.v4.new_notebook(cells=cells, metadata={"rise": {"theme": "white"}})


def test_each_deck_shows_the_cells_of_its_own_edition(tmp_path):
    """make teacher-slides (from notebooks/) drops the student's cells; make slides (from
    student/) keeps them and drops the teacher's."""
    from quatlesson.course import editions

    source = tmp_path / "notebooks"
    source.mkdir()
    nbformat.write(edition_notebook(), source / "demo.ipynb")
    editions.write_student_edition(source, tmp_path / "student")
    [teacher] = build_slides.build_all([source], tmp_path / "slides-teacher")
    [student] = build_slides.build_all([tmp_path / "student"], tmp_path / "slides")
    teacher_text, student_text = (deck.read_text(encoding="utf-8") for deck in (teacher, student))
    assert "TEACHER-ONLY" in teacher_text and "LEARNER-AND-TEACHER" in teacher_text
    assert "STUDENT-ONLY" not in teacher_text
    assert "STUDENT-ONLY" in student_text
    assert "TEACHER-ONLY" not in student_text and "LEARNER-AND-TEACHER" not in student_text
    [page] = build_slides.build_solution_pages([source], tmp_path / "solutions")
    assert "STUDENT-ONLY" not in page.read_text(encoding="utf-8")


def plain_words(text: str) -> str:
    """Text with markdown's and HTML's markup gone and its spaces collapsed, to compare."""
    text = html.unescape(re.sub(r"<[^>]+>", " ", text))
    return " ".join(re.sub(r"[*`$#_]", "", text).split())


def test_the_teachers_deck_says_only_what_the_teachers_edition_says(course_decks):
    """A cell of the student's edition only (e.g. 00's: solutions are released by the
    teacher) is not in the teacher's decks, built from notebooks/."""
    found = 0
    for deck, path in zip(course_decks, NOTEBOOKS):
        cells = nbformat.read(path, as_version=4).cells
        teachers = " ".join(
            plain_words(cell.source) for cell in cells if "teacher" in editions_of(cell)
        )
        text = plain_words(deck.read_text(encoding="utf-8"))
        for cell in cells:
            if "teacher" in editions_of(cell):
                continue
            for sentence in re.split(r"(?<=[.:;])\s+", plain_words(cell.source)):
                if len(sentence) > 30 and sentence not in teachers:
                    assert sentence not in text, f"{deck.name} shows {sentence!r}"
                    found += 1
    if not found:
        pytest.skip("no notebook has a cell for the student's or learner's edition only")


STORED_ALT = re.compile(r'<img src="data:image/png;base64,[^"]*" alt="([^"]*)"')


def widget_pictures(path: Path) -> list[list[str]]:
    """The alt texts of the picture stored with each widget view on a slide of ``path``."""
    cells = nbformat.read(path, as_version=4).cells
    return [
        STORED_ALT.findall(output.data.get("text/html", ""))
        for cell in cells
        if build_slides.slide_type_of(cell) != "skip"
        for output in cell.get("outputs", [])
        if build_slides.WIDGET_VIEW in output.get("data", {})
    ]


def test_each_widget_view_keeps_its_picture_and_alt_text_above_the_note(course_decks):
    """A static deck shows each widget view's stored first frame, an <img> whose alt is the
    view's description, then the Live widget note (issue 23). Needs the notebooks stored
    with their pictures (re-executed with quatlesson.widgets.ViewBox)."""
    kept, missing = 0, []
    for deck, path in zip(course_decks, NOTEBOOKS):
        page = html.unescape(deck.read_text(encoding="utf-8"))  # nbconvert writes ' for &#x27;
        for alts in widget_pictures(path):
            places = [page.find(f'alt="{html.unescape(alt)}"') for alt in alts]
            if not alts or -1 in places:
                missing.append(f"{deck.name}: {alts or 'a widget view without its picture'}")
            elif page.find(build_slides.WIDGET_NOTE, max(places)) == -1:
                missing.append(f"{deck.name}: no Live widget note after {alts}")
            else:
                kept += 1
    assert missing == [], "widget views not kept as pictures on the slides:\n" + "\n".join(missing)
    assert kept >= 10


# --- the presenter's copy (make present): a code cell too tall beside its picture --------


def picture_cell(source: str) -> nbformat.NotebookNode:
    """A code cell that printed a line and then showed a picture, as 06's sphere cells do."""
    cell = nbformat.v4.new_code_cell(source, execution_count=7)
    cell.outputs = [
        nbformat.v4.new_output("stream", name="stdout", text="printed\n"),
        nbformat.v4.new_output("display_data", data={"image/png": "", "text/plain": "<Figure>"}),
    ]
    return cell


def printed_by(*sources: str) -> str:
    """What running these cells one after the other in one namespace prints."""
    import contextlib
    import io

    namespace, out = {}, io.StringIO()
    with contextlib.redirect_stdout(out):
        for source in sources:
            exec(source, namespace)
    return out.getvalue()


def test_code_too_tall_beside_its_picture_is_cut_between_statements_into_sub_slides():
    """On a 1280x720 projector code beside its picture holds some 26 lines at 18 px: a
    taller cell becomes cells of whole statements, each fitting, that print what it printed;
    the stored outputs go with the last part, and each part after the first starts a
    sub-slide."""
    from quatlesson.course import presenting

    statements = [f"value_{n} = {n} * 2\nprint('value', value_{n})" for n in range(20)]
    cell = picture_cell("\n".join(statements) + "\nshow = value_19")
    cell.id = "sphere"
    notebook = nbformat.v4.new_notebook(cells=[cell])
    assert presenting.code_too_tall(cell)
    assert presenting.split_long_markdown(notebook) >= 1
    parts = notebook.cells
    assert all(not presenting.code_too_tall(part) for part in parts)
    limit = (presenting.SCREEN_PX - presenting.BESIDE_MARGIN_PX) / presenting.BESIDE_LINE_PX
    assert all(
        presenting.wrapped_lines(part["source"], presenting.BESIDE_CHARACTERS) <= limit
        for part in parts
    )
    assert printed_by(*(part["source"] for part in parts)) == printed_by(cell.source)
    assert [len(part["outputs"]) for part in parts] == [0] * (len(parts) - 1) + [2]
    assert [presenting.slide_type_of(part) for part in parts[1:]] == ["subslide"] * (len(parts) - 1)
    assert [part["id"] for part in parts] == ["sphere"] + [
        f"sphere-{n}" for n in range(2, len(parts) + 1)
    ]


@pytest.mark.parametrize(
    "source",
    [
        # an exercise: the learner's edition rewrites it, so it stays whole
        "\n".join(f"x{n} = {n}" for n in range(30)) + "\nanswer = x0\ncheck('an-id', answer)",
        # IPython's own lines: Python cannot read them, so nothing tells where a statement ends
        "%time x = 1\n" + "\n".join(f"x{n} = {n}" for n in range(30)),
        # each line but the last shows a value: a cut there would show it on the slide
        "\n".join(f"x{n}" for n in range(30)) + "\ny = 1",
        # beside no picture: not this rule's to cut
        None,
    ],
)
def test_code_that_cannot_be_cut_the_same_way_stays_one_cell(source):
    from quatlesson.course import presenting

    if source is None:
        cell = nbformat.v4.new_code_cell("\n".join(f"x{n} = {n}" for n in range(40)))
    else:
        cell = picture_cell(source)
    assert presenting.code_parts(cell) == [cell]


def test_06s_sphere_cell_is_cut_in_the_presenters_copy_and_no_exercise_is(tmp_path):
    """06's picture of the three paths and the whole great circle (21 lines of code, 30 as
    they wrap beside the picture) made a live slide 760 px tall on a 720 px screen."""
    from quatlesson.course import presenting

    presenting.stage_source(ROOT / "notebooks", tmp_path)
    staged = json.loads((tmp_path / "06_animating_rotations.ipynb").read_text(encoding="utf-8"))
    parts = [cell for cell in staged["cells"] if cell.get("id", "").startswith("37ee2017")]
    assert len(parts) >= 2
    assert not any(presenting.code_too_tall(part) for part in parts)
    assert "great_circles=whole" in "".join(parts[-1]["source"])

    def exercises(cells: list[dict]) -> list[str]:
        texts = ["".join(cell["source"]) for cell in cells if cell["cell_type"] == "code"]
        return [text for text in texts if "check(" in text]

    for path in NOTEBOOKS:
        notebook = json.loads(path.read_text(encoding="utf-8"))
        built = json.loads((tmp_path / path.name).read_text(encoding="utf-8"))
        assert exercises(built["cells"]) == exercises(notebook["cells"]), path.name


def test_a_widgets_picture_leaves_room_for_the_code_above_it():
    """00's dot-product widget is called under its import (3 lines of code): its picture at
    the height a one-line call leaves made a live slide 741 px tall on a 720 px screen."""
    from quatlesson.course import presenting

    def picture_room(source: str) -> int:
        """The px the widget cell's picture leaves for the rest of its slide."""
        cell = nbformat.v4.new_code_cell(source)
        cell.outputs = [nbformat.v4.new_output("display_data", data={presenting.WIDGET_VIEW: {}})]
        notebook = nbformat.v4.new_notebook(cells=[cell])
        presenting.set_for_presenting(notebook)
        styles = cell.metadata[presenting.STYLES_KEY]["styles"]
        height = styles[f"{presenting.WIDGET_BOX} > .widget-image"]["max-height"]
        return int(re.fullmatch(r"calc\(100vh - (\d+)px\)", height).group(1))

    one_line = picture_room("sphere_widget()")
    under_its_import = picture_room(
        "from quatlesson.widgets.vectors import dot_cross_frame, dot_cross_widget\n\n"
        "dot_cross_widget()"
    )
    assert one_line == 80  # as before: the slides of 03 and 06 measured to fit with it
    assert under_its_import >= one_line + 2 * presenting.LINE_PX


# --- the presenter's copy: a code cell too tall with its outputs --------------------------


def printing_cell(source: str, printed_lines: int, picture: bool) -> nbformat.NotebookNode:
    """A code cell that printed ``printed_lines`` lines, and then showed a picture or not."""
    cell = nbformat.v4.new_code_cell(source, execution_count=3)
    cell.outputs = [
        nbformat.v4.new_output("stream", name="stdout", text="a line\n" * printed_lines)
    ]
    if picture:
        cell.outputs.append(
            nbformat.v4.new_output("display_data", data={"image/png": "", "text/plain": "<Figure>"})
        )
    return cell


def test_a_picture_drawn_after_much_printing_goes_on_a_sub_slide_of_its_own():
    """07's four path readouts then a picture: a live slide 1356 px tall on 720. The cell is
    cut before the statement that draws the picture; the printing stays on the slide, the
    picture (and its statement) start the next sub-slide, and the two print what it did."""
    from quatlesson.course import presenting

    source = "for n in range(4):\n    print('readout', n)\n    print('more')\nshow = 'picture'"
    cell = printing_cell(source, printed_lines=14, picture=True)
    cell.id = "paths"
    notebook = nbformat.v4.new_notebook(cells=[cell])
    assert presenting.output_too_tall(cell) and not presenting.code_too_tall(cell)
    assert presenting.split_long_markdown(notebook) == 1
    printing, picture = notebook.cells
    assert printing["source"].startswith("for n") and picture["source"] == "show = 'picture'"
    assert [o["output_type"] for o in printing["outputs"]] == ["stream"]
    assert [o["output_type"] for o in picture["outputs"]] == ["display_data"]
    assert presenting.slide_type_of(printing) is None
    assert presenting.slide_type_of(picture) == "subslide"
    assert picture["id"] == "paths-2"
    assert printed_by(printing["source"], picture["source"]) == printed_by(source)
    assert not any(presenting.output_too_tall(part) for part in notebook.cells)


def test_a_long_table_building_cell_prints_its_table_on_the_next_sub_slide():
    """07's 25-line cell building a table and printing it: a live slide 1027 px tall. It is
    cut between statements until each part fits, the print (and the stored table) last."""
    from quatlesson.course import presenting

    rows = "rows = [\n" + "".join(f"    ['row {n}', {n}],\n" for n in range(14)) + "]\n"
    source = "header = ['name', 'value']\nwidth = 8\n" + rows + "print(header, rows)"
    cell = printing_cell(source, printed_lines=6, picture=False)
    assert presenting.output_too_tall(cell)
    parts = presenting.output_parts(cell)
    assert len(parts) >= 2
    assert parts[-1]["source"] == "print(header, rows)"
    assert [len(part["outputs"]) for part in parts] == [0] * (len(parts) - 1) + [1]
    assert [presenting.slide_type_of(part) for part in parts[1:]] == ["subslide"] * (len(parts) - 1)
    assert printed_by(*(part["source"] for part in parts)) == printed_by(source)
    assert not any(presenting.output_too_tall(part) for part in parts)


def test_code_alone_taller_than_the_screen_is_set_at_18_px():
    """07's table of 24 lines in one statement: no cut shortens it, so its code is set at
    18 px (25.2 px a line: it fits); shorter code stays at the deck's 20 px."""
    from quatlesson.course import presenting

    rows = "rows = [\n" + "".join(f"    ['row {n}', {n}],\n" for n in range(22)) + "]\n"
    tall, short = nbformat.v4.new_code_cell(rows), nbformat.v4.new_code_cell("rows = []")
    notebook = nbformat.v4.new_notebook(cells=[tall, short])
    presenting.set_for_presenting(notebook)

    def code_font(cell) -> str | None:
        styles = cell.metadata[presenting.STYLES_KEY]["styles"]
        return styles[".jp-InputArea .cm-content"].get("font-size")

    assert (code_font(tall), code_font(short)) == ("18px", None)
    lines = presenting.wrapped_lines(rows, presenting.SLIDE_CHARACTERS)
    assert lines * presenting.BESIDE_LINE_PX + presenting.SLIDE_MARGIN_PX <= presenting.SCREEN_PX


@pytest.mark.parametrize(
    "cell",
    [
        # an exercise: the learner's edition rewrites it
        printing_cell("x = 1\nprint(x)\nanswer = x\ncheck('an-id', answer)", 30, picture=False),
        # a set-up cell is no slide
        printing_cell("import math\nimport cmath", 30, picture=False),
        # a short cell fits as it is
        printing_cell("x = 1\nprint(x)", 3, picture=True),
        # one statement: nowhere to cut
        printing_cell("print('\\n'.join(map(str, range(30))))", 30, picture=False),
    ],
)
def test_a_cell_that_fits_or_cannot_be_cut_stays_whole(cell):
    from quatlesson.course import presenting

    assert presenting.output_parts(cell) == [cell]


def test_07s_tall_cells_are_cut_in_the_presenters_copy(tmp_path):
    """In the staged 07 no code cell is taller than the screen with its outputs (code alone
    is set at 18 px), and its
    pictures drawn after the readouts (the paths, the gimbal) are on sub-slides of their own."""
    from quatlesson.course import presenting

    presenting.stage_source(ROOT / "notebooks", tmp_path)
    staged = json.loads((tmp_path / "07_the_alternatives.ipynb").read_text(encoding="utf-8"))
    source = json.loads((ROOT / "notebooks" / "07_the_alternatives.ipynb").read_text())
    tall = [cell for cell in source["cells"] if presenting.output_too_tall(cell)]
    assert tall, "07 has no tall cell any more: this test checks nothing"
    still = [cell for cell in staged["cells"] if presenting.output_too_tall(cell)]
    # what no cut shortens is code alone, set at 18 px
    assert all(presenting.code_alone_too_tall(c) and not c["outputs"] for c in still), still
    pictures_alone = [
        cell
        for cell in staged["cells"]
        if presenting.has_picture(cell)
        and presenting.slide_type_of(cell) == "subslide"
        and all("image/png" in o.get("data", {}) for o in cell["outputs"])
        and "-" in cell.get("id", "")
    ]
    assert len(pictures_alone) >= 2


def test_the_students_first_cell_with_its_student_line_is_skipped_in_the_decks():
    """07's student's edition's first cell (imports and the student line) was 845 px tall
    on a posted deck's 720: a set-up cell, with the student line, is not a slide."""
    from quatlesson.course.editions import STUDENT_LINES
    from quatlesson.course.slide_layout import is_set_up_cell

    imports = "%matplotlib inline\nimport numpy as np\nfrom quatlesson import Quaternion\n"
    first = {"cell_type": "code", "metadata": {}, "source": imports + "\n".join(STUDENT_LINES)}
    assert is_set_up_cell(first)
    only_student = {"cell_type": "code", "metadata": {}, "source": "\n".join(STUDENT_LINES)}
    assert not is_set_up_cell(only_student)  # no import: not a set-up cell
    work = {"cell_type": "code", "metadata": {}, "source": imports + "student = None\nq = 1"}
    assert not is_set_up_cell(work)
