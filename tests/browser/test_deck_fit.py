"""Every slide of every static deck fits its slide and a hall can read all its text,
measured in Chromium at 1280x720.

A static deck does not scroll: whatever is below the slide's edge (reveal's
``Reveal.getConfig().height``) or right of it is never seen. Each deck of the student's
edition (`make slides`) and of the teacher's (`make teacher-slides`) is opened, every
slide is shown in turn (``Reveal.slide(h, v)``) with its fragments, once its math is typeset
again and it is fitted (as the deck does when a slide is shown), and its content is
measured in slide units (``Reveal.getScale()`` undone). A slide whose content is the same
as one measured before, in the other edition's deck, is not measured twice. Code that
would run off the right edge must wrap; a slide that stays too tall even when the deck's
own fitting has shrunk it as far as it may (see tools/slides_template/offline_reveal) must
be split (by the deck builder, tools/build_slides.py): the failure names the slide's title.

On the same pass each slide's smallest text is measured as the screen shows it: each
visible text node's element, its computed font size times every scale above it (reveal's
fitting of the slide to the window, the deck's shrinking of a tall slide). None may be
under 18 px, the least a hall can read (speaker notes, MathJax's hidden copy of each
formula for screen readers and empty or hidden boxes are not seen, so not measured).
The solution pages (`make solutions`) are web pages, not decks: they are not measured.

Each deck posted to students (`make slides`, the student's edition) is also opened as
reveal.js prints it (``?print-pdf``: every slide laid out at its size, with its fragments;
shown as a deck, axe-core would see only the current slide), each slide shown to assistive
technology as it is when presented (reveal hides all but the current one), and axe-core
(tests/browser/axe.py) must find no WCAG 2.1 AA violation in it. Every formula must have its
MathML copy for screen readers (MathJax's AssistiveMML) and the deck may ask for nothing but
its own files. The teacher's decks use the same template and styles (they add the solution
cells): at some 10 s of the browser's processor time a deck (opening it to print and axe's
run, measured 2026-12-18), they are not checked again.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPOSITORY / "tools"))
sys.path.insert(0, str(REPOSITORY / "tests"))

import build_slides  # noqa: E402  (tools/ is a folder of scripts, not a package)
from test_posting import write_student_edition  # noqa: E402

from .axe import describe, formulas_problems, violations  # noqa: E402

pytestmark = pytest.mark.browser

NOTEBOOKS = sorted((REPOSITORY / "notebooks").glob("*.ipynb"))
EDITIONS = ("student", "teacher")
SLACK = 2  # px: rounding of the scaled layout
# The least text size a hall can read, on the screen at 1280x720 (docs/teaching.md).
HALL_FONT_PX = 18

# Each slide (a stack of sub-slides is measured one by one) with its place and a digest of
# its content: a slide the same in both editions (most are) is measured once.
SLIDE_KEYS = """
() => Reveal.getSlides().filter((slide) => !slide.querySelector("section")).map((slide) => {
  const text = slide.innerHTML;
  let h = 5381;
  for (let i = 0; i < text.length; i++) { h = ((h * 33) ^ text.charCodeAt(i)) | 0; }
  return {...Reveal.getIndices(slide), key: text.length + ":" + (h >>> 0).toString(16)};
})
"""

# For the slides at ``where`` (their h, v): how far the visible content reaches, in slide
# pixels, and which of its blocks scroll sideways (content wider than the block itself).
# Each is measured as the deck shows it: all its fragments in, its math typeset again and
# the slide fitted once MathJax is done (the template's ``slidechanged``), a frame drawn.
MEASURE_SLIDES = """
async (where) => {
  const frame = () => new Promise((done) => requestAnimationFrame(done));
  const settled = async () => {
    await frame();
    const hub = window.MathJax && MathJax.Hub;
    while (hub && (hub.queue.pending || hub.queue.running)) {
      await new Promise((done) => setTimeout(done, 5));
    }
    await frame();
  };
  // The smallest text a slide shows, as the screen shows it: each visible text node's
  // element's computed font size times every scale above it (reveal's fitting of the
  // slide to the window, the deck's shrinking of a tall slide). Speaker notes, MathJax's
  // hidden copy for screen readers, hidden fragments and empty boxes show nothing.
  const scales = new Map();
  const scaleOf = (element) => {
    if (!element || element === document.documentElement) return 1;
    if (scales.has(element)) return scales.get(element);
    const style = getComputedStyle(element);
    let scale = scaleOf(element.parentElement);
    if (style.transform && style.transform !== "none") {
      const m = new DOMMatrix(style.transform);
      scale *= Math.hypot(m.a, m.b);
    }
    const zoom = parseFloat(style.zoom);
    if (zoom && zoom !== 1) scale *= zoom;
    scales.set(element, scale);
    return scale;
  };
  const smallestText = (slide) => {
    scales.clear();
    let least = Infinity, text = "";
    const walker = document.createTreeWalker(slide, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (!node.textContent.trim()) continue;
      const element = node.parentElement;
      if (element.closest("aside.notes, script, style, .MJX_Assistive_MathML")) continue;
      const style = getComputedStyle(element);
      if (style.visibility !== "visible" || style.display === "none") continue;
      const range = document.createRange();
      range.selectNodeContents(node);
      const boxes = Array.from(range.getClientRects());
      if (!boxes.some((r) => r.width >= 1 && r.height >= 1)) continue;
      const size = parseFloat(style.fontSize) * scaleOf(element);
      if (size < least) { least = size; text = node.textContent.trim().slice(0, 40); }
    }
    return {least, text};
  };
  Reveal.configure({transition: "none", backgroundTransition: "none"});
  const shown = [];
  for (const {h, v} of where) {
    Reveal.slide(h, v, 1000);  // 1000: every fragment shown
    await settled();
    const slide = Reveal.getCurrentSlide();
    const scale = Reveal.getScale();
    const box = slide.getBoundingClientRect();
    let bottom = 0, right = 0;
    for (const element of slide.querySelectorAll("*")) {
      if (element.closest("aside.notes")) continue;
      const r = element.getBoundingClientRect();
      if (!r.width && !r.height) continue;
      bottom = Math.max(bottom, (r.bottom - box.top) / scale);
      right = Math.max(right, (r.right - box.left) / scale);
    }
    const sideways = Array.from(slide.querySelectorAll("pre, table, .jp-OutputArea-output"))
      .filter((e) => e.scrollWidth > e.clientWidth + 2).length;
    const title = slide.querySelector("h1, h2, h3");
    const {least, text} = smallestText(slide);
    shown.push({
      bottom: Math.round(bottom), right: Math.round(right), sideways,
      smallest: Math.round(least * 10) / 10, smallestText: text,
      title: (title ? title.textContent : slide.textContent).replace("¶", "").trim().slice(0, 60),
    });
  }
  return shown;
}
"""
# What each slide measured, by its digest (SLIDE_KEYS), for the decks after it.
MEASURED: dict[str, dict] = {}


@pytest.fixture(scope="module")
def decks(tmp_path_factory) -> dict[str, Path]:
    """Every deck of both editions, by ``"<edition>/<notebook>"``."""
    work = tmp_path_factory.mktemp("decks")
    write_student_edition(REPOSITORY / "notebooks", work / "student")
    sources = {"student": work / "student", "teacher": REPOSITORY / "notebooks"}
    built = {}
    for edition, source in sources.items():
        for deck in build_slides.build_all([source], work / f"slides-{edition}"):
            built[f"{edition}/{deck.name.removesuffix('.slides.html')}"] = deck
    return built


@pytest.fixture(scope="module")
def deck_page(browser):
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    page = context.new_page()
    page.requested = []  # every address the page asked for (a deck needs only its own files)
    page.on("request", lambda request: page.requested.append(request.url))
    yield page
    context.close()


def slides_that_do_not_fit(page, deck: Path) -> list[str]:
    page.goto(deck.as_uri())
    page.wait_for_selector(".reveal.ready", timeout=30_000)
    page.wait_for_function("() => !window.MathJax || MathJax.Hub.queue.pending === 0")
    height, width = page.evaluate("() => [Reveal.getConfig().height, Reveal.getConfig().width]")
    slides = page.evaluate(SLIDE_KEYS)
    new = [slide for slide in slides if slide["key"] not in MEASURED]
    for slide, measured in zip(new, page.evaluate(MEASURE_SLIDES, new)):
        MEASURED[slide["key"]] = measured
    problems = []
    for where in slides:
        slide = MEASURED[where["key"]] | where
        name = f"slide {slide['h']}.{slide['v']} {slide['title']!r}"
        if slide["bottom"] > height + SLACK:
            problems.append(f"{name}: {slide['bottom']} px tall, the slide is {height}")
        if slide["right"] > width + SLACK or slide["sideways"]:
            problems.append(f"{name}: runs off the right edge ({slide['right']} px of {width})")
        if slide["smallest"] < HALL_FONT_PX:
            problems.append(
                f"{name}: text at {slide['smallest']} px, under {HALL_FONT_PX}"
                f" ({slide['smallestText']!r})"
            )
    return problems


@pytest.mark.parametrize("edition", EDITIONS)
@pytest.mark.parametrize("notebook", [path.stem for path in NOTEBOOKS])
def test_every_slide_fits(decks, deck_page, edition, notebook):
    assert slides_that_do_not_fit(deck_page, decks[f"{edition}/{notebook}"]) == []


# The print view's slides as assistive technology sees each when it is presented (reveal
# marks all others hidden).
SHOW_EVERY_SLIDE = """
() => document.querySelectorAll(".reveal .slides section").forEach((slide) => {
  slide.removeAttribute("hidden");
  slide.removeAttribute("aria-hidden");
})
"""


def accessibility_problems(page, deck: Path) -> list[str]:
    """What axe-core finds on the deck's slides, its formulas without a MathML copy, and
    the addresses it asked for outside its own files."""
    del page.requested[:]
    page.goto(deck.as_uri() + "?print-pdf")
    page.wait_for_selector(".reveal.ready", timeout=30_000)
    page.wait_for_function("() => !window.MathJax || MathJax.Hub.queue.pending === 0")
    page.evaluate(SHOW_EVERY_SLIDE)
    found = violations(page)
    problems = [describe(found, deck.name)] if found else []
    return problems + formulas_problems(page)


@pytest.mark.parametrize("notebook", [path.stem for path in NOTEBOOKS])
def test_every_slide_of_the_posted_decks_is_accessible(decks, deck_page, notebook):
    assert accessibility_problems(deck_page, decks[f"student/{notebook}"]) == []
