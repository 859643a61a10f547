"""Every notebook of the course, run in JupyterLab in headless Chromium, as a student sees it.

For each notebook in notebooks/ (or in ``$QUATLESSON_NOTEBOOKS``), found by glob so that new
notebooks are covered at once: before running it, check that every stored widget output
shows its picture (an <img> with alt text), not its ``VBox(children=...)`` text; then
restart the kernel and run all cells from the menus (the run test_live_slides.py then
presents), and check that

- no cell shows an error or warning, inside widgets too, except the cells tagged
  ``raises-exception`` (read from the .ipynb), where an error is the point;
- every widget renders: each cell displays as many widgets as in the stored notebook, none
  shows "Error displaying widget", and the rendered sliders, Play widgets, Images, Output
  widgets, ipympl canvases... are as many as the kernel displayed;
- each slider, moved with the keyboard (ArrowRight on its focused handle) and with a mouse
  drag, changes its readout, redraws the figure it drives (its pixels change: an Image
  widget, an inline plot in an Output widget, or an ipympl canvas) and changes the printed
  values;
- each Play widget, started, advances what it drives;
- nothing shows an error after all this moving.

When a check fails, a screenshot of the whole notebook as it was then is kept outside the
repository (``$QUATLESSON_ARTIFACTS`` or
``/tmp/quatlesson-browser-artifacts/<notebook>-at-failure.png``). With
``QUATLESSON_SCREENSHOTS=all`` every notebook is also pictured after Run All
(``<notebook>.png``): a whole-notebook picture costs the browser a second or more.
"""

from __future__ import annotations

import re
import time
from collections import Counter
from pathlib import Path

import pytest

from .axe import Known
from .axe import describe as describe_violations
from .axe import violations as axe_violations
from .helpers import (
    NOTEBOOKS,
    SCREENSHOTS_OF_PASSING_TESTS,
    NotebookInLab,
    cell_tags,
    stored_widget_views,
)

NOTEBOOK_NAMES = sorted(path.name for path in NOTEBOOKS.glob("*.ipynb"))

pytestmark = pytest.mark.browser


def describe(snapshot: list[dict], cell: int, width: int = 100) -> dict:
    """What a cell shows that a widget may change (for failure messages, texts shortened)."""
    shown = snapshot[cell]
    texts = [text if len(text) <= width else text[:width] + "…" for text in shown["texts"]]
    return {"figures": shown["figures"], "texts": texts, "readouts": shown["readouts"]}


def missing_changes(before: list[dict], after: list[dict], cell: int) -> list[str]:
    """What did not change, of what a control in ``cell`` should change.

    Its own readout must change; if its cell shows a redrawable figure, some figure must be
    redrawn; if its cell shows printed text, some text must change (anywhere in the
    notebook: a control may drive a figure shown in another cell); a control whose cell
    shows neither must change something somewhere.
    """

    def changed(key: str) -> bool:
        return any(b[key] != a[key] for b, a in zip(before, after))

    missing = []
    if before[cell]["readouts"] == after[cell]["readouts"]:
        missing.append("its readout")
    if before[cell]["figures"] and not changed("figures"):
        missing.append("the figure")
    if before[cell]["texts"] and not changed("texts"):
        missing.append("the printed values")
    if not before[cell]["figures"] and not before[cell]["texts"]:
        if not (changed("figures") or changed("texts")):
            missing.append("any figure or printed value")
    return missing


def slider_label(slider) -> str:
    """The description a slider shows beside it."""
    return slider.locator(".widget-label").first.text_content().strip() or "(no label)"


def move_slider(
    notebook: NotebookInLab, slider, how: str, before: list[dict], attempts: int = 3
) -> tuple[str | None, list[dict]]:
    """Move ``slider`` ("key" or "drag") until what it drives changes.

    ``before`` is the settled snapshot to compare with. Returns a description of the
    failure (None if it worked) and the settled snapshot after the move.
    """
    cell = notebook.cell_index_of(slider)
    for _ in range(attempts):
        if how == "key":
            notebook.press_slider_key(slider)
        else:
            notebook.drag_slider(slider)
        after = notebook.wait_until_settled(changed_from=before)
        missing = missing_changes(before, after, cell)
        if not missing:
            return None, after
    problem = (
        f"cell {cell}: slider {slider_label(slider)!r} moved by {how} {attempts} times, "
        f"but {', '.join(missing)} did not change; cell shows {describe(after, cell)}"
    )
    return problem, after


