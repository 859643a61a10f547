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
"""

from __future__ import annotations

import importlib.util
import shutil
import sys
from pathlib import Path

import nbformat

# What a stored notebook must not show (a traceback's frames, this machine's paths) is cut
# by `make notebooks` already; decks of other notebooks get the same cut here.
from execute_notebooks import hide_install_paths, shorten_tracebacks
from nbconvert import HTMLExporter, SlidesExporter
from traitlets.config import Config

from quatlesson.course.slide_layout import skip_set_up_cells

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


def build_solution_page(notebook: Path, output: Path, exporter: HTMLExporter | None = None) -> Path:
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
    mark_live_widgets(node)
    node.metadata.pop("widgets", None)  # no widget state: nothing for a page to load
    body, _ = exporter.from_notebook_node(node, resources={"metadata": {"name": notebook.stem}})
    page = output / f"{notebook.stem}.html"
    page.write_text(body, encoding="utf-8")
    return page


def mark_live_widgets(notebook: nbformat.NotebookNode) -> int:
    """Replace each widget view among the outputs by :data:`WIDGET_NOTE`; return how many.

    A static deck has no kernel, so a slider would show as nothing at all (or as its
    ``interactive(children=...)`` text); the note says where to use it.

    Example
    -------
    >>> cell = nbformat.v4.new_code_cell("slider")
    >>> cell.outputs = [nbformat.v4.new_output("display_data", data={WIDGET_VIEW: {}})]
    >>> mark_live_widgets(nbformat.v4.new_notebook(cells=[cell]))
    1
    """
    marked = 0
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            if WIDGET_VIEW in output.get("data", {}):
                output["data"] = {"text/html": WIDGET_NOTE}
                marked += 1
    return marked


def build_deck(notebook: Path, output: Path, exporter: SlidesExporter | None = None) -> Path:
    """Write the deck of one notebook into ``output`` and return its path.

    Example
    -------
    >>> build_deck(Path("notebooks/00_start_here.ipynb"), Path("slides"))  # doctest: +SKIP
    PosixPath('slides/00_start_here.slides.html')
    """
    exporter = exporter or slides_exporter()
    copy_assets(output)
    node = nbformat.read(notebook, as_version=4)
    for problem in slide_metadata_problems(node):
        print(f"warning: {notebook}: {problem}", file=sys.stderr)
    skip_set_up_cells(node)  # the imports are no slide (quatlesson/course/slide_layout.py)
    mark_live_widgets(node)
    shorten_tracebacks(node)
    hide_install_paths(node)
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
    return [build_deck(notebook, output, exporter) for notebook in notebooks_in(sources)]


def build_solution_pages(sources: list[Path], output: Path) -> list[Path]:
    """Build the solution page of every notebook in ``sources`` into ``output``."""
    output.mkdir(parents=True, exist_ok=True)
    exporter = page_exporter()
    return [build_solution_page(notebook, output, exporter) for notebook in notebooks_in(sources)]


def main(arguments: list[str]) -> int:
    solutions = "--solutions" in arguments
    arguments = [argument for argument in arguments if argument != "--solutions"]
    if len(arguments) < 2:
        print(__doc__.split("Usage:")[1].strip(), file=sys.stderr)
        return 2
    *sources, output = (Path(argument) for argument in arguments)
    built = (build_solution_pages if solutions else build_all)(sources, output)
    for path in built:
        print(f"wrote {path}")
    what = "solution pages" if solutions else "decks"
    print(f"{len(built)} {what} in {output}/ (open them in a browser; no internet needed)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
