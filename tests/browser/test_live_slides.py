"""Live slides in the lecture: each widget moves on its slide, and the text is readable.

`make teach` presents a notebook with jupyterlab-slideshow (command ``deck:start``): the
slides are the notebook itself inside JupyterLab, so its widgets work there. For every
notebook that shows a widget, this test runs it, starts the deck on its first slide and
goes through it as a teacher does with the Space key (``deck:go`` down, else forward).
On each slide that shows a slider it presses ArrowRight on the slider's handle and waits
for that cell's picture to change; on every slide it measures the computed font size of
the text, which must be at least 20 px on a 1280x720 page (the course's deck styles in
jupyter/overrides.json, installed by the Makefile into the venv's own JupyterLab).

The notebooks are presented from the browser tests' copy, which has no slide type ``"-"``
(removed as ``make notebooks`` does, tools/execute_notebooks.py): jupyterlab-slideshow
leaves a cell typed ``"-"`` out of the slides. Each deck is the run of the notebook that
test_notebooks_in_lab.py checked just before (``ran_notebook``): one Run All for both.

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

from .helpers import NOTEBOOKS, PANEL, WIDGET_VIEW

REPOSITORY = Path(__file__).resolve().parents[2]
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
START_DECK = (
    f"(path) => {{ const panel = ({PANEL})(path); panel.content.activeCellIndex = 0;"
    " window.jupyterapp.commands.execute('deck:start'); }"
)
# Space in a deck (the next fragment or sub-slide, else the next slide), again and again,
# noting what each slide shows once the deck has restyled its cells; it stops on a slide
# with a slider not yet moved (``args.moved``: Python moves it), or on the last slide
# (Space goes nowhere: ``done``). One call for many slides: a call per slide costs more
# than the slide itself.
WALK = (
    "async (args) => { const panel = ("
    + PANEL
    + """)(args.path);
  const onScreen = ("""
    + ON_SCREEN
    + """);
  const pause = (ms) => new Promise((done) => setTimeout(done, ms));
  const cells = panel.content.widgets;
  const slides = [];
  while (slides.length < args.most) {
    const before = panel.content.activeCellIndex;
    window.jupyterapp.commands.execute('deck:go', {direction: 'down', alternate: 'forward'});
    for (let waited = 0; panel.content.activeCellIndex === before; waited += 5) {
      if (waited >= 3000) { return {slides, done: true}; }
      await pause(5);
    }
    // The deck then restyles its cells: the active one is shown once it is on screen.
    for (let waited = 0; waited < 1000; waited += 5) {
      const active = cells[panel.content.activeCellIndex];
      if (active && active.node.classList.contains('jp-deck-mod-onscreen')) { break; }
      await pause(5);
    }
    await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
    const slide = onScreen(args);
    slides.push(slide);
    if (slide.sliders.some((cell) => !args.moved.includes(cell))) { break; }
  }
  return {slides, done: false};
}"""
)
MOST_SLIDES = 1000  # a deck that never ends is a failure, not a hang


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
def deck_styles(jupyter_lab):
    """The course's deck styles are installed; no deck is left presenting afterwards."""
    assert INSTALLED_STYLES.is_file() and json.loads(INSTALLED_STYLES.read_text()) == json.loads(
        DECK_STYLES.read_text()
    ), f"{INSTALLED_STYLES} is not the course's {DECK_STYLES}: run `make test` (it installs it)"
    yield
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
    shown, moved = [slide], {}
    while len(shown) < MOST_SLIDES:
        for cell in shown[-1]["sliders"]:
            if cell not in moved:
                moved[cell] = move_slider_on_slide(notebook, cell)
                page.screenshot(path=str(pictures / f"live_{Path(path).stem}_cell{cell}.png"))
        walked = notebook._in_page(
            WALK, path=path, text=TEXT, moved=list(moved), most=MOST_SLIDES - len(shown)
        )
        shown += walked["slides"]
        if walked["done"]:
            return shown, moved
    raise AssertionError(f"{path}: the deck did not end after {MOST_SLIDES} slides")


def move_slider_on_slide(notebook, cell: int) -> bool:
    """Press ArrowRight on the cell's first slider; does its picture change?"""
    before = poll(lambda: figures_of(notebook, cell), 10)
    handle_cell = notebook.page.locator(f"#{notebook.panel_id} .jp-Notebook .jp-Cell").nth(cell)
    notebook.press_slider_key(handle_cell.locator(".widget-slider").first)
    return bool(poll(lambda: figures_of(notebook, cell) not in ([], before), 15))


@pytest.mark.parametrize("name", LIVE)
def test_each_widget_moves_on_its_slide_and_the_text_is_readable(
    name, deck_styles, ran_notebook, artifacts_dir
):
    notebook = ran_notebook(name)
    slider_cells = {notebook.cell_index_of(s) for s in notebook.sliders()}
    viewport = notebook.page.viewport_size
    notebook.page.set_viewport_size({"width": 1280, "height": 720})
    try:
        shown, moved = present(notebook, artifacts_dir)
    finally:
        notebook.page.evaluate("() => { window.jupyterapp.commands.execute('deck:stop'); }")
        notebook.page.wait_for_selector(".jp-Deck", state="detached", timeout=10_000)
        notebook.page.set_viewport_size(viewport)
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


@pytest.mark.parametrize(("command", "presents"), [("teach", True), ("lab", False)])
def test_only_make_teach_presents(command, presents, made_lab):
    """A deck left running in the Jupyter settings reopens in `make teach`, never in `make lab`."""
    seen = made_lab(command)  # see helpers.watch_make_command_lab
    assert seen["presenting"] == presents, f"make {command}: presenting {seen['presenting']}"
    # The deck (and its toolbar button) come with the slideshow extension, if it loads.
    assert bool(seen["deck_elements"]) == presents, (
        f"make {command}: {seen['deck_elements']} deck elements"
    )
