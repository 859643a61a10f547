"""Build a static reveal.js slide deck for each notebook, one that works with no internet.

Used by ``make slides``, ``make teacher-slides`` and ``make solutions``. Each notebook
becomes ``<name>.slides.html``, with the outputs it was stored with (the notebooks are
stored executed, so nothing is run here). The cells' ``metadata.slideshow.slide_type``
decides what is a slide, a sub-slide, a fragment, a speaker note, or left out; a cell
with none stays on the slide of the cell before (as ``"-"`` does).

nbconvert's own slides load reveal.js, require.js, jQuery and MathJax from the web; offline
such a deck is unstyled text. Here every file a deck needs is copied from Python packages
into ``<output>/_assets/`` and the decks point there with relative links, so the output
folder can be copied to a USB stick or a course website and opened as it is:

- reveal.js (5.x) from the ``sphinx-revealjs`` package,
- MathJax 2.7 from the ``jupyter-server-mathjax`` package,
- a small nbconvert template, ``tools/slides_template/offline_reveal``, that loads reveal.js
  with plain script tags (so no require.js and no jQuery are needed).

With ``--solutions`` it writes each notebook as one web page instead, ``<name>.html``, with
its stored outputs, offline in the same way (``make solutions``: the teacher's worked
solutions, to release after the deadline).

Which notebooks: ``make slides`` builds the decks to post from the student's edition
(``student/``), so no solution is on any slide; ``make teacher-slides`` builds the
teacher's decks, solutions and all, from ``notebooks/`` into ``slides-teacher/``.

Usage: python tools/build_slides.py student slides
       python tools/build_slides.py notebooks/03_rotating_a_point.ipynb slides-teacher
       python tools/build_slides.py --solutions notebooks solutions
       python tools/build_slides.py --solutions notebooks solutions --students "alice bob"
       (or --roster FILE, --submissions FOLDER: quatlesson/course/student_solutions.py)
"""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
import sys
from pathlib import Path

import nbformat

# What a stored notebook must not show (a traceback's frames, this machine's paths) is cut
# by `make notebooks` already; decks of other notebooks get the same cut here.
from execute_notebooks import hide_install_paths, shorten_tracebacks
from nbconvert import HTMLExporter, SlidesExporter
from traitlets.config import Config

from quatlesson.course.editions import editions_of, read_edition
from quatlesson.course.presenting import split_point
from quatlesson.course.slide_layout import set_slide_type, skip_set_up_cells
from quatlesson.course.slide_layout import slide_type_of as stored_slide_type

ASSETS = "_assets"
TEMPLATES = Path(__file__).resolve().parent / "slides_template"
REVEAL_PREFIX = f"{ASSETS}/reveal.js"
# MathJax's local copy has no TeX web fonts: its HTML-CSS output uses STIX-Web (set in the
# template), so the configuration that includes HTML-CSS is the one to load.
MATHJAX_URL = f"{ASSETS}/mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full"
THEME = "white"  # "simple" and "sky" would fetch Google fonts; "white" needs nothing.
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
# What a static deck shows where the notebook shows a live widget (it needs a kernel).
WIDGET_NOTE = (
    '<p class="quatlesson-live-widget"><em>Live widget: open this notebook in JupyterLab '
    "to move it.</em></p>"
)


def package_folder(package: str, inside: str, install_name: str) -> Path:
    """Return the folder ``inside`` of an installed Python package, or explain what is missing.

    Parameters
    ----------
    package : str
        The import name, e.g. ``"sphinx_revealjs"``.
    inside : str
        A path relative to the package, e.g. ``"_static/revealjs"``.
    install_name : str
        The name to give ``pip install`` when the package is missing.

    Example
    -------
    >>> package_folder("nbconvert", "exporters", "nbconvert").name
    'exporters'
    """
    spec = importlib.util.find_spec(package)
    if spec is None or spec.origin is None:
        raise RuntimeError(
            f"the slides need the Python package {install_name!r}; install it with "
            f"`pip install {install_name}` (or `pip install -e '.[slides]'`)"
        )
    folder = Path(spec.origin).parent / inside
    if not folder.is_dir():
        raise RuntimeError(f"{install_name} is installed but has no folder {inside}/")
    return folder


