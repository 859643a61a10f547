r"""What ``make grade`` writes: ``grades.csv``, ``report.html`` and the terminal's summary.

* ``grades.csv``: one row per student: ``student``, one column per exercise (1 or 0),
  ``total``, ``notes`` (what went wrong with a submission, if anything) and ``flags``
  (signs of tampering the grader saw);
* ``report.html``: the submissions flagged for the teacher, if any; per exercise, the share
  of the class that got it right, with a bar chart (inline SVG, so it opens offline), and
  the named mistakes counted ("18 of 60: the order reversed"); per student, each verdict
  with the checker's message, which is the feedback to send them.

Nothing from a submission reaches the teacher raw: names, notes and messages lose their
control characters and are cut to a bounded length (:func:`plain_text`), a CSV cell a
spreadsheet would run as a formula starts with ``'`` (:func:`spreadsheet_safe`), and the
report escapes everything (:func:`html_text`).

A file already there is never overwritten: the new ones then go into a folder named after
the time, inside the grades folder, and the summary says where.

Examples
--------
>>> print(spreadsheet_safe("=HYPERLINK()"))
'=HYPERLINK()
>>> print(plain_text("Zo\x1b[31më"))
Zoë
"""

from __future__ import annotations

import csv
import html
import re
import unicodedata
from collections import Counter
from datetime import datetime
from pathlib import Path

from quatlesson.course.grade_verdicts import Graded, Verdict

NOT_SUBMITTED = Verdict(False, "Not submitted.", "missing")
NAME_LIMIT, MESSAGE_LIMIT = 100, 2000  # characters shown of a name, of a message


# ----- text from a submission, made safe to show -----------------------------------------

# A terminal's escape sequences: ESC [ ... (colours, cursor moves), ESC ] ... BEL or ESC \
# (a window title, a link), and ESC followed by one character.
ESCAPE_SEQUENCE = re.compile(r"\x1b\[[0-?]*[ -/]*[@-~]|\x1b\][^\x07\x1b]*(\x07|\x1b\\)?|\x1b.?")
LINE_BREAKS = "\t\n\r\v\f\x1c\x1d\x1e\x1f\x85\u2028\u2029"
# Control characters, format characters (bidi overrides, zero-width ones) and lone
# surrogates (left by a file name that is not UTF-8, which no terminal can print).
HIDDEN = ("Cc", "Cf", "Cs")


def plain_text(text: str, limit: int = NAME_LIMIT) -> str:
    r"""``text`` from a submission as it may be shown: escape sequences and control and
    format characters removed (line breaks and tabs become spaces), at most ``limit``
    characters (a longer one is cut, ending in "…"). Letters of any language are kept.

    Examples
    --------
    >>> plain_text("ann\rben\x1b]0;a title\x07 \u202eZoë 李")
    'ann ben Zoë 李'
    >>> plain_text("x" * 10_000_000, limit=5)
    'xxxx…'
    """
    start = text[: limit * 10]  # only the start can be shown: a 10 MB name is not read whole
    shown = "".join(_plain_character(character) for character in ESCAPE_SEQUENCE.sub("", start))
    if len(shown) > limit or len(start) < len(text):
        return shown[: limit - 1] + "…"
    return shown


def _plain_character(character: str) -> str:
    if character in LINE_BREAKS:
        return " "
    return "" if unicodedata.category(character) in HIDDEN else character


def html_text(text: str, limit: int = MESSAGE_LIMIT) -> str:
    """``text`` from a submission for the report: plain (:func:`plain_text`), then escaped,
    quotes too, so that it is safe inside an element and inside an attribute.

    Examples
    --------
    >>> html_text('"><script>')
    '&quot;&gt;&lt;script&gt;'
    """
    return html.escape(plain_text(text, limit), quote=True)


FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def spreadsheet_safe(text: str, limit: int = MESSAGE_LIMIT) -> str:
    r"""Text for a CSV cell: plain (:func:`plain_text`), and with a leading ``'`` when a
    spreadsheet would run it as a formula, that is when it starts with ``=``, ``+``, ``-``,
    ``@``, a tab or a carriage return (OWASP's advice on CSV injection). A file name such
    as ``=cmd.ipynb`` is the student's choice.

    Examples
    --------
    >>> print(spreadsheet_safe("@SUM(1)"), spreadsheet_safe("\tx"), spreadsheet_safe("Zoë"))
    '@SUM(1) ' x Zoë
    """
    cell = plain_text(text, limit)
    if text.startswith(FORMULA_STARTS) or cell.lstrip().startswith(FORMULA_STARTS):
        return "'" + cell
    return cell


def flags_of(graded: Graded) -> list[str]:
    """What the grader saw in a submission that the teacher should look at (a redefined
    ``check``, ...): its ``flags``, none if it has none.

    Examples
    --------
    >>> flags_of(Graded("ann", "ann.ipynb"))
    []
    """
    return list(getattr(graded, "flags", []))


# ----- one row per student ---------------------------------------------------------------


def exercise_columns(graded: list[Graded], teacher: dict[str, list[str]]) -> list[str]:
    """The exercise ids of every teacher's notebook some submission is a copy of, in order.

    Examples
    --------
    >>> exercise_columns([Graded("ann", "ann.ipynb", "b.ipynb")], {"a.ipynb": ["x"],
    ...                  "b.ipynb": ["y", "z"]})
    ['y', 'z']
    """
    used = {one.notebook for one in graded}
    return [id for notebook, ids in teacher.items() if notebook in used for id in ids]


def by_student(graded: list[Graded], teacher: dict[str, list[str]]) -> dict[str, Graded]:
    """The submissions of each student merged into one: all their verdicts and notes.

    A notebook that others handed in and this student did not gets a note and 0s.
    """
    students: dict[str, Graded] = {}
    for one in graded:
        merged = students.setdefault(one.student, Graded(one.student, ""))
        merged.verdicts.update(one.verdicts)
        merged.notes += one.notes
        merged.seconds += one.seconds
        merged.flags = flags_of(merged) + flags_of(one)
    handed_in = [notebook for notebook in teacher if notebook in {g.notebook for g in graded}]
    for student, merged in students.items():
        theirs = {one.notebook for one in graded if one.student == student}
        for notebook in handed_in:
            if notebook not in theirs:
                merged.notes.append(f"no submission of {notebook}")
                merged.verdicts |= {id: NOT_SUBMITTED for id in teacher[notebook]}
    return students


def total(student: Graded) -> int:
    """The number of exercises right."""
    return sum(verdict.correct for verdict in student.verdicts.values())


