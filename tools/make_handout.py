"""Pack the student version of the course into one archive a student unpacks and runs.

Used by ``make handout`` (after ``make student``). It writes
``handout/quatlesson-handout.zip``, one folder ``quatlesson-handout/`` holding:

- ``notebooks/``: the student notebooks from ``student/`` (each solution replaced by
  ``# YOUR CODE HERE: replace ... by your answer`` / ``answer = ...``), same names;
- ``quatlesson/``: the helper package (its checkers give the feedback), less the
  checkers of the notebooks handed out *graded* (``--graded``; by default the problem
  set): those are replaced by checkers of the answer's form only, which hold no answer
  (see :mod:`quatlesson.course.handing_out`); ``--practice`` keeps a notebook's checkers;
- ``README.md``: for the student (how to open it, answer, check, get a hint, where the
  progress is), not the teacher's README;
- ``pyproject.toml``, ``constraints.txt``, ``environment.yml``, ``postBuild``: the same
  set-up as the teacher's copy (pip, conda or Binder);
- ``Makefile``: the teacher's, with the same ``make lab`` and ``make test``, less the
  teacher's targets (notebooks, student, slides, handout...), installing only the
  notebooks' packages and the tests' (no slide tools);
- ``tests/``: the package tests of :data:`SHIPPED_TESTS`, which hold no exercise's
  answer, and ``test_notebooks_run.py``, which runs each notebook top to bottom: an
  exercise not answered yet says so and is no error.

README.md and test_notebooks_run.py come from ``tools/handout_files/``, copied as they are.

Why ``make test`` there does not compare outputs with nbval: what a filled-in exercise
cell prints is the student's own. So the hand-out's ``make test`` checks what can
honestly be checked: the package works, and every notebook runs to its end.

Usage: python tools/make_handout.py student handout [--graded NAME ...] [--practice NAME ...]
"""

from __future__ import annotations

import argparse
import re
import sys
import zipfile
from pathlib import Path

from quatlesson.course.handing_out import (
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
TEACHER_TARGETS = (
    "teach",
    "test-notebook",
    "notebooks",
    "student",
    "student-repo",
    "slides",
    "teacher-slides",
    "solutions",
    "handout",
    "grade",
)
# The teacher's tests a student gets: they test the package and hold no exercise's answer.
# The others stay with the teacher: they hold the right answers (test_checker_truth.py,
# test_problem_set.py...) or need what the hand-out leaves out (notebooks, tools/, docs/).
SHIPPED_TESTS = (
    "test_against_scipy.py",
    "test_angular_speed.py",
    "test_binder.py",
    "test_environment.py",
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
HANDOUT_TEST = "\t$(RUN) $(BIN)/python -m pytest tests"
# A student needs the notebooks' packages and the tests' (make test), not the slide tools.
HANDOUT_EXTRAS = "'.[check]'"


def handout_makefile(text: str) -> str:
    """The teacher's Makefile made into the hand-out's: teacher targets out, ``test`` changed.

    Blocks (paragraphs separated by blank lines) that define a teacher target are dropped;
    the ``test`` recipe becomes ``pytest tests`` (the package tests and the notebook run);
    the install of the package and its extras becomes :data:`HANDOUT_EXTRAS`.

    Example
    -------
    >>> print(handout_makefile(".PHONY: lab test slides\\n\\ntest: x\\n\\tpytest --nbval a\\n\\n"
    ...     "# Decks.\\nslides: x\\n\\tbuild\\n"))  # doctest: +NORMALIZE_WHITESPACE
    .PHONY: lab test
    <BLANKLINE>
    test: x
        $(RUN) $(BIN)/python -m pytest tests
    <BLANKLINE>
    """
    blocks = text.split("\n\n")
    kept = [block for block in blocks if defined_target(block) not in TEACHER_TARGETS]
    result = "\n\n".join(kept)
    result, found = re.subn(
        r"(?m)^(test:.*\n)\t.*pytest.*$", lambda m: m.group(1) + HANDOUT_TEST, result
    )
    if found != 1:
        raise ValueError("the Makefile has no `test:` target running pytest to adapt")
    result = re.sub(r"(-e )'\.\[[^\]]*\]'", lambda m: m.group(1) + HANDOUT_EXTRAS, result)
    result = re.sub(
        r"(?m)^\.PHONY:.*$",
        lambda m: " ".join(word for word in m.group(0).split() if word not in TEACHER_TARGETS),
        result,
    )
    result = re.sub(
        r"(?m)^(\trm -rf .*)$",
        lambda m: " ".join(word for word in m.group(1).split(" ") if word not in TEACHER_TARGETS),
        result,
    )
    return result if result.endswith("\n") else result + "\n"


def defined_target(block: str) -> str | None:
    """The target a Makefile block defines (``name:`` at a line start), or None."""
    match = re.search(r"(?m)^([A-Za-z_][\w.-]*)\s*:(?!=)", block)
    return match.group(1) if match else None


def package_tests(tests_dir: Path) -> list[Path]:
    """The teacher's test files shipped to students: those of :data:`SHIPPED_TESTS`.

    Raises ``ValueError`` when one of them needs what the hand-out leaves out.
    """
    paths = [tests_dir / name for name in SHIPPED_TESTS]
    for path in paths:
        if NEEDS_TEACHER_FILES.search(path.read_text(encoding="utf-8")):
            raise ValueError(f"{path.name} needs notebooks/, tools/ or docs/: do not ship it")
    return paths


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
    files.update(students_package(student_dir, chosen, root))
    for name in SETUP_FILES:
        files[name] = (root / name).read_bytes()
    makefile = (root / "Makefile").read_text(encoding="utf-8")
    files["Makefile"] = handout_makefile(makefile).encode("utf-8")
    for path in package_tests(root / "tests"):
        files[f"tests/{path.name}"] = path.read_bytes()
    for path in sorted(HANDOUT_FILES.rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            files[path.relative_to(HANDOUT_FILES).as_posix()] = path.read_bytes()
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