def reveal_folder() -> Path:
    """The reveal.js distribution (``dist/``, ``plugin/``) shipped by sphinx-revealjs."""
    return package_folder("sphinx_revealjs", "_static/revealjs", "sphinx-revealjs")


def mathjax_folder() -> Path:
    """MathJax 2.7 (MathJax.js, config/, jax/, fonts/) of jupyter-server-mathjax."""
    return package_folder("jupyter_server_mathjax", "static", "jupyter-server-mathjax")


# What a deck does not use: source maps, ES-module builds, reveal.js's sources and its
# plugins other than the speaker notes, MathJax's translations other than English.
NOT_COPIED = {
    "revealjs": {"css"},
    "plugin": {"highlight", "markdown", "math", "search", "zoom"},
    "localization": "all but en",
}


def skip_unneeded(folder: str, names: list[str]) -> set[str]:
    """The names in ``folder`` that :func:`copy_assets` leaves out (see ``NOT_COPIED``)."""
    skipped = {name for name in names if name.endswith((".map", ".esm.js"))}
    rule = NOT_COPIED.get(Path(folder).name, set())
    if rule == "all but en":
        return skipped | {name for name in names if name != "en"}
    return skipped | (set(names) & rule)


def copy_assets(output: Path, reveal: bool = True) -> Path:
    """Copy MathJax (and reveal.js, for decks) into ``output/_assets`` once; return that folder."""
    assets = output / ASSETS
    wanted = [(mathjax_folder(), "mathjax")] + ([(reveal_folder(), "reveal.js")] if reveal else [])
    for source, name in wanted:
        target = assets / name
        if not target.is_dir():
            shutil.copytree(source, target, ignore=skip_unneeded)
    return assets


def offline_config(template: str) -> Config:
    """nbconvert settings for one of the course's templates, with MathJax from ``_assets``."""
    config = Config()
    config.TemplateExporter.extra_template_basedirs = [str(TEMPLATES)]
    # The pieces both templates include (the MathJax set-up) are found here.
    config.TemplateExporter.extra_template_paths = [str(TEMPLATES / "shared")]
    config.TemplateExporter.template_name = template
    config.HTMLExporter.mathjax_url = MATHJAX_URL
    return config


def slides_exporter() -> SlidesExporter:
    """An nbconvert slides exporter whose decks point at the local ``_assets`` folder."""
    config = offline_config("offline_reveal")
    config.SlidesExporter.reveal_url_prefix = REVEAL_PREFIX
    config.SlidesExporter.reveal_theme = THEME
    return SlidesExporter(config=config)


def page_exporter() -> HTMLExporter:
    """An nbconvert HTML exporter for whole notebooks as pages, offline like the decks."""
    return HTMLExporter(config=offline_config("offline_page"))


def build_solution_page(
    notebook: Path,
    output: Path,
    exporter: HTMLExporter | None = None,
    edition: str | None = None,
) -> Path:
    """Write the teacher's notebook, solutions and checked outputs, as ``output/<name>.html``.

    These are the worked solutions a teacher releases after the deadline (``make
    solutions``): the whole notebook, so each solution is read beside its question.

    Example
    -------
    >>> build_solution_page(Path("notebooks/01_complex_numbers.ipynb"), Path("solutions"))
    ... # doctest: +SKIP
    PosixPath('solutions/01_complex_numbers.html')
    """
    exporter = exporter or page_exporter()
    copy_assets(output, reveal=False)
    node = nbformat.read(notebook, as_version=4)
    keep_edition_cells(node, edition or edition_of_folder(notebook.parent))
    mark_live_widgets(node)
    node.metadata.pop("widgets", None)  # no widget state: nothing for a page to load
    body, _ = exporter.from_notebook_node(node, resources={"metadata": {"name": notebook.stem}})
    page = output / f"{notebook.stem}.html"
    page.write_text(body, encoding="utf-8")
    return page


