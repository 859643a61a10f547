"""One feedback page per student, to send as it is: ``feedback/<student>.html``.

Each page stands alone (no script, no other file: the math of the checkers' messages is
MathML, which browsers draw themselves), is named after the student safely
(:func:`~quatlesson.course.grade_text.file_name_for`), and holds only what is theirs: their
points, each exercise as the notebook names it (with their own numbers, where the notebook
declares variants) with ✓ or ✗ and the checker's message, and the notes on their
submission. What the grader flagged for the teacher is not on it.

A blank answer reads "Not answered." (the notebook's own message, "then run the cell
again", is for a student at work, not for one reading their grades).

Examples
--------
>>> from quatlesson.course.grade_report import class_sheet
>>> from quatlesson.course.grade_verdicts import Graded, Verdict
>>> sheet = class_sheet([Graded("ann", "a.ipynb", "09.ipynb", {"x": Verdict(True, "Yes.")})],
...                     {"09.ipynb": ["x"]})
>>> "ann: 1 of 1 points" in feedback_html(sheet, "ann")
True
"""

from __future__ import annotations

import html
from pathlib import Path

from quatlesson.course.grade_report import ClassSheet, points_text
from quatlesson.course.grade_text import NAME_LIMIT, file_name_for, html_text, math_html
from quatlesson.course.grade_verdicts import Verdict

#: The folder of the students' pages, in the grades folder.
FEEDBACK_FOLDER = "feedback"


def report_message(verdict: Verdict) -> str:
    """What a verdict says to a student reading their grades: the checker's message, or
    "Not answered." for an exercise left blank.

    Examples
    --------
    >>> report_message(Verdict(False, "Replace the ... then run the cell again.", "not answered"))
    'Not answered.'
    """
    return "Not answered." if verdict.status == "not answered" else verdict.message


def page_names(sheet: ClassSheet) -> dict[str, str]:
    """Each student's page, as a path relative to the grades folder.

    Examples
    --------
    >>> from quatlesson.course.grade_verdicts import Graded
    >>> page_names(ClassSheet({"../x": Graded("../x", ""), "x": Graded("x", "")}, []))
    {'../x': 'feedback/x.html', 'x': 'feedback/x-2.html'}
    """
    taken: set[str] = set()
    return {name: f"{FEEDBACK_FOLDER}/{file_name_for(name, taken)}.html" for name in sheet.students}


def feedback_html(sheet: ClassSheet, student: str) -> str:
    """One student's page (everything from a submission escaped, :func:`html_text`)."""
    name = html_text(student, NAME_LIMIT)
    notes = "".join(f"<li>{html_text(note)}</li>" for note in sheet.students[student].notes)
    late = "<p><strong>Handed in after the deadline.</strong></p>" if sheet.late(student) else ""
    return "\n".join([
        "<!DOCTYPE html>",
        f'<html lang="en"><head><meta charset="utf-8"><title>Feedback: {name}</title>',
        "<style>body{font-family:sans-serif;max-width:50em;margin:auto;padding:0 1em}"
        "td,th{padding:4px 8px;text-align:left;vertical-align:top}"
        ".right{color:#1a7f37}.wrong{color:#cf222e}</style></head><body>",
        f"<h1>{name}: {points_text(sheet.total(student))} of "
        f"{points_text(sheet.out_of())} points</h1>",
        late,
        f"<ul>{notes}</ul>" if notes else "",
        "<table><tr><th>exercise</th><th></th><th>points</th><th>feedback</th></tr>",
        *(_row(sheet, student, id) for id in sheet.columns),
        "</table>",
        "</body></html>",
    ]) + "\n"  # fmt: skip


def _row(sheet: ClassSheet, student: str, exercise_id: str) -> str:
    verdict = sheet.verdict(student, exercise_id)
    points = sheet.points(student, exercise_id)
    mark = '<td class="right">✓</td>' if verdict.correct else '<td class="wrong">✗</td>'
    message = html_text(report_message(verdict))
    shown = math_html(message) if verdict.status in ("answered", "not answered") else message
    name = html.escape(sheet.names.get(exercise_id, ""))
    numbers = sheet.students[student].numbers.get(exercise_id)
    if numbers:  # the notebook declares variants: these were this student's numbers
        name += f"<br><small>your numbers: {html.escape(numbers)}</small>"
    return (
        f"<tr><td>{name} <code>{html.escape(exercise_id)}</code></td>{mark}"
        f"<td>{points_text(points)} of {points_text(sheet.out_of(exercise_id))}</td>"
        f"<td>{shown}</td></tr>"
    )


def write_feedback_pages(grades: Path, sheet: ClassSheet, pages: dict[str, str]) -> None:
    """Write each student's page into ``grades`` at the path ``pages`` gives it."""
    (grades / FEEDBACK_FOLDER).mkdir(parents=True, exist_ok=True)
    for student, page in pages.items():
        (grades / page).write_text(feedback_html(sheet, student), encoding="utf-8")
