"""What ``make grade`` writes into the grades folder, updated in place.

The grades folder holds the class sheet ``grades.csv``, the class's page ``report.html``,
one page per student in ``feedback/``, the marks for a learning platform (``canvas.csv``,
``moodle.csv``) and the journal of results (``results.jsonl``). Run again on the same
folder after a submission changed or was added, and only that one is graded again (the
journal keeps the others); the sheet and the pages are then updated in place, and the
previous sheet and page, when the marks changed, are kept beside them with their date:
``grades.2026-12-16T14-05.csv``, ``report.2026-12-16T14-05.html``.

Examples
--------
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as folder:
...     old = Path(folder) / "grades.csv"
...     _ = old.write_text("student,total\\nann,1\\n")
...     kept = keep_previous(Path(folder), "student,total\\nann,2\\n")
...     kept.name.startswith("grades.20"), old.exists()
(True, False)
"""

from __future__ import annotations

from datetime import datetime
from pathlib import Path

from quatlesson.course.grade_export import write_gradebooks
from quatlesson.course.grade_feedback import FEEDBACK_FOLDER, page_names, write_feedback_pages
from quatlesson.course.grade_report import ClassSheet, csv_text, report_html

SHEET, PAGE = "grades.csv", "report.html"


def keep_previous(grades: Path, new_sheet: str) -> Path | None:
    """Move the sheet and the class's page already in ``grades`` aside, named with the
    date they were written, when the new sheet differs from that one; return the kept
    sheet's path (``None`` when there was none, or it is the same)."""
    sheet = grades / SHEET
    try:
        if sheet.read_text(encoding="utf-8") == new_sheet:
            return None
    except (OSError, UnicodeDecodeError):
        if not sheet.exists():
            return None
    stamp = f"{datetime.fromtimestamp(sheet.stat().st_mtime):%Y-%m-%dT%H-%M}"
    number, suffix = 2, ""
    while (grades / f"grades.{stamp}{suffix}.csv").exists():
        suffix, number = f"-{number}", number + 1
    kept = grades / f"grades.{stamp}{suffix}.csv"
    sheet.rename(kept)
    if (grades / PAGE).is_file():
        (grades / PAGE).rename(grades / f"report.{stamp}{suffix}.html")
    return kept


def write_reports(grades: Path, sheet: ClassSheet) -> list[str]:
    """Write (or update in place) everything in ``grades``; return one line per thing
    written, for the summary."""
    from quatlesson.exercises import all_exercises

    grades.mkdir(parents=True, exist_ok=True)
    new_sheet = csv_text(sheet)
    kept = keep_previous(grades, new_sheet)
    (grades / SHEET).write_text(new_sheet, encoding="utf-8", newline="")
    pages = page_names(sheet)
    tasks = {found.id: found.task for found in all_exercises()}
    (grades / PAGE).write_text(report_html(sheet, tasks, pages), encoding="utf-8")
    write_feedback_pages(grades, sheet, pages)
    platform = write_gradebooks(grades, sheet)
    lines = [f"Wrote {grades / SHEET} and {grades / PAGE} (the class), "
             f"{len(pages)} feedback pages in {grades / FEEDBACK_FOLDER} (one per student, to "
             f"send), {' and '.join(map(str, platform))} (for Canvas, Moodle)."]  # fmt: skip
    if kept:
        lines.append(f"Updated in place: the previous sheet is kept as {kept}.")
    return lines
