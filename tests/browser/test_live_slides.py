"""Live slides in the lecture: each widget moves on its slide, and the text is readable.

`make teach` presents a notebook with jupyterlab-slideshow (command ``deck:start``): the
slides are the notebook itself inside JupyterLab, so its widgets work there. For every
notebook that shows a widget, this test runs it, starts the deck on its first slide and
goes through it as a teacher does with the Space key (``deck:go`` down, else forward).
On each slide that shows a slider it presses ArrowRight on the slider's handle and waits
for that cell's picture to change; on every slide it measures the computed font size of
the text, which must be at least 20 px on a 1280x720 page (the course's deck styles in
jupyter/overrides.json, installed by the Makefile into the venv's own JupyterLab).

The notebooks are presented from a copy without the slide type ``"-"`` (removed as
``make notebooks`` does, tools/execute_notebooks.py): jupyterlab-slideshow leaves a cell
typed ``"-"`` out of the slides.

Last, `make lab` (the learner's edition) must never open presenting, not even when a deck
was left running in the same Jupyter settings: the slideshow is switched off there.
"""

from __future__ import annotations

import json
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from .helpers import NOTEBOOKS, PANEL, WIDGET_VIEW, make_command_lab

REPOSITORY = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPOSITORY / "tools"))
sys.path.insert(0, str(REPOSITORY / "tests"))

from execute_notebooks import drop_default_slide_types  # noqa: E402

pytestmark = pytest.mark.browser

SMALLEST_FONT_PX = 20  # body text on a 1280x720 projector
SLIDESHOW_SETTINGS = "jupyterlab-slideshow:plugin"
DECK_STYLES = REPOSITORY / "jupyter" / "overrides.json"
INSTALLED_STYLES = Path(sys.prefix) / "share" / "jupyter" / "lab" / "settings" / "overrides.json"


def shows_a_widget(path: Path) -> bool:
    """Does the stored notebook display a widget?"""
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return any(
        WIDGET_VIEW in output.get("data", {}) for c in cells for output in c.get("outputs", [])
    )


LIVE = [path.name for path in sorted(NOTEBOOKS.glob("*.ipynb")) if shows_a_widget(path)]

# What the deck shows now: the cells on screen, their sliders and figures, the font sizes.
ON_SCREEN = """(args) => {
  const panel = document.getElementById(args.panelId);
  const cells = Array.from(panel.querySelectorAll('.jp-Notebook .jp-Cell'));
  const shown = cells.map((cell, index) => [cell, index])
    .filter(([cell]) => cell.classList.contains('jp-deck-mod-onscreen'));
  const fonts = [];
  for (const [cell, index] of shown) {
    for (const element of cell.querySelectorAll(args.text)) {
      if (!element.textContent.trim() || !element.getClientRects().length) continue;
      fonts.push({cell: index, size: parseFloat(getComputedStyle(element).fontSize),
                  text: element.textContent.trim().slice(0, 40)});
    }
  }
  return {
    presenting: panel.classList.contains('jp-Deck'),
    cells: shown.map(([, index]) => index),
    sliders: shown.filter(([cell]) => cell.querySelector('.widget-slider')).map(([, i]) => i),
    fonts,
  };
}"""
# Markdown text, code, printed output and the widgets' labels and readouts.
TEXT = (
    ".jp-RenderedMarkdown p, .jp-RenderedMarkdown li, .jp-InputArea .cm-line,"
    " .jp-OutputArea-output pre, .widget-label, .widget-readout"
)
ACTIVE_CELL = f"(path) => ({PANEL})(path).content.activeCellIndex"
START_DECK = (
    f"(path) => {{ const panel = ({PANEL})(path); panel.content.activeCellIndex = 0;"
    " window.jupyterapp.commands.execute('deck:start'); }"
)
# Space in a deck: the next fragment or sub-slide, else the next slide.
NEXT = (
    "() => { window.jupyterapp.commands.execute("
    "'deck:go', {direction: 'down', alternate: 'forward'}); }"
)


def figures_of(notebook, cell: int) -> list[str]:
    """Digests of the figures a cell's widgets draw (see helpers.SNAPSHOT)."""
    return notebook.snapshot()[cell]["figures"]


def poll(condition, timeout: float, interval: float = 0.2):
    """``condition()`` once it is truthy, or its last value after ``timeout`` seconds."""
    deadline = time.monotonic() + timeout
    value = condition()
    while not value and time.monotonic() < deadline:
        time.sleep(interval)
        value = condition()
    return value


def stop_presenting(lab) -> None:
    """Save ``active: false`` for the slideshow, so later tests open no deck."""
    body = json.dumps({"raw": json.dumps({"active": False})}).encode()
    request = urllib.request.Request(
        f"{lab.url}lab/api/settings/{SLIDESHOW_SETTINGS}",
        data=body,
        method="PUT",
        headers={"Authorization": f"token {lab.token}", "Content-Type": "application/json"},
    )
    urllib.request.urlopen(request, timeout=30).close()


