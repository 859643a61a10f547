"""hint, solution, progress, and the check that records progress in the learner's edition.

Each test works in a folder of its own (the kernel's working folder is the notebook's
folder, which says which edition it is) and starts with a fresh kernel's memory.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from quatlesson.course.editions import build_learner_edition, write_student_edition
from quatlesson.exercises import all_exercises, check, hint, progress, self_study, solution
from quatlesson.exercises.hints import HINTS

ROOT = Path(__file__).resolve().parent.parent
SAMPLE = ROOT / "tests" / "data" / "sample_exercises.ipynb"
BAD_INPUTS = [None, 3, 2.5, ["dot-product"], "no-such-exercise", ""]


@pytest.fixture(autouse=True)
def fresh_kernel(monkeypatch, tmp_path):
    """A kernel that has given no hints and checked nothing, working in an empty folder."""
    monkeypatch.setattr(self_study, "_hints_given", {})
    monkeypatch.setattr(self_study, "_done_this_session", {})
    monkeypatch.setattr(self_study, "_said", set())
    monkeypatch.chdir(tmp_path)


def edition_folder(tmp_path: Path, edition: str) -> Path:
    """A folder holding the sample course in ``edition``'s form; the kernel works in it."""
    source = tmp_path / "notebooks"
    source.mkdir()
    shutil.copy(SAMPLE, source / "01_sample.ipynb")
    target = {"learner": tmp_path / "learn", "student": tmp_path / "student"}.get(edition, source)
    if edition == "learner":
        build_learner_edition(source, target)
    elif edition == "student":
        write_student_edition(source, target)
    return target


# ----- hints -------------------------------------------------------------------------------


def test_every_exercise_has_two_or_three_hints_and_every_hint_an_exercise():
    ids = [found.id for found in all_exercises()]
    assert sorted(HINTS) == sorted(ids)
    wrong = {
        exercise: len(HINTS[exercise]) for exercise in ids if len(HINTS[exercise]) not in (2, 3)
    }
    assert not wrong, f"these exercises need 2 or 3 hints: {wrong}"


def test_each_call_gives_the_next_hint_then_all_of_them():
    steps = HINTS["dot-product"]
    for number, step in enumerate(steps, start=1):
        assert str(hint("dot-product")) == f"Hint {number} of 3 for 'dot-product': {step}"
    last = str(hint("dot-product"))
    assert last.startswith("That was every hint for 'dot-product':")
    assert all(step in last for step in steps)
    assert str(hint("cross-product")).startswith("Hint 1 of 3")  # each exercise its own count


def test_after_the_last_hint_the_learners_edition_points_to_the_solution(tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "learner"))
    for _ in HINTS["rotate-2d"]:
        hint("rotate-2d")
    assert "solution('rotate-2d') shows the worked solution." in str(hint("rotate-2d"))


@pytest.mark.parametrize("function", [hint, solution])
@pytest.mark.parametrize("bad", BAD_INPUTS, ids=repr)
def test_hint_and_solution_answer_bad_input_with_a_clear_message(function, bad):
    message = str(function(bad))
    if isinstance(bad, str):
        assert f"There is no exercise {bad!r}." in message and "check(...)" in message
    else:
        assert message == (
            f"{function.__name__} needs an exercise id, as text such as 'dot-product'; got {bad!r}."
        )


def test_a_misspelt_id_gets_a_suggestion():
    assert "Did you mean 'dot-product'?" in str(hint("dot-prodcut"))


# ----- solutions ---------------------------------------------------------------------------


def test_the_learners_edition_shows_the_worked_solution_only_when_asked(tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "learner"))
    shown = str(solution("rotate-2d"))
    assert shown.startswith("Worked solution of 'rotate-2d' (01_sample).")
    assert "\n\nanswer = (1 + 2j) * 1j\n\n" in shown and "The checker accepts" in shown


def test_the_students_edition_has_no_solutions(tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "student"))
    assert str(solution("rotate-2d")).startswith(
        "Solutions are not part of this edition of the course (the student's edition)."
    )


def test_the_teachers_edition_points_to_the_solution_in_the_cell(tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "teacher"))
    assert "between ### BEGIN SOLUTION and ### END SOLUTION" in str(solution("rotate-2d"))


