"""The marks for a learning platform: ``canvas.csv`` and ``moodle.csv``.

Both hold one column of marks, the assignment's total points per student, under the
assignment's title (the grading file's ``title``, else the assigned notebooks' names):

* ``canvas.csv``, Canvas's gradebook import: ``Student, ID, SIS User ID, SIS Login ID,
  Section`` then the assignment, and a ``Points Possible`` row. The student's name in
  the grader (their nbgrader folder, or their file's name) is put as their SIS Login ID;
* ``moodle.csv``, for Moodle's "Import grades from a CSV file": ``Username``, the
  assignment, and ``Out of``.

docs/teaching.md gives the steps to import them. Names are
:func:`~quatlesson.course.grade_text.spreadsheet_safe`.

Examples
--------
>>> from quatlesson.course.grade_report import class_sheet
>>> from quatlesson.course.grade_verdicts import Graded, Verdict
>>> sheet = class_sheet([Graded("ann", "a.ipynb", "09_problem_set.ipynb",
...                             {"x": Verdict(True, "Yes.")})], {"09_problem_set.ipynb": ["x"]})
>>> print(moodle_csv(sheet), end="")
Username,09_problem_set,Out of
ann,1,1
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from quatlesson.course.grade_report import ClassSheet, points_text
from quatlesson.course.grade_text import NAME_LIMIT, spreadsheet_safe

CANVAS_FILE, MOODLE_FILE = "canvas.csv", "moodle.csv"


def assignment_title(sheet: ClassSheet) -> str:
    """The grading file's ``title``, or the assigned notebooks' names joined by ``+``."""
    if sheet.grading.title:
        return spreadsheet_safe(sheet.grading.title)
    return " + ".join(name.removesuffix(".ipynb") for name in sheet.notebooks) or "homework"


def canvas_csv(sheet: ClassSheet) -> str:
    """Canvas's gradebook import: a ``Points Possible`` row, then one row per student."""
    file = io.StringIO()
    writer = csv.writer(file, lineterminator="\n")
    writer.writerow(["Student", "ID", "SIS User ID", "SIS Login ID", "Section",
                     assignment_title(sheet)])  # fmt: skip
    writer.writerow(["Points Possible", "", "", "", "", points_text(sheet.out_of())])
    for name in sheet.students:
        student = spreadsheet_safe(name, NAME_LIMIT)
        writer.writerow([student, "", "", student, "", points_text(sheet.total(name))])
    return file.getvalue()


def moodle_csv(sheet: ClassSheet) -> str:
    """For Moodle's CSV grade import: username, points, out of."""
    file = io.StringIO()
    writer = csv.writer(file, lineterminator="\n")
    writer.writerow(["Username", assignment_title(sheet), "Out of"])
    for name in sheet.students:
        points = [points_text(sheet.total(name)), points_text(sheet.out_of())]
        writer.writerow([spreadsheet_safe(name, NAME_LIMIT), *points])
    return file.getvalue()


def write_gradebooks(grades: Path, sheet: ClassSheet) -> list[Path]:
    """Write ``canvas.csv`` and ``moodle.csv`` into ``grades``; return their paths."""
    written = []
    for name, text in ((CANVAS_FILE, canvas_csv(sheet)), (MOODLE_FILE, moodle_csv(sheet))):
        (grades / name).write_text(text, encoding="utf-8", newline="")
        written.append(grades / name)
    return written
