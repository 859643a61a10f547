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

from quatlesson.course.presenting import PRESENTER_FOLDER, build_presenters_copy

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
  // How far the slide's content reaches on the screen, and what scrolls sideways.
  let top = Infinity, bottom = -Infinity, right = -Infinity;
  for (const [cell] of shown) {
    for (const element of cell.querySelectorAll(args.content)) {
      const r = element.getBoundingClientRect();
      if (!r.width || !r.height) continue;
      top = Math.min(top, r.top); bottom = Math.max(bottom, r.bottom);
      right = Math.max(right, r.right);
    }
  }
  const sideways = shown.flatMap(([cell, index]) =>
    Array.from(cell.querySelectorAll('.cm-scroller, .jp-OutputArea-output'))
      .filter((e) => e.scrollWidth > e.clientWidth + 2)
      .map((e) => `cell ${index} ${e.className.split(" ")[0]}: ${e.scrollWidth}>${e.clientWidth}`));
  return {
    presenting: panel.classList.contains('jp-Deck'),
    cells: shown.map(([, index]) => index),
    sliders: shown.filter(([cell]) => cell.querySelector('.widget-slider')).map(([, i]) => i),
    fonts,
    fit: {top: Math.round(top), bottom: Math.round(bottom), right: Math.round(right), sideways,
          width: window.innerWidth, height: window.innerHeight},
    text: shown.map(([cell]) => cell.innerText).join(' | '),
    // What the cells printed or showed (a checker's verdict), not the prose about them.
    printed: shown.flatMap(([cell]) => Array.from(cell.querySelectorAll('.jp-OutputArea-output'))
      .map((output) => output.innerText)).join(' | '),
  };
}"""
# What a slide shows (for its fit): lines of code and text, outputs, pictures, widgets.
CONTENT = (
    ".jp-InputArea .cm-line, .jp-RenderedMarkdown > *, .jp-OutputArea-output > *,"
    " .jp-OutputArea-output img, .widget-slider, .widget-readout, .widget-html"
)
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
        lambda: (
            (now := notebook._in_page(ON_SCREEN, text=TEXT, content=CONTENT))
            and now["presenting"]
            and now
        ),
        30,
    )
    shown, moved = [slide], {}
    while len(shown) < MOST_SLIDES:
        for cell in shown[-1]["sliders"]:
            if cell not in moved:
                moved[cell] = move_slider_on_slide(notebook, cell)
                page.screenshot(path=str(pictures / f"live_{Path(path).stem}_cell{cell}.png"))
        walked = notebook._in_page(
            WALK,
            path=path,
            text=TEXT,
            content=CONTENT,
            moved=list(moved),
            most=MOST_SLIDES - len(shown),
        )
        shown += walked["slides"]
        if walked["done"]:
            return shown, moved
    raise AssertionError(f"{path}: the deck did not end after {MOST_SLIDES} slides")


def present_on_a_projector(notebook, pictures: Path) -> tuple[list[dict], dict[int, bool]]:
    """:func:`present` on a 1280x720 page; the deck is stopped and the page restored after."""
    viewport = notebook.page.viewport_size
    notebook.page.set_viewport_size({"width": 1280, "height": 720})
    try:
        return present(notebook, pictures)
    finally:
        notebook.page.evaluate("() => { window.jupyterapp.commands.execute('deck:stop'); }")
        notebook.page.wait_for_selector(".jp-Deck", state="detached", timeout=10_000)
        notebook.page.set_viewport_size(viewport)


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
    shown, moved = present_on_a_projector(notebook, artifacts_dir)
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


# --- the lecture: the presenter's copy (make present) ---------------------------------

# Run All and the walk through a deck cost 10 to 100 s a notebook (measured, as loaded as
# the machine was: 00 10-15 s, 03 42 s, 06 66 s, 07 32-97 s; 247 s for all ten): all ten
# would add minutes of CI, so these four; 00, 06 and 07 are the decks the layout's rules for
# tall cells were made for (all ten fit, checked once by hand).
PRESENTED = [
    "00_start_here.ipynb",
    "03_rotating_a_point.ipynb",
    "06_animating_rotations.ipynb",
    "07_the_alternatives.ipynb",
]
CORRECT = "✓ Correct"
HALL_FONT_PX = 18  # the least a hall can read (a cell of much code is set at 18 px)
SLACK = 2  # px: rounding of the layout


@pytest.fixture(scope="module")
def presenters_copy(lab_root) -> Path:
    """The presenter's copy, built as `make present` builds it, in the served folder."""
    build_presenters_copy(NOTEBOOKS, lab_root / PRESENTER_FOLDER)
    return lab_root / PRESENTER_FOLDER