def write_csv(path: Path, students: dict[str, Graded], columns: list[str]) -> None:
    """Write ``grades.csv``: student, 1 or 0 per exercise, total, notes, flags. The marks
    and the total are numbers; every text cell is :func:`spreadsheet_safe`."""
    with path.open("w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(["student", *columns, "total", "notes", "flags"])
        for name, student in students.items():
            marks = [int(student.verdicts.get(id, NOT_SUBMITTED).correct) for id in columns]
            notes = spreadsheet_safe("; ".join(student.notes))
            flags = spreadsheet_safe("; ".join(flags_of(student)))
            writer.writerow([spreadsheet_safe(name, NAME_LIMIT), *marks, total(student),
                             notes, flags])  # fmt: skip


# ----- the report ------------------------------------------------------------------------


def mistake_counts(students: dict[str, Graded], exercise_id: str) -> list[tuple[str, int]]:
    """How many students gave each kind of wrong answer to one exercise, most first:
    each named mistake, then the unnamed kinds (not answered, an error, ...).

    Examples
    --------
    >>> wrong = Verdict(False, "...", mistake="the order reversed")
    >>> mistake_counts({"a": Graded("a", "", verdicts={"x": wrong})}, "x")
    [('the order reversed', 1)]
    """
    named: Counter[str] = Counter()
    unnamed: Counter[str] = Counter()
    for student in students.values():
        verdict = student.verdicts.get(exercise_id, NOT_SUBMITTED)
        if verdict.correct:
            continue
        if verdict.mistake:
            named[verdict.mistake] += 1
        else:
            unnamed[_unnamed(verdict)] += 1
    return named.most_common() + unnamed.most_common()


def _unnamed(verdict: Verdict) -> str:
    return {
        "answered": "a wrong answer of no known kind",
        "not answered": "(not answered)",
        "error": "(the cell raised an error)",
        "missing": "(no exercise cell, or not submitted)",
        "not run": "(not run: the notebook was stopped)",
        "unreadable": "(an answer the grader could not read)",
    }.get(verdict.status, verdict.status)


def bar_chart(shares: list[tuple[str, float]]) -> str:
    """An inline SVG bar chart: one bar per exercise, the share of the class right.

    Examples
    --------
    >>> bar_chart([("compose", 0.5)]).startswith("<svg")
    True
    """
    row, label_width, bar_width = 22, 210, 300
    height = row * len(shares) + 10
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{label_width + bar_width + 60}" '
        f'height="{height}" role="img" aria-label="share of the class right, per exercise">'
    ]
    for number, (label, share) in enumerate(shares):
        y = 5 + number * row
        parts += [
            f'<text x="{label_width - 6}" y="{y + 15}" text-anchor="end" '
            f'font-size="13">{html.escape(label)}</text>',
            f'<rect x="{label_width}" y="{y + 3}" width="{bar_width}" height="15" fill="#eee"/>',
            f'<rect x="{label_width}" y="{y + 3}" width="{bar_width * share:.1f}" height="15" '
            'fill="#1a7f37"/>',
            f'<text x="{label_width + bar_width + 6}" y="{y + 15}" font-size="13">'
            f"{share:.0%}</text>",
        ]
    return "\n".join(parts + ["</svg>"])


def report_html(students: dict[str, Graded], columns: list[str], tasks: dict[str, str]) -> str:
    """The whole report, as one HTML page (everything from a submission is
    :func:`html_text`: escaped, without control characters)."""
    count = len(students)
    right = {id: sum(s.verdicts.get(id, NOT_SUBMITTED).correct for s in students.values())
             for id in columns}  # fmt: skip
    page = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8"><title>Grades</title>',
        "<style>body{font-family:sans-serif;max-width:60em;margin:auto}"
        "td,th{padding:2px 8px;text-align:left;vertical-align:top}"
        ".right{color:#1a7f37}.wrong{color:#cf222e}</style></head><body>",
        f"<h1>Grades of {count} students</h1>",
        f"<p>Written {datetime.now():%Y-%m-%d %H:%M}. "
        f"Average {sum(map(total, students.values())) / max(count, 1):.1f} of {len(columns)} "
        "exercises right.</p>",
        *_flagged_section(students),
        "<h2>The class, exercise by exercise</h2>",
        bar_chart([(id, right[id] / max(count, 1)) for id in columns]),
    ]
    for id in columns:
        page += [
            f"<h3><code>{html.escape(id)}</code>: {right[id]} of {count} right</h3>",
            f"<p>{html.escape(tasks.get(id, ''))}</p><ul>",
            *(
                f"<li>{number} of {count}: {html_text(kind)}</li>"
                for kind, number in mistake_counts(students, id)
            ),
            "</ul>",
        ]
    page.append("<h2>Each student: the feedback to send</h2>")
    for number, (name, student) in enumerate(students.items(), start=1):
        page += _student_section(number, name, student, columns)
    return "\n".join(page + ["</body></html>"]) + "\n"


