"""The teacher's week (issue 25): marks as teachers give them, and a report to send.

Points and partial credit from grading.toml; notes only for the notebooks assigned; the
notebooks' deliberate error cells never a student's error; exercises named and ordered as
the notebook numbers them; the math of the feedback rendered; one page per student, named
safely; late submissions flagged; the sheet updated in place; Canvas and Moodle files.
Built from ``Graded`` objects, except one small class graded twice by `make grade`.
"""

from __future__ import annotations

import csv
import io
import os
from datetime import UTC, datetime
from pathlib import Path

import pytest
from grading_helpers import (
    RIGHT_COMPOSE,
    WRONG_COMPOSE,
    grade_with_make,
    setup,
    small_notebook,
    write,
)

from quatlesson.course.grade_export import canvas_csv, moodle_csv
from quatlesson.course.grade_feedback import feedback_html, page_names
from quatlesson.course.grade_folder import write_reports
from quatlesson.course.grade_points import Grading, GradingFileError, grading_from_text
from quatlesson.course.grade_report import class_sheet, csv_text, report_html
from quatlesson.course.grade_submissions import (
    REPOSITORY_NOTEBOOKS,
    exercise_names,
    expected_errors,
    find_submissions,
    teacher_exercises,
)
from quatlesson.course.grade_verdicts import Graded, Verdict, without_expected_errors

pytestmark = pytest.mark.xdist_group("test_grade_teachers_week")

TEACHER = {"03.ipynb": ["a", "b"], "04.ipynb": ["x", "y"]}
RIGHT, WRONG = Verdict(True, "Right."), Verdict(False, "Not yet.")
NOT_NORMALISED = Verdict(
    False, "This looks like ...", mistake="the right rotation, but not of norm 1"
)


def handed_in(student: str, notebook: str = "04.ipynb", **verdicts: Verdict) -> Graded:
    return Graded(student, f"{student}.ipynb", notebook, verdicts)


def week(count: int = 4) -> list[Graded]:
    """``count`` students hand in 04; the first also hands in 03."""
    graded = [handed_in(f"s{n}", x=RIGHT, y=WRONG) for n in range(count)]
    return graded + [handed_in("s0", "03.ipynb", a=RIGHT, b=RIGHT)]


# ----- what was assigned -------------------------------------------------------------------


def test_one_student_handing_in_another_notebook_changes_no_one_elses_grade():
    sheet = class_sheet(week(), TEACHER)
    assert sheet.columns == ["x", "y"] and sheet.out_of() == 2
    assert all("no submission" not in " ".join(s.notes) for s in sheet.students.values())
    assert "03.ipynb, which was not assigned" in sheet.students["s0"].notes[0]


def test_the_grading_file_says_what_was_assigned():
    sheet = class_sheet(week(), TEACHER, grading=grading_from_text('assigned = ["03", "04"]'))
    assert sheet.columns == ["a", "b", "x", "y"]
    assert sheet.students["s1"].notes == ["no submission of 03.ipynb"]


# ----- points --------------------------------------------------------------------------------


GRADING = """
deadline = 2026-12-20T23:59:00+01:00
[points]
y = 2
[partial.y]
"the right rotation, but not of norm 1" = 0.5
[handed_in]
s1 = 2026-12-21T08:00:00+01:00
s2 = 2026-12-20T12:00:00+01:00
"""


def test_points_per_exercise_and_partial_credit_by_named_mistake():
    grading = grading_from_text(GRADING)
    graded = [handed_in("ann", x=RIGHT, y=NOT_NORMALISED), handed_in("ben", x=WRONG, y=RIGHT)]
    sheet = class_sheet(graded, TEACHER, grading=grading)
    assert (sheet.points("ann", "y"), sheet.total("ann"), sheet.out_of()) == (1.0, 2.0, 3.0)
    rows = list(csv.DictReader(io.StringIO(csv_text(sheet))))
    assert (rows[0]["y"], rows[0]["total"], rows[0]["out of"]) == ("1", "2", "3")
    assert rows[1]["total"] == "2"


def test_without_a_grading_file_each_exercise_is_one_point():
    sheet = class_sheet([handed_in("ann", x=RIGHT, y=NOT_NORMALISED)], TEACHER)
    assert (sheet.total("ann"), sheet.out_of()) == (1.0, 2.0)


UNUSABLE = ["[points]\nx = 'two'", "[partial.x]\n'm' = 2", 'deadline = "Friday"', "points = 3",
            "dealine = 2026-12-20"]  # fmt: skip