def check_sliders(
    notebook: NotebookInLab, quiet_cells: set[int], ways: tuple[str, ...] = ("key", "drag")
) -> list[str]:
    """Move every visible slider in each of ``ways`` (keyboard, mouse); return what failed.

    A cell that starts showing an error after a move is reported with the slider that
    caused it, and added to ``quiet_cells`` (cells whose errors are already accounted for).
    """
    problems = []
    state = notebook.wait_until_settled()
    for slider in notebook.sliders():
        if not slider.is_visible():
            continue
        for how in ways:
            problem, state = move_slider(notebook, slider, how, state)
            if problem:
                problems.append(problem)
            for cell, texts in notebook.errors_shown(quiet_cells).items():
                quiet_cells.add(cell)
                problems.append(
                    f"cell {cell}: after moving slider {slider_label(slider)!r} by {how}, "
                    f"it shows an error:\n" + "\n".join(texts)
                )
    return problems


def check_plays(notebook: NotebookInLab, timeout: float = 10) -> list[str]:
    """Start every Play widget, see what it drives advance, stop it; return what failed."""
    problems = []
    for play in notebook.plays():
        cell = notebook.cell_index_of(play)
        play.scroll_into_view_if_needed()
        before = notebook.wait_until_settled()
        play.locator("button").nth(0).click()  # play (the same button pauses)
        deadline = time.monotonic() + timeout
        missing = ["anything"]
        while missing and time.monotonic() < deadline:
            time.sleep(0.3)
            now = notebook.snapshot()
            missing = missing_changes(before, now, cell)
            if before[cell]["readouts"] == [] and missing == ["its readout"]:
                missing = []  # a Play with no slider beside it has no readout to advance
        play.locator("button").nth(1).click()  # stop (back to the first frame)
        notebook.wait_until_settled()
        if missing:
            problems.append(
                f"cell {cell}: Play started, but {', '.join(missing)} did not advance "
                f"in {timeout:.0f} s; cell shows {describe(now, cell)}"
            )
    return problems


def check_no_errors(notebook: NotebookInLab, expected_errors: set[int], when: str) -> list[str]:
    """Report cells showing errors or warnings (outside the raises-exception cells)."""
    return [
        f"cell {cell} shows an error or warning {when}:\n" + "\n".join(texts)
        for cell, texts in notebook.errors_shown(expected_errors).items()
    ]


def check_widgets_render(notebook: NotebookInLab, stored_views: list[int]) -> list[str]:
    """Report widget views that failed, and cells where fewer or more widgets rendered.

    ``stored_views`` is the number of widget views each cell has in the stored notebook
    (made by tools/execute_notebooks.py): a cell that displayed a widget there and not in
    JupyterLab, or the other way round, is reported too.
    """
    problems = [
        f"cell {cell}: the stored notebook displays {stored} widget(s) here, "
        f"JupyterLab's run displayed {len(live)}"
        for cell, (stored, live) in enumerate(zip(stored_views, notebook.displayed_widget_ids()))
        if stored != len(live)
    ]
    problems += [
        f"cell {cell}: widget failed to display: {texts}"
        for cell, texts in notebook.widget_failures().items()
    ]
    problems += [
        f"cell {cell}: {message}" for cell, message in notebook.widget_count_mismatches().items()
    ]
    return problems


