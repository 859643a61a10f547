"""The course's other pages pass axe-core at WCAG 2.1 AA, in headless Chromium.

- each solution page (`make solutions`: tools/build_slides.py --solutions, the teacher's
  notebooks as web pages), whose formulas also have their MathML copy to be read aloud and
  which asks for nothing outside its own files;
- the grade report (``report.html``) and a student's feedback page, as make grade writes
  them for the class of tests/test_grade_report.py (hostile names, messages with math).

The rules, and the failure message, are tests/browser/axe.py's. The pages are opened in one
page of the session's browser (the static decks' worker: no JupyterLab).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPOSITORY / "tools"))
sys.path.insert(0, str(REPOSITORY / "tests"))

import build_slides  # noqa: E402  (tools/ is a folder of scripts, not a package)
from test_grade_report import the_class  # noqa: E402

from quatlesson.course.grade_feedback import feedback_html, page_names  # noqa: E402
from quatlesson.course.grade_report import class_sheet, report_html  # noqa: E402
from quatlesson.course.grade_verdicts import Graded, Verdict  # noqa: E402

from .axe import describe, formulas_problems, violations  # noqa: E402

pytestmark = pytest.mark.browser

NOTEBOOKS = sorted((REPOSITORY / "notebooks").glob("*.ipynb"))


@pytest.fixture(scope="module")
def solution_pages(tmp_path_factory) -> dict[str, Path]:
    """The solution page of every notebook, by the notebook's name (as make solutions)."""
    output = tmp_path_factory.mktemp("solutions")
    pages = build_slides.build_solution_pages([REPOSITORY / "notebooks"], output)
    return {page.stem: page for page in pages}


@pytest.fixture(scope="module")
def grade_pages(tmp_path_factory) -> dict[str, Path]:
    """The class's report and one student's feedback page, written as make grade does."""
    folder = tmp_path_factory.mktemp("grades")
    student = "ann"  # a checker's message with math (MathML on her page)
    turn = Verdict(False, "Not yet: multiply by e^{iπ/2}.", mistake="the angle doubled")
    graded = [*the_class(), Graded(student, "ann.ipynb", "n.ipynb", verdicts={"x": turn})]
    sheet = class_sheet(graded, {"n.ipynb": ["x"]}, {"x": "Problem 1 · A quarter turn"})
    pages = page_names(sheet)
    (folder / "report.html").write_text(
        report_html(sheet, {"x": "Turn the point."}, pages), encoding="utf-8"
    )
    (folder / pages[student]).parent.mkdir(parents=True, exist_ok=True)
    (folder / pages[student]).write_text(feedback_html(sheet, student), encoding="utf-8")
    return {"report": folder / "report.html", "feedback": folder / pages[student]}


@pytest.fixture(scope="module")
def checked_page(browser):
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    page.requested = []  # every address the page asked for: formulas_problems reads it
    page.on("request", lambda request: page.requested.append(request.url))
    yield page
    context.close()


@pytest.mark.parametrize("notebook", [path.stem for path in NOTEBOOKS])
def test_each_solution_page_is_accessible(solution_pages, checked_page, notebook):
    page = checked_page
    del page.requested[:]
    page.goto(solution_pages[notebook].as_uri())
    page.wait_for_function("() => window.MathJax && MathJax.Hub.queue.pending === 0")
    found = violations(page)
    problems = [describe(found, f"{notebook}.html")] if found else []
    assert problems + formulas_problems(page) == []


@pytest.mark.parametrize("which", ["report", "feedback"])
def test_the_grade_report_and_feedback_pages_are_accessible(grade_pages, checked_page, which):
    page = checked_page
    page.goto(grade_pages[which].as_uri())
    found = violations(page)
    assert not found, describe(found, grade_pages[which].name)
    if which == "feedback":  # its checkers' math is MathML, drawn by the browser itself
        assert page.locator("math").count() > 0
