"""Each student's worked solutions of their own numbers (issue 24): ``make solutions
STUDENTS=... ROSTER=... SUBMISSIONS=...`` runs ``tools/build_slides.py --solutions`` with
those options; here it is run as make runs it, on a copy of notebook 09, for two students.
"""

from __future__ import annotations

import html
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from quatlesson.course.student_solutions import (
    StudentsProblem,
    split_student_options,
    students_asked,
    submitters,
    write_keeping_previous,
)
from quatlesson.exercises.variants import generators, variant_of

ROOT = Path(__file__).resolve().parents[1]
PROBLEM_SET = ROOT / "notebooks" / "09_problem_set.ipynb"
PROBLEMS = [exercise for exercise in generators() if exercise.startswith("ps-")]


def build_solutions(*options: str, cwd: Path) -> subprocess.CompletedProcess:
    environment = {**os.environ, "PYTHONHASHSEED": "0"}
    environment.pop("MPLBACKEND", None)
    command = [sys.executable, str(ROOT / "tools" / "build_slides.py"), "--solutions"]
    return subprocess.run(
        [*command, "notebooks", "solutions", *options],
        cwd=cwd,
        env=environment,
        capture_output=True,
        text=True,
        timeout=600,
    )


def page_text(path: Path) -> str:
    """A page as a reader reads it: its text, without the markup."""
    return html.unescape(re.sub(r"<[^>]+>", "", path.read_text(encoding="utf-8")))


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """``make solutions STUDENTS=alice ROSTER=roster.txt`` (bob), on a copy of 09."""
    course = tmp_path_factory.mktemp("course")
    (course / "notebooks").mkdir()
    shutil.copy(PROBLEM_SET, course / "notebooks")
    (course / "roster.txt").write_text("# week 9\nbob\n", encoding="utf-8")
    run = build_solutions("--students", "alice", "--roster", "roster.txt", cwd=course)
    assert run.returncode == 0, run.stderr[-3000:]
    return course, run


def test_each_student_gets_a_page_beside_the_usual_one(built):
    course, run = built
    assert (course / "solutions" / "09_problem_set.html").is_file()
    for student in ("alice", "bob"):
        assert (course / "solutions" / "students" / student / "09_problem_set.html").is_file()
    assert run.stdout.strip().splitlines()[-1].startswith("2 students' pages, for 2 students")


def test_each_page_shows_its_students_numbers_solved_and_judged_right(built):
    course, _ = built
    shown = {}
    for student in ("alice", "bob"):
        text = page_text(course / "solutions" / "students" / student / "09_problem_set.html")
        assert f"Worked solutions for {student}" in text
        for exercise in PROBLEMS:
            assert variant_of(exercise, student).text in text, (student, exercise)
        # every worked solution, computed from the student's numbers, is judged right on
        # their own variant (the one "Not yet." is the slip shown on purpose at the top)
        assert text.count("✓ Correct.") == len(PROBLEMS) and text.count("✗ Not yet.") == 1
        shown[student] = text
    differ = [
        exercise
        for exercise in PROBLEMS
        if variant_of(exercise, "alice").numbers != variant_of(exercise, "bob").numbers
    ]
    assert len(differ) >= 12
    for exercise in differ:
        assert variant_of(exercise, "bob").text not in shown["alice"], exercise
        assert variant_of(exercise, None).text not in shown["bob"], exercise


def test_a_roster_that_cannot_be_read_stops_before_any_page(tmp_path):
    (tmp_path / "notebooks").mkdir()
    run = build_solutions("--roster", "no-such-roster.txt", cwd=tmp_path)
    assert run.returncode == 2
    assert "the roster no-such-roster.txt could not be read" in run.stderr
    assert not (tmp_path / "solutions").exists()


def test_a_page_that_differs_is_kept_aside_and_said(tmp_path):
    page = tmp_path / "09_problem_set.html"
    page.write_text("the teacher's own notes", encoding="utf-8")
    said = write_keeping_previous(page, "alice's page")
    assert "kept as" in said and page.read_text(encoding="utf-8") == "alice's page"
    assert (tmp_path / "09_problem_set.previous.html").read_text() == "the teacher's own notes"
    write_keeping_previous(page, "alice's new page")
    assert (tmp_path / "09_problem_set.previous-2.html").read_text() == "alice's page"
    assert write_keeping_previous(page, "alice's new page").endswith("unchanged")


def test_the_students_of_a_folder_of_submissions_are_named_as_the_grader_names_them(tmp_path):
    flat = tmp_path / "flat"
    flat.mkdir()
    for name in ("alice.ipynb", "bob.ipynb"):
        (flat / name).write_text("{}", encoding="utf-8")
    nbgrader = tmp_path / "course" / "submitted" / "carol" / "ps"
    nbgrader.mkdir(parents=True)
    (nbgrader / "09_problem_set.ipynb").write_text("{}", encoding="utf-8")
    assert submitters(flat) == ["alice", "bob"]
    assert submitters(tmp_path / "course") == ["carol"]
    options = {"--students": "Alice dave", "--submissions": str(flat)}
    assert students_asked(options) == ["Alice", "dave", "bob"]  # alice once: one seed
    with pytest.raises(StudentsProblem, match="no folder of submissions"):
        students_asked({"--submissions": str(tmp_path / "none")})


def test_the_options_are_read_as_make_passes_them():
    assert split_student_options(["--submissions", "in", "notebooks", "out"]) == (
        ["notebooks", "out"],
        {"--submissions": "in"},
    )
    with pytest.raises(StudentsProblem, match="--students needs names"):
        split_student_options(["--students", " ", "notebooks", "out"])
