"""The hand-out of `make handout`: it builds, unpacks, holds what a student needs, and runs.

The student notebooks come from quatlesson.course.editions (what `make student` runs); the
archive from tools/make_handout.py. Running the hand-out's notebooks takes about a minute:
each one in a fresh kernel, as a student's `make test` does.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import nbformat
import pytest

from quatlesson.course.editions import write_student_edition

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

import make_handout  # noqa: E402  (tools/ is a folder of scripts, not a package)

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


@pytest.fixture(scope="module")
def archive(tmp_path_factory) -> Path:
    work = tmp_path_factory.mktemp("handout")
    write_student_edition(ROOT / "notebooks", work / "student")
    return make_handout.make_handout(work / "student", work / "handout")


@pytest.fixture(scope="module")
def unpacked(archive, tmp_path_factory) -> Path:
    target = tmp_path_factory.mktemp("unpacked")
    with zipfile.ZipFile(archive) as packed:
        packed.extractall(target)
    return target / make_handout.TOP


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
    package = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "quatlesson").rglob("*.py"))
    shipped = sorted(
        p.relative_to(unpacked).as_posix() for p in (unpacked / "quatlesson").rglob("*.py")
    )
    assert shipped == package
    for name in ("pyproject.toml", "constraints.txt", "environment.yml"):
        assert (unpacked / name).read_bytes() == (ROOT / name).read_bytes()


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


def test_its_makefile_keeps_lab_and_test_only(unpacked):
    makefile = (unpacked / "Makefile").read_text(encoding="utf-8")
    targets = {make_handout.defined_target(block) for block in makefile.split("\n\n")}
    assert {"lab", "test", "venv", "clean"} <= targets
    assert not targets & set(make_handout.TEACHER_TARGETS)
    dry_run = subprocess.run(
        ["make", "-n", "test"], cwd=unpacked, capture_output=True, text=True, check=True
    )
    assert "-m pytest tests" in dry_run.stdout
    assert "--nbval" not in dry_run.stdout
    # Only the notebooks' packages and the tests': no slide, lecture or browser tools.
    assert "-e '.[check]'" in makefile and "build_slides" not in makefile


def test_a_makefile_without_a_test_target_is_refused():
    with pytest.raises(ValueError, match="no `test:` target"):
        make_handout.handout_makefile("lab:\n\tjupyter lab\n")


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
    assert shipped_notebook_test().unexpected_errors(notebook) == [
        "cell 1: NotImplementedError: x",
        "cell 2: NameError: x",
    ]


def test_the_handouts_notebooks_run_up_to_the_exercises(unpacked):
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            "tests/test_notebooks_run.py",
        ],
        cwd=unpacked,
        env=handout_env(unpacked),
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout[-4000:]
    assert f"{len(NOTEBOOKS) + 1} passed" in result.stdout
