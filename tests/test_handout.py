"""The hand-out of `make handout`: it builds, unpacks, holds what a student needs, and runs.

The student notebooks come from quatlesson.course.editions (what `make student` runs); the
archive from tools/make_handout.py. Running the hand-out's notebooks takes about a minute:
each one in a fresh kernel, as a student's `make test` does.
"""

from __future__ import annotations

import cmath
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import nbformat
import pytest
from fresh_venv import fresh_venv
from test_lab_extension import LABEXTENSIONS, NAME, SOURCE, files_of, package
from test_make_lab import make_environment
from test_student_repo import listed_lab_extensions

from quatlesson.course.editions import read_course, write_student_edition

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

import make_handout  # noqa: E402  (tools/ is a folder of scripts, not a package)

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
# What only the teacher runs: the grader and its kernel, the hand-out, the class's
# repository, the lecture's slides, each student's solution pages. None of it is in the
# hand-out.
TEACHERS_MODULES = {
    *(p.relative_to(ROOT).as_posix() for p in (ROOT / "quatlesson/course").glob("grade*.py")),
    "quatlesson/course/limited_kernel.py",
    "quatlesson/course/handing_out.py",
    "quatlesson/course/student_repo.py",
    "quatlesson/course/presenting.py",
    "quatlesson/course/slide_layout.py",
    "quatlesson/course/student_solutions.py",
}
# Words for teachers, not students: none is in the hand-out's README, Makefile or tests of
# the student's notebooks.
TEACHERS_PHRASES = (
    "teacher's helpers", "teacher's edition", "teacher's targets", "make teach",
    "make grade", "make present", "make student", "make handout", "nbval", "grader",
    "the solutions", "presenter", "lecture",
)  # fmt: skip


