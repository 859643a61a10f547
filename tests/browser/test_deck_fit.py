"""Every slide of every static deck fits its slide, measured in Chromium at 1280x720.

A static deck does not scroll: whatever is below the slide's edge (reveal's
``Reveal.getConfig().height``) or right of it is never seen. Each deck of the student's
edition (`make slides`) and of the teacher's (`make teacher-slides`) is opened, every
slide is shown in turn (``Reveal.slide(h, v)``) with its fragments, once its math is typeset
again and it is fitted (as the deck does when a slide is shown), and its content is
measured in slide units (``Reveal.getScale()`` undone). A slide whose content is the same
as one measured before, in the other edition's deck, is not measured twice. Code that
would run off the right edge must wrap; a slide that stays too tall even when the deck's
own fitting has shrunk it as far as it may (see tools/slides_template/offline_reveal) must
be split in its notebook: the failure names the slide's title.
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

pytestmark = pytest.mark.browser

NOTEBOOKS = sorted((REPOSITORY / "notebooks").glob("*.ipynb"))
EDITIONS = ("student", "teacher")
SLACK = 2  # px: rounding of the scaled layout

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
    shown.push({
      bottom: Math.round(bottom), right: Math.round(right), sideways,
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
    return problems


@pytest.mark.parametrize("edition", EDITIONS)
@pytest.mark.parametrize("notebook", [path.stem for path in NOTEBOOKS])
def test_every_slide_fits(decks, deck_page, edition, notebook):
    assert slides_that_do_not_fit(deck_page, decks[f"{edition}/{notebook}"]) == []
