"""The class sheet and the class's page: ``grades.csv``, ``report.html`` and the summary.

* the class sheet (:class:`ClassSheet`): one row per student, the exercises of the assigned
  notebooks as columns, named and ordered as the notebooks number them, each worth the
  points the teacher set (:mod:`quatlesson.course.grade_points`);
* ``grades.csv``: ``student``, the points of each exercise (its column named
  ``Problem 4 · Two turns, in order [ps-composition-order]``), ``total``, ``out of``,
  ``late``, ``notes`` (what went wrong with a submission) and ``flags`` (signs of
  tampering the grader saw);
* ``report.html``, for the teacher, one page: the flagged submissions, the scores of the
  class in one table (each name links to the student's own feedback page,
  :mod:`quatlesson.course.grade_feedback`), and per exercise the share of the class right,
  with a bar chart (inline SVG, so it opens offline), and the named mistakes counted
  ("18 of 60: the order reversed"); where a notebook declares variants, each student's
  numbers beside their marks, and a section of copies: answers wrong for the student's own
  variant but right for another student's (:func:`~quatlesson.exercises.variants.copying.
  copies`).

A notebook counts as assigned when the grading file lists it, or else when most of the
class handed it in: one student handing in another notebook as well gives no one else a
"no submission" note, and their extra notebook is not counted.

Nothing from a submission reaches the teacher raw (:mod:`quatlesson.course.grade_text`).

Examples
--------
>>> sheet = class_sheet([Graded("ann", "a.ipynb", "09.ipynb", {"x": Verdict(True, "Yes.")})],
...                     {"09.ipynb": ["x"]}, {"x": "Problem 1 · A turn"})
>>> sheet.label("x"), sheet.total("ann"), sheet.out_of()
('Problem 1 · A turn [x]', 1.0, 1.0)
"""

from __future__ import annotations

import csv
import html
import io
from collections import Counter
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from quatlesson.course.grade_points import Grading
from quatlesson.course.grade_probe import read_answer_json
from quatlesson.course.grade_text import (
    NAME_LIMIT,
    html_text,
    plain_text,
    spreadsheet_safe,
)
from quatlesson.course.grade_verdicts import Graded, Verdict
from quatlesson.exercises.variants.copying import Copy, copies

NOT_SUBMITTED = Verdict(False, "Not submitted.", "missing")

#: Why a folder of files says nothing of when each was handed in.
UNKNOWN_TIMES = (
    "Late submissions cannot be flagged: a folder of files does not say when each was "
    "handed in (a file's modification time is not to be trusted: a download, a copy or an "
    "unzip sets it, and a student can set it). Give each student's time in grading.toml's "
    "[handed_in], or collect with nbgrader, whose timestamp.txt is read."
)


# ----- the class sheet ---------------------------------------------------------------------


@dataclass
class ClassSheet:
    """The class, graded: each student's merged submissions, the exercise columns in the
    notebooks' order, their names, the teacher's points and deadline, and when each student
    handed in (where that is known)."""

    students: dict[str, Graded]
    columns: list[str]
    names: dict[str, str] = field(default_factory=dict)
    grading: Grading = field(default_factory=Grading)
    times: dict[str, datetime] = field(default_factory=dict)
    #: The notebooks assigned, whose exercises are the columns.
    notebooks: list[str] = field(default_factory=list)
    #: Answers wrong for their student's own variant but right for another's.
    copies: list[Copy] = field(default_factory=list)

    def label(self, exercise_id: str) -> str:
        """The exercise as the notebook names it, its id beside."""
        name = self.names.get(exercise_id, "")
        return f"{name} [{exercise_id}]" if name else exercise_id

    def short_label(self, exercise_id: str) -> str:
        """The start of its name, "Problem 4", for a table's heading; its id when its name
        has no such start."""
        name = self.names.get(exercise_id, "")
        start = name.split(" · ")[0].split(":")[0]
        return start if start != name and len(start) <= 24 else exercise_id

    def verdict(self, student: str, exercise_id: str) -> Verdict:
        return self.students[student].verdicts.get(exercise_id, NOT_SUBMITTED)

    def points(self, student: str, exercise_id: str) -> float:
        return self.grading.points(exercise_id, self.verdict(student, exercise_id))

    def total(self, student: str) -> float:
        return sum(self.points(student, id) for id in self.columns)

    def out_of(self, exercise_id: str | None = None) -> float:
        """One exercise's points, or (with none given) those of all of them."""
        if exercise_id is not None:
            return self.grading.out_of(exercise_id)
        return sum(self.grading.out_of(id) for id in self.columns)

    def late(self, student: str) -> bool:
        return self.grading.is_late(self.times.get(student))

    def times_unknown(self) -> bool:
        """A deadline is set, and some student's time of handing in is not known."""
        return bool(self.grading.deadline) and any(s not in self.times for s in self.students)