@pytest.fixture(scope="module")
def live_slides(lab_root: Path, jupyter_lab) -> Path:
    """Copies of the notebooks, as `make notebooks` stores them (no slide type "-")."""
    assert INSTALLED_STYLES.is_file() and json.loads(INSTALLED_STYLES.read_text()) == json.loads(
        DECK_STYLES.read_text()
    ), f"{INSTALLED_STYLES} is not the course's {DECK_STYLES}: run `make test` (it installs it)"
    folder = lab_root / "live-slides"
    folder.mkdir(exist_ok=True)
    for name in LIVE:
        notebook = json.loads((lab_root / name).read_text(encoding="utf-8"))
        drop_default_slide_types(notebook)
        (folder / name).write_text(json.dumps(notebook, indent=1), encoding="utf-8")
    yield folder
    stop_presenting(jupyter_lab)


def present(notebook, pictures: Path) -> tuple[list[dict], dict[int, bool]]:
    """Start the deck on its first slide and press Space to the end; move each slider met.

    Returns what each slide showed (see ``ON_SCREEN``) and, for each cell whose slider
    was on a slide, whether moving it changed that cell's picture. A screenshot of each
    slider's slide goes to ``pictures``.
    """
    page, path = notebook.page, notebook.path
    page.evaluate(START_DECK, path)
    slide = poll(
        lambda: (now := notebook._in_page(ON_SCREEN, text=TEXT)) and now["presenting"] and now, 30
    )
    shown, moved = [], {}
    while True:
        shown.append(slide)
        for cell in slide["sliders"]:
            if cell not in moved:
                moved[cell] = move_slider_on_slide(notebook, cell)
                page.screenshot(path=str(pictures / f"live_{Path(path).stem}_cell{cell}.png"))
        before = page.evaluate(ACTIVE_CELL, path)
        page.evaluate(NEXT)
        if not poll(lambda before=before: page.evaluate(ACTIVE_CELL, path) != before, 3):
            return shown, moved  # the last slide: Space goes nowhere
        page.wait_for_timeout(150)  # the deck restyles the cells after the move
        slide = notebook._in_page(ON_SCREEN, text=TEXT)


def move_slider_on_slide(notebook, cell: int) -> bool:
    """Press ArrowRight on the cell's first slider; does its picture change?"""
    before = poll(lambda: figures_of(notebook, cell), 10)
    handle_cell = notebook.page.locator(f"#{notebook.panel_id} .jp-Notebook .jp-Cell").nth(cell)
    notebook.press_slider_key(handle_cell.locator(".widget-slider").first)
    return bool(poll(lambda: figures_of(notebook, cell) not in ([], before), 15))


@pytest.mark.parametrize("name", LIVE)
def test_each_widget_moves_on_its_slide_and_the_text_is_readable(
    name, live_slides, open_notebook, artifacts_dir
):
    notebook = open_notebook(f"live-slides/{name}")
    notebook.restart_and_run_all()
    slider_cells = {notebook.cell_index_of(s) for s in notebook.sliders()}
    notebook.page.set_viewport_size({"width": 1280, "height": 720})
    try:
        shown, moved = present(notebook, artifacts_dir)
    finally:
        notebook.page.evaluate("() => { window.jupyterapp.commands.execute('deck:stop'); }")
    assert all(slide["presenting"] for slide in shown)
    assert len(shown) > 1, f"{name}: the deck did not move on"
    assert set(moved) == slider_cells, (
        f"{name}: cells with sliders {sorted(slider_cells)}, on a slide {sorted(moved)}"
    )
    assert [cell for cell, changed in moved.items() if not changed] == [], (
        f"{name}: these cells' pictures did not follow their slider"
    )
    small = [f for slide in shown for f in slide["fonts"] if f["size"] < SMALLEST_FONT_PX]
    assert small == [], f"{name}: text smaller than {SMALLEST_FONT_PX} px: {small[:5]}"


# --- the learner's JupyterLab never presents ------------------------------------------


def left_presenting(config_dir: Path) -> None:
    """The user settings a deck leaves behind while it runs (``active`` is saved there)."""
    settings = config_dir / "lab" / "user-settings" / "jupyterlab-slideshow"
    settings.mkdir(parents=True)
    (settings / "plugin.jupyterlab-settings").write_text(json.dumps({"active": True}))


@pytest.mark.parametrize(("command", "presents"), [("teach", True), ("lab", False)])
def test_only_make_teach_presents(command, presents, browser, tmp_path):
    """A deck left running in the Jupyter settings reopens in `make teach`, never in `make lab`."""
    left_presenting(tmp_path / "jupyter_config_dir")
    with make_command_lab(command, tmp_path) as url:
        context = browser.new_context(viewport={"width": 1280, "height": 720})
        page = context.new_page()
        page.goto(url)
        page.wait_for_selector(".jp-NotebookPanel .jp-Cell", timeout=60_000)
        if presents:
            page.wait_for_selector(".jp-NotebookPanel.jp-Deck", timeout=30_000)
        # Time for a deck to appear, and for the kernel to finish starting: a server
        # stopped while a kernel starts may hang on its way out.
        page.wait_for_timeout(5000)
        # The deck (and its toolbar button) come with the slideshow extension, if it loads.
        found = page.locator(".jp-Deck, .jp-Deck-Remote, [data-command='deck:toggle']").count()
        context.close()
        assert bool(found) == presents, f"make {command}: {found} deck elements"
