"""From a key press on a slider to the new picture on the page, in JupyterLab in Chromium.

What a student feels is not how long the kernel takes to draw a frame
(``bench_frames.py``) but the whole trip: the key press, the slider's message to the
kernel, the update and the new PNG, its way back, and the browser showing it. This script
measures that trip as a student makes it, in a real JupyterLab in headless Chromium:

1. It starts JupyterLab on a scratch copy of ``notebooks/`` (the repository's notebooks are
   never changed) and opens each notebook that shows a widget, then restarts its kernel
   and runs all its cells from the menu.
2. For every slider of every widget view it focuses the slider's handle and presses
   ArrowRight (ArrowLeft at the slider's end) ``--presses`` times, one press at a time. For
   each press it times, in the page, from the key's ``keydown`` to the moment the pixels
   of a figure of that view differ from what they were (only the figures' pixels are
   watched: the slider's own readout changes at once, before the kernel has drawn anything).
3. It prints, per view, the median and the 90th percentile over all its sliders' presses,
   against the target of issue 16: under 100 ms median (aim: 50 ms). Then, for a key held
   down (six presses 30 ms apart), the median time from the last press to the last new
   picture: the last position must win, not a queue of stale frames. (ipywidgets keeps one
   message per widget on its way to the kernel and merges newer values into the next.)
4. For each Play widget it presses Play and counts, over ``--play-seconds``, how many
   different pictures the page shows per second (the Play widgets say 10 a second).

Usage: python benchmarks/bench_slider_browser.py [--presses N] [--play-seconds S]
       [--only 01_complex_numbers.ipynb ...]

Needs Debian's Chromium (/usr/bin/chromium) and the ``playwright`` package (the ``test``
extra); Playwright's own browsers are never used. The machine should otherwise be quiet:
on a busy machine the figures include waiting for a processor.
"""

from __future__ import annotations

import argparse
import signal
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPOSITORY))

from tests.browser.helpers import (  # noqa: E402
    NOTEBOOKS,
    NotebookInLab,
    copy_notebooks,
    launch_chromium,
    read_cells,
    start_jupyter_lab,
    stored_widget_views,
)

TARGET_MS = 100.0
AIM_MS = 50.0
PLAY_TARGET_FPS = 10.0

# Page code. A figure's pixels are read into a small typed-array digest (no PNG encoding,
# which would cost more than the frame itself), and compared on every animation frame.
PIXEL_WATCH = """() => {
// An image's digest is kept with its address: polling costs nothing until a new one comes.
window.quatlessonSeen = new WeakMap();
window.quatlessonPixels = (element) => {
  const seen = window.quatlessonSeen.get(element);
  if (element.tagName === 'IMG' && seen && seen.src === element.src) { return seen.digest; }
  const digest = window.quatlessonDigest(element);
  if (element.tagName === 'IMG' && digest !== null) {
    window.quatlessonSeen.set(element, {src: element.src, digest});
  }
  return digest;
};
window.quatlessonDigest = (element) => {
  let canvas = element;
  if (element.tagName === 'IMG') {
    if (!element.complete || !element.naturalWidth) { return null; }
    canvas = document.createElement('canvas');
    canvas.width = element.naturalWidth;
    canvas.height = element.naturalHeight;
    canvas.getContext('2d').drawImage(element, 0, 0);
  }
  if (!canvas.width || !canvas.height) { return null; }
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  const words = new Uint32Array(data.buffer);
  let h = 5381;
  for (let i = 0; i < words.length; i++) { h = (Math.imul(h, 33) ^ words[i]) | 0; }
  return canvas.width + 'x' + canvas.height + ':' + (h >>> 0).toString(16);
};
// null while any figure is still loading its new picture (nothing new is shown yet).
window.quatlessonDigests = (figures) => {
  const digests = figures.map(window.quatlessonPixels);
  return digests.includes(null) ? null : digests.join('|');
};
// The figures of the widget view that holds the element (its cell's output area).
window.quatlessonFigures = (element, selector) =>
  Array.from(element.closest('.jp-Cell').querySelectorAll(selector));
}
"""

# Arm a watch on ``handle``: resolves with the milliseconds from the next keydown there
# to the first animation frame whose figure pixels differ from now (null on timeout).
ARM_PRESS = """
(handle, [selector, timeout]) => {
  const figures = window.quatlessonFigures(handle, selector);
  const before = window.quatlessonDigests(figures);
  window.quatlessonPress = new Promise((resolve) => {
    let pressed = null;
    const onKey = () => { pressed = performance.now(); };
    handle.addEventListener('keydown', onKey, {capture: true, once: true});
    const started = performance.now();
    const poll = () => {
      const now = performance.now();
      const shown = pressed === null ? null : window.quatlessonDigests(figures);
      if (shown !== null && shown !== before) {
        resolve(now - pressed);
      } else if (now - started > timeout) {
        resolve(null);
      } else {
        requestAnimationFrame(poll);
      }
    };
    requestAnimationFrame(poll);
  });
}
"""

