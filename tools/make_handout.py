"""Pack the student version of the course into one archive a student unpacks and runs.

Used by ``make handout`` (after ``make student``). It writes
``handout/quatlesson-handout.zip``, one folder ``quatlesson-handout/`` holding:

- ``notebooks/``: the student notebooks from ``student/`` (each solution replaced by
  ``# YOUR CODE HERE: replace ... by your answer`` / ``answer = ...``), same names.
  The student works in ``learn/``, which ``make lab`` makes from them;
- ``quatlesson/``: the helper package (its checkers give the feedback), less the teacher's
  parts (:data:`~quatlesson.course.handing_out.TEACHERS_PARTS`: the grader, the hand-out,
  the class's repository, the lecture's slides) and less the checkers of the notebooks
  handed out *graded* (``--graded``; by default the problem set): those are replaced by
  checkers of the answer's form only, which hold no answer (see
  :mod:`quatlesson.course.handing_out`); ``--practice`` keeps a notebook's checkers;
- ``README.md`` and ``Makefile``: written for the student (``make lab``, ``make test``);
- ``pyproject.toml``, ``constraints.txt``, ``environment.yml``, ``postBuild``: the same
  set-up as the teacher's copy (pip, conda or Binder);
- ``jupyter/labextensions/quatlesson-access/``: the course's JupyterLab extension, prebuilt
  (it names the widgets' slider handles, Play buttons and live pictures for screen
  readers), which ``make lab`` copies into the hand-out's venv before JupyterLab starts;
- ``tests/``: the package tests of :data:`SHIPPED_TESTS`, which hold no exercise's
  answer, and ``test_notebooks_run.py``, which runs each of the student's own notebooks
  in ``learn/`` top to bottom: an exercise not answered yet says so and is no error, a
  cell that raises is named with its notebook and number.

README.md and tests/test_notebooks_run.py come from ``tools/handout_files/``, copied as
they are (the README's graded line filled in); the Makefile from its
``Makefile.template`` there, whose ``{{ the course's lab }}`` lines take the rules of the
course's own Makefile (:func:`handout_makefile`), so ``make lab`` is the same in both.

Why ``make test`` there does not compare outputs with nbval: what a filled-in exercise
cell prints is the student's own. So the hand-out's ``make test`` checks what can
honestly be checked: the package works, and every notebook of the student's runs to its end.

Usage: python tools/make_handout.py student handout [--graded NAME ...] [--practice NAME ...]
"""

from __future__ import annotations

import argparse
import re
import sys
import zipfile
from pathlib import Path

from quatlesson.course.handing_out import (
    TEACHERS_PARTS,
    add_choice_options,
    graded_notebooks,
    readme_for,
    students_package,
)

ROOT = Path(__file__).resolve().parents[1]
HANDOUT_FILES = Path(__file__).resolve().parent / "handout_files"
ARCHIVE = "quatlesson-handout.zip"
TOP = "quatlesson-handout"
SETUP_FILES = (
    "pyproject.toml",
    "constraints.txt",
    "environment.yml",
    "postBuild",
    "jupyter/overrides.json",
    "jupyter/learner/labconfig/page_config.json",
)
# Folders shipped whole, every file in them.
SETUP_FOLDERS = ("jupyter/labextensions/quatlesson-access",)
# The teacher's tests a student gets: they test the package and hold no exercise's answer.
# The others stay with the teacher: they hold the right answers (test_checker_truth.py,
# test_problem_set.py...) or need what the hand-out leaves out (notebooks, tools/, docs/,
# the teacher's parts of the package: test_environment.py reads student_repo's versions).
SHIPPED_TESTS = (
    "test_against_scipy.py",
    "test_angular_speed.py",
    "test_binder.py",
    "test_facing.py",
    "test_live_picture.py",
    "test_numerical_edges.py",
    "test_plotting.py",
    "test_point_error.py",
    "test_practice_against_scipy.py",
    "test_properties.py",
    "test_quaternion.py",
    "test_widgets_increments.py",
)
NEEDS_TEACHER_FILES = re.compile(r"notebooks|tools|docs")
# An import of a module the hand-out leaves out (TEACHERS_PARTS), e.g. quatlesson.course.grade.
NEEDS_TEACHERS_PARTS = re.compile(
    "|".join(
        re.escape(part.removesuffix(".py").replace("/", ".")).replace(r"\*", r"\w*") + r"\b"
        for part in TEACHERS_PARTS
        if part.endswith(".py")
    )
)
MAKEFILE_TEMPLATE = "Makefile.template"
# A line of the template that stands for a rule or variable of the course's own Makefile.
BORROWED = re.compile(r"(?m)^\{\{ the course's (\S+) \}\}$")
# A student needs the notebooks' packages and the tests' (make test), not the slide tools.
HANDOUT_EXTRAS = "'.[check]'"