@pytest.mark.parametrize("text", UNUSABLE)
def test_a_grading_file_that_cannot_be_used_says_why(text):
    with pytest.raises(GradingFileError):
        grading_from_text(text)


# ----- late ----------------------------------------------------------------------------------


def test_late_from_the_grading_files_times_and_unknown_times_said_so():
    graded = [handed_in(name, x=RIGHT, y=RIGHT) for name in ("s1", "s2", "s3")]
    sheet = class_sheet(graded, TEACHER, grading=grading_from_text(GRADING))
    rows = {row["student"]: row["late"] for row in csv.DictReader(io.StringIO(csv_text(sheet)))}
    assert rows == {"s1": "late", "s2": "", "s3": "unknown"}
    page = report_html(sheet, {}, page_names(sheet))
    assert "modification time is not to be trusted" in page
    assert "after the deadline" in feedback_html(sheet, "s1")


def test_nbgraders_timestamp_is_read(tmp_path):
    for student, when in (("ann", "2026-12-20 22:00:00.5 UTC"), ("ben", "2026-12-21 09:00:00")):
        folder = tmp_path / "submitted" / student / "week3"
        folder.mkdir(parents=True)
        (folder / "04.ipynb").write_text("{}")
        (folder / "timestamp.txt").write_text(when)
    found = {s.student: s.handed_in for s in find_submissions(tmp_path)}
    assert found["ben"] == datetime(2026, 12, 21, 9, tzinfo=UTC)
    deadline = datetime(2026, 12, 20, 23, 59, tzinfo=UTC)
    assert [Grading(deadline=deadline).is_late(t) for t in found.values()] == [False, True]


# ----- the teacher's notebooks -----------------------------------------------------------


def test_exercises_are_named_and_ordered_as_the_notebook_numbers_them():
    order = teacher_exercises(REPOSITORY_NOTEBOOKS)["09_problem_set.ipynb"]
    assert order[:4] == ["ps-complex-2d", "ps-inverse", "ps-vector-to-vector",
                         "ps-composition-order"]  # fmt: skip
    names = exercise_names(REPOSITORY_NOTEBOOKS)
    assert names["ps-composition-order"] == "Problem 4 · Two turns, in order"
    sheet = class_sheet([Graded("ann", "a.ipynb", "09_problem_set.ipynb")],
                        {"09_problem_set.ipynb": order}, names)  # fmt: skip
    assert (
        csv_text(sheet).splitlines()[0].split(",")[1]
        == "Problem 1 · A turn in the plane [ps-complex-2d]"
    )


def test_a_deliberate_error_cell_is_not_the_students_error():
    expected = expected_errors(REPOSITORY_NOTEBOOKS)["05_sample_question.ipynb"]
    graded = Graded("ann", "05.ipynb", "05_sample_question.ipynb",
                    notes=["code cell 2: ValueError: not a unit quaternion",
                           "code cell 3: NameError: name 'x' is not defined"])  # fmt: skip
    cells = ["q = 1", "q.rotate((1, 0, 0))\n", "x"]
    assert without_expected_errors(graded, cells, expected).notes == [graded.notes[1]]


# ----- the pages -------------------------------------------------------------------------


def test_the_math_of_the_feedback_is_rendered_and_a_blank_answer_reads_not_answered():
    blank = Verdict(
        False, "Replace the ... by your answer, then run the cell again.", "not answered"
    )
    turned = Verdict(False, "Multiplying by i turns by 90°; multiply by e^{i·120°}.")
    sheet = class_sheet([handed_in("ann", x=turned, y=blank)], TEACHER)
    page = feedback_html(sheet, "ann")
    assert "<math><msup><mi>e</mi>" in page and "e^{" not in page
    assert "<td>Not answered.</td>" in page and "run the cell again" not in page
    assert "<script" not in page and "src=" not in page, "a page to send stands alone"


def test_one_page_per_student_named_safely(tmp_path):
    names = ["../../evil", "Zoë 李", "zoë 李", "CON", "\u202e"]
    sheet = class_sheet([handed_in(name, x=RIGHT) for name in names], TEACHER)
    write_reports(tmp_path, sheet)
    pages = sorted(path.name for path in (tmp_path / "feedback").iterdir())
    assert pages == sorted(["evil.html", "Zoë-李.html", "zoë-李-2.html", "student-CON.html",
                            "student.html"])  # fmt: skip
    assert not (tmp_path.parent / "evil.html").exists()
    assert "Zoë 李: 1 of 2 points" in (tmp_path / "feedback" / "Zoë-李.html").read_text()