# Arm a watch for a held key: resolves, once nothing has changed for ``quiet`` ms after
# the last keydown, with the ms from that keydown to the last new picture, and how many
# new pictures were shown in all.
ARM_HELD = """
(handle, [selector, quiet]) => {
  const figures = window.quatlessonFigures(handle, selector);
  let last = window.quatlessonDigests(figures);
  window.quatlessonHeld = new Promise((resolve) => {
    let lastKey = null, lastChange = null, shown = 0;
    const onKey = () => { lastKey = performance.now(); };
    handle.addEventListener('keydown', onKey, {capture: true});
    const poll = () => {
      const now = performance.now();
      const digests = window.quatlessonDigests(figures);
      if (digests !== null && digests !== last) { last = digests; lastChange = now; shown += 1; }
      if (lastKey !== null && now - Math.max(lastKey, lastChange || 0) > quiet) {
        handle.removeEventListener('keydown', onKey, {capture: true});
        resolve({after: lastChange === null ? null : lastChange - lastKey, shown});
      } else {
        requestAnimationFrame(poll);
      }
    };
    requestAnimationFrame(poll);
  });
}
"""

# Count the different pictures shown over ``seconds`` (checked on every animation frame).
COUNT_FRAMES = """
async (play, [selector, seconds]) => {
  const figures = window.quatlessonFigures(play, selector);
  let last = window.quatlessonDigests(figures);
  let changes = 0, first = null, latest = null;
  const started = performance.now();
  while (performance.now() - started < seconds * 1000) {
    await new Promise(r => requestAnimationFrame(r));
    const now = window.quatlessonDigests(figures);
    if (now !== null && now !== last) {
      last = now;
      changes += 1;
      latest = performance.now();
      if (first === null) { first = latest; }
    }
  }
  return {changes, first, latest};
}
"""

FIGURES = ".widget-image img, img.widget-image, .widget-output img, .jupyter-matplotlib canvas"


def widget_notebooks(folder: Path, only: list[str]) -> list[str]:
    """The notebooks whose stored outputs show at least one widget view."""
    names = sorted(path.name for path in folder.glob("*.ipynb"))
    if only:
        names = [name for name in names if name in only]
    return [name for name in names if any(stored_widget_views(folder / name))]


def view_name(notebook: str, cells: list[dict], cell: int) -> str:
    """``03 cell 42: rotation_widget()``: the notebook's number, the cell and its last line."""
    lines = [line for line in "".join(cells[cell]["source"]).splitlines() if line.strip()]
    return f"{notebook[:2]} cell {cell}: {lines[-1][:40] if lines else ''}"


def percentile(values: list[float], fraction: float) -> float:
    """The value below which ``fraction`` of ``values`` lie (nearest rank).

    Examples
    --------
    >>> percentile([1, 2, 3, 4, 5, 6, 7, 8, 9, 10], 0.9)
    9
    """
    ordered = sorted(values)
    return ordered[max(0, min(len(ordered) - 1, round(fraction * len(ordered)) - 1))]


def time_presses(notebook: NotebookInLab, slider, presses: int) -> tuple[list[float], int]:
    """Press a slider's key ``presses`` times; the times (ms) and how many showed nothing."""
    handle = slider.locator(".noUi-handle").first
    times, missed = [], 0
    for _ in range(presses):
        notebook.wait_until_settled(quiet=0.3)
        handle.scroll_into_view_if_needed()
        handle.evaluate(ARM_PRESS, [FIGURES, 3000])
        notebook.press_slider_key(slider)
        elapsed = notebook.page.evaluate("window.quatlessonPress")
        if elapsed is None:
            missed += 1
        else:
            times.append(elapsed)
    return times, missed


def time_held_key(notebook: NotebookInLab, slider, presses: int = 6) -> float | None:
    """Hold a slider's key (``presses`` presses 30 ms apart, a key's repeat rate): the ms
    from the last press to the last new picture, or None if the last press showed nothing
    (the slider reached its end)."""
    handle = slider.locator(".noUi-handle").first
    notebook.wait_until_settled(quiet=0.3)
    handle.scroll_into_view_if_needed()
    upper_half = handle.evaluate(
        "h => 2 * Number(h.getAttribute('aria-valuenow'))"
        " > Number(h.getAttribute('aria-valuemin')) + Number(h.getAttribute('aria-valuemax'))"
    )
    handle.evaluate(ARM_HELD, [FIGURES, 800])
    handle.focus()
    for _ in range(presses):
        notebook.page.keyboard.press("ArrowLeft" if upper_half else "ArrowRight")
        notebook.page.wait_for_timeout(30)
    held = notebook.page.evaluate("window.quatlessonHeld")
    return held["after"] if held["after"] is not None and held["after"] >= 0 else None