@pytest.fixture(scope="module")
def student(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("handout") / "student"
    write_student_edition(ROOT / "notebooks", folder)
    return folder


@pytest.fixture(scope="module")
def archive(student) -> Path:
    """The hand-out as `make handout` builds it: the problem set graded (the default)."""
    return make_handout.make_handout(student, student.parent / "handout")


@pytest.fixture(scope="module")
def unpacked(archive, tmp_path_factory) -> Path:
    target = tmp_path_factory.mktemp("unpacked")
    with zipfile.ZipFile(archive) as packed:
        packed.extractall(target)
    return target / make_handout.TOP


@pytest.fixture(scope="module")
def venv(tmp_path_factory) -> Path:
    """A fresh venv (the course venv's packages, not its quatlesson), shared by the tests
    that run the hand-out's own Python or its make."""
    folder = tmp_path_factory.mktemp("handout-venv") / "venv"
    fresh_venv(folder)
    return folder


def handout_env(folder: Path) -> dict[str, str]:
    """The environment of a student's `make test` in ``folder``: its own package first."""
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env.update(PYTHONPATH=str(folder), PYTHONHASHSEED="0")
    return env


def code_sources(path: Path) -> list[str]:
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return ["".join(cell["source"]) for cell in cells if cell["cell_type"] == "code"]


def test_the_archive_is_where_make_handout_says(archive):
    assert archive.name == "quatlesson-handout.zip"
    with zipfile.ZipFile(archive) as packed:
        assert all(name.startswith("quatlesson-handout/") for name in packed.namelist())


def test_it_holds_what_a_student_needs(unpacked):
    top = {path.name for path in unpacked.iterdir()}
    assert top == {
        "notebooks", "quatlesson", "tests", "pyproject.toml", "constraints.txt",
        "environment.yml", "postBuild", "Makefile", "README.md", "jupyter",
    }  # fmt: skip
    assert sorted(p.name for p in (unpacked / "notebooks").iterdir()) == [p.name for p in NOTEBOOKS]
    package = sorted(
        p.relative_to(ROOT).as_posix()
        for p in (ROOT / "quatlesson").rglob("*.py")
        if p.relative_to(ROOT).as_posix() not in TEACHERS_MODULES
    )
    shipped = sorted(
        p.relative_to(unpacked).as_posix() for p in (unpacked / "quatlesson").rglob("*.py")
    )
    assert shipped == package
    for name in ("pyproject.toml", "constraints.txt", "environment.yml"):
        assert (unpacked / name).read_bytes() == (ROOT / name).read_bytes()
    # The course's JupyterLab extension (issue 26: the widgets named for screen readers).
    assert files_of(unpacked / SOURCE.relative_to(ROOT)) == files_of(SOURCE)


def test_its_readme_is_for_the_student(unpacked):
    readme = (unpacked / "README.md").read_text(encoding="utf-8")
    for told in ("make lab", "answer = ...", "check(", "hint(", "progress()", "make test"):
        assert told in readme
    assert "learn/progress.json" in readme  # where the progress is
    assert readme != (ROOT / "README.md").read_text(encoding="utf-8")
    assert "make teach" not in readme and "make grade" not in readme


def test_its_notebooks_are_the_student_versions(unpacked):
    for teacher in NOTEBOOKS:
        student = unpacked / "notebooks" / teacher.name
        assert not any("BEGIN SOLUTION" in source for source in code_sources(student))
        solutions = sum("BEGIN SOLUTION" in source for source in code_sources(teacher))
        stubs = sum("# YOUR CODE HERE" in source for source in code_sources(student))
        assert stubs == solutions, teacher.name


def test_post_build_stays_executable(archive):
    with zipfile.ZipFile(archive) as packed:
        mode = packed.getinfo("quatlesson-handout/postBuild").external_attr >> 16
    assert mode & 0o111


def recipe(makefile: str, target: str) -> str:
    """The rule of ``target`` in a Makefile's text: its first line and its recipe lines."""
    match = re.search(rf"(?m)^{re.escape(target)}:.*\n(\t.*\n)*", makefile)
    assert match, f"no target {target} in the Makefile"
    return match.group(0)


def test_its_makefile_has_lab_and_test_only(unpacked):
    makefile = (unpacked / "Makefile").read_text(encoding="utf-8")
    targets = set(re.findall(r"(?m)^([a-z][\w-]*):(?!=)", makefile))
    assert targets == {"venv", "lab", "test", "clean"}
    assert re.search(r"(?m)^\.PHONY: lab test venv clean$", makefile)
    teachers = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert recipe(makefile, "lab") == recipe(teachers, "lab")  # the same make lab
    assert recipe(makefile, "$(LAB_DEFAULTS)") == recipe(teachers, "$(LAB_DEFAULTS)")
    assert recipe(makefile, "$(LAB_EXTENSION)") == recipe(teachers, "$(LAB_EXTENSION)")
    assert recipe(makefile, "$(STAMP)") == recipe(teachers, "$(STAMP)").replace(
        "-e '.[test,slides,lecture]'", "-e '.[check]'"
    )  # only the notebooks' packages and the tests': no slide, lecture or browser tools
    dry_run = subprocess.run(
        ["make", "-n", "test"],
        cwd=unpacked,
        env=make_environment(),  # a student's make: not make test's own (MAKELEVEL, -w)
        capture_output=True,
        text=True,
        check=True,
    )
    # learn/, the student's own notebooks, made (never overwritten) before the tests run.
    assert dry_run.stdout.splitlines()[-2:] == [
        ".venv/bin/python -m quatlesson.course.editions learner notebooks learn",
        "env -u MPLBACKEND PYTHONHASHSEED=0 .venv/bin/python -m pytest tests",
    ]
    assert recipe(makefile, "clean") == "clean:\n\trm -rf $(VENV)\n"  # learn/ stays


def make_in(folder: Path, venv: Path, *arguments: str) -> str:
    """A student's `make ARGUMENTS` in ``folder``, with ``venv`` as its VENV taken as set up
    (``-o``: its pip install is not run); what it printed."""
    made = subprocess.run(
        ["make", "--no-print-directory", f"VENV={venv}", "-o", f"{venv}/.installed", *arguments],
        cwd=folder, env=make_environment(), capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert made.returncode == 0, made.stdout[-2000:] + made.stderr[-2000:]
    return made.stdout


def test_make_lab_installs_the_jupyterlab_extension_before_jupyterlab_starts(unpacked, venv):
    """Issue 26: the hand-out's make lab copies the extension it ships into its venv, as the
    course's make lab does, and that venv's JupyterLab then lists it, enabled."""
    planned = make_in(unpacked, venv, "-n", "lab")
    copied = f"mv {venv / LABEXTENSIONS}/.{NAME}.copy {venv / LABEXTENSIONS / NAME}"
    before, starts, _ = planned.partition("/jupyter lab --ServerApp.ip=")
    assert starts and copied in before, planned
    make_in(unpacked, venv, str(venv / LABEXTENSIONS / NAME))
    assert files_of(venv / LABEXTENSIONS / NAME) == files_of(SOURCE)
    listed = listed_lab_extensions(venv / "bin" / "python", {**os.environ, "HOME": str(venv)})
    assert f"{venv / LABEXTENSIONS}\n        {NAME} v{package()['version']} enabled OK" in listed


def test_its_readmes_conda_set_up_installs_the_extension_too(unpacked, tmp_path):
    """The README's command for conda users, run as written with CONDA_PREFIX set."""
    readme = (unpacked / "README.md").read_text(encoding="utf-8")
    [command] = re.findall(rf"`([^`\n]*cp -R {SOURCE.relative_to(ROOT)}[^`\n]*)`", readme)
    prefix = tmp_path / "conda-env"
    env = {**os.environ, "CONDA_PREFIX": str(prefix)}
    subprocess.run(["bash", "-c", command], cwd=unpacked, env=env, check=True, timeout=60)
    assert files_of(prefix / LABEXTENSIONS / NAME) == files_of(SOURCE)


def test_it_speaks_only_to_students_and_carries_no_grader(archive, unpacked):
    for name in ("README.md", "Makefile", "tests/test_notebooks_run.py"):
        text = (unpacked / name).read_text(encoding="utf-8").lower()
        assert [phrase for phrase in TEACHERS_PHRASES if phrase.lower() in text] == [], name
    with zipfile.ZipFile(archive) as packed:
        names = {name.removeprefix(f"{make_handout.TOP}/") for name in packed.namelist()}
    assert not names & TEACHERS_MODULES
    assert not [name for name in names if re.fullmatch(r"grade(_\w+)?\.py", Path(name).name)]
    assert "quatlesson/course/editions.py" in names  # make lab builds learn/ with it


def test_a_course_without_the_extension_makes_no_handout(tmp_path):
    """The hand-out never goes out without the folder its make lab copies."""
    (tmp_path / SOURCE.relative_to(ROOT)).mkdir(parents=True)  # there, but empty
    for folder in make_handout.SETUP_FOLDERS:
        with pytest.raises(FileNotFoundError, match="the hand-out needs it"):
            make_handout.folder_files(tmp_path, folder)


def test_no_student_notebooks_is_explained(tmp_path):
    with pytest.raises(FileNotFoundError, match="run `make student` first"):
        make_handout.make_handout(tmp_path, tmp_path / "handout")


def test_its_tests_need_nothing_the_handout_leaves_out(unpacked):
    shipped = sorted(p.name for p in (unpacked / "tests").glob("test_*.py"))
    assert "test_notebooks_run.py" in shipped
    assert "test_handout.py" not in shipped and "test_slides.py" not in shipped
    collected = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider", "tests"],
        cwd=unpacked,
        env=handout_env(unpacked),
        capture_output=True,
        text=True,
    )
    assert collected.returncode == 0, collected.stdout[-3000:]


def test_the_kernel_imports_the_handouts_own_package(unpacked):
    where = subprocess.run(
        [sys.executable, "-c", "import quatlesson; print(quatlesson.__file__)"],
        cwd=unpacked,
        env=handout_env(unpacked),
        capture_output=True,
        text=True,
        check=True,
    )
    assert Path(where.stdout.strip()).is_relative_to(unpacked)


# --- the notebooks run, stopping only at exercises -------------------------------------


def shipped_notebook_test():
    """The module tests/test_notebooks_run.py as shipped in the hand-out."""
    path = make_handout.HANDOUT_FILES / "tests" / "test_notebooks_run.py"
    spec = importlib.util.spec_from_file_location("test_notebooks_run", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def ran_cell(source: str, error: str | None, tags: tuple[str, ...] = ()) -> nbformat.NotebookNode:
    cell = nbformat.v4.new_code_cell(source, metadata={"tags": list(tags)})
    if error:
        cell.outputs = [nbformat.v4.new_output("error", ename=error, evalue="x", traceback=[])]
    return cell


def test_only_unfinished_exercises_are_forgiven():
    notebook = nbformat.v4.new_notebook(
        cells=[
            ran_cell(
                "# YOUR CODE HERE\nraise NotImplementedError()\ncheck('a', answer)",
                "NotImplementedError",
            ),
            ran_cell("raise NotImplementedError()", "NotImplementedError"),
            ran_cell("print(answer)", "NameError"),
            ran_cell("1 / 0", "ZeroDivisionError", tags=("raises-exception",)),
            ran_cell("print(1)", None),
            ran_cell("# YOUR CODE HERE: replace ... by your answer\nanswer = ...", None),
        ]
    )
    assert shipped_notebook_test().unexpected_errors(notebook, "mine.ipynb") == [
        "notebook mine.ipynb, cell 2 (it starts `raise NotImplementedError()`) raised "
        "NotImplementedError: x",
        "notebook mine.ipynb, cell 3 (it starts `print(answer)`) raised NameError: x",
    ]


def raise_in_cell(path: Path, marker: str, source: str) -> int:
    """Make the first cell of the notebook at ``path`` holding ``marker`` read ``source``
    (a student's edit); return its number, counted from 1 as the hand-out's test counts."""
    notebook = nbformat.read(path, as_version=4)
    index = next(i for i, cell in enumerate(notebook.cells) if marker in cell.source)
    notebook.cells[index].source = source
    nbformat.write(notebook, path)
    return index + 1


def test_make_test_runs_the_students_own_notebooks_and_names_the_cell(unpacked, venv, tmp_path):
    """In a fresh venv with the hand-out's package only: make lab's build of learn/ works,
    every untouched notebook of learn/ runs (unanswered exercises are no error), and a cell
    of the student's that raises is reported with its notebook and number."""
    folder = shutil.copytree(unpacked, tmp_path / make_handout.TOP)
    python = venv / "bin" / "python"
    env = {**handout_env(folder), "HOME": str(tmp_path)}
    build = [str(python), "-m", "quatlesson.course.editions", "learner", "notebooks", "learn"]
    built = subprocess.run(build, cwd=folder, env=env, capture_output=True, text=True)
    assert built.returncode == 0, built.stderr[-3000:]
    learn = folder / "learn"
    assert sorted(p.name for p in learn.glob("*.ipynb")) == [p.name for p in NOTEBOOKS]
    mine = learn / "01_complex_numbers.ipynb"
    edited = "answer = rotated_point\ncheck('rotate-2d', answer)"  # a name never defined
    number = raise_in_cell(mine, "answer = ...", edited)
    (learn / "01_complex_numbers.course-update.ipynb").write_bytes(mine.read_bytes())  # not theirs
    run_tests = ["-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/test_notebooks_run.py"]
    result = subprocess.run(
        [str(python), *run_tests],
        cwd=folder, env=env, capture_output=True, text=True, timeout=1200,
    )  # fmt: skip
    report = result.stdout
    assert result.returncode == 1, report[-4000:]
    assert f"1 failed, {len(NOTEBOOKS)} passed" in report, report[-4000:]
    assert (
        f"notebook 01_complex_numbers.ipynb, cell {number} (it starts `answer = rotated_point`) "
        "raised NameError: name 'rotated_point' is not defined"
    ) in report
    assert "Traceback" not in report  # plain words


# --- no answer key in anything given to students (issue 22) ----------------------------

GRADED = "09_problem_set"


def answer_keys() -> list[str]:
    """What gives the graded answers away: the teacher's table of exact answers, the
    names of the problem set's answer constants and of its judges."""
    from quatlesson.exercises import problem_set

    names = [name for name in vars(problem_set) if name.endswith("_ANSWER")]
    names += [
        name
        for name, value in vars(problem_set).items()
        if name.startswith("judge_") and value.__module__ == problem_set.__name__
    ]
    assert len(names) >= 26  # 12 answer constants, 14 judges
    return ["EXACT_ANSWERS", *names]


def graded_solutions() -> dict[str, str]:
    """The worked solution of each graded exercise, from the teacher's notebook."""
    course = read_course(ROOT / "notebooks")
    return course[f"{GRADED}.ipynb"].solutions


def right_answers() -> dict[str, object]:
    """Each graded exercise's right answer, computed by running the teacher's solution.

    The solutions compute from ``numbers`` (a cell above each answer cell runs
    ``numbers = problem(id)``): run alone, each gets the fixed variant's numbers first.
    """
    from quatlesson.exercises.variants import variant_of

    notebook = nbformat.read(ROOT / "notebooks" / f"{GRADED}.ipynb", as_version=4)
    imports = next(cell.source for cell in notebook.cells if cell.cell_type == "code")
    answers = {}
    for exercise, code in graded_solutions().items():
        scope: dict = {}
        exec(imports.replace("%matplotlib inline", ""), scope)  # noqa: S102 (the teacher's)
        scope["numbers"] = dict(variant_of(exercise, None).numbers)
        exec(code, scope)  # noqa: S102
        answers[exercise] = scope["answer"]
    return answers


def wrong_twin(answer: object) -> object:
    """A wrong answer of the same form as ``answer``: same kind, same length or norm."""
    from quatlesson import Quaternion

    nudge = Quaternion.from_axis_angle((1, 2, 3), 0.3)
    if isinstance(answer, Quaternion):
        return nudge * answer
    if isinstance(answer, complex):
        return answer * cmath.exp(0.3j)
    if isinstance(answer, tuple) and len(answer) == 2:  # (axis, angle)
        return (tuple(answer[0]), float(answer[1]) + 7)
    if isinstance(answer, (int, float)):
        return float(answer) + 7
    return tuple(nudge.rotate(tuple(answer)))  # a point: same length, turned


def as_json(answer: object) -> dict:
    """An answer as JSON the hand-out's own Python turns back into the same answer."""
    from quatlesson import Quaternion

    if isinstance(answer, Quaternion):
        return {"quaternion": [float(part) for part in answer]}
    if isinstance(answer, complex):
        return {"complex": [answer.real, answer.imag]}
    if isinstance(answer, tuple) and len(answer) == 2:
        return {"axis_angle": [[float(v) for v in answer[0]], float(answer[1])]}
    if isinstance(answer, (int, float)):
        return {"number": float(answer)}
    return {"point": [float(v) for v in answer]}


# Run by the hand-out's own Python: the oracle loop of the issue (every numeric constant of
# the package's modules, range(-360, 361), simple tuples) and the teacher's right answers
# with a wrong twin each. It prints, for each graded exercise, how many candidates
# `check` calls correct and the whole verdict on the right answer and on its twin.
ORACLE = r"""
import itertools, json, pkgutil, sys, importlib
import numpy as np
import quatlesson
from quatlesson import Quaternion
from quatlesson.exercises import check

def answer(data):
    (kind, value), = data.items()
    if kind == "quaternion": return Quaternion(*value)
    if kind == "complex": return complex(*value)
    if kind == "axis_angle": return (tuple(value[0]), value[1])
    if kind == "number": return value
    return tuple(value)

def numeric(value, depth=0):
    if isinstance(value, (bool, np.bool_)): return []
    if isinstance(value, (int, float, complex, np.number, Quaternion)): return [value]
    if isinstance(value, np.ndarray) and value.size <= 4: return [value]
    if isinstance(value, (tuple, list)) and depth < 2:
        found = [value] if len(value) <= 4 else []
        return found + [v for item in value for v in numeric(item, depth + 1)]
    return []

candidates = list(range(-360, 361))
candidates += list(itertools.product((-1, 0, 1), repeat=3))
candidates += [Quaternion(*parts) for parts in itertools.product((-1, 0, 0.5, 1), repeat=4)]
for module in pkgutil.walk_packages(quatlesson.__path__, "quatlesson."):
    if module.name.endswith("__main__"): continue
    for value in vars(importlib.import_module(module.name)).values():
        candidates += numeric(value)

def verdict(feedback):
    return [type(feedback).__name__, feedback.correct, feedback.message, feedback.mistake,
            feedback.answered, str(feedback), feedback._repr_html_()]

given = json.loads(sys.argv[1])
report = {"package": quatlesson.__file__, "candidates": len(candidates)}
for exercise, (right, twin) in given.items():
    right, twin = answer(right), answer(twin)
    report[exercise] = {
        "called correct": sum(bool(check(exercise, c).correct) for c in candidates + [right]),
        "right": verdict(check(exercise, right)),
        "twin": verdict(check(exercise, twin)),
    }
print(json.dumps(report))
"""


def test_no_teachers_test_answer_constant_or_solution_is_shipped(archive, unpacked):
    shipped = {p.name for p in (unpacked / "tests").glob("test_*.py")}
    assert shipped == {*make_handout.SHIPPED_TESTS, "test_notebooks_run.py"}
    for teachers in ("test_checker_truth.py", "test_problem_set.py", "test_exercises.py"):
        assert teachers not in shipped
    answer_lines = {
        line.strip()
        for code in graded_solutions().values()
        for line in code.splitlines()
        if line.strip().startswith("answer =")
    }
    # One per problem, less the solutions that end alike (e.g. `answer = (axis, theta)`).
    assert len(graded_solutions()) == 14 and len(answer_lines) >= 12
    # `answer = q` names a value worked out above it, and tells nothing on its own.
    answer_lines = {
        line for line in answer_lines if not line.split("=", 1)[1].strip().isidentifier()
    }
    keys = answer_keys()
    with zipfile.ZipFile(archive) as packed:
        files = {name: packed.read(name) for name in packed.namelist()}
    for where, data in files.items():
        text = data.decode("utf-8", errors="replace")
        assert not [key for key in keys if re.search(rf"\b{key}\b", text)], where
        assert not [line for line in answer_lines if line in text], where
        if where.endswith("solutions.json"):
            assert json.loads(text) == {}, where


def test_the_graded_checkers_are_replaced_and_the_readme_says_so(unpacked):
    stand_in = (unpacked / "quatlesson/exercises/problem_set.py").read_text(encoding="utf-8")
    assert "register_graded(" in stand_in and "judge_" not in stand_in
    assert (unpacked / "quatlesson/exercises/start.py").read_bytes() == (
        ROOT / "quatlesson/exercises/start.py"
    ).read_bytes()  # a practice notebook keeps its checkers
    readme = (unpacked / "README.md").read_text(encoding="utf-8")
    assert "`09_problem_set` is graded homework" in readme and "{graded" not in readme


def test_no_call_in_a_graded_handout_tells_right_from_wrong(unpacked, venv, tmp_path):
    """The oracle loop of issue 22, run in a fresh venv on the installed hand-out."""
    from quatlesson.exercises import check as teachers_check

    given = {}
    for exercise, right in right_answers().items():
        twin = wrong_twin(right)
        assert teachers_check(exercise, right).correct, exercise
        assert not teachers_check(exercise, twin).correct, exercise
        given[exercise] = [as_json(right), as_json(twin)]
    python = venv / "bin" / "python"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {**handout_env(unpacked), "HOME": str(tmp_path)}
    run = subprocess.run(
        [str(python), "-c", ORACLE, json.dumps(given)],
        cwd=elsewhere, env=env, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr[-3000:]
    report = json.loads(run.stdout)
    assert Path(report["package"]).is_relative_to(unpacked)  # the hand-out's own package
    assert report["candidates"] > 1000
    for exercise in given:
        assert report[exercise]["called correct"] == 0, exercise
        assert report[exercise]["right"] == report[exercise]["twin"], exercise


def test_a_notebook_handed_out_as_practice_keeps_its_checkers(student):
    files = make_handout.handout_contents(student, practice=[GRADED])
    name = "quatlesson/exercises/problem_set.py"
    assert files[name] == (ROOT / name).read_bytes()
    assert b"no notebook is graded homework" in files["README.md"]


def test_grading_a_notebook_that_shares_its_checkers_is_refused(student):
    with pytest.raises(ValueError, match="basics.*also rotate-2d"):
        make_handout.handout_contents(student, graded=["05_sample_question"])
    with pytest.raises(ValueError, match="no notebook '99_nothing'"):
        make_handout.handout_contents(student, graded=["99_nothing"])