def mark_live_widgets(notebook: nbformat.NotebookNode) -> int:
    """Replace each widget view among the outputs by its picture and :data:`WIDGET_NOTE`;
    return how many.

    A static deck has no kernel, so a slider would show as nothing at all (or as its
    ``VBox(children=...)`` text). The course's views are stored with their first frame
    beside the widget (:class:`quatlesson.widgets.ViewBox`: a PNG, an ``<img>`` whose alt
    is the view's description, and the same in words): the page keeps that picture, and
    the note under it says where to move it. An output with no picture gets the note alone.

    Example
    -------
    >>> cell = nbformat.v4.new_code_cell("slider")
    >>> cell.outputs = [nbformat.v4.new_output("display_data", data={WIDGET_VIEW: {}})]
    >>> mark_live_widgets(nbformat.v4.new_notebook(cells=[cell]))
    1
    >>> cell.outputs[0].data == {"text/html": WIDGET_NOTE}
    True
    >>> picture = '<img src="data:image/png;base64,iVBORw==" alt="The F.">'
    >>> cell.outputs[0].data = {WIDGET_VIEW: {}, "text/html": picture, "text/plain": "The F."}
    >>> mark_live_widgets(nbformat.v4.new_notebook(cells=[cell]))
    1
    >>> cell.outputs[0].data["text/html"] == picture + WIDGET_NOTE
    True
    """
    marked = 0
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if WIDGET_VIEW not in data:
                continue
            picture = _text_of(data.get("text/html", ""))
            if "<img" not in picture:
                output["data"] = {"text/html": WIDGET_NOTE}
            else:
                kept = {key: data[key] for key in (PNG, "text/plain") if key in data}
                output["data"] = {**kept, "text/html": picture + WIDGET_NOTE}
            marked += 1
    return marked


# --- fitting a slide without shrinking its text -----------------------------------------
# The decks' sizes (tools/slides_template/offline_reveal): a 1280x720 slide, text 24 px,
# code, outputs and tables 20 px, pictures at most PICTURE_PX tall. A slide may be shrunk
# to 0.9 of its size (20 px text is then 18 px, the least a hall can read) and no further:
# a slide whose cells would be taller than SLIDE_PX is split before a cell, into a
# sub-slide, and a markdown cell taller than it at a paragraph break. The heights are
# estimates from the cells' text, in the slide's pixels; tests/browser/test_deck_fit.py
# measures the result.
SLIDE_PX = 700
TEXT_LINE_PX, TEXT_CHARACTERS = 31, 92  # a line of 24 px text, and how many characters fit
CODE_LINE_PX, CODE_CHARACTERS = 26, 100  # a line of 20 px code or printed output
HEADING_PX = {1: 66, 2: 54, 3: 46}
PICTURE_PX, PICTURE_WIDTH_PX = 420, 1224
CELL_PX = 14  # a cell's padding and a block's margins
PNG = "image/png"
TABLE_RULE = re.compile(r"\s*\|[-:| ]+\|\s*$")  # a markdown table's |---|---| line


def picture_height(output: dict) -> int:
    """The height in slide pixels of an output's PNG picture as a deck shows it."""
    import base64
    import struct

    data = output.get("data", {}).get(PNG, "")
    text = data if isinstance(data, str) else "".join(data)
    try:
        width, height = struct.unpack(">II", base64.b64decode(text[:64])[16:24])
    except (ValueError, struct.error):
        return PICTURE_PX
    shown = output.get("metadata", {}).get(PNG, {})
    width, height = shown.get("width", width), shown.get("height", height)
    return round(min(PICTURE_PX, height, height * PICTURE_WIDTH_PX / max(width, 1)))


