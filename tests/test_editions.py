"""The learner's edition (what `make lab` opens): built from notebooks/ into a folder of its
own, solutions kept out of sight in .quatlesson/solutions.json, and no learner's work ever
lost when it is built again. Its notebooks run to the end, every exercise "not answered
yet", and putting the solutions back makes every check say correct."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import nbformat
import pytest
from notebook_runs import (
    CORRECT,
    HELP_TAG,
    NOT_ANSWERED,
    NOTEBOOKS,
    ROOT,
    errors_by_cell,
    help_cell,
    help_replies,
    run_notebook,
    shown_text,
    tagged,
)

from quatlesson.course.editions import (
    STUB,
    build_learner_edition,
    exercise_cells,
    foreign_wording,
    make_edition_notebook,
    read_edition,
    solution_cells,
    write_student_edition,
)

SAMPLE = ROOT / "tests" / "data" / "sample_exercises.ipynb"
PLAIN = '{\n "cells": [],\n "metadata": {},\n "nbformat": 4,\n "nbformat_minor": 5\n}\n'


@pytest.fixture
def course(tmp_path) -> Path:
    """A small course: the sample notebook and a plain one, in a notebooks/ of its own."""
    folder = tmp_path / "notebooks"
    folder.mkdir()
    (folder / "01_sample.ipynb").write_bytes(SAMPLE.read_bytes())
    (folder / "02_plain.ipynb").write_text(PLAIN, encoding="utf-8")
    return folder


def edit_a_cell(path: Path, text: str) -> None:
    """Change the first cell's text, as a learner (or the course's author) would."""
    notebook = json.loads(path.read_text(encoding="utf-8"))
    notebook["cells"].insert(0, {"cell_type": "markdown", "metadata": {}, "source": text})
    path.write_text(json.dumps(notebook, indent=1), encoding="utf-8")


def built_then_edited_by_the_learner(course: Path, tmp_path: Path) -> tuple[Path, bytes]:
    """Build the learner's edition, edit its 01_sample; return the folder and that file."""
    learn = tmp_path / "learn"
    build_learner_edition(course, learn)
    edit_a_cell(learn / "01_sample.ipynb", "My own notes.")
    return learn, (learn / "01_sample.ipynb").read_bytes()


def notebooks_in(folder: Path) -> list[str]:
    return sorted(path.name for path in folder.glob("*.ipynb"))


# ----- building and rebuilding ------------------------------------------------------------


def test_a_fresh_build_writes_every_notebook_its_marker_and_its_solutions(course, tmp_path):
    learn = tmp_path / "learn"
    lines = build_learner_edition(course, learn)
    assert lines == [f"{learn}: the learner's edition, 2 notebooks (2 added)"]
    assert notebooks_in(learn) == ["01_sample.ipynb", "02_plain.ipynb"]
    edition = read_edition(learn)
    assert edition.kind == "learner"
    assert edition.exercises == {
        "01_sample": ["rotate-2d", "rotate-point", "sample-question"],
        "02_plain": [],
    }
    solutions = json.loads((learn / ".quatlesson" / "solutions.json").read_text())
    assert solutions["rotate-2d"] == {"notebook": "01_sample", "code": "answer = (1 + 2j) * 1j"}
    built = json.loads((learn / "01_sample.ipynb").read_text(encoding="utf-8"))
    assert solution_cells(built) == []
    assert "(1 + 2j) * 1j" not in json.dumps(built)  # the solution is out of sight
    assert (learn / "02_plain.ipynb").read_text(encoding="utf-8") == PLAIN


def test_an_untouched_notebook_is_refreshed_when_the_course_changes(course, tmp_path):
    learn = tmp_path / "learn"
    build_learner_edition(course, learn)
    edit_a_cell(course / "01_sample.ipynb", "A new introduction.")
    lines = build_learner_edition(course, learn)
    assert lines == [f"{learn}: the learner's edition, 2 notebooks (1 refreshed)"]
    assert "A new introduction." in (learn / "01_sample.ipynb").read_text(encoding="utf-8")
    assert notebooks_in(learn) == ["01_sample.ipynb", "02_plain.ipynb"]