def handout_makefile(template: str, course_makefile: str) -> str:
    """The hand-out's Makefile: ``template``, written for students, with each line
    ``{{ the course's NAME }}`` replaced by the rule or variable ``NAME`` of the course's
    Makefile, so ``make lab`` is the teacher's own; the package's extras become
    :data:`HANDOUT_EXTRAS`.

    Example
    -------
    >>> course = "lab: venv\\n\\tjupyter lab\\n\\nvenv:\\n\\tpip install -e '.[test]'\\n"
    >>> template = "# Yours.\\n{{ the course's lab }}\\n{{ the course's venv }}\\n"
    >>> print(handout_makefile(template, course))  # doctest: +NORMALIZE_WHITESPACE
    # Yours.
    lab: venv
        jupyter lab
    venv:
        pip install -e '.[check]'
    <BLANKLINE>
    """
    text = BORROWED.sub(lambda match: makefile_part(course_makefile, match.group(1)), template)
    return re.sub(r"(-e )'\.\[[^\]]*\]'", lambda match: match.group(1) + HANDOUT_EXTRAS, text)


def makefile_part(makefile: str, name: str) -> str:
    """The variable ``name`` (``NAME := ...``) or the rule ``name:`` with its recipe lines.

    Example
    -------
    >>> makefile_part("A := 1\\nlab: x\\n\\trun\\n\\nb:\\n", "lab")
    'lab: x\\n\\trun'
    """
    variable = re.search(rf"(?m)^{re.escape(name)} *:=.*$", makefile)
    rule = re.search(rf"(?m)^{re.escape(name)}:(?!=).*\n(?:\t.*(?:\n|$))*", makefile)
    if not (variable or rule):
        raise ValueError(f"the course's Makefile has no {name} to give the hand-out")
    return (variable or rule).group(0).rstrip("\n")


def package_tests(tests_dir: Path) -> list[Path]:
    """The teacher's test files shipped to students: those of :data:`SHIPPED_TESTS`.

    Raises ``ValueError`` when one of them needs what the hand-out leaves out.

    Example
    -------
    >>> NEEDS_TEACHERS_PARTS.search("from quatlesson.course.grade_text import x").group(0)
    'quatlesson.course.grade_text'
    """
    paths = [tests_dir / name for name in SHIPPED_TESTS]
    for path in paths:
        text = path.read_text(encoding="utf-8")
        if NEEDS_TEACHER_FILES.search(text):
            raise ValueError(f"{path.name} needs notebooks/, tools/ or docs/: do not ship it")
        if found := NEEDS_TEACHERS_PARTS.search(text):
            raise ValueError(f"{path.name} needs {found.group(0)}, not handed out: do not ship it")
    return paths


def folder_files(root: Path, folder: str) -> dict[str, bytes]:
    """Every file under ``root / folder``, by its path relative to ``root``, with its bytes.

    Raises ``FileNotFoundError`` when the folder has no file: a hand-out is never made
    without it.

    Example
    -------
    >>> sorted(folder_files(ROOT, "jupyter/labextensions/quatlesson-access"))[0]
    'jupyter/labextensions/quatlesson-access/package.json'
    """
    files = {
        path.relative_to(root).as_posix(): path.read_bytes()
        for path in sorted((root / folder).rglob("*"))
        if path.is_file()
    }
    if not files:
        raise FileNotFoundError(f"no {folder} in {root}: the hand-out needs it")
    return files