def test_a_lost_solutions_file_says_how_to_get_it_back(tmp_path, monkeypatch):
    learn = edition_folder(tmp_path, "learner")
    (learn / ".quatlesson" / "solutions.json").write_text("{", encoding="utf-8")
    monkeypatch.chdir(learn)
    assert "`make lab` builds it again" in str(solution("rotate-2d"))


# ----- progress ----------------------------------------------------------------------------


def test_a_correct_check_is_recorded_beside_the_learners_notebooks(tmp_path, monkeypatch):
    learn = edition_folder(tmp_path, "learner")
    monkeypatch.chdir(learn)
    assert not check("rotate-2d", 2 - 1j).correct  # a wrong answer is not recorded
    assert not (learn / "progress.json").exists()
    assert check("rotate-2d", -2 + 1j).correct
    assert json.loads((learn / "progress.json").read_text()) == {"done": ["rotate-2d"]}
    # a new kernel (memory forgotten) still knows, from the file
    monkeypatch.setattr(self_study, "_done_this_session", {})
    assert str(progress("01_sample")) == (
        "Your progress (recorded in progress.json beside your notebooks):\n"
        "01_sample: 1 of 3 done   ✓ rotate-2d  · rotate-point  · sample-question"
    )


@pytest.mark.parametrize(
    "broken",
    ["{not json", '{"done": "everything"}', "[1, 2]", '{"done": [1, 2]}', ""],
    ids=["not JSON", "done is text", "a list", "numbers", "empty"],
)
def test_a_broken_progress_file_never_breaks_check_it_starts_afresh_and_says_so_once(
    broken, tmp_path, monkeypatch, capsys
):
    learn = edition_folder(tmp_path, "learner")
    monkeypatch.chdir(learn)
    (learn / "progress.json").write_text(broken, encoding="utf-8")
    assert check("rotate-2d", -2 + 1j).correct
    said = capsys.readouterr().out
    assert "Your progress file progress.json could not be read" in said
    assert "It is kept as progress.unreadable.json." in said
    assert (learn / "progress.unreadable.json").read_text(encoding="utf-8") == broken
    assert json.loads((learn / "progress.json").read_text()) == {"done": ["rotate-2d"]}
    (learn / "progress.json").write_text(broken, encoding="utf-8")
    assert check("rotate-2d", -2 + 1j).correct
    assert capsys.readouterr().out == ""  # once is enough


def test_a_missing_progress_file_starts_afresh(tmp_path, monkeypatch):
    learn = edition_folder(tmp_path, "learner")
    monkeypatch.chdir(learn)
    check("rotate-2d", -2 + 1j)
    (learn / "progress.json").unlink()
    monkeypatch.setattr(self_study, "_done_this_session", {})
    assert "0 of 3 done" in str(progress("01_sample"))
    assert check("sample-question", ((0, 1, 0), 90)).correct
    assert json.loads((learn / "progress.json").read_text()) == {"done": ["sample-question"]}


@pytest.mark.parametrize("edition", ["teacher", "student"])
def test_the_other_editions_write_nothing_and_count_this_kernels_checks(
    edition, tmp_path, monkeypatch
):
    folder = edition_folder(tmp_path, edition)
    monkeypatch.chdir(folder)
    before = sorted(path.name for path in tmp_path.rglob("*"))
    assert check("rotate-2d", -2 + 1j).correct
    assert sorted(path.name for path in tmp_path.rglob("*")) == before
    assert str(progress()) == (
        f"Exercises checked correct since the kernel started (the {edition}'s edition keeps "
        "no record on disk):\n"
        "01_sample: 1 of 3 done   ✓ rotate-2d  · rotate-point  · sample-question"
    )


@pytest.mark.parametrize("bad", [3, None, ["01_sample"], "no-such-notebook"], ids=repr)
def test_progress_answers_bad_input_with_a_clear_message(bad, tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "learner"))
    if bad is None:
        assert "01_sample: 0 of 3 done" in str(progress(bad))  # None means every notebook
    elif isinstance(bad, str):
        assert str(progress(bad)) == (
            "There is no notebook 'no-such-notebook' in this edition. Notebooks: 01_sample."
        )
    else:
        assert str(progress(bad)) == (
            "progress takes a notebook's name, such as '03_rotating_a_point', or nothing; "
            f"got {bad!r}."
        )


def test_progress_accepts_the_file_name_too(tmp_path, monkeypatch):
    monkeypatch.chdir(edition_folder(tmp_path, "learner"))
    assert progress("01_sample.ipynb") == progress("01_sample")
