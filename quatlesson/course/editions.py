"""The course's three editions, built from the one source in ``notebooks/``.

- The **teacher's edition** is ``notebooks/`` itself: every exercise cell holds its
  solution between nbgrader's markers, and the stored outputs show it checked::

      ### BEGIN SOLUTION
      answer = (1 + 2j) * 1j
      ### END SOLUTION
      check("rotate-2d", answer)

- The **learner's edition** (``make lab``, in ``learn/``) and the **student's edition**
  (``make student``, in ``student/``) have each solution region replaced, at the same
  indentation, by::

      # YOUR CODE HERE: replace ... by your answer
      answer = ...
      check("rotate-2d", answer)

  and that cell's outputs cleared. ``check`` reads ``answer = ...`` as "not answered yet"
  (a verdict, not an error), so Run All goes through every cell. The outputs of the cells
  that show ``progress(...)`` are cleared too: the teacher's copy shows every exercise done.
  Every other cell, and every other line of the file, is left as it was, except:

- **the first code cell's helpers.** In the learner's edition of a notebook with an
  exercise that has variants (``another(id)``), its ``from quatlesson.exercises import
  ...`` line imports ``another`` too. In the student's edition of a notebook that declares
  variants (metadata ``{"quatlesson": {"variants": true}}``), it imports ``another`` and
  ``use_student``, and the cell ends with the student's line and its registration
  (:data:`STUDENT_LINES`), so each student gets their own numbers
  (:func:`first_cell_additions`).
- **cells for some editions only.** A cell tagged ``edition-teacher``, ``edition-learner``
  or ``edition-student`` (one tag or more) is in those editions only: each edition's text
  is its own, e.g. what ``solution(id)`` does. ``notebooks/`` holds every cell, since it is
  the source. :data:`ONE_EDITION_WORDING` lists wording true in some editions only; a build
  warns of any left in a cell of another edition (:func:`foreign_wording`).

Each edition folder holds ``.quatlesson/edition.json``, which says which edition it is and
which exercises each notebook has. The learner's edition also keeps there the worked
solutions (``solutions.json``, read by ``solution(id)``, never shown in a notebook) and
what it last built (``built.json``). Its ``progress.json`` is the learner's own record of
the exercises done; a build never touches it.

**No learner's work is ever lost.** Building the learner's edition again (every
``make lab``) compares each notebook's cells with those it last wrote there:

- a notebook the learner never changed is refreshed when the course's version changed;
- a notebook the learner changed is never overwritten; when the course's version changed
  too, the new one is written beside it, as ``NAME.course-update.ipynb``, and one line says so;
- a notebook new in the course is added, and one the learner deleted is restored;
- only the cells count (their kind and text): running a notebook without editing it
  leaves it "unchanged", since its outputs come back by running it again;
- while a Jupyter server serves the folder (JupyterLab left open, perhaps with unsaved
  edits: :func:`jupyter_servers_on`), no notebook is refreshed under it: the course's
  new version goes beside it too, and the next build with JupyterLab closed refreshes it;
- a notebook that cannot be read (empty, half written) is kept aside, as
  ``NAME.unreadable.ipynb``, and the course's version written in its place.

Every file is written whole or not at all, and the build record after each notebook, so a
build stopped half-way loses nothing and marks nothing as changed; two builds at once take
turns (:mod:`quatlesson.course.safe_writing`). A folder that cannot be written gets a
one-line message, not a traceback.

Usage::

    python -m quatlesson.course.editions learner notebooks learn
    python -m quatlesson.course.editions student notebooks student

The markers are nbgrader's, but nbgrader's autograder cannot score these notebooks (``check``
never raises): grade the student's edition with ``make grade`` (:mod:`quatlesson.course.grade`).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path

from quatlesson.course.safe_writing import (
    free_name,
    keep_aside,
    locked,
    write_atomically,
    write_if_changed,
)

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
STUB = ("# YOUR CODE HERE: replace ... by your answer", "answer = ...")

STATE_FOLDER = ".quatlesson"  # a dot folder: JupyterLab's file browser does not show it
EDITION_FILE = "edition.json"
SOLUTIONS_FILE = "solutions.json"
BUILT_FILE = "built.json"
PROGRESS_FILE = "progress.json"
BUILD_LOCK = "build.lock"  # in STATE_FOLDER: one build of a folder at a time
PROGRESS_LOCK = "progress.lock"  # in STATE_FOLDER: one kernel recording progress at a time
UPDATE_MARK = ".course-update"
UNREADABLE_MARK = ".unreadable"  # a file that could not be read, kept aside
SERVER_FILES = ("jpserver-*.json", "nbserver-*.json")  # Jupyter Server's, classic Notebook's
EDITIONS = ("learner", "student", "teacher")

_BEGIN_LINE = re.compile(r"^(?P<indent>\s*)#+\s*BEGIN SOLUTION\s*$")
_END_LINE = re.compile(r"^\s*#+\s*END SOLUTION\s*$")
_CHECK_CALL = re.compile(r"""\bcheck\(\s*["'](?P<id>[^"']+)["']""")
_PROGRESS_CALL = re.compile(r"\bprogress\(")
EDITION_TAG = "edition-"  # + an edition's name: a cell in that edition only

# Wording true in some editions only, and those editions. A cell saying one of these
# belongs, by its edition-* tags, to those editions; the tests of the editions and each
# build check that no other edition says it.
ONE_EDITION_WORDING = {
    "replace the solution": ("teacher",),  # only the teacher's cells hold solutions
    "raise NotImplementedError()": (),  # an old stub: every edition has `answer = ...`
    "the student version": (),  # an old name: the student's edition
    "the folder `notebooks/`": ("teacher", "learner"),  # in a hand-out it is the student's
    "shows its worked solution": ("teacher", "learner"),  # solution(id) shows it
    "your teacher releases them after the deadline": ("student",),  # solution(id), homework
}


#: The first code cell's import of the helpers (a comment may follow it).
_HELPERS_IMPORT = re.compile(
    r"^from quatlesson\.exercises import (?P<names>[\w ,]+?)\s*(#.*)?$",
    re.MULTILINE,
)
#: What the student's edition of a notebook that declares variants adds to its first cell.
STUDENT_LINES = (
    "student = None  # write your name or id here; on a JupyterHub it is filled from "
    "JUPYTERHUB_USER",
    "use_student(student)",
)


class SolutionMarkerError(ValueError):
    """The solution markers of a cell do not pair up, or a solution has no ``check`` call."""


# ----- one cell ----------------------------------------------------------------------------


def has_solution(source: str) -> bool:
    """True when the code contains a solution marker (BEGIN or END).

    Examples
    --------
    >>> has_solution("### BEGIN SOLUTION\\nx = 1\\n### END SOLUTION\\n")
    True
    >>> has_solution("print('### BEGIN SOLUTION')")
    False
    """
    return any(_BEGIN_LINE.match(line) or _END_LINE.match(line) for line in source.splitlines())


def _regions(source: str) -> list[tuple[str, str | None, str]]:
    """Split one cell's code into (kind, indent, line) with kind "code", "begin" or "inside".

    The END line itself is dropped. Raises SolutionMarkerError when markers do not pair up.
    """
    lines: list[tuple[str, str | None, str]] = []
    opened_at = None  # line number of the BEGIN of the region we are in, if any
    for number, line in enumerate(source.splitlines(keepends=True), start=1):
        begin, end = _BEGIN_LINE.match(line), _END_LINE.match(line)
        if begin and opened_at is not None:
            raise SolutionMarkerError(
                f"{BEGIN} at line {number} is inside the solution opened at line {opened_at}: "
                "regions cannot be nested"
            )
        if begin:
            opened_at = number
            lines.append(("begin", begin["indent"], line))
        elif end and opened_at is None:
            raise SolutionMarkerError(f"{END} at line {number} has no {BEGIN} before it")
        elif end:
            opened_at = None
        else:
            lines.append(("inside" if opened_at is not None else "code", None, line))
    if opened_at is not None:
        raise SolutionMarkerError(f"{BEGIN} at line {opened_at} is never closed by {END}")
    return lines


def remove_solutions(source: str) -> str:
    """Replace each solution region of one cell's code by the stub, keeping its indentation.

    Parameters
    ----------
    source : str
        The code of one cell.

    Returns
    -------
    str
        The code with every region from ``### BEGIN SOLUTION`` to ``### END SOLUTION``
        (markers included) replaced by the two lines of :data:`STUB`.

    Raises
    ------
    SolutionMarkerError
        For a BEGIN inside a region, a BEGIN never closed, or an END without a BEGIN;
        the message gives the line number within the cell.

    Examples
    --------
    >>> code = "### BEGIN SOLUTION\\nanswer = 2 * 16\\n### END SOLUTION\\ncheck('a', answer)"
    >>> print(remove_solutions(code))
    # YOUR CODE HERE: replace ... by your answer
    answer = ...
    check('a', answer)
    """
    kept = []
    for kind, indent, line in _regions(source):
        if kind == "begin":
            kept.extend(indent + stub_line + "\n" for stub_line in STUB)
        elif kind == "code":
            kept.append(line)
    text = "".join(kept)
    # A cell that ended with the END marker ends with the stub, with no newline after it.
    ends_in_region = source.splitlines() and _END_LINE.match(source.splitlines()[-1])
    return text.rstrip("\n") if ends_in_region and not source.endswith("\n") else text


def solution_code(source: str) -> str:
    """The code inside the solution regions of one cell, markers left out.

    Examples
    --------
    >>> code = "### BEGIN SOLUTION\\nanswer = 32\\n### END SOLUTION\\ncheck('a', answer)"
    >>> print(solution_code(code))
    answer = 32
    """
    inside = [line for kind, _, line in _regions(source) if kind == "inside"]
    return "".join(inside).rstrip("\n")


def exercise_of(source: str) -> str | None:
    """The exercise id of the first ``check("id", ...)`` call in a cell, or None.

    Examples
    --------
    >>> exercise_of('answer = 1\\ncheck("dot-product", answer)')
    'dot-product'
    """
    found = _CHECK_CALL.search(source)
    return found["id"] if found else None


# ----- one notebook ------------------------------------------------------------------------


def _source_text(cell: dict) -> str:
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


def _set_source(cell: dict, text: str) -> None:
    """Store ``text`` the way the cell stored its source: one string or a list of lines."""
    if isinstance(cell.get("source"), list):
        cell["source"] = text.splitlines(keepends=True)
    else:
        cell["source"] = text


def _code_cells(notebook: dict) -> list[tuple[int, dict, str]]:
    cells = enumerate(notebook.get("cells", []))
    return [(n, cell, _source_text(cell)) for n, cell in cells if cell.get("cell_type") == "code"]


def solution_cells(notebook: dict) -> list[int]:
    """The indices of the code cells that contain solution markers.

    Examples
    --------
    >>> notebook = {"cells": [
    ...     {"cell_type": "markdown", "source": "### BEGIN SOLUTION"},
    ...     {"cell_type": "code", "source": "### BEGIN SOLUTION\\nx = 1\\n### END SOLUTION"},
    ... ]}
    >>> solution_cells(notebook)
    [1]
    """
    return [index for index, _, source in _code_cells(notebook) if has_solution(source)]


def exercise_cells(notebook: dict) -> dict[str, int]:
    """{exercise id: cell index} of the exercise cells, in either form (solution or stub).

    Examples
    --------
    >>> stub = "\\n".join(STUB) + '\\ncheck("dot-product", answer)'
    >>> exercise_cells({"cells": [{"cell_type": "code", "source": stub}]})
    {'dot-product': 0}
    """
    found = {}
    for index, _, source in _code_cells(notebook):
        if has_solution(source) or STUB[0] in source:
            exercise = exercise_of(source)
            if exercise is not None:
                found.setdefault(exercise, index)
    return found


def editions_of(cell: dict) -> tuple[str, ...]:
    """The editions a cell is in: those its ``edition-*`` tags name, or every edition.

    Examples
    --------
    >>> editions_of({"metadata": {"tags": ["edition-student"]}})
    ('student',)
    >>> editions_of({"metadata": {}})
    ('learner', 'student', 'teacher')
    """
    tags = cell.get("metadata", {}).get("tags", [])
    named = tuple(edition for edition in EDITIONS if EDITION_TAG + edition in tags)
    return named or EDITIONS


def foreign_wording(notebook: dict, edition: str) -> list[str]:
    """What the cells of ``edition`` say that is meant for other editions only.

    Parameters
    ----------
    notebook : dict
        A notebook as read from its JSON; only the cells of ``edition`` count.
    edition : str
        "learner", "student" or "teacher".

    Returns
    -------
    list of str
        One line per cell and phrase of :data:`ONE_EDITION_WORDING` not meant for
        ``edition``, such as ``cell 3 says 'replace the solution' (meant for the teacher's)``.

    Examples
    --------
    >>> cell = {"cell_type": "markdown", "source": "Replace the solution by your code."}
    >>> foreign_wording({"cells": [cell]}, "learner")
    ["cell 0 says 'replace the solution' (meant for the teacher's)"]
    >>> foreign_wording({"cells": [cell]}, "teacher")
    []
    """
    found = []
    for index, cell in enumerate(notebook.get("cells", [])):
        text = _source_text(cell).lower()
        for phrase, editions in ONE_EDITION_WORDING.items():
            if edition in editions_of(cell) and edition not in editions and phrase.lower() in text:
                meant = " and ".join(f"the {name}'s" for name in editions) or "no edition"
                found.append(f"cell {index} says {phrase!r} (meant for {meant})")
    return found


def declares_variants(notebook: dict) -> bool:
    """True when the teacher's notebook gives each student their own numbers: its metadata
    says ``{"quatlesson": {"variants": true}}``.

    Examples
    --------
    >>> declares_variants({"metadata": {"quatlesson": {"variants": True}}})
    True
    >>> declares_variants({"metadata": {}}), declares_variants({})
    (False, False)
    """
    declared = notebook.get("metadata", {}).get("quatlesson", {})
    return isinstance(declared, dict) and declared.get("variants") is True


def has_variant_exercises(notebook: dict) -> bool:
    """True when an exercise of the notebook has variants (a generator: ``another(id)``).

    Examples
    --------
    >>> stub = "\\n".join(STUB) + '\\ncheck("ps-inverse", answer)'
    >>> has_variant_exercises({"cells": [{"cell_type": "code", "source": stub}]})
    True
    """
    # Imported here: importing quatlesson.exercises imports this module.
    from quatlesson.exercises.variants import has_variants

    return any(has_variants(exercise) for exercise in exercise_cells(notebook))


def first_cell_additions(notebook: dict, edition: str) -> None:
    """Give the first code cell, in place, what ``edition`` of this notebook offers beyond
    ``check, hint, progress, solution``: ``another`` in the learner's edition of a
    notebook with variants; in the student's edition of one that declares them,
    ``another``, ``use_student`` and :data:`STUDENT_LINES`. Otherwise nothing changes.

    Examples
    --------
    >>> cell = {"cell_type": "code", "source": "from quatlesson.exercises import check, hint"}
    >>> notebook = {"metadata": {"quatlesson": {"variants": True}}, "cells": [cell]}
    >>> first_cell_additions(notebook, "student")
    >>> print(cell["source"])  # doctest: +ELLIPSIS
    from quatlesson.exercises import another, check, hint, use_student
    student = None  # write your name or id here; on a JupyterHub it is filled from ...
    use_student(student)
    """
    if edition == "student" and declares_variants(notebook):
        names, lines = ("another", "use_student"), STUDENT_LINES
    elif edition == "learner" and has_variant_exercises(notebook):
        names, lines = ("another",), ()
    else:
        return
    cells = _code_cells(notebook)
    if not cells:
        return
    _, cell, source = cells[0]
    found = _HELPERS_IMPORT.search(source)
    if found:
        listed = [name.strip() for name in found["names"].split(",") if name.strip()]
        imported = ", ".join(sorted({*listed, *names}))
        source = source[: found.start("names")] + imported + source[found.end("names") :]
    else:
        lines = (f"from quatlesson.exercises import {', '.join(names)}", *lines)
    _set_source(cell, "\n".join([source.rstrip("\n"), *lines]) if lines else source)


def make_edition_notebook(
    notebook: dict, name: str = "notebook", edition: str = "student"
) -> dict[str, str]:
    """Make a notebook (a dict as read from its JSON) into its learner's or student's edition.

    In place: the cells tagged for other editions only are dropped (see
    :func:`editions_of`); each solution cell gets the stub, no outputs and no execution
    count, and so does the output of each cell calling ``progress(``; the first code cell
    gets the edition's helpers (:func:`first_cell_additions`). Returns the solutions
    taken out, {exercise id: solution code}. ``name`` is used in error messages.

    Raises
    ------
    SolutionMarkerError
        When the markers of a cell do not pair up, or a solution cell has no
        ``check("id", ...)`` call; the message names the notebook, the cell and its first line.

    Examples
    --------
    >>> notebook = {"cells": [{"cell_type": "code", "execution_count": 3, "outputs": ["x"],
    ...     "metadata": {}, "source": "### BEGIN SOLUTION\\nanswer = 32\\n### END SOLUTION\\n"
    ...     "check('dot-product', answer)"}]}
    >>> make_edition_notebook(notebook)
    {'dot-product': 'answer = 32'}
    >>> cell = notebook["cells"][0]
    >>> print(cell["source"])
    # YOUR CODE HERE: replace ... by your answer
    answer = ...
    check('dot-product', answer)
    >>> cell["outputs"], cell["execution_count"]
    ([], None)
    """
    if any(edition not in editions_of(cell) for cell in notebook.get("cells", [])):
        notebook["cells"] = [cell for cell in notebook["cells"] if edition in editions_of(cell)]
    solutions = {}
    for index, cell, source in _code_cells(notebook):
        if has_solution(source):
            try:
                stubbed = remove_solutions(source)  # first: are the markers right?
                exercise = exercise_of(source)
                if exercise is None:
                    raise SolutionMarkerError(
                        'the cell has a solution but no check("exercise-id", answer) call'
                    )
                solutions[exercise] = solution_code(source)
                _set_source(cell, stubbed)
            except SolutionMarkerError as error:
                first_line = source.splitlines()[0] if source.strip() else ""
                raise SolutionMarkerError(
                    f"{name}: cell {index} (first line {first_line!r}): {error}"
                ) from None
        elif not _PROGRESS_CALL.search(source):
            continue
        cell["outputs"] = []
        cell["execution_count"] = None
    first_cell_additions(notebook, edition)
    return solutions


def edition_text(
    text: str, name: str = "notebook", edition: str = "student"
) -> tuple[str, dict[str, str]]:
    """The ``edition`` of a notebook file's text, in the same JSON layout, and its solutions.

    A notebook with nothing to change comes back exactly as it was.

    Examples
    --------
    >>> text = '{\\n "cells": [],\\n "nbformat": 4\\n}\\n'
    >>> edition_text(text) == (text, {})
    True
    """
    notebook = _parse(text, name)
    original = json.dumps(notebook)
    solutions = make_edition_notebook(notebook, name, edition)
    if json.dumps(notebook) == original:
        return text, solutions
    return _dump_like(notebook, text), solutions


def _parse(text: str, name: str) -> dict:
    try:
        notebook = json.loads(text)
    except json.JSONDecodeError as error:
        raise ValueError(f"{name} is not a notebook (not valid JSON: {error})") from None
    if not isinstance(notebook, dict):
        raise ValueError(f"{name} is not a notebook (its JSON is not an object)")
    return notebook


def _dump_like(notebook: dict, original: str) -> str:
    """Write ``notebook`` as JSON with the indentation, escaping and final newline of
    ``original`` (key order is the one read, so it is kept too)."""
    second_line = original.split("\n", 2)[1] if original.count("\n") >= 2 else ""
    indent = len(second_line) - len(second_line.lstrip(" ")) or 1
    ascii_only = original.isascii() and "\\u" in original
    text = json.dumps(notebook, indent=indent, ensure_ascii=ascii_only)
    return text + "\n" if original.endswith("\n") else text


def cells_digest(text: str) -> str | None:
    """A fingerprint of a notebook's cells (kind and text), or None if it is not a notebook.

    Outputs, execution counts and metadata do not count: running a notebook leaves it the
    same, editing a cell does not.

    Examples
    --------
    >>> ran = '{"cells": [{"cell_type": "code", "source": "1", "outputs": ["1"]}]}'
    >>> cells_digest(ran) == cells_digest('{"cells": [{"cell_type": "code", "source": "1"}]}')
    True
    >>> cells_digest("not json") is None
    True
    """
    try:
        cells = json.loads(text)["cells"]
        content = [[cell["cell_type"], _source_text(cell)] for cell in cells]
    except (ValueError, KeyError, TypeError):
        return None
    return hashlib.sha256(json.dumps(content).encode("utf-8")).hexdigest()


# ----- the course, read once ---------------------------------------------------------------


@dataclass(frozen=True)
class EditionNotebook:
    """One notebook's edition: its file text, its solutions, its exercise ids in order, and
    the wording in it meant for other editions (:func:`foreign_wording`)."""

    text: str
    solutions: dict[str, str]
    exercises: list[str]
    foreign_wording: list[str]


def read_course(source_dir: Path | str, edition: str = "student") -> dict[str, EditionNotebook]:
    """The ``edition`` of every ``*.ipynb`` in ``source_dir``, by file name, all checked first.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     read_course(folder)
    {}
    """
    source_dir = Path(source_dir)
    if not source_dir.is_dir():
        raise FileNotFoundError(f"no folder of notebooks at {source_dir}")
    course = {}
    for path in sorted(source_dir.glob("*.ipynb")):
        text, solutions = edition_text(path.read_text(encoding="utf-8"), str(path), edition)
        notebook = _parse(text, str(path))
        exercises = list(exercise_cells(notebook))
        wording = [f"{path.name}: {line}" for line in foreign_wording(notebook, edition)]
        course[path.name] = EditionNotebook(text, solutions, exercises, wording)
    return course


def _warnings(course: dict[str, EditionNotebook]) -> list[str]:
    """One line per cell of the edition that says what is meant for another edition."""
    return [f"warning: {line}" for notebook in course.values() for line in notebook.foreign_wording]


def _exercise_map(course: dict[str, EditionNotebook]) -> dict[str, list[str]]:
    return {Path(name).stem: notebook.exercises for name, notebook in course.items()}


def _write_json(path: Path, data: object) -> None:
    """Write JSON whole or not at all, and only when it changed."""
    write_if_changed(path, json.dumps(data, indent=1, ensure_ascii=False) + "\n")


def _check_target(source_dir: Path, target_dir: Path) -> None:
    if target_dir.resolve() == source_dir.resolve():
        raise ValueError(
            f"an edition must go to a folder of its own, not over the solutions in {source_dir}"
        )


def _write_marker(target_dir: Path, edition: str, course: dict[str, EditionNotebook]) -> None:
    marker = {"edition": edition, "exercises": _exercise_map(course)}
    _write_json(target_dir / STATE_FOLDER / EDITION_FILE, marker)


# ----- the student's edition ---------------------------------------------------------------


def write_student_edition(source_dir: Path | str, target_dir: Path | str) -> list[Path]:
    """Write the student's edition of every notebook of ``source_dir`` into ``target_dir``.

    Every notebook is checked before anything is written, so a marker error leaves the
    target folder as it was. The target is rewritten every time: it is for handing out,
    not for working in. No solutions are written anywhere. Wording meant for other
    editions (:func:`foreign_wording`) is reported on stderr, one line a cell.

    Returns
    -------
    list of Path
        The notebooks written, in name order.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     write_student_edition(folder, Path(folder) / "student")
    []
    """
    source_dir, target_dir = Path(source_dir), Path(target_dir)
    course = read_course(source_dir, "student")
    _check_target(source_dir, target_dir)
    for line in _warnings(course):
        print(line, file=sys.stderr)
    written = []
    for name, notebook in course.items():
        target = target_dir / name
        write_atomically(target, notebook.text)
        written.append(target)
    _write_marker(target_dir, "student", course)
    return written


# ----- the learner's edition ---------------------------------------------------------------


def build_learner_edition(source_dir: Path | str, target_dir: Path | str) -> list[str]:
    """Build or update the learner's edition in ``target_dir``, never losing their work.

    See the module's docstring for what happens to each notebook. The worked solutions go
    to ``target_dir/.quatlesson/solutions.json``; ``progress.json`` is not touched. A second
    build of the same folder started meanwhile waits for this one to finish.

    Returns
    -------
    list of str
        One line for each notebook that needs the learner's attention (a course update
        written beside their own, a notebook kept aside), a warning for each cell that says
        what is meant for another edition (:func:`foreign_wording`), then a one-line summary.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     summary = build_learner_edition(folder, Path(folder) / "learn")[-1]
    >>> print(summary.split(": ", 1)[1])
    the learner's edition, 0 notebooks (nothing changed)
    """
    source_dir, target_dir = Path(source_dir), Path(target_dir)
    course = read_course(source_dir, "learner")
    _check_target(source_dir, target_dir)
    waiting = f"Another build of {target_dir} is running: waiting for it to finish."
    with locked(target_dir / STATE_FOLDER / BUILD_LOCK, waiting):
        return _build_learner_edition(course, target_dir)


def _build_learner_edition(course: dict[str, EditionNotebook], target_dir: Path) -> list[str]:
    """The build itself, holding the folder's build lock."""
    built = _read_built(target_dir)
    servers = jupyter_servers_on(target_dir)
    lines, counts = _warnings(course), {}
    for name, notebook in course.items():
        what, record, line = _update_one(target_dir, name, notebook.text, built.get(name), servers)
        if built.get(name) != record:
            built[name] = record
            _write_json(target_dir / STATE_FOLDER / BUILT_FILE, built)  # one notebook at a time
        counts[what] = counts.get(what, 0) + 1
        if line:
            lines.append(line)
    solutions = {
        exercise: {"notebook": Path(name).stem, "code": code}
        for name, notebook in course.items()
        for exercise, code in notebook.solutions.items()
    }
    _write_json(target_dir / STATE_FOLDER / SOLUTIONS_FILE, solutions)
    _write_json(target_dir / STATE_FOLDER / BUILT_FILE, built)
    _write_marker(target_dir, "learner", course)
    done = ", ".join(f"{n} {what}" for what, n in counts.items() if what != "kept")
    summary = f"{len(course)} notebooks ({done or 'nothing changed'})"
    lines.append(f"{target_dir}: the learner's edition, {summary}")
    return lines


def _read_built(target_dir: Path) -> dict[str, dict]:
    """What the last build wrote: {name: {"written": digest, "course": digest}}.

    A missing or unreadable record counts as "nothing known", which keeps every notebook
    already there as the learner's own: the safe side.
    """
    try:
        built = json.loads((target_dir / STATE_FOLDER / BUILT_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return built if isinstance(built, dict) else {}


def _update_one(
    target_dir: Path, name: str, text: str, record: object, servers: list[dict]
) -> tuple[str, dict, str]:
    """Bring one notebook of the learner's edition up to date.

    Returns what happened ("added", "restored", "rebuilt", "refreshed", "kept", "updated
    beside"), the new record for built.json, and a line for the learner when they must know.
    ``servers`` are the Jupyter servers serving ``target_dir``: with one, nothing is
    refreshed in place.
    """
    record = record if isinstance(record, dict) else {}
    path = target_dir / name
    new = cells_digest(text)
    if not path.exists():
        write_atomically(path, text)
        return ("restored" if record else "added"), {"written": new, "course": new}, ""
    current = _cells_on_disk(path)
    if current is None:
        aside = keep_aside(path, UNREADABLE_MARK)
        write_atomically(path, text)
        line = (
            f"{path} could not be read as a notebook: it is kept as {aside.name}, "
            "and the course's version is back in its place"
        )
        return "rebuilt", {"written": new, "course": new}, line
    if current == new:  # the course's version: also after a build stopped half-way
        return "kept", {"written": new, "course": new}, ""
    changed_by_learner = current != record.get("written")
    if new == record.get("course"):
        return "kept", record, ""
    if not changed_by_learner and not servers:
        write_atomically(path, text)
        return "refreshed", {"written": new, "course": new}, ""
    beside = _write_beside(path, text)
    if changed_by_learner:
        line = f"{path} has your changes, so the course's new version of it is beside it: {beside}"
        return "updated beside", {"written": record.get("written"), "course": new}, line
    # Not recorded as done: the next build with JupyterLab closed refreshes it in place.
    line = (
        f"{path} may be open in the JupyterLab serving {target_dir} (process "
        f"{servers[0]['pid']}), so the course's new version of it is beside it: {beside}; "
        "run make lab again once that JupyterLab is stopped to have it in place"
    )
    return "updated beside", record, line


def _cells_on_disk(path: Path) -> str | None:
    """The :func:`cells_digest` of the notebook at ``path``; None if it cannot be read."""
    try:
        return cells_digest(path.read_text(encoding="utf-8", errors="replace"))
    except OSError:
        return None


def _write_beside(path: Path, text: str) -> str:
    """Write the course's ``text`` beside ``path``, unless a copy beside has its cells
    already; return that copy's file name."""
    wanted = cells_digest(text)
    for update in sorted(path.parent.glob(f"{path.stem}{UPDATE_MARK}*{path.suffix}")):
        if _cells_on_disk(update) == wanted:
            return update.name
    beside = free_name(path, UPDATE_MARK)
    write_atomically(beside, text)
    return beside.name


# ----- Jupyter servers serving a folder ----------------------------------------------------


def jupyter_servers_on(folder: Path | str) -> list[dict]:
    """The running Jupyter servers whose root folder is ``folder`` or a folder holding it.

    Each Jupyter server writes ``jpserver-<pid>.json`` (``nbserver-`` for the classic
    Notebook) in Jupyter's runtime folder (``jupyter --runtime-dir``), saying its
    ``root_dir`` and its ``pid``, and removes it when it stops. A file whose process is
    gone was left by a server that was killed: it does not count.

    Returns
    -------
    list of dict
        Each server's file, as read (``url``, ``root_dir``, ``pid``, ...).

    Examples
    --------
    >>> jupyter_servers_on("/no/such/folder/learn")
    []
    """
    runtime = _runtime_folder()
    folder = Path(folder).resolve()
    servers = []
    for pattern in SERVER_FILES if runtime else ():
        for info_file in sorted(runtime.glob(pattern)):
            try:
                info = json.loads(info_file.read_text(encoding="utf-8"))
                root = Path(info.get("root_dir") or info["notebook_dir"]).resolve()
                pid = int(info["pid"])
            except (OSError, ValueError, KeyError, TypeError, AttributeError):
                continue  # being written, or not a server's file
            if (root == folder or root in folder.parents) and _running(pid):
                servers.append(info)
    return servers


def _runtime_folder() -> Path | None:
    """Jupyter's runtime folder (``$JUPYTER_RUNTIME_DIR`` if set), None without Jupyter."""
    try:
        from jupyter_core.paths import jupyter_runtime_dir
    except ImportError:
        return None
    return Path(jupyter_runtime_dir())


def _running(pid: int) -> bool:
    """True while process ``pid`` runs (or may run: on Windows it is not asked)."""
    if pid <= 0:
        return False
    if sys.platform == "win32":
        return True  # os.kill would stop it there; counting it as running is the safe side
    try:
        os.kill(pid, 0)  # signal 0: only asks whether it exists
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # another user's process
    return True


# ----- which edition a folder holds (used by hint, solution, progress) ---------------------


@dataclass(frozen=True)
class Edition:
    """The edition a folder holds, and its exercises by notebook (file stem, in order)."""

    kind: str
    folder: Path
    exercises: dict[str, list[str]]


def read_edition(folder: Path | str) -> Edition:
    """Which edition ``folder`` holds, from its ``.quatlesson/edition.json``.

    Without that file (``notebooks/`` itself, or a hand-out's copy) the notebooks of the
    folder are read: with solutions in them it is the teacher's edition, else the student's.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     read_edition(folder).kind
    'student'
    """
    folder = Path(folder)
    try:
        marker = json.loads((folder / STATE_FOLDER / EDITION_FILE).read_text(encoding="utf-8"))
        if marker["edition"] in EDITIONS and isinstance(marker["exercises"], dict):
            return Edition(marker["edition"], folder, marker["exercises"])
    except (OSError, ValueError, KeyError, TypeError):
        pass
    exercises, solutions = {}, False
    for path in sorted(folder.glob("*.ipynb")):
        if UPDATE_MARK in path.name or UNREADABLE_MARK in path.name:
            continue
        try:
            notebook = json.loads(path.read_text(encoding="utf-8"))
            exercises[path.stem] = list(exercise_cells(notebook))
            solutions = solutions or bool(solution_cells(notebook))
        except (OSError, ValueError, AttributeError, TypeError):
            continue  # not a notebook: it has no exercises
    return Edition("teacher" if solutions else "student", folder, exercises)


# ----- command line ------------------------------------------------------------------------

USAGE = "usage: python -m quatlesson.course.editions {learner|student} SOURCE_DIR TARGET_DIR"


def main(arguments: list[str] | None = None) -> int:
    """Command line: ``python -m quatlesson.course.editions learner|student SOURCE TARGET``."""
    arguments = sys.argv[1:] if arguments is None else arguments
    if len(arguments) != 3 or arguments[0] not in ("learner", "student"):
        print(USAGE, file=sys.stderr)
        return 2
    edition, source, target = arguments
    try:
        if edition == "learner":
            lines = build_learner_edition(source, target)
        else:
            written = write_student_edition(source, target)
            lines = [f"{target}: the student's edition, {len(written)} notebooks"]
    except (ValueError, FileNotFoundError) as error:
        print(f"editions: {error}", file=sys.stderr)
        return 1
    except OSError as error:  # a folder that cannot be written: say so in one line
        print(
            f"editions: cannot write the {edition}'s edition in {target}: {error}", file=sys.stderr
        )
        return 1
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