def test_the_class_page_is_one_table_not_every_students_feedback():
    sheet = class_sheet(week(60), TEACHER)
    page = report_html(sheet, {}, page_names(sheet))
    assert page.count('<tr id="student-') == 60
    assert "Not yet." not in page, "each student's messages are on their own page"


def test_the_sheet_is_updated_in_place_and_the_previous_one_kept(tmp_path):
    write_reports(tmp_path, class_sheet(week(), TEACHER))
    old = (tmp_path / "grades.csv").read_text()
    write_reports(tmp_path, class_sheet(week(), TEACHER))
    assert list(tmp_path.glob("grades.*.csv")) == [], "nothing changed: nothing kept"
    os.utime(tmp_path / "grades.csv", (0, 1_700_000_000))
    regraded = week()
    regraded[1] = handed_in("s1", x=RIGHT, y=RIGHT)
    lines = write_reports(tmp_path, class_sheet(regraded, TEACHER))
    kept = list(tmp_path.glob("grades.*.csv"))
    assert [path.name[:17] for path in kept] == ["grades.2023-11-14"]
    assert kept[0].read_text() == old and "previous sheet is kept" in lines[-1]
    assert list(tmp_path.glob("report.2023-11-14*.html"))
    assert "s1,1,1,2,2" in (tmp_path / "grades.csv").read_text()


def test_canvas_and_moodle_files():
    sheet = class_sheet(week(2), TEACHER, grading=Grading(title="Week 3"))
    assert canvas_csv(sheet).splitlines() == [
        "Student,ID,SIS User ID,SIS Login ID,Section,Week 3",
        "Points Possible,,,,,2",
        "s0,,,s0,,1",
        "s1,,,s1,,1",
    ]
    assert moodle_csv(sheet).splitlines() == ["Username,Week 3,Out of", "s0,1,2", "s1,1,2"]


# ----- make grade, twice, on a small class in nbgrader's layout ------------------------------


def hand_in(course: Path, student: str, name: str, *cells: str, when: str = "") -> None:
    folder = course / "submitted" / student / "week3"
    folder.mkdir(parents=True, exist_ok=True)
    write(folder / name, small_notebook(setup(student), *cells))
    if when:
        (folder / "timestamp.txt").write_text(when)


@pytest.fixture(scope="module")
def week_graded(tmp_path_factory):
    """Three students hand in 04 (one late, one also 05 with its deliberate error cell);
    graded, then one submission changed and graded again."""
    course = tmp_path_factory.mktemp("week")
    (course / "grading.toml").write_text(
        "deadline = 2026-12-20T23:59:00+00:00\n[points]\ncompose = 3\n", encoding="utf-8"
    )
    notebook = "04_composing_rotations.ipynb"
    hand_in(course, "ann", notebook, RIGHT_COMPOSE, when="2026-12-20 20:00:00 UTC")
    hand_in(course, "ben", notebook, WRONG_COMPOSE, when="2026-12-21 10:00:00 UTC")
    hand_in(course, "cat", notebook, RIGHT_COMPOSE, when="2026-12-19 10:00:00 UTC")
    hand_in(course, "cat", "05_sample_question.ipynb",
            "q = Quaternion(2, 0, 0, 0)", "q.rotate((1, 0, 0))")  # fmt: skip
    first = grade_with_make(course, course / "grades")
    hand_in(course, "ben", notebook, RIGHT_COMPOSE)
    second = grade_with_make(course, course / "grades")
    return course, first, second


def test_make_grade_uses_the_grading_file_and_nbgraders_times(week_graded):
    _, (rows, report, output), _ = week_graded
    assert set(rows) == {"ann", "ben", "cat"}
    assert [rows[s]["total"] for s in ("ann", "ben", "cat")] == ["3", "0", "3"]
    assert rows["ben"]["late"] == "late" and rows["ann"]["late"] == ""
    assert "no submission" not in report, "05 was not assigned"
    assert "ValueError" not in rows["cat"]["notes"]
    assert "Late: ben." in output


def test_a_second_make_grade_regrades_only_the_changed_one_in_place(week_graded):
    course, _, (rows, _, output) = week_graded
    assert "Grading 1 submissions" in output
    assert rows["ben"]["total"] == "3"
    assert len(list((course / "grades").glob("grades.*.csv"))) == 1
    assert sorted(p.name for p in (course / "grades" / "feedback").iterdir()) == [
        "ann.html", "ben.html", "cat.html"]  # fmt: skip
    assert (course / "grades" / "canvas.csv").is_file()