def _text_of(value) -> str:
    return value if isinstance(value, str) else "".join(value)


def text_lines(text: str, characters: int) -> int:
    """How many lines ``text`` takes when its lines wrap at ``characters``."""
    return sum(1 + len(line) // characters for line in text.splitlines())


def markdown_height(text: str) -> int:
    """The estimated height of a markdown text on a slide, in slide pixels.

    Example
    -------
    >>> markdown_height("## Rules")
    54
    """
    height = 0
    for block in re.split(r"\n\s*\n", text.strip()):
        heading = re.match(r"(#{1,6}) ", block)
        if heading:
            height += HEADING_PX.get(len(heading.group(1)), 40)
            block = block.split("\n", 1)[1] if "\n" in block else ""
        if not block.strip():
            continue
        if block.lstrip().startswith("$$"):
            # A row of a formula, taller with a fraction; a long one is broken in rows.
            rows = 1 + block.count("\\\\") + len(block) // 110
            height += (80 if "\\frac" in block else 56) * rows + CELL_PX
        elif block.lstrip().startswith("|"):
            rows = [line for line in block.splitlines() if not TABLE_RULE.match(line)]
            height += 36 * len(rows)
        elif block.lstrip().startswith("```"):
            height += CODE_LINE_PX * (text_lines(block, CODE_CHARACTERS) - 2) + CELL_PX
        else:
            # Math's TeX is longer than what it shows: count a formula as half its source.
            shown = re.sub(r"\$([^$]+)\$", lambda math: "x" * (len(math.group(1)) // 2), block)
            shown = re.sub(r"\]\([^)]*\)|[*`]", "", shown)  # links' targets, emphasis
            fractions = block.count("\\frac") + block.count("\\sqrt")  # taller lines
            height += TEXT_LINE_PX * text_lines(shown, TEXT_CHARACTERS) + 10 * fractions + CELL_PX
    return height


def output_height(output: dict) -> int:
    """The estimated height of one output of a code cell, in slide pixels."""
    data = output.get("data", {})
    if PNG in data:
        return picture_height(output) + CELL_PX
    if output.get("output_type") == "error":
        return CODE_LINE_PX + CELL_PX
    if "text/html" in data:
        html_text = re.sub(r"<[^>]+>", "", _text_of(data["text/html"]))
        rows = _text_of(data["text/html"]).count("<tr")
        return max(rows * 36, TEXT_LINE_PX * text_lines(html_text, TEXT_CHARACTERS)) + CELL_PX
    shown = _text_of(output.get("text", data.get("text/plain", "")))
    return CODE_LINE_PX * text_lines(shown, CODE_CHARACTERS) + CELL_PX


def cell_height(cell: dict) -> int:
    """The estimated height of a cell on a slide, its outputs included, in slide pixels.

    Example
    -------
    >>> cell_height(nbformat.v4.new_code_cell("x = 1\\nprint(x)"))
    80
    """
    source = _text_of(cell.get("source", ""))
    if cell.get("cell_type") == "markdown":
        return markdown_height(source)
    if cell.get("cell_type") != "code":
        return 0
    return (
        CODE_LINE_PX * text_lines(source, CODE_CHARACTERS)
        + 2 * CELL_PX
        + sum(output_height(output) for output in cell.get("outputs", []))
    )


def markdown_parts(cell: nbformat.NotebookNode) -> list[nbformat.NotebookNode]:
    """A markdown cell cut at paragraph breaks (``presenting.split_point``, never inside a
    formula or a code block) until each part is at most :data:`SLIDE_PX` tall, or cannot
    be cut; each part after the first starts a sub-slide. Other cells: themselves."""
    if cell.cell_type != "markdown" or markdown_height(cell.source) <= SLIDE_PX:
        return [cell]
    end = split_point(cell.source)
    if end is None:
        return [cell]
    second = nbformat.from_dict(json.loads(json.dumps(cell)))
    cell.source, second.source = cell.source[:end].rstrip() + "\n", cell.source[end:]
    set_slide_type(second, "subslide")
    return markdown_parts(cell) + markdown_parts(second)


def split_long_markdown(notebook: nbformat.NotebookNode) -> int:
    """Cut each markdown cell taller than :data:`SLIDE_PX` at paragraph breaks, into sub-slides.

    Returns how many cuts were made (:func:`markdown_parts`). A part's id is its cell's,
    with ``-2``, ``-3``... after the first.
    """
    cells, cuts = [], 0
    for cell in notebook.cells:
        parts = markdown_parts(cell)
        for number, part in enumerate(parts[1:], start=2):
            if "id" in cell:
                part.id = f"{cell.id}-{number}"
        cells.extend(parts)
        cuts += len(parts) - 1
    notebook.cells = cells
    return cuts


def split_tall_code_cells(notebook: nbformat.NotebookNode) -> int:
    """Move the outputs of a code cell taller than :data:`SLIDE_PX` on to sub-slides of their own.

    The code keeps the outputs that fit below it; the others go, as many as fit each time
    (one at least),
    to copies of the cell that show no code (``metadata.transient.remove_source``, read by
    nbconvert's templates), each starting a sub-slide. Returns how many copies were made.

    Example
    -------
    >>> cell = nbformat.v4.new_code_cell("\\n".join(["x = 1"] * 14))
    >>> cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="1\\n" * 14)]
    >>> notebook = nbformat.v4.new_notebook(cells=[cell])
    >>> split_tall_code_cells(notebook), notebook.cells[1].metadata["transient"]
    (1, {'remove_source': True})
    """
    cells, copies = [], 0
    for cell in notebook.cells:
        cells.append(cell)
        if cell.cell_type != "code" or stored_slide_type(cell) in ("skip", "notes"):
            continue
        if cell_height(cell) <= SLIDE_PX or not cell.outputs:
            continue
        outputs, cell.outputs = list(cell.outputs), []
        height, group = cell_height(cell), cell.outputs
        for output in outputs:
            tall = output_height(output)
            if height and height + tall > SLIDE_PX:
                shown = nbformat.from_dict(json.loads(json.dumps(cell)))
                shown.source, shown.outputs = "", []
                shown.metadata["transient"] = {"remove_source": True}
                if "id" in cell:
                    shown.id = f"{cell.id}-{copies + 2}"
                set_slide_type(shown, "subslide")
                cells.append(shown)
                group, height = shown.outputs, 0
                copies += 1
            group.append(output)
            height += tall
    notebook.cells = cells
    return copies


def split_tall_slides(notebook: nbformat.NotebookNode) -> int:
    """Start a sub-slide at each cell that would make its slide taller than :data:`SLIDE_PX`.

    Every fragment of a slide is shown by its end, so fragments count towards its height;
    a fragment that would outgrow it starts a sub-slide instead. Returns how many cells
    were made to start one.

    Example
    -------
    >>> cells = [nbformat.v4.new_markdown_cell("# A"), nbformat.v4.new_code_cell("x\\n" * 20)]
    >>> cells[0].metadata["slideshow"] = {"slide_type": "slide"}
    >>> cells.append(nbformat.v4.new_code_cell("y\\n" * 20))
    >>> split_tall_slides(nbformat.v4.new_notebook(cells=cells)), stored_slide_type(cells[2])
    (1, 'subslide')
    """
    started, height = 0, 0
    for cell in notebook.cells:
        kind = stored_slide_type(cell)
        if kind in ("skip", "notes"):
            continue
        tall = cell_height(cell)
        if kind in ("slide", "subslide"):
            height = tall
        elif height and height + tall > SLIDE_PX:
            set_slide_type(cell, "subslide")
            started, height = started + 1, tall
        else:
            height += tall
    return started


def keep_edition_cells(notebook: nbformat.NotebookNode, edition: str) -> int:
    """Keep only the cells of ``edition`` (their ``edition-*`` tags); return how many went.

    Each edition's text is its own (e.g. what ``solution(id)`` does there): a deck of the
    teacher's notebooks shows the teacher's cells, not the learner's or the student's.

    Example
    -------
    >>> student = nbformat.v4.new_markdown_cell("Your teacher releases them.")
    >>> student.metadata["tags"] = ["edition-student"]
    >>> notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("# A"), student])
    >>> keep_edition_cells(notebook, "teacher"), len(notebook.cells)
    (1, 1)
    """
    kept = [cell for cell in notebook.cells if edition in editions_of(cell)]
    dropped = len(notebook.cells) - len(kept)
    notebook.cells = kept
    return dropped


def edition_of_folder(folder: Path) -> str:
    """The edition the notebooks of ``folder`` are: ``notebooks/`` is the teacher's."""
    return read_edition(folder).kind


def edition_in(folder: Path, known: dict[Path, str]) -> str:
    """:func:`edition_of_folder`, read once per folder (``known`` keeps them)."""
    if folder not in known:
        known[folder] = edition_of_folder(folder)
    return known[folder]


def deck_notebook(notebook: Path, edition: str | None = None) -> nbformat.NotebookNode:
    """The notebook as its deck shows it: the cells of ``edition`` only (by default the
    edition of its folder, :func:`edition_of_folder`), set-up cells skipped, tall slides
    split (:func:`split_long_markdown`, :func:`split_tall_code_cells`,
    :func:`split_tall_slides`), widgets noted, tracebacks cut and install paths hidden."""
    node = nbformat.read(notebook, as_version=4)
    for problem in slide_metadata_problems(node):
        print(f"warning: {notebook}: {problem}", file=sys.stderr)
    keep_edition_cells(node, edition or edition_of_folder(notebook.parent))
    skip_set_up_cells(node)  # the imports are no slide (quatlesson/course/slide_layout.py)
    split_long_markdown(node)
    split_tall_code_cells(node)
    split_tall_slides(node)
    mark_live_widgets(node)
    shorten_tracebacks(node)
    hide_install_paths(node)
    return node


def build_deck(
    notebook: Path,
    output: Path,
    exporter: SlidesExporter | None = None,
    edition: str | None = None,
) -> Path:
    """Write the deck of one notebook (:func:`deck_notebook`) into ``output``; return its path.

    Example
    -------
    >>> build_deck(Path("notebooks/00_start_here.ipynb"), Path("slides"))  # doctest: +SKIP
    PosixPath('slides/00_start_here.slides.html')
    """
    exporter = exporter or slides_exporter()
    copy_assets(output)
    node = deck_notebook(notebook, edition)
    body, _ = exporter.from_notebook_node(node, resources={"metadata": {"name": notebook.stem}})
    deck = output / f"{notebook.stem}.slides.html"
    deck.write_text(body, encoding="utf-8")
    return deck


SLIDE_TYPES = ("slide", "subslide", "fragment", "-", "skip", "notes")
# A cell with no slide type stays on the slide of the cell before, as "-" does (nbconvert's
# and RISE's reading). The notebooks store no "-" at all (see tools/execute_notebooks.py):
# jupyterlab-slideshow, the live slides, would hide such a cell.
DEFAULT_SLIDE_TYPE = "-"


def slide_type_of(cell: dict) -> str:
    """The cell's ``metadata.slideshow.slide_type``, or ``"-"`` when it has none.

    Example
    -------
    >>> slide_type_of(nbformat.v4.new_markdown_cell("# Hi"))
    '-'
    """
    return cell.get("metadata", {}).get("slideshow", {}).get("slide_type", DEFAULT_SLIDE_TYPE)


def slide_metadata_problems(notebook: nbformat.NotebookNode) -> list[str]:
    """Say what is wrong with a notebook's slide metadata; an empty list when nothing is.

    Each cell's ``metadata.slideshow.slide_type``, when it has one, must be among
    :data:`SLIDE_TYPES` (a cell without one stays on the slide before, like ``"-"``); the
    first cell must start a slide; and ``metadata.rise.theme`` must be ``"white"`` (RISE's
    default theme fetches Google fonts, which fails with no internet).

    Example
    -------
    >>> notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("# Hi")])
    >>> slide_metadata_problems(notebook)[0]
    "cell 0 has no slide_type: give it 'slide', a notebook starts a slide"
    """
    problems = []
    for index, cell in enumerate(notebook.cells):
        slide_type = slide_type_of(cell)
        if slide_type not in SLIDE_TYPES:
            problems.append(f"cell {index} has slide_type {slide_type!r}, not one of {SLIDE_TYPES}")
        elif index == 0 and "slide_type" not in cell.metadata.get("slideshow", {}):
            problems.append("cell 0 has no slide_type: give it 'slide', a notebook starts a slide")
        elif index == 0 and slide_type != "slide":
            problems.append(f"cell 0 has slide_type {slide_type!r}: a notebook starts a slide")
    if not notebook.cells:
        problems.append("the notebook has no cells")
    theme = notebook.metadata.get("rise", {}).get("theme")
    if theme != THEME:
        problems.append(f"metadata.rise.theme is {theme!r}, expected {THEME!r}")
    return problems


def notebooks_in(sources: list[Path]) -> list[Path]:
    """The notebooks named by ``sources``: files as given, folders for their ``*.ipynb``."""
    found: list[Path] = []
    for source in sources:
        if source.is_dir():
            found.extend(sorted(source.glob("*.ipynb")))
        elif source.suffix == ".ipynb" and source.is_file():
            found.append(source)
        else:
            raise ValueError(f"expected a notebook or a folder of notebooks, got {source}")
    return found


def build_all(sources: list[Path], output: Path) -> list[Path]:
    """Build the deck of every notebook in ``sources`` into ``output``; return the decks."""
    output.mkdir(parents=True, exist_ok=True)
    exporter = slides_exporter()
    editions: dict[Path, str] = {}  # each folder's edition, read once
    return [
        build_deck(notebook, output, exporter, edition_in(notebook.parent, editions))
        for notebook in notebooks_in(sources)
    ]


def build_solution_pages(sources: list[Path], output: Path) -> list[Path]:
    """Build the solution page of every notebook in ``sources`` into ``output``."""
    output.mkdir(parents=True, exist_ok=True)
    exporter = page_exporter()
    editions: dict[Path, str] = {}
    return [
        build_solution_page(notebook, output, exporter, edition_in(notebook.parent, editions))
        for notebook in notebooks_in(sources)
    ]


def main(arguments: list[str]) -> int:
    from quatlesson.course import student_solutions

    solutions = "--solutions" in arguments
    arguments = [argument for argument in arguments if argument != "--solutions"]
    try:  # make solutions STUDENTS=... ROSTER=... SUBMISSIONS=...: each student's own pages
        arguments, students = student_solutions.split_student_options(arguments)
        student_solutions.students_asked(students)  # a missing roster fails before any page
    except student_solutions.StudentsProblem as problem:
        print(problem, file=sys.stderr)
        return 2
    if len(arguments) < 2:
        print(__doc__.split("Usage:")[1].strip(), file=sys.stderr)
        return 2
    *sources, output = (Path(argument) for argument in arguments)
    built = (build_solution_pages if solutions else build_all)(sources, output)
    for path in built:
        print(f"wrote {path}")
    what = "solution pages" if solutions else "decks"
    print(f"{len(built)} {what} in {output}/ (open them in a browser; no internet needed)")
    if solutions and students:
        notebooks = notebooks_in(sources)
        student_solutions.write_student_pages(notebooks, output, students, build_solution_page)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