def test_running_a_notebook_without_editing_it_leaves_it_untouched(course, tmp_path):
    learn = tmp_path / "learn"
    build_learner_edition(course, learn)
    ran = json.loads((learn / "01_sample.ipynb").read_text(encoding="utf-8"))
    for cell in ran["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"], cell["execution_count"] = [{"output_type": "stream"}], 7
    (learn / "01_sample.ipynb").write_text(json.dumps(ran), encoding="utf-8")
    assert build_learner_edition(course, learn)[-1].endswith("(nothing changed)")
    assert json.loads((learn / "01_sample.ipynb").read_text()) == ran  # not even refreshed
    edit_a_cell(course / "01_sample.ipynb", "A new introduction.")
    build_learner_edition(course, learn)
    assert "A new introduction." in (learn / "01_sample.ipynb").read_text(encoding="utf-8")


def test_a_notebook_the_learner_changed_is_kept_when_the_course_did_not_change(course, tmp_path):
    learn, mine = built_then_edited_by_the_learner(course, tmp_path)
    for _ in range(2):
        lines = build_learner_edition(course, learn)
        assert lines == [f"{learn}: the learner's edition, 2 notebooks (nothing changed)"]
    assert (learn / "01_sample.ipynb").read_bytes() == mine
    assert notebooks_in(learn) == ["01_sample.ipynb", "02_plain.ipynb"]


def test_changed_on_both_sides_the_course_update_goes_beside_the_learners_notebook(
    course, tmp_path
):
    learn, mine = built_then_edited_by_the_learner(course, tmp_path)
    edit_a_cell(course / "01_sample.ipynb", "A new introduction.")
    lines = build_learner_edition(course, learn)
    assert lines == [
        f"{learn / '01_sample.ipynb'} has your changes, so the course's new version of it is "
        "beside it: 01_sample.course-update.ipynb",
        f"{learn}: the learner's edition, 2 notebooks (1 updated beside)",
    ]
    assert (learn / "01_sample.ipynb").read_bytes() == mine
    update = (learn / "01_sample.course-update.ipynb").read_text(encoding="utf-8")
    assert "A new introduction." in update and solution_cells(json.loads(update)) == []
    # Said once: the next build has nothing new to say, and writes nothing more.
    assert build_learner_edition(course, learn)[-1].endswith("(nothing changed)")
    # A second course change does not overwrite the first update (the learner may use it).
    edit_a_cell(course / "01_sample.ipynb", "Another change.")
    assert "01_sample.course-update-2.ipynb" in build_learner_edition(course, learn)[0]
    assert (learn / "01_sample.course-update.ipynb").read_text(encoding="utf-8") == update
    assert read_edition(learn).exercises["01_sample"]  # updates are not counted as notebooks


def test_a_deleted_notebook_is_restored_and_a_new_one_added(course, tmp_path):
    learn = tmp_path / "learn"
    build_learner_edition(course, learn)
    (learn / "02_plain.ipynb").unlink()
    (course / "03_new.ipynb").write_text(PLAIN, encoding="utf-8")
    lines = build_learner_edition(course, learn)
    assert lines == [f"{learn}: the learner's edition, 3 notebooks (1 restored, 1 added)"]
    assert notebooks_in(learn) == ["01_sample.ipynb", "02_plain.ipynb", "03_new.ipynb"]


def test_the_progress_file_is_never_touched_by_a_build(course, tmp_path):
    learn = tmp_path / "learn"
    build_learner_edition(course, learn)
    progress = learn / "progress.json"
    progress.write_text('{"done": ["rotate-2d"]}  hand-edited\n', encoding="utf-8")
    edit_a_cell(course / "01_sample.ipynb", "A new introduction.")
    build_learner_edition(course, learn)
    assert progress.read_text(encoding="utf-8") == '{"done": ["rotate-2d"]}  hand-edited\n'