def solution_lines(copy: Path, stem: str) -> dict[str, list[str]]:
    """{exercise id: the lines of its worked solution found nowhere else in the notebook}."""
    solutions = json.loads((copy / ".quatlesson" / "solutions.json").read_text(encoding="utf-8"))
    notebook = (copy / f"{stem}.ipynb").read_text(encoding="utf-8")
    return {
        exercise: [
            line.strip()
            for line in found["code"].splitlines()
            if line.strip()
            and not line.strip().startswith("#")
            and json.dumps(line.strip())[1:-1] not in notebook
        ]
        for exercise, found in solutions.items()
        if found["notebook"] == stem
    }


def slides_that_do_not_fit(shown: list[dict]) -> list[str]:
    """One line for each slide whose content is cut off at an edge of the screen."""
    problems = []
    for number, slide in enumerate(shown):
        fit, where = slide["fit"], f"slide {number} (cells {slide['cells']})"
        if fit["top"] < -SLACK or fit["bottom"] > fit["height"] + SLACK:
            problems.append(f"{where}: from {fit['top']} to {fit['bottom']} px of {fit['height']}")
        if fit["right"] > fit["width"] + SLACK or fit["sideways"]:
            problems.append(
                f"{where}: runs off the right edge ({fit['right']} px, {fit['sideways']})"
            )
    return problems


@pytest.mark.parametrize("name", PRESENTED)
def test_the_presenters_deck_poses_the_exercises_fits_and_its_sliders_move(
    name, presenters_copy, deck_styles, open_notebook, artifacts_dir
):
    """`make present`: every slide fits 1280x720, each slider redraws its picture on its
    slide, and no worked solution (nor a "✓ Correct") shows until solution(id) is asked."""
    notebook = open_notebook(f"{PRESENTER_FOLDER}/{name}")
    notebook.run_all()
    slider_cells = {notebook.cell_index_of(s) for s in notebook.sliders()}
    shown, moved = present_on_a_projector(notebook, artifacts_dir)
    assert slider_cells and set(moved) == slider_cells, (
        f"{name}: cells with sliders {sorted(slider_cells)}, on a slide {sorted(moved)}"
    )
    assert [cell for cell, changed in moved.items() if not changed] == [], (
        f"{name}: these cells' pictures did not follow their slider"
    )
    cut = slides_that_do_not_fit(shown)
    assert not cut, f"{name}: slides cut off on a 1280x720 screen:\n" + "\n".join(cut)
    said = "\n".join(slide["text"] for slide in shown)
    solutions = solution_lines(presenters_copy, Path(name).stem)
    seen = {
        exercise: [line for line in lines if line in said] for exercise, lines in solutions.items()
    }
    assert solutions and not any(seen.values()), f"{name}: solutions on the slides: {seen}"
    assert CORRECT not in "\n".join(slide["printed"] for slide in shown)  # 00's prose names it
    small = [f for slide in shown for f in slide["fonts"] if f["size"] < HALL_FONT_PX]
    assert small == [], f"{name}: text smaller than {HALL_FONT_PX} px: {small[:5]}"
    exercise, lines = next((e, lines) for e, lines in solutions.items() if lines)
    asked = notebook.kernel_eval(f"str(solution({exercise!r}))")
    assert lines[0] in asked.replace("\\n", "\n"), f"solution({exercise!r}) said {asked}"
