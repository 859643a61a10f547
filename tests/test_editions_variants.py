"""The editions' first code cell where exercises have variants (issue 24): the learner's
edition imports ``another``; the student's edition of a notebook that declares variants
(metadata ``{"quatlesson": {"variants": true}}``) gets the student's line and
``use_student(student)``. A notebook that declares nothing is handed out as before.

Built from a copy of tests/data's sample notebook with one problem-set exercise added;
one run of its learner's edition (a small notebook, one kernel) tries ``another`` there.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from quatlesson.course.editions import (
    STUDENT_LINES,
    build_learner_edition,
    exercise_cells,
    exercise_of,
    write_student_edition,
)
from quatlesson.exercises.variants import has_variants
from tests.notebook_runs import errors_by_cell, run_notebook, shown_text

ROOT = Path(__file__).resolve().parent.parent
SAMPLE = ROOT / "tests" / "data" / "sample_exercises.ipynb"
INVERSE_CELL = {
    "id": "ps-inverse",
    "cell_type": "code",
    "execution_count": None,
    "metadata": {},
    "outputs": [],
    "source": "### BEGIN SOLUTION\nanswer = Quaternion(1, 2, 2, 4).inverse()\n"
    '### END SOLUTION\ncheck("ps-inverse", answer)',
}
PRACTICE_CELL = (
    "from quatlesson.exercises.variants.judging import solve\n"
    'variant = another("ps-inverse")\n'
    'print(check("ps-inverse", solve(variant)))\n'
    'print(solution("ps-inverse"))\n'
    "print(progress())"
)


def teachers_folder(tmp_path: Path, declared: bool) -> Path:
    """The sample notebook with a ps-inverse exercise, declaring variants or not."""
    notebook = json.loads(SAMPLE.read_text(encoding="utf-8"))
    notebook["cells"].append(INVERSE_CELL)
    if declared:
        notebook["metadata"]["quatlesson"] = {"variants": True}
    folder = tmp_path / "notebooks"
    folder.mkdir()
    (folder / "01_sample.ipynb").write_text(json.dumps(notebook, indent=1), encoding="utf-8")
    return folder


def first_code_cell(path: Path) -> str:
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return "".join(next(cell for cell in cells if cell["cell_type"] == "code")["source"])


def import_line(source: str) -> str:
    return next(line for line in source.splitlines() if "quatlesson.exercises import" in line)


@pytest.mark.parametrize("declared", [False, True])
def test_the_learners_edition_offers_another_where_exercises_have_variants(tmp_path, declared):
    build_learner_edition(teachers_folder(tmp_path, declared), tmp_path / "learn")
    first = first_code_cell(tmp_path / "learn" / "01_sample.ipynb")
    assert import_line(first) == (
        "from quatlesson.exercises import another, check, hint, progress, solution  # noqa: F401"
    )
    assert "student = None" not in first


def test_the_students_edition_of_a_declaring_notebook_has_the_student_line(tmp_path):
    write_student_edition(teachers_folder(tmp_path, True), tmp_path / "student")
    first = first_code_cell(tmp_path / "student" / "01_sample.ipynb")
    assert "import another, check, hint, progress, solution, use_student" in import_line(first)
    assert first.endswith("\n".join(STUDENT_LINES))
    assert "JUPYTERHUB_USER" in STUDENT_LINES[0]


def test_without_the_declaration_the_students_edition_is_as_before(tmp_path):
    teachers = teachers_folder(tmp_path, False)
    write_student_edition(teachers, tmp_path / "student")
    assert first_code_cell(tmp_path / "student" / "01_sample.ipynb") == first_code_cell(
        teachers / "01_sample.ipynb"
    )


def test_a_notebook_without_variants_keeps_its_first_cell_in_the_learners_edition(tmp_path):
    """The sample without its exercises that have variants (rotate-2d and rotate-point
    have them since 01 and 03 do): only sample-question is left, which has none."""
    notebook = json.loads(SAMPLE.read_text(encoding="utf-8"))
    notebook["cells"] = [
        cell for cell in notebook["cells"]
        if not has_variants(exercise_of("".join(cell["source"])))
    ]  # fmt: skip
    (tmp_path / "notebooks").mkdir()
    plain = tmp_path / "notebooks" / "01_sample.ipynb"
    plain.write_text(json.dumps(notebook), encoding="utf-8")
    assert "sample-question" in exercise_cells(notebook)
    build_learner_edition(tmp_path / "notebooks", tmp_path / "learn")
    assert first_code_cell(tmp_path / "learn" / "01_sample.ipynb") == first_code_cell(plain)


def test_in_a_learners_notebook_another_gives_a_variant_that_check_judges(tmp_path):
    build_learner_edition(teachers_folder(tmp_path, False), tmp_path / "learn")
    notebook = json.loads((tmp_path / "learn" / "01_sample.ipynb").read_text(encoding="utf-8"))
    notebook["cells"].append({**INVERSE_CELL, "id": "practice", "source": PRACTICE_CELL})
    ran = run_notebook(notebook, tmp_path / "learn")
    assert errors_by_cell(ran) == {}
    shown = shown_text(ran["cells"][-2])  # the last is the cell asking for help
    assert "✓ Correct" in shown and "Worked solution of your variant of 'ps-inverse'" in shown
    assert "Variants solved (another(id) gives a new one): ps-inverse 1" in shown