def test_without_a_record_of_the_last_build_every_notebook_there_counts_as_the_learners(
    course, tmp_path
):
    learn, mine = built_then_edited_by_the_learner(course, tmp_path)
    (learn / ".quatlesson" / "built.json").write_text("{broken", encoding="utf-8")
    lines = build_learner_edition(course, learn)
    assert (learn / "01_sample.ipynb").read_bytes() == mine
    assert "01_sample.course-update.ipynb" in lines[0]


def test_a_broken_learners_notebook_is_kept_aside_never_overwritten(course, tmp_path):
    learn = tmp_path / "learn"
    build_learner_edition(course, learn)
    (learn / "01_sample.ipynb").write_text("{half a notebook", encoding="utf-8")
    edit_a_cell(course / "01_sample.ipynb", "A new introduction.")
    build_learner_edition(course, learn)
    assert (learn / "01_sample.unreadable.ipynb").read_text(encoding="utf-8") == "{half a notebook"
    assert "A new introduction." in (learn / "01_sample.ipynb").read_text(encoding="utf-8")


def test_the_learners_edition_goes_to_a_folder_of_its_own(course):
    with pytest.raises(ValueError, match="folder of its own"):
        build_learner_edition(course, course)


# ----- the course's notebooks, run -------------------------------------------------------


@pytest.fixture(scope="module")
def learn(tmp_path_factory) -> Path:
    """The learner's edition of the course, built once for this module."""
    folder = tmp_path_factory.mktemp("edition") / "learn"
    build_learner_edition(ROOT / "notebooks", folder)
    return folder


def test_every_exercise_of_the_course_has_its_solution_in_the_solutions_file(learn):
    solutions = json.loads((learn / ".quatlesson" / "solutions.json").read_text())
    for path in NOTEBOOKS:
        notebook = json.loads(path.read_text(encoding="utf-8"))
        for exercise in exercise_cells(notebook):
            assert solutions[exercise]["notebook"] == path.stem
            assert "answer =" in solutions[exercise]["code"], exercise


def with_solutions_put_back(notebook: dict, solutions: dict) -> dict:
    """The notebook with each exercise's stub replaced by its worked solution."""
    stub = re.compile(rf"(?m)^(?P<indent>[ \t]*){re.escape(STUB[0])}\n(?P=indent){STUB[1]}\n?")
    for exercise, index in exercise_cells(notebook).items():
        cell = notebook["cells"][index]
        source = "".join(cell["source"])
        code = solutions[exercise]["code"] + "\n"
        cell["source"] = stub.sub(lambda found, code=code: code, source, count=1)
    return notebook


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_the_learners_edition_of_a_notebook_runs_to_the_end_not_answered(path, learn):
    notebook = json.loads((learn / path.name).read_text(encoding="utf-8"))
    ran = run_notebook(notebook, learn)
    assert errors_by_cell(ran) == {}, f"{path.name}: {errors_by_cell(ran)}"
    silent = [
        exercise
        for exercise, index in exercise_cells(ran).items()
        if NOT_ANSWERED not in shown_text(ran["cells"][index])
    ]
    assert not silent, f"{path.name}: these exercises do not say {NOT_ANSWERED!r}: {silent}"
    # The same kernel, after Run All, asked hint(id) and solution(id) of every exercise.
    [asked] = [cell for cell in ran["cells"] if tagged(cell, HELP_TAG)] or [{}]
    assert list(help_replies(asked)) == list(exercise_cells(notebook)), path.name


