"""Pack the student version of the course into one archive a student unpacks and runs.

Used by ``make handout`` (after ``make student``). It writes
``handout/quatlesson-handout.zip``, one folder ``quatlesson-handout/`` holding:

- ``notebooks/``: the student notebooks from ``student/`` (each solution replaced by
  ``# YOUR CODE HERE: replace ... by your answer`` / ``answer = ...``), same names;
- ``quatlesson/``: the helper package (its checkers give the feedback);
- ``README.md``: for the student (how to open it, answer, check, get a hint, where the
  progress is), not the teacher's README;
- ``pyproject.toml``, ``constraints.txt``, ``environment.yml``, ``postBuild``: the same
  set-up as the teacher's copy (pip, conda or Binder);
- ``Makefile``: the teacher's, with the same ``make lab`` and ``make test``, less the
  teacher's targets (notebooks, student, slides, handout...), installing only the
  notebooks' packages and the tests' (no slide tools);
- ``tests/``: the package's own tests, and ``test_notebooks_run.py``, which runs each
  notebook top to bottom: an exercise not answered yet says so and is no error.

README.md and test_notebooks_run.py come from ``tools/handout_files/``, copied as they are.

Why ``make test`` there does not compare outputs with nbval: what a filled-in exercise
cell prints is the student's own. So the hand-out's ``make test`` checks what can
honestly be checked: the package works, and every notebook runs to its end.

Usage: python tools/make_handout.py student handout
"""

from __future__ import annotations

import re
import sys
import zipfile
from pathlib import Path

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
# Test files of the teacher's copy that need what the hand-out leaves out: the teacher's
# notebooks, tools/ or docs/. Every other tests/test_*.py tests the package and is shipped.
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
    """The teacher's test files that test only the package (see ``NEEDS_TEACHER_FILES``)."""
    return [
        path
        for path in sorted(tests_dir.glob("test_*.py"))
        if not NEEDS_TEACHER_FILES.search(path.read_text(encoding="utf-8"))
    ]


def handout_contents(student_dir: Path, root: Path = ROOT) -> dict[str, bytes]:
    """Every file of the hand-out: its path inside the archive, and its bytes."""
    notebooks = sorted(student_dir.glob("*.ipynb"))
    if not notebooks:
        raise FileNotFoundError(f"no student notebooks in {student_dir}: run `make student` first")
    files: dict[str, bytes] = {}
    for notebook in notebooks:
        files[f"notebooks/{notebook.name}"] = notebook.read_bytes()
    for path in sorted((root / "quatlesson").rglob("*.py")):
        files[path.relative_to(root).as_posix()] = path.read_bytes()
    for name in SETUP_FILES:
        files[name] = (root / name).read_bytes()
    makefile = (root / "Makefile").read_text(encoding="utf-8")
    files["Makefile"] = handout_makefile(makefile).encode("utf-8")
    for path in package_tests(root / "tests"):
        files[f"tests/{path.name}"] = path.read_bytes()
    for path in sorted(HANDOUT_FILES.rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            files[path.relative_to(HANDOUT_FILES).as_posix()] = path.read_bytes()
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


def make_handout(student_dir: Path, output_dir: Path, root: Path = ROOT) -> Path:
    """Build ``output_dir/quatlesson-handout.zip`` from ``student_dir``; return its path."""
    return write_archive(handout_contents(student_dir, root), output_dir / ARCHIVE)


def main(arguments: list[str]) -> int:
    if len(arguments) != 2:
        print("usage: python tools/make_handout.py STUDENT_DIR OUTPUT_DIR", file=sys.stderr)
        return 2
    try:
        archive = make_handout(Path(arguments[0]), Path(arguments[1]))
    except (FileNotFoundError, ValueError) as error:
        print(f"make_handout: {error}", file=sys.stderr)
        return 1
    with zipfile.ZipFile(archive) as packed:
        count = len(packed.namelist())
    print(f"wrote {archive} ({count} files); a student unpacks it and runs `make lab`")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