def measure_play(notebook: NotebookInLab, play, seconds: float) -> float:
    """Press Play, count the pictures shown per second, press Stop; return frames/s."""
    play.scroll_into_view_if_needed()
    notebook.wait_until_settled()
    buttons = play.locator("button")
    buttons.nth(0).click()
    counted = play.evaluate(COUNT_FRAMES, [FIGURES, seconds])
    buttons.nth(1).click()
    notebook.wait_until_settled()
    if counted["changes"] < 2:
        return 0.0
    # Frames per second between the first and the last new picture (no start-up delay).
    return (counted["changes"] - 1) / ((counted["latest"] - counted["first"]) / 1000)


def bench_notebook(page, lab, name: str, presses: int, play_seconds: float) -> list[tuple]:
    """Open, run all, and measure every slider and Play of one notebook; return result rows."""
    notebook = NotebookInLab(page, lab, name)
    notebook.open()
    notebook.restart_and_run_all()
    notebook.scroll_through()
    page.evaluate(PIXEL_WATCH)
    cells = read_cells(lab.root_dir / name)
    by_view: dict[int, tuple[list[float], int, int]] = {}
    for slider in notebook.sliders():
        if not slider.is_visible():
            continue
        cell = notebook.cell_index_of(slider)
        times, missed = time_presses(notebook, slider, presses)
        held = time_held_key(notebook, slider)
        old_times, old_missed, old_held, count = by_view.get(cell, ([], 0, [], 0))
        held_times = old_held + ([] if held is None else [held])
        by_view[cell] = (old_times + times, old_missed + missed, held_times, count + 1)
    rows = []
    for cell, (times, missed, held, count) in sorted(by_view.items()):
        rows.append(("slider", view_name(name, cells, cell), count, times, missed, held))
    for play in notebook.plays():
        cell = notebook.cell_index_of(play)
        fps = measure_play(notebook, play, play_seconds)
        rows.append(("play", view_name(name, cells, cell), fps))
    lab.shutdown_kernels()
    return rows


def print_row(row: tuple) -> None:
    if row[0] == "slider":
        _, name, count, times, missed, held = row
        if not times:
            print(f"{name:48} {count:2} sliders: no press changed the picture")
            return
        median, p90 = statistics.median(times), percentile(times, 0.9)
        verdict = "ok" if median < TARGET_MS else "SLOW"
        aim = " (aim reached)" if median < AIM_MS else ""
        lost = f", {missed} presses showed nothing" if missed else ""
        print(
            f"{name:48} {count:2} sliders {len(times):3} presses  median {median:6.1f} ms"
            f"  p90 {p90:6.1f} ms  < {TARGET_MS:.0f} ms: {verdict}{aim}{lost}"
        )
        if held:
            print(
                f"{'':48}    key held: last press to last picture {statistics.median(held):6.1f} ms"
            )
    else:
        _, name, fps = row
        verdict = "ok" if fps >= PLAY_TARGET_FPS * 0.95 else "SLOW"
        print(f"{name:48} Play: {fps:5.1f} frames/s shown (says {PLAY_TARGET_FPS:.0f}): {verdict}")


def reference_loop_seconds(additions: int = 5_000_000) -> float:
    """CPU seconds of a plain Python loop of ``additions`` additions: this machine's speed now.

    The benchmark's figures follow the machine: printed after them, this tells a slow day
    from a slow change (the README gives it for the day its figures were measured).

    Examples
    --------
    >>> reference_loop_seconds(1000) < 1
    True
    """
    started = time.process_time()
    total = 0
    for number in range(additions):
        total += number
    return time.process_time() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presses", type=int, default=10, help="key presses per slider")
    parser.add_argument("--play-seconds", type=float, default=4.0, help="seconds of Play")
    parser.add_argument("--only", nargs="*", default=[], help="notebook file names")
    args = parser.parse_args()
    # Stopped from outside (kill PID): still stop the server and the browser it started.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("stopped"))
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix="bench-slider-") as scratch:
        root = copy_notebooks(NOTEBOOKS, Path(scratch) / "notebooks")
        lab = start_jupyter_lab(root, Path(scratch) / "state")
        try:
            with sync_playwright() as playwright:
                browser = launch_chromium(playwright)
                page = browser.new_page(viewport={"width": 1280, "height": 900})
                page.set_default_timeout(30_000)
                started = time.monotonic()
                for name in widget_notebooks(root, args.only):
                    for row in bench_notebook(page, lab, name, args.presses, args.play_seconds):
                        print_row(row)
                        sys.stdout.flush()
                browser.close()
                print(f"measured in {time.monotonic() - started:.0f} s")
                speed = reference_loop_seconds()
                print(f"this machine's speed: 5 million additions in a Python loop, {speed:.2f} s")
        finally:
            lab.stop()


if __name__ == "__main__":
    main()