def test_asking_for_help_fails_when_the_notebook_does_not_offer_hint_and_solution():
    """The help asked after Run All: a NameError, or a reply that is no help, is an error."""
    asked = help_cell(["dot-product"], "student")
    asked["outputs"] = [nbformat.v4.new_output("error", ename="NameError", evalue="name 'hint'")]
    assert errors_by_cell({"cells": [asked]}) == {0: "NameError: name 'hint'"}
    reply = {"dot-product": ("Hint 1 of 3 for 'dot-product': ...", "Worked solution of ...")}
    asked["outputs"] = [nbformat.v4.new_output("execute_result", data={"text/plain": repr(reply)})]
    [problem] = errors_by_cell({"cells": [asked]}).values()
    assert "solution('dot-product') said 'Worked solution of ...'" in problem


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_putting_the_solutions_back_makes_every_check_correct_and_records_it(path, tmp_path):
    learn = tmp_path / "learn"
    build_learner_edition(ROOT / "notebooks", learn)
    solutions = json.loads((learn / ".quatlesson" / "solutions.json").read_text())
    notebook = json.loads((learn / path.name).read_text(encoding="utf-8"))
    ran = run_notebook(with_solutions_put_back(notebook, solutions), learn)
    assert errors_by_cell(ran) == {}, f"{path.name}: {errors_by_cell(ran)}"
    exercises = exercise_cells(ran)
    not_correct = [e for e, n in exercises.items() if CORRECT not in shown_text(ran["cells"][n])]
    assert not not_correct, f"{path.name}: solutions put back but not correct: {not_correct}"
    recorded = json.loads((learn / "progress.json").read_text()) if exercises else {"done": []}
    assert set(exercises) <= set(recorded["done"])


def test_a_copy_of_the_teachers_notebooks_elsewhere_is_the_teachers_edition(tmp_path):
    """A copy of notebooks/ elsewhere (the browser tests' scratch copy) is the teacher's."""
    shutil.copy(SAMPLE, tmp_path / "01_sample.ipynb")
    assert read_edition(tmp_path).kind == "teacher"
    assert read_edition(tmp_path).exercises == {
        "01_sample": ["rotate-2d", "rotate-point", "sample-question"]
    }


# ----- each edition's text is its own -----------------------------------------------------


def markdown(text: str, *tags: str) -> dict:
    return {"cell_type": "markdown", "metadata": {"tags": list(tags)}, "source": text}


def test_a_cell_tagged_for_some_editions_is_in_those_only():
    cells = [
        markdown("Everyone reads this."),
        markdown("solution(id) shows its worked solution.", "edition-learner", "edition-teacher"),
        markdown("Your teacher releases them after the deadline.", "edition-student"),
    ]
    for edition, kept in [("learner", [0, 1]), ("student", [0, 2])]:
        notebook = {"cells": [dict(cell) for cell in cells]}
        make_edition_notebook(notebook, edition=edition)
        assert notebook["cells"] == [cells[n] for n in kept], edition
        assert foreign_wording(notebook, edition) == []
    untagged = markdown(cells[2]["source"])
    assert foreign_wording({"cells": [untagged]}, "learner") == [
        "cell 0 says 'your teacher releases them after the deadline' (meant for the student's)"
    ]


def test_the_old_wording_of_the_teachers_edition_is_caught():
    said = markdown("Replace the solution by your own code, as in the student version.")
    assert foreign_wording({"cells": [said]}, "student") == [
        "cell 0 says 'replace the solution' (meant for the teacher's)",
        "cell 0 says 'the student version' (meant for no edition)",
    ]


@pytest.fixture(scope="module")
def student(tmp_path_factory) -> Path:
    """The student's edition of the course, written once for this module."""
    folder = tmp_path_factory.mktemp("edition") / "student"
    write_student_edition(ROOT / "notebooks", folder)
    return folder


@pytest.mark.parametrize("edition", ["learner", "student", "teacher"])
def test_no_edition_says_what_is_meant_for_another(edition, learn, student):
    folder = {"learner": learn, "student": student, "teacher": ROOT / "notebooks"}[edition]
    said = {
        path.name: foreign_wording(json.loads(path.read_text(encoding="utf-8")), edition)
        for path in sorted(folder.glob("*.ipynb"))
    }
    assert len(said) == len(NOTEBOOKS)
    assert {name: lines for name, lines in said.items() if lines} == {}, (
        f"the {edition}'s edition says what is meant for another (see ONE_EDITION_WORDING; "
        "tag the cell edition-<name> for the editions it is meant for)"
    )