def class_sheet(
    graded: list[Graded],
    teacher: dict[str, list[str]],
    names: dict[str, str] | None = None,
    grading: Grading | None = None,
    times: dict[str, datetime] | None = None,
) -> ClassSheet:
    """The class sheet of the graded submissions (see :class:`ClassSheet`); ``times`` are
    the hand-in times nbgrader gave, to which the grading file's ``[handed_in]`` adds."""
    grading = grading or Grading()
    assigned = assigned_notebooks(graded, teacher, grading)
    columns = [id for notebook in assigned for id in teacher[notebook]]
    students = by_student(graded, teacher, assigned)
    known = {**(times or {}), **grading.handed_in}
    found = class_copies(students)
    return ClassSheet(students, columns, names or {}, grading, known, assigned, found)


def class_copies(students: dict[str, Graded]) -> list[Copy]:
    """The copies among the answers judged on the students' own variants (none where no
    notebook declares variants).

    Examples
    --------
    >>> class_copies({"ann": Graded("ann", "a.ipynb")})
    []
    """
    answers = {
        name: {id: read_answer_json(text) for id, text in student.answers.items()}
        for name, student in students.items()
        if student.answers
    }
    return copies(answers) if len(answers) > 1 else []


def assigned_notebooks(graded: list[Graded], teacher: dict[str, list[str]],
                       grading: Grading | None = None) -> list[str]:  # fmt: skip
    """The teacher's notebooks that were assigned, in order: those the grading file
    lists, or else those most of the class handed in (if none did, the ones handed in
    most).

    Examples
    --------
    >>> graded = [Graded("ann", "a.ipynb", "04.ipynb"), Graded("ann", "b.ipynb", "03.ipynb"),
    ...           Graded("ben", "b.ipynb", "04.ipynb")]
    >>> assigned_notebooks(graded, {"03.ipynb": ["x"], "04.ipynb": ["y"]})
    ['04.ipynb']
    """
    if grading and grading.assigned:
        return [notebook for notebook in teacher if notebook in grading.assigned]
    students = {one.student for one in graded}
    handed_in = Counter(notebook for notebook, _ in {(g.notebook, g.student) for g in graded})
    most = [n for n in teacher if 2 * handed_in[n] > len(students)]
    top = max(handed_in.values(), default=0)
    return most or [n for n in teacher if top and handed_in[n] == top]


def by_student(graded: list[Graded], teacher: dict[str, list[str]],
               assigned: list[str] | None = None) -> dict[str, Graded]:  # fmt: skip
    """The submissions of each student merged into one: their verdicts on the
    ``assigned`` notebooks (by default :func:`assigned_notebooks`) and all their notes.

    An assigned notebook a student did not hand in gets a note and 0s; a notebook handed
    in that was not assigned gets a note and is not counted.
    """
    if assigned is None:
        assigned = assigned_notebooks(graded, teacher)
    students: dict[str, Graded] = {}
    for one in graded:
        merged = students.setdefault(one.student, Graded(one.student, ""))
        if one.notebook and one.notebook not in assigned:
            merged.notes.append(f"{one.file} is a copy of {one.notebook}, which was not "
                                "assigned: not counted")  # fmt: skip
        else:
            merged.verdicts.update(one.verdicts)
            merged.numbers.update(one.numbers)
            merged.answers.update(one.answers)
        merged.notes += one.notes
        merged.seconds += one.seconds
        merged.flags = flags_of(merged) + flags_of(one)
    for student, merged in students.items():
        theirs = {one.notebook for one in graded if one.student == student}
        for notebook in assigned:
            if notebook not in theirs:
                merged.notes.append(f"no submission of {notebook}")
                merged.verdicts |= {id: NOT_SUBMITTED for id in teacher[notebook]}
    return students


def flags_of(graded: Graded) -> list[str]:
    """What the grader saw in a submission that the teacher should look at (a redefined
    ``check``, ...): its ``flags``, none if it has none.

    Examples
    --------
    >>> flags_of(Graded("ann", "ann.ipynb"))
    []
    """
    return list(getattr(graded, "flags", []))


def total(student: Graded) -> int:
    """The number of exercises right."""
    return sum(verdict.correct for verdict in student.verdicts.values())


def points_text(points: float) -> str:
    """Points as a teacher writes them: ``2``, ``0.5``.

    Examples
    --------
    >>> points_text(2.0), points_text(0.5), points_text(1 / 3)
    ('2', '0.5', '0.33')
    """
    return f"{points:.2f}".rstrip("0").rstrip(".")


