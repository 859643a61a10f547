"""Every slide of every static deck fits its slide, measured in Chromium at 1280x720.

A static deck does not scroll: whatever is below the slide's edge (reveal's
``Reveal.getConfig().height``) or right of it is never seen. Each deck of the student's
edition (`make slides`) and of the teacher's (`make teacher-slides`) is opened, every
slide is shown in turn (``Reveal.slide(h, v)``) with its fragments, and its content is
measured in slide units (``Reveal.getScale()`` undone). Code that would run off the right
edge must wrap; a slide that stays too tall even when the deck's own fitting has shrunk it
as far as it may (see tools/slides_template/offline_reveal) must be split in its notebook:
the failure names the slide's title.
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

# For each slide: how far its visible content reaches, in slide pixels, and which of its
# blocks scroll sideways (content wider than the block itself).
MEASURE_SLIDES = """
async () => {
  const shown = [];
  const config = Reveal.getConfig();
  for (const slide of Reveal.getSlides()) {
    if (slide.querySelector("section")) continue;  // a stack of sub-slides: measured one by one
    const where = Reveal.getIndices(slide);
    Reveal.slide(where.h, where.v, 1000);  // 1000: every fragment shown
    await new Promise((done) => setTimeout(done, 100));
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
      h: where.h, v: where.v, bottom: Math.round(bottom), right: Math.round(right), sideways,
      title: (title ? title.textContent : slide.textContent).replace("¶", "").trim().slice(0, 60),
    });
  }
  return {height: config.height, width: config.width, slides: shown};
}
"""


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
    measured = page.evaluate(MEASURE_SLIDES)
    height, width = measured["height"], measured["width"]
    problems = []
    for slide in measured["slides"]:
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