# Issue 23: before the kernel has run a widget cell, its stored picture shows.
STORED_OUTPUTS_SHOWN = """async (args) => {
  const panel = Array.from(window.jupyterapp.shell.widgets('main'))
    .find(widget => widget.id === args.panelId);
  const pause = (ms) => new Promise((done) => setTimeout(done, ms));
  const seen = [];
  for (const index of args.cells) {
    await panel.content.scrollToItem(index, 'start');  // cells render when seen
    const node = panel.content.widgets[index].node;
    let outputs = [];
    for (let wait = 0; wait < 100 && !outputs.length; wait++) {
      outputs = Array.from(node.querySelectorAll('.jp-OutputArea-output'));
      if (!outputs.length) { await pause(100); }
    }
    const images = outputs.flatMap((output) => Array.from(output.querySelectorAll('img')));
    for (let wait = 0; wait < 50 && images.some((img) => !img.complete); wait++) {
      await pause(100);
    }
    seen.push({
      cell: index,
      alts: images.filter((img) => img.naturalWidth > 0)
        .map((img) => (img.getAttribute('alt') || '').trim()),
      texts: outputs.map((output) => output.innerText.trim()).filter((text) => text),
    });
  }
  return seen;
}"""


def check_pictures_before_running(notebook: NotebookInLab) -> list[str]:
    """Before Run All, each stored widget view shows its picture, an <img> with alt text,
    not its ``VBox(children=...)`` text (the notebook is untrusted: no widget renderer)."""
    stored = stored_widget_views(notebook.lab.root_dir / notebook.path)
    cells = [index for index, views in enumerate(stored) if views]
    problems = []
    for shown in notebook._in_page(STORED_OUTPUTS_SHOWN, cells=cells):
        pictures = [alt for alt in shown["alts"] if alt]
        texts = [text[:80] for text in shown["texts"]]
        if len(pictures) < stored[shown["cell"]] or any("Box(children" in t for t in texts):
            problems.append(
                f"cell {shown['cell']} before Run All: {stored[shown['cell']]} widget view(s) "
                f"stored, pictures with alt text shown: {pictures}; texts shown: {texts}"
            )
    return problems


# Issue 26: figures carry alt text, and a widget can be driven by keyboard alone.
FIGURES_WITHOUT_ALT = """(panelId) => Array.from(document.getElementById(panelId)
  .querySelectorAll('.jp-OutputArea-output img')).filter(img => !img.closest('.jupyter-widgets')
  && !(img.getAttribute('alt') || '').trim()).length"""
LIVE_TEXT = "(box) => box.querySelector('[aria-live]').textContent"
# What a screen reader is told of the widgets (the course's JupyterLab extension,
# jupyter/labextensions/quatlesson-access, names them). Per slider: its description, the
# number shown beside it, its handle's value text.
SLIDER_TEXTS = """(panelId) => Array.from(document.getElementById(panelId)
  .querySelectorAll('.jp-Cell-outputArea .widget-slider')).map(slider => [
    slider.querySelector('.widget-label')?.textContent.trim() ?? '',
    slider.querySelector('.widget-readout')?.textContent.trim() ?? '',
    slider.querySelector('.noUi-handle')?.getAttribute('aria-valuetext') ?? ''])"""
UNIT = re.compile(r"\(([^()\s]{1,5})\)$")  # "angle θ (°)" ends with its unit, °
# A widget view: its pictures, then a live region with their description in words.
VIEWS = ".widget-vbox:has(.widget-image, .jupyter-matplotlib):has(> .widget-html [aria-live])"
LIVE_WORDS = "(view) => view.querySelector('[aria-live] p')?.textContent.trim() ?? ''"


def unnamed_sliders(notebook: NotebookInLab) -> list[str]:
    """Sliders a screen reader cannot tell apart or read: its handle and its number box
    must be named by its description, and the handle's value text must be the number shown,
    with the unit the description ends with in brackets."""
    panel = notebook.page.locator(f"#{notebook.panel_id}")
    sliders = notebook.page.evaluate(SLIDER_TEXTS, notebook.panel_id)
    problems = []
    for description, shown, spoken in sliders:
        unit = UNIT.search(description)
        if spoken.replace(" ", "") != shown + (unit.group(1) if unit else ""):
            problems.append(f"slider {description!r} shows {shown}; its value is read {spoken!r}")
    for description, count in Counter(slider[0] for slider in sliders).items():
        for role in ("slider", "textbox"):
            named = panel.get_by_role(role, name=description, exact=True).count()
            if not description or named != count:
                problems.append(f"{count} slider(s) {description!r}: {named} {role}(s) so named")
    return problems


