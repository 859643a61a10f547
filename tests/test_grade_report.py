"""What make grade shows the teacher, fed with hostile names and messages.

Nothing from a submission reaches the teacher raw: the terminal gets no control characters,
``grades.csv`` no cell a spreadsheet would run as a formula, ``report.html`` nothing
unescaped; and what the grader flagged is shown in each. The submissions are ``Graded``
objects built here, so no kernel runs and the tests take a moment.
"""

from __future__ import annotations

import csv
import io
import unicodedata
from html.parser import HTMLParser
from pathlib import Path

import pytest

from quatlesson.course.grade import progress_bar
from quatlesson.course.grade_feedback import feedback_html, page_names
from quatlesson.course.grade_report import class_sheet, report_html, summary, write_csv
from quatlesson.course.grade_verdicts import Graded, Verdict

TEACHER = {"n.ipynb": ["x"]}
FORMULAS = ['=HYPERLINK("http://evil","click")', "+cmd|' /C calc'!A0", "@SUM(1)", "-1+1", "\tx"]
HOSTILE = [
    *FORMULAS,
    "\x1b[31mred\x1b[0m",
    "ann\rben",
    "\x1b]0;title\x07ann",
    "\u202eann\u2066cba\u2069",
    '"><script>alert(1)</script>',
    "\b\b\bzoe",
    "\r=1+1",
]
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def hostile_graded(text: str) -> Graded:
    """A submission whose name, note, checker's message and flag are all ``text``."""
    message = Verdict(False, f"The exercise cell raised an error: {text}", "error")
    graded = Graded(text, f"{text}.ipynb", "n.ipynb", verdicts={"x": message}, notes=[text])
    graded.flags = [text]  # set, not passed: Graded may not have the field yet
    return graded


def the_class() -> list[Graded]:
    """The hostile submissions and one honest one, by a student named in two scripts."""
    honest = Graded("Zoë 李", "Zoë 李.ipynb", "n.ipynb", verdicts={"x": Verdict(True, "Right.")})
    return [*map(hostile_graded, HOSTILE), honest]


def hidden_characters(text: str) -> set[str]:
    """The control and format characters in ``text``, line breaks apart."""
    return {c for c in text if c != "\n" and unicodedata.category(c) in ("Cc", "Cf", "Cs")}


def terminal_output(graded: list[Graded]) -> str:
    """What make grade prints: a progress bar line per submission, then the summary."""
    stream = io.StringIO()
    for done, one in enumerate(graded, start=1):
        progress_bar(done, len(graded), one, stream)
    return stream.getvalue() + summary(class_sheet(graded, TEACHER), graded, 1.0, [])


def csv_rows(graded: list[Graded], folder: Path) -> list[dict[str, str]]:
    write_csv(folder / "grades.csv", class_sheet(graded, TEACHER))
    with (folder / "grades.csv").open(newline="", encoding="utf-8") as file:
        return list(csv.DictReader(file))


def report(graded: list[Graded]) -> str:
    sheet = class_sheet(graded, TEACHER)
    return report_html(sheet, {"x": "Compose."}, page_names(sheet))


def feedback_pages(graded: list[Graded]) -> list[str]:
    sheet = class_sheet(graded, TEACHER)
    return [feedback_html(sheet, student) for student in sheet.students]


# ----- the terminal ------------------------------------------------------------------------


def test_the_terminal_shows_no_control_characters():
    output = terminal_output(the_class())
    assert hidden_characters(output) == set()
    assert "Zoë 李" in output and "1/13 =HYPERLINK" in output
    assert "ann ben" in output, "a carriage return becomes a space"


def test_a_huge_name_is_cut_on_the_terminal():
    huge = Graded("x" * 10_000_000, "huge.ipynb", "n.ipynb", notes=["too big"])
    lines = terminal_output([huge]).splitlines()
    assert max(map(len, lines)) < 300
    assert "x…" in lines[0]


def test_the_summary_says_how_many_submissions_were_flagged():
    output = terminal_output(the_class())
    assert f"{len(HOSTILE)} submissions flagged for the teacher: see report.html" in output
    quiet = terminal_output([Graded("ann", "ann.ipynb", "n.ipynb")])
    assert "flagged" not in quiet