def exercise_columns(graded: list[Graded], teacher: dict[str, list[str]]) -> list[str]:
    """The exercise ids of the assigned notebooks, in order.

    Examples
    --------
    >>> exercise_columns([Graded("ann", "ann.ipynb", "b.ipynb")], {"a.ipynb": ["x"],
    ...                  "b.ipynb": ["y", "z"]})
    ['y', 'z']
    """
    return class_sheet(graded, teacher).columns


# ----- grades.csv ----------------------------------------------------------------------------


def csv_text(sheet: ClassSheet) -> str:
    """``grades.csv``: student, the points of each exercise, total, out of, late, notes,
    flags. Points are numbers; every text cell is :func:`spreadsheet_safe`."""
    file = io.StringIO()
    writer = csv.writer(file, lineterminator="\n")
    labels = [spreadsheet_safe(sheet.label(id)) for id in sheet.columns]
    writer.writerow(["student", *labels, "total", "out of", "late", "notes", "flags"])
    for name, student in sheet.students.items():
        points = [points_text(sheet.points(name, id)) for id in sheet.columns]
        writer.writerow([
            spreadsheet_safe(name, NAME_LIMIT), *points, points_text(sheet.total(name)),
            points_text(sheet.out_of()), _late_cell(sheet, name),
            spreadsheet_safe("; ".join(student.notes)),
            spreadsheet_safe("; ".join(flags_of(student))),
        ])  # fmt: skip
    return file.getvalue()


def _late_cell(sheet: ClassSheet, student: str) -> str:
    if not sheet.grading.deadline:
        return ""
    if student not in sheet.times:
        return "unknown"
    return "late" if sheet.late(student) else ""


def write_csv(path: Path, sheet: ClassSheet) -> None:
    """Write :func:`csv_text` to ``path``."""
    path.write_text(csv_text(sheet), encoding="utf-8", newline="")


# ----- report.html, the class's page ---------------------------------------------------------


STYLE = (
    "<style>body{font-family:sans-serif;max-width:72em;margin:auto;padding:0 1em}"
    "td,th{padding:2px 8px;text-align:left;vertical-align:top}"
    "table.scores td.points,table.scores th.points{text-align:right}"
    "table.scores tr:nth-child(even){background:#f6f8fa}"
    ".right{color:#1a7f37}.wrong{color:#cf222e}.late{color:#9a6700;font-weight:bold}</style>"
)


def report_html(sheet: ClassSheet, tasks: dict[str, str], pages: dict[str, str]) -> str:
    """The class's page (everything from a submission is :func:`html_text`: escaped,
    without control characters); ``pages`` gives each student's feedback page, relative
    to it."""
    count = len(sheet.students)
    average = sum(map(sheet.total, sheet.students)) / max(count, 1)
    page = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8"><title>Grades</title>',
        STYLE + "</head><body>",
        f"<h1>Grades of {count} students</h1>",
        f"<p>Written {datetime.now():%Y-%m-%d %H:%M}. Average "
        f"{points_text(average)} of {points_text(sheet.out_of())} points.{_deadline(sheet)}</p>",
        f"<p>{html.escape(UNKNOWN_TIMES)}</p>" if sheet.times_unknown() else "",
        *_flagged_section(sheet.students),
        *_copies_section(sheet),
        "<h2>Scores</h2>",
        *_scores_table(sheet, pages),
        "<h2>The class, exercise by exercise</h2>",
        bar_chart([(sheet.short_label(id), _share_right(sheet, id)) for id in sheet.columns]),
    ]
    for id in sheet.columns:
        right = sum(sheet.verdict(name, id).correct for name in sheet.students)
        page += [
            f"<h3>{html.escape(sheet.names.get(id, id))} <code>{html.escape(id)}</code>: "
            f"{right} of {count} right</h3>",
            f"<p>{html.escape(tasks.get(id, ''))}</p><ul>",
            *(
                f"<li>{number} of {count}: {html_text(kind)}</li>"
                for kind, number in mistake_counts(sheet.students, id)
            ),
            "</ul>",
        ]
    return "\n".join(page + ["</body></html>"]) + "\n"


def _deadline(sheet: ClassSheet) -> str:
    deadline = sheet.grading.deadline
    return f" Deadline {deadline:%Y-%m-%d %H:%M %Z}." if deadline else ""


def _share_right(sheet: ClassSheet, exercise_id: str) -> float:
    right = sum(sheet.verdict(name, exercise_id).correct for name in sheet.students)
    return right / max(len(sheet.students), 1)