def unnamed_play_buttons(notebook: NotebookInLab) -> list[str]:
    """Play widgets whose buttons have no name (a screen reader would say "button")."""
    problems = []
    for play in notebook.plays():
        names = re.findall(r'- button(?: "(.*?)")?', play.aria_snapshot())
        if not names or "" in names or names[0] not in ("play", "pause"):
            problems.append(f"cell {notebook.cell_index_of(play)}: Play's buttons read {names}")
    return problems


def unnamed_pictures(notebook: NotebookInLab) -> list[str]:
    """Widget views whose picture is not an image named by the words of its live region."""
    problems = []
    for view in notebook.page.locator(f"#{notebook.panel_id} {VIEWS}").all():
        words = view.evaluate(LIVE_WORDS)
        if not view.get_by_role("img", name=words, exact=True).count():
            names = [image.get_attribute("aria-label") for image in view.get_by_role("img").all()]
            problems.append(
                f"cell {notebook.cell_index_of(view)}: no picture is named {words!r}; "
                f"its images are named {names}"
            )
    return problems


def check_ipympl_view(notebook: NotebookInLab) -> list[str]:
    """The first view drawn by ipympl (%matplotlib widget): its canvas is an image whose
    name follows the words of its view when its first slider moves by keyboard, and the
    buttons of its toolbar (shown while the mouse is over the figure) have names."""
    views = notebook.page.locator(f"#{notebook.panel_id} {VIEWS}:has(.jupyter-matplotlib)")
    if not views.count():
        return []
    view = views.first
    cell = notebook.cell_index_of(view)
    canvas = view.locator(".jupyter-matplotlib-canvas-div canvas").first
    before = canvas.get_attribute("aria-label")
    state = notebook.wait_until_settled()
    notebook.press_slider_key(view.locator(".widget-slider").first)
    notebook.wait_until_settled(changed_from=state)
    role, after = canvas.get_attribute("role"), canvas.get_attribute("aria-label")
    words = view.evaluate(LIVE_WORDS)
    problems = []
    if role != "img" or after == before or after != words:
        problems.append(
            f"cell {cell}: after a key moved its slider, its canvas is {role!r} named "
            f"{after!r} (was {before!r}); its live words: {words!r}"
        )
    toolbar = view.locator(".jupyter-matplotlib-toolbar")
    if toolbar.count():
        view.locator(".jupyter-matplotlib-canvas-div").first.hover()
        toolbar.wait_for(state="visible", timeout=10_000)
        names = re.findall(r'- button(?: "(.*?)")?', toolbar.aria_snapshot())
        if not names or "" in names:
            problems.append(f"cell {cell}: the figure's toolbar buttons read {names}")
    return problems


def check_accessibility(notebook: NotebookInLab) -> list[str]:
    """Figures have alt text; sliders, buttons and widget pictures have names a screen
    reader reads; Tab reaches the first view's slider, ArrowRight moves it, and its picture
    and the description in its live region change; so does an ipympl canvas's name."""
    page = notebook.page
    problems = []
    if page.evaluate(FIGURES_WITHOUT_ALT, notebook.panel_id):
        problems.append("a figure has no alt text")
    problems += unnamed_sliders(notebook)
    problems += unnamed_play_buttons(notebook)
    problems += unnamed_pictures(notebook)
    problems += check_ipympl_view(notebook)
    views = page.locator(f"#{notebook.panel_id} .widget-vbox:has(.widget-image):has([aria-live])")
    if not views.count():
        return problems
    view = views.first
    handles = view.locator(".noUi-handle")
    if handles.count() < 2:
        return problems
    handles.first.focus()  # from the first slider, Tab on to the second one
    for _ in range(3):
        page.keyboard.press("Tab")
        if handles.nth(1).evaluate("h => h === document.activeElement"):
            break
    else:
        return problems + ["Tab from a view's first slider did not reach its second"]
    cell = notebook.cell_index_of(view)
    state = notebook.wait_until_settled()
    before = view.evaluate(LIVE_TEXT)
    page.keyboard.press("ArrowRight")
    after = notebook.wait_until_settled(changed_from=state)
    if view.evaluate(LIVE_TEXT) == before or after[cell]["figures"] == state[cell]["figures"]:
        problems.append(
            f"cell {cell}: ArrowRight on its slider did not change its picture and words"
        )
    return problems


