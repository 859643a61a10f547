"""Nothing posted for students leaks a solution.

What students see: the decks of `make slides`, the hand-out of `make handout` and the
student repository of `make student-repo`. Each is built here from the student's edition
(what `make student` writes) and scanned for

- solution code: every line that stands between ``### BEGIN SOLUTION`` and
  ``### END SOLUTION`` in notebooks/ and nowhere else in the teacher's notebooks (a line a
  worked example also shows is not a leak);
- a checker's verdict ``✓`` in an output: it would show an exercise answered.

The teacher's own outputs are built too (`make teacher-slides`, `make solutions`) and must
hold the solutions: that proves the scan finds what it looks for.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))

import build_slides  # noqa: E402  (tools/ is a folder of scripts, not a package)
import make_handout  # noqa: E402

NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SOLUTION = re.compile(r"^[ \t]*#+ *BEGIN SOLUTION *\n(.*?)^[ \t]*#+ *END SOLUTION", re.M | re.S)
VERDICT = "✓"
# nbconvert's HTML wraps each output in an element of this class.
OUTPUT_CLASS = "jp-OutputArea-output"


def write_student_edition(source: Path, target: Path) -> None:
    """What `make student` writes: the editions builder, or the older student_version."""
    try:
        from quatlesson.course.editions import write_student_edition as write
    except ImportError:
        from quatlesson.student_version import write_student_versions as write
    write(source, target)


def code_of(path: Path) -> list[str]:
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return ["".join(cell["source"]) for cell in cells if cell["cell_type"] == "code"]


def solution_lines() -> set[str]:
    """Lines only the solutions have, whitespace collapsed (see the module docstring)."""
    inside, outside = set(), set()
    for path in NOTEBOOKS:
        for source in code_of(path):
            solutions = SOLUTION.findall(source)
            inside |= {squash(line) for region in solutions for line in region.splitlines()}
            outside |= {squash(line) for line in SOLUTION.sub("", source).splitlines()}
    return {line for line in inside - outside if line}


def squash(text: str) -> str:
    return " ".join(text.split())


def leaked_lines(text: str, lines: set[str]) -> set[str]:
    """The solution lines found in ``text`` (compared line by line, whitespace collapsed)."""
    return {squash(line) for line in text.splitlines()} & lines


def page_text(html: str) -> tuple[str, str]:
    """The text of an HTML page as a reader sees it, and the text of its outputs alone."""
    soup = BeautifulSoup(html, "html.parser")
    outputs = "\n".join(node.get_text() for node in soup.find_all(class_=OUTPUT_CLASS))
    return soup.get_text(), outputs


def notebook_text(raw: str) -> tuple[str, str]:
    """All the sources of a notebook, and the text of all its outputs."""
    cells = json.loads(raw)["cells"]
    sources = "\n".join("".join(cell["source"]) for cell in cells)
    outputs = "\n".join(json.dumps(cell.get("outputs", []), ensure_ascii=False) for cell in cells)
    return sources, outputs


def problems_in(name: str, text: str, outputs: str, lines: set[str]) -> list[str]:
    found = [f"{name}: solution line {line!r}" for line in sorted(leaked_lines(text, lines))]
    if VERDICT in outputs:
        found.append(f"{name}: an output shows a {VERDICT} verdict")
    return found


def scan_folder(folder: Path, lines: set[str]) -> list[str]:
    """Every leak in the decks, pages, notebooks and text files under ``folder``."""
    found = []
    for path in sorted(folder.rglob("*")):
        if "_assets" in path.parts or not path.is_file():
            continue
        found += scan_file(path.relative_to(folder).as_posix(), path.read_bytes(), lines)
    return found


def scan_file(name: str, data: bytes, lines: set[str]) -> list[str]:
    if name.endswith(".html"):
        text, outputs = page_text(data.decode("utf-8"))
    elif name.endswith(".ipynb"):
        text, outputs = notebook_text(data.decode("utf-8"))
    elif name.endswith((".md", ".py", ".txt", ".json", ".yml")):
        text, outputs = data.decode("utf-8"), ""
    else:
        return []
    return problems_in(name, text, outputs, lines)


@pytest.fixture(scope="module")
def lines() -> set[str]:
    found = solution_lines()
    assert len(found) >= len(NOTEBOOKS), "the notebooks should have solutions to look for"
    return found


@pytest.fixture(scope="module")
def student(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("posting") / "student"
    write_student_edition(ROOT / "notebooks", folder)
    return folder


def test_the_posted_decks_show_no_solution(student, lines, tmp_path):
    decks = build_slides.build_all([student], tmp_path / "slides")
    assert len(decks) == len(NOTEBOOKS)
    assert scan_folder(tmp_path / "slides", lines) == []


def library_lines(student: Path) -> set[str]:
    """Lines the course's package and tests write themselves, whitespace collapsed.

    The hand-out ships the package and its tests as the teacher's tree has them, but for the
    checker modules of graded notebooks and their variant judges, which it replaces: a
    line of the library (``v = q.vector`` in ``to_axis_angle``, ``answer = q`` in a
    checker) is not a solution's, even when a worked solution writes it too.
    """
    from quatlesson.course import handing_out

    by_notebook = handing_out.exercises_of(student)
    graded = handing_out.graded_notebooks(list(by_notebook))
    ids = {exercise for name in graded for exercise in by_notebook[name]}
    replaced = {module.replace(".", "/") + ".py" for module in handing_out.modules_to_replace(ids)}
    replaced |= {
        handing_out.VARIANT_JUDGES[module]
        for module in handing_out.modules_to_replace(ids)
        if module in handing_out.VARIANT_JUDGES
    }
    sources = [*sorted((ROOT / "quatlesson").rglob("*.py")), *sorted((ROOT / "tests").glob("*.py"))]
    return {
        squash(line)
        for path in sources
        if path.relative_to(ROOT).as_posix() not in replaced
        for line in path.read_text(encoding="utf-8").splitlines()
    }


def test_the_handout_carries_no_solution(student, lines, tmp_path):
    archive = make_handout.make_handout(student, tmp_path / "handout")
    solutions_own = lines - library_lines(student)
    assert len(solutions_own) > len(lines) / 2  # the scan still looks for most of them
    with zipfile.ZipFile(archive) as packed:
        found = [
            problem
            for name in packed.namelist()
            for problem in scan_file(name, packed.read(name), solutions_own)
        ]
    assert found == []


def test_the_teachers_decks_and_solution_pages_do_show_them(lines, tmp_path):
    """The scan sees solutions where they belong: it would see them if they leaked."""
    [notebook] = [path for path in NOTEBOOKS if path.name.startswith("05")]
    decks = build_slides.build_all([notebook], tmp_path / "slides-teacher")
    pages = build_slides.build_solution_pages([notebook], tmp_path / "solutions")
    for built in (*decks, *pages):
        found = scan_folder(built.parent, lines)
        assert any("solution line" in problem for problem in found), built
        assert any(VERDICT in problem for problem in found), built


def test_the_solution_pages_are_offline_and_whole(tmp_path):
    [page] = build_slides.build_solution_pages([NOTEBOOKS[1]], tmp_path / "solutions")
    assert page == tmp_path / "solutions" / f"{NOTEBOOKS[1].stem}.html"
    html = page.read_text(encoding="utf-8")
    assert re.findall(r"""<script[^>]+src="https?:""", html) == []
    assert (page.parent / "_assets/mathjax/MathJax.js").is_file()
    assert not (page.parent / "_assets/reveal.js").exists()
    assert html.count("BEGIN SOLUTION") == sum("BEGIN SOLUTION" in c for c in code_of(NOTEBOOKS[1]))


def make_recipe(target: str) -> str:
    """What `make <target>` would run (a dry run: nothing is built)."""
    dry_run = subprocess.run(
        # --no-print-directory: under `make test` this make is a sub-make, which would add
        # "Entering/Leaving directory" lines around its output.
        ["make", "--no-print-directory", "-n", target],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    # A recipe continued over lines (a trailing backslash) is one command: join it.
    commands = dry_run.stdout.replace("\\\n", " ").splitlines()
    return " ".join(commands[-1].split())


def test_make_slides_builds_from_the_students_edition_and_teacher_slides_apart():
    assert make_recipe("slides").endswith("tools/build_slides.py student slides")
    assert make_recipe("teacher-slides").endswith("tools/build_slides.py notebooks slides-teacher")
    assert make_recipe("solutions").endswith("--solutions notebooks solutions")