def _flagged_section(students: dict[str, Graded]) -> list[str]:
    """The students whose submissions were flagged, each with what the grader saw, linked
    to their section (its id is their number, so nothing a student wrote is in an id)."""
    items = [
        f'<li><a href="#student-{number}">{html_text(name, NAME_LIMIT)}</a><ul>'
        + "".join(f"<li>{html_text(flag)}</li>" for flag in flags_of(student))
        + "</ul></li>"
        for number, (name, student) in enumerate(students.items(), start=1)
        if flags_of(student)
    ]
    if not items:
        return []
    return [
        '<h2 id="flagged">Flagged for the teacher</h2>',
        "<p>The grader saw these in the submissions: look at them before you trust the marks.</p>",
        f"<ul>{''.join(items)}</ul>",
    ]


def _student_section(number: int, name: str, student: Graded, columns: list[str]) -> list[str]:
    rows = []
    for id in columns:
        verdict = student.verdicts.get(id, NOT_SUBMITTED)
        mark = '<td class="right">✓</td>' if verdict.correct else '<td class="wrong">✗</td>'
        rows.append(f"<tr><td><code>{html.escape(id)}</code></td>{mark}"
                    f"<td>{html_text(verdict.message)}</td></tr>")  # fmt: skip
    notes = "".join(f"<li>{html_text(note)}</li>" for note in student.notes)
    return [
        f'<section id="student-{number}">',
        f"<h3>{html_text(name, NAME_LIMIT)}: {total(student)} of {len(columns)}</h3>",
        f"<ul>{notes}</ul>" if notes else "",
        "<table>",
        *rows,
        "</table>",
        "</section>",
    ]


# ----- writing, never over a teacher's files ---------------------------------------------


def output_folder(grades: Path, now: datetime | None = None) -> Path:
    """``grades`` itself, or a new folder in it named after the time when ``grades.csv`` or
    ``report.html`` is there already (so no earlier grading is lost).

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = (Path(folder) / "grades.csv").write_text("kept")
    ...     output_folder(Path(folder), datetime(2026, 12, 16, 14, 5)).name
    '2026-12-16T14-05-00'
    """
    if not any((grades / name).exists() for name in ("grades.csv", "report.html")):
        return grades
    stamp = f"{now or datetime.now():%Y-%m-%dT%H-%M-%S}"
    folder, number = grades / stamp, 2
    while folder.exists():
        folder, number = grades / f"{stamp}-{number}", number + 1
    return folder


def write_reports(graded: list[Graded], teacher: dict[str, list[str]], grades: Path) -> Path:
    """Write ``grades.csv`` and ``report.html``; return the folder they are in."""
    from quatlesson.exercises import all_exercises

    folder = output_folder(grades)
    folder.mkdir(parents=True, exist_ok=True)
    students = by_student(graded, teacher)
    columns = exercise_columns(graded, teacher)
    tasks = {found.id: found.task for found in all_exercises()}
    write_csv(folder / "grades.csv", students, columns)
    (folder / "report.html").write_text(report_html(students, columns, tasks), encoding="utf-8")
    return folder


def summary(graded: list[Graded], teacher: dict[str, list[str]], seconds: float,
            folder: Path) -> str:  # fmt: skip
    """The few lines printed at the end: who, how well, what went wrong, what was flagged,
    where it is. Students' names are :func:`plain_text`."""
    students = by_student(graded, teacher)
    columns = exercise_columns(graded, teacher)
    totals = [total(student) for student in students.values()]
    troubled = [plain_text(name) for name, student in students.items() if student.notes]
    flagged = sum(bool(flags_of(one)) for one in graded)
    lines = [
        f"Graded {len(graded)} submissions of {len(students)} students in {seconds:.0f} s: "
        f"average {sum(totals) / max(len(totals), 1):.1f} of {len(columns)} exercises right.",
    ]
    if troubled:
        lines.append(f"With notes (see grades.csv): {', '.join(troubled)}.")
    if flagged:
        submissions = "submission" if flagged == 1 else "submissions"
        lines.append(f"{flagged} {submissions} flagged for the teacher: see report.html.")
    lines.append(f"Wrote {folder / 'grades.csv'} and {folder / 'report.html'}.")
    return "\n".join(lines)