# What axe-core finds in JupyterLab's own page (4.6.7), not in what the course wrote or
# drew: left out by rule and place (tests/browser/axe.py's Known), each with why. Seen on
# every notebook, the same; nothing else is left out.
JUPYTERLAB_KNOWN: tuple[Known, ...] = (
    Known("aria-input-field-name", ".jp-CodeMirrorEditor .cm-content",
          "CodeMirror's cell editor: a textbox JupyterLab gives no name"),
    Known("aria-required-children", ".jp-WindowedPanel-viewport",
          "JupyterLab's list of cells: a feed whose cells are not articles"),
    Known("button-name", ".jp-collapseHeadingButton",
          "JupyterLab's button that folds a heading's section: empty, unnamed"),
    Known("aria-allowed-attr", ".jp-NotebookPanel-toolbar jp-button",
          "the notebook toolbar's buttons: aria-pressed on a plain button"),
)  # fmt: skip


def check_axe(notebook: NotebookInLab) -> list[str]:
    """axe-core over the notebook's panel after Run All (its cells, their outputs and
    widgets, and the panel's toolbar), at WCAG 2.1 AA: no violation but
    :data:`JUPYTERLAB_KNOWN`'s."""
    found = axe_violations(notebook.page, f"#{notebook.panel_id}", JUPYTERLAB_KNOWN)
    return [describe_violations(found, "the notebook's panel")] if found else []


@pytest.mark.parametrize("name", NOTEBOOK_NAMES, ids=[Path(n).stem for n in NOTEBOOK_NAMES])
def test_notebook_runs_and_its_widgets_work(name, ran_notebook, lab_root, artifacts_dir):
    tags = cell_tags(lab_root / name)
    expected_errors = {index for index, cell in enumerate(tags) if "raises-exception" in cell}
    timings = {"open and run all": time.monotonic()}
    notebook = ran_notebook(name, before_running=check_pictures_before_running)
    problems = list(notebook.seen_before_running)
    moved = "no widget moved"
    shots = []
    passed = False
    try:
        timings["checks"] = time.monotonic()
        notebook.scroll_through()
        problems += check_no_errors(notebook, expected_errors, "after Run All")
        problems += check_widgets_render(notebook, stored_widget_views(lab_root / name))
        timings["axe"] = time.monotonic()
        problems += check_axe(notebook)
        if SCREENSHOTS_OF_PASSING_TESTS:
            timings["screenshot"] = time.monotonic()
            shots.append(notebook.screenshot(artifacts_dir / f"{Path(name).stem}.png"))
        if not problems:  # moving broken widgets would only repeat the same failures
            timings["widgets"] = time.monotonic()
            problems += check_sliders(notebook, quiet_cells=expected_errors)
            problems += check_plays(notebook)
            problems += check_accessibility(notebook)
            problems += check_no_errors(notebook, expected_errors, "after pressing Play")
            moved = f"{len(notebook.sliders())} sliders, {len(notebook.plays())} Play widgets moved"
        passed = not problems
    finally:
        if not passed:  # keep what the page showed when it went wrong
            shots.append(notebook.screenshot(artifacts_dir / f"{Path(name).stem}-at-failure.png"))
        timings["end"] = time.monotonic()
        steps = list(timings.items())
        spent = ", ".join(f"{a} {t1 - t0:.1f} s" for (a, t0), (_, t1) in zip(steps, steps[1:]))
        print(f"{name}: {moved}; {spent}; screenshots: {', '.join(map(str, shots)) or 'none'}")
    if problems and notebook.console_errors:
        # The first line of a console error is its message (the rest is a JS stack).
        logged = list(dict.fromkeys(text.splitlines()[0] for text in notebook.console_errors))
        problems.append("the browser's console logged:\n" + "\n".join(logged[-5:]))
    assert not problems, f"{name} in JupyterLab:\n" + "\n".join(problems)