# ----- grades.csv --------------------------------------------------------------------------


def test_no_csv_cell_runs_as_a_formula_or_holds_control_characters(tmp_path):
    rows = csv_rows(the_class(), tmp_path)
    assert list(rows[0]) == ["student", "x", "total", "out of", "late", "notes", "flags"]
    for row in rows:
        for column, cell in row.items():
            assert not cell.startswith(FORMULA_STARTS), (column, cell)
            assert hidden_characters(cell) == set(), (column, cell)
    neutralised = [row["student"] for row in rows if row["student"].startswith("'")]
    assert len(neutralised) == len(FORMULAS) + 1, "and '\\r=1+1'"
    by_name = {row["student"]: row for row in rows}
    assert '\'=HYPERLINK("http://evil","click")' in by_name
    sum_row = by_name["'@SUM(1)"]
    assert sum_row["notes"] == sum_row["flags"] == "'@SUM(1)"
    assert by_name["Zoë 李"]["x"] == by_name["Zoë 李"]["total"] == "1", "marks are numbers"


# ----- report.html -------------------------------------------------------------------------


class Structure(HTMLParser):
    """The page's elements as parsed: every end tag must close the element last opened."""

    VOID = {"meta", "br", "hr", "img", "input", "link"}

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.open: list[str] = []
        self.tags: set[str] = set()
        self.ids: list[str] = []
        self.links: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attributes):
        self.tags.add(tag)
        attributes = dict(attributes)
        self.ids += [attributes["id"]] if "id" in attributes else []
        self.links += [attributes["href"]] if "href" in attributes else []
        if tag not in self.VOID:
            self.open.append(tag)

    def handle_startendtag(self, tag, attributes):
        self.tags.add(tag)

    def handle_endtag(self, tag):
        assert self.open and self.open[-1] == tag, f"</{tag}> closes {self.open[-1:]}"
        self.open.pop()

    def handle_data(self, data):
        self.text.append(data)


def parsed(page: str) -> Structure:
    structure = Structure()
    structure.feed(page)
    structure.close()
    assert structure.open == [], f"never closed: {structure.open}"
    return structure


def test_the_report_escapes_everything_and_stays_valid():
    page = report(the_class())
    assert hidden_characters(page) == set()
    structure = parsed(page)
    assert "script" not in structure.tags
    assert len(structure.ids) == len(set(structure.ids)), "ids are unique"
    text = "".join(structure.text)
    assert '"><script>alert(1)</script>' in text, "the name is shown as written"
    assert "Zoë 李" in text


def test_each_feedback_page_escapes_everything_and_stays_valid():
    pages = feedback_pages(the_class())
    for page in pages:
        assert hidden_characters(page) == set()
        assert "script" not in parsed(page).tags
    texts = ["".join(parsed(page).text) for page in pages]
    assert any('"><script>alert(1)</script>: 0 of 1 points' in text for text in texts)
    assert any("Zoë 李: 1 of 1 points" in text for text in texts)


def test_the_report_lists_the_flagged_submissions_for_the_teacher():
    page = report(the_class())
    assert "Flagged for the teacher" in page
    flagged = page.split('<h2 id="flagged">Flagged for the teacher</h2>')[1].split("<h2>")[0]
    structure = parsed(flagged)
    assert len(structure.links) == len(HOSTILE), "one link to each flagged student"
    assert set(structure.links) <= {"#" + id for id in parsed(page).ids}
    assert "Zoë" not in flagged, "an honest submission is not flagged"
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in flagged
    assert "Zoë" not in flagged, "an honest submission is not flagged"


@pytest.mark.parametrize("name", ['"><script>', "x' onmouseover='alert(1)", "#top"])
def test_no_student_text_is_in_an_attribute_but_their_safe_page_name(name):
    structure = parsed(report([hostile_graded(name)]))
    assert structure.ids == ["flagged", "student-1"]
    page, *others = [link for link in structure.links if link.startswith("feedback/")]
    assert (
        others == []
        and page.removeprefix("feedback/").removesuffix(".html").replace("-", "").isalnum()
    )
    assert set(structure.links) - {page} <= {"#student-1", "#flagged"}