def handout_contents(
    student_dir: Path,
    root: Path = ROOT,
    graded: list[str] | None = None,
    practice: list[str] = (),
) -> dict[str, bytes]:
    """Every file of the hand-out: its path inside the archive, and its bytes.

    ``graded`` and ``practice`` name notebooks (see
    :func:`quatlesson.course.handing_out.graded_notebooks`; by default the problem set
    is graded).
    """
    notebooks = sorted(student_dir.glob("*.ipynb"))
    if not notebooks:
        raise FileNotFoundError(f"no student notebooks in {student_dir}: run `make student` first")
    chosen = graded_notebooks([path.stem for path in notebooks], graded, practice)
    files: dict[str, bytes] = {}
    for notebook in notebooks:
        files[f"notebooks/{notebook.name}"] = notebook.read_bytes()
    files.update(students_package(student_dir, chosen, root, leave_out=TEACHERS_PARTS))
    for name in SETUP_FILES:
        files[name] = (root / name).read_bytes()
    for folder in SETUP_FOLDERS:
        files.update(folder_files(root, folder))
    for path in package_tests(root / "tests"):
        files[f"tests/{path.name}"] = path.read_bytes()
    for path in sorted(HANDOUT_FILES.rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts and path.name != MAKEFILE_TEMPLATE:
            files[path.relative_to(HANDOUT_FILES).as_posix()] = path.read_bytes()
    template = (HANDOUT_FILES / MAKEFILE_TEMPLATE).read_text(encoding="utf-8")
    course_makefile = (root / "Makefile").read_text(encoding="utf-8")
    files["Makefile"] = handout_makefile(template, course_makefile).encode("utf-8")
    files["README.md"] = readme_for(files["README.md"].decode("utf-8"), chosen).encode("utf-8")
    return files


def write_archive(files: dict[str, bytes], archive: Path) -> Path:
    """Write ``files`` under the folder ``quatlesson-handout/`` of a zip archive."""
    archive.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(archive, "w", compression=zipfile.ZIP_DEFLATED) as packed:
        for name, data in sorted(files.items()):
            info = zipfile.ZipInfo(f"{TOP}/{name}", date_time=(2024, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            # postBuild is a script: keep it executable (rwxr-xr-x); the rest rw-r--r--.
            info.external_attr = (0o100755 if name == "postBuild" else 0o100644) << 16
            packed.writestr(info, data)
    return archive


def make_handout(
    student_dir: Path,
    output_dir: Path,
    root: Path = ROOT,
    graded: list[str] | None = None,
    practice: list[str] = (),
) -> Path:
    """Build ``output_dir/quatlesson-handout.zip`` from ``student_dir``; return its path."""
    files = handout_contents(student_dir, root, graded, practice)
    return write_archive(files, output_dir / ARCHIVE)


def main(arguments: list[str]) -> int:
    parser = argparse.ArgumentParser(
        prog="python tools/make_handout.py", description=__doc__.split("\n")[0]
    )
    parser.add_argument("student_dir", type=Path)
    parser.add_argument("output_dir", type=Path)
    add_choice_options(parser)
    options = parser.parse_args(arguments)
    try:
        names = [path.stem for path in sorted(options.student_dir.glob("*.ipynb"))]
        graded = graded_notebooks(names, options.graded, options.practice)
        archive = make_handout(options.student_dir, options.output_dir, graded=graded)
    except (FileNotFoundError, ValueError) as error:
        print(f"make_handout: {error}", file=sys.stderr)
        return 1
    with zipfile.ZipFile(archive) as packed:
        count = len(packed.namelist())
    print(
        f"wrote {archive} ({count} files; graded: {', '.join(graded) or 'none'}); "
        "a student unpacks it and runs `make lab`"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