def _scores_table(sheet: ClassSheet, pages: dict[str, str]) -> list[str]:
    """One row per student: their name (a link to their page), points per exercise,
    total, late, what the grader flagged and the notes. Ids are row numbers, so nothing a
    student wrote is in an attribute but the page's file name, which is made safe."""
    headings = "".join(
        f'<th class="points">{html.escape(sheet.short_label(id))}<br>'
        f"<code>{html.escape(id)}</code> ({points_text(sheet.out_of(id))})</th>"
        for id in sheet.columns
    )
    rows = [
        '<table class="scores"><tr><th>student</th>' + headings
        + f'<th class="points">total ({points_text(sheet.out_of())})</th>'
        "<th>late</th><th>flags</th><th>notes</th></tr>"
    ]  # fmt: skip
    for number, (name, student) in enumerate(sheet.students.items(), start=1):
        cells = "".join(f'<td class="points">{_mark(sheet, name, id)}</td>' for id in sheet.columns)
        link = f'<a href="{html.escape(pages[name], quote=True)}">' if name in pages else "<a>"
        flagged = len(flags_of(student))
        flags = f'<a href="#flagged">{flagged}</a>' if flagged else ""
        rows.append(
            f'<tr id="student-{number}"><td>{link}{html_text(name, NAME_LIMIT)}</a></td>{cells}'
            f'<td class="points">{points_text(sheet.total(name))}</td>'
            f'<td class="late">{html.escape(_late_cell(sheet, name))}</td><td>{flags}</td>'
            f"<td>{'; '.join(html_text(note) for note in student.notes)}</td></tr>"
        )
    return rows + ["</table>"]


def _mark(sheet: ClassSheet, student: str, exercise_id: str) -> str:
    points = sheet.points(student, exercise_id)
    kind = "right" if sheet.verdict(student, exercise_id).correct else "wrong"
    numbers = sheet.students[student].numbers.get(exercise_id)
    shown = f"<br><small>{html.escape(numbers)}</small>" if numbers else ""
    return f'<span class="{kind}">{points_text(points)}</span>{shown}'


def copy_text(sheet: ClassSheet, copy: Copy) -> str:
    """One copy as the report says it.

    Examples
    --------
    >>> sheet = ClassSheet({}, [], {"ps-inverse": "Problem 4 · The inverse"})
    >>> copy_text(sheet, Copy("ps-inverse", "carol", "bob"))
    "carol's answer to Problem 4 matches the answer of bob's variant"
    """
    return (
        f"{plain_text(copy.student, NAME_LIMIT)}'s answer to {sheet.short_label(copy.exercise_id)} "
        f"matches the answer of {plain_text(copy.matches, NAME_LIMIT)}'s variant"
    )


def _copies_section(sheet: ClassSheet) -> list[str]:
    """The answers wrong for their student's own variant but right for another's."""
    if not sheet.copies:
        return []
    items = "".join(f"<li>{html.escape(copy_text(sheet, copy))}</li>" for copy in sheet.copies)
    return [
        '<h2 id="copies">Copies</h2>',
        "<p>Each student was judged on their own numbers. These answers are wrong for the "
        "student's own variant and right for another student's: look at them.</p>",
        f"<ul>{items}</ul>",
    ]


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


# ----- the terminal's summary ----------------------------------------------------------------


def summary(sheet: ClassSheet, graded: list[Graded], seconds: float, written: list[str]) -> str:
    """The few lines printed at the end: who, how well, what went wrong, what was flagged,
    what was written where (``written``, one line each). Names are :func:`plain_text`."""
    count = len(sheet.students)
    average = sum(map(sheet.total, sheet.students)) / max(count, 1)
    troubled = [plain_text(name) for name, student in sheet.students.items() if student.notes]
    late = [plain_text(name) for name in sheet.students if sheet.late(name)]
    flagged = sum(bool(flags_of(one)) for one in graded)
    lines = [
        f"Graded {len(graded)} submissions of {count} students in {seconds:.0f} s: "
        f"average {points_text(average)} of {points_text(sheet.out_of())} points.",
    ]
    if troubled:
        lines.append(f"With notes (see grades.csv): {', '.join(troubled)}.")
    if late:
        lines.append(f"Late: {', '.join(late)}.")
    if sheet.times_unknown():
        lines.append("Late submissions not flagged: the hand-in times are not known "
                     "(see report.html).")  # fmt: skip
    if flagged:
        submissions = "submission" if flagged == 1 else "submissions"
        lines.append(f"{flagged} {submissions} flagged for the teacher: see report.html.")
    return "\n".join(lines + written)
