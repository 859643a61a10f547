"""Finding the submissions to grade, reading them safely, and finding their exercises.

A folder of submissions is either flat (``alice.ipynb``, ``bob.ipynb``: a student is a
file's stem) or nbgrader's layout, ``submitted/<student>/<assignment>/*.ipynb`` (a student
is the folder's name). An exercise cell is a code cell that calls
``check("<id>", answer)``; the exercises a notebook should have are those of the teacher's
notebook it is a copy of (the one with the same file name, or else the one with which it
shares the most exercises), so a deleted exercise cell still counts, as 0.

Examples
--------
>>> exercise_calls('answer = 1\\ncheck("rotate-2d", answer)')
[('rotate-2d', 'answer')]
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

#: A submission larger than this is not read (no notebook of the course comes close).
MAX_NOTEBOOK_BYTES = 50 * 1024 * 1024

#: Files that nbgrader and Jupyter put beside submissions, which are not submissions.
NOT_SUBMISSIONS = {"timestamp.txt", ".ipynb_checkpoints", ".DS_Store"}

_CHECK_CALL = re.compile(
    r"^\s*check\(\s*(?P<quote>[\"'])(?P<id>[\w.-]+)(?P=quote)\s*,\s*(?P<argument>.+?)\s*\)\s*$",
    re.MULTILINE,
)


class NotANotebook(ValueError):
    """A submitted file that cannot be read as a notebook; the message says why."""


@dataclass(frozen=True)
class Submission:
    """One submitted file: whose it is, and where."""

    student: str
    path: Path


# ----- finding them ------------------------------------------------------------------------


def find_submissions(folder: Path) -> list[Submission]:
    """Every submission in ``folder``, flat or in nbgrader's layout, in name order.

    In a flat folder every file counts (a file that is not a notebook gets its row, saying
    so); in nbgrader's layout, the notebooks in each student's folders.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = (Path(folder) / "alice.ipynb").write_text("{}")
    ...     [s.student for s in find_submissions(Path(folder))]
    ['alice']
    """
    if not folder.is_dir():
        raise FileNotFoundError(
            f"no folder of submissions at {folder}: give the folder holding the notebooks, "
            "e.g. make grade SUBMISSIONS=path/to/folder"
        )
    if folder.name != "submitted" and (folder / "submitted").is_dir():
        return find_submissions(folder / "submitted")  # an nbgrader course folder
    found = []
    for entry in sorted(folder.iterdir()):
        if entry.name in NOT_SUBMISSIONS or entry.name.startswith("."):
            continue
        if entry.is_dir():  # nbgrader: <student>/<assignment>/*.ipynb, or <student>/*.ipynb
            notebooks = sorted(entry.glob("*.ipynb")) + sorted(entry.glob("*/*.ipynb"))
            found += [Submission(entry.name, path) for path in notebooks] or [
                Submission(entry.name, entry)
            ]
        else:
            found.append(Submission(entry.stem, entry))
    return found


# ----- reading one -------------------------------------------------------------------------


def read_code_cells(path: Path) -> list[str]:
    """The code of each code cell of the notebook at ``path``, in order.

    Stored outputs are not read. Raises :class:`NotANotebook`, saying what is wrong.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     bad = Path(folder) / "x.ipynb"
    ...     _ = bad.write_text("{ not json")
    ...     read_code_cells(bad)
    Traceback (most recent call last):
    ...
    quatlesson.course.grade_submissions.NotANotebook: not a notebook: not valid JSON (line 1)
    """
    if path.is_dir():
        raise NotANotebook("no notebook (.ipynb) in this folder")
    if path.suffix != ".ipynb":
        raise NotANotebook(f"not a notebook: a {path.suffix or 'plain'} file, not .ipynb")
    if path.stat().st_size > MAX_NOTEBOOK_BYTES:
        raise NotANotebook(f"not read: larger than {MAX_NOTEBOOK_BYTES // 2**20} MB")
    try:
        notebook = json.loads(path.read_bytes().decode("utf-8"))
    except UnicodeDecodeError:
        raise NotANotebook("not a notebook: not text (UTF-8)") from None
    except json.JSONDecodeError as error:
        raise NotANotebook(f"not a notebook: not valid JSON (line {error.lineno})") from None
    except RecursionError:
        raise NotANotebook("not a notebook: JSON nested too deep") from None
    cells = notebook.get("cells") if isinstance(notebook, dict) else None
    if not isinstance(cells, list):
        raise NotANotebook("not a notebook: the JSON has no list of cells")
    if not cells:
        raise NotANotebook("an empty notebook: it has no cells")
    return [_source(cell) for cell in cells if isinstance(cell, dict) and _is_code(cell)]


def _is_code(cell: dict) -> bool:
    return cell.get("cell_type") == "code"


def _source(cell: dict) -> str:
    source = cell.get("source", "")
    if isinstance(source, list):
        return "".join(line for line in source if isinstance(line, str))
    return source if isinstance(source, str) else ""


def exercise_calls(code: str) -> list[tuple[str, str]]:
    """The ``(exercise id, argument)`` of each ``check("<id>", argument)`` line of a cell.

    Examples
    --------
    >>> exercise_calls("check('compose', q_y * q_x)")
    [('compose', 'q_y * q_x')]
    >>> exercise_calls("print('no check here')")
    []
    """
    return [(found["id"], found["argument"]) for found in _CHECK_CALL.finditer(code)]


# ----- the teacher's notebooks: which exercises to expect ----------------------------------


def teacher_exercises(folder: Path) -> dict[str, list[str]]:
    """For each teacher's notebook in ``folder``, by file name, its exercise ids in order.

    Examples
    --------
    >>> from quatlesson.course.grade_submissions import REPOSITORY_NOTEBOOKS
    >>> teacher_exercises(REPOSITORY_NOTEBOOKS)["00_start_here.ipynb"][:2]
    ['dot-product', 'cross-product']
    """
    if not folder.is_dir():
        raise FileNotFoundError(
            f"no teacher's notebooks at {folder}: give the folder of the course's notebooks "
            "with --notebooks"
        )
    exercises = {}
    for path in sorted(folder.glob("*.ipynb")):
        ids = [id for code in read_code_cells(path) for id, _ in exercise_calls(code)]
        if ids:
            exercises[path.name] = list(dict.fromkeys(ids))
    return exercises


def matching_notebook(name: str, found_ids: list[str], teacher: dict[str, list[str]]) -> str:
    """The teacher's notebook a submission is a copy of: the same file name, or else the
    one with which it shares the most exercises; ``""`` when it shares none.

    Examples
    --------
    >>> teacher = {"01.ipynb": ["a", "b"], "02.ipynb": ["c"]}
    >>> matching_notebook("alice.ipynb", ["c"], teacher)
    '02.ipynb'
    >>> matching_notebook("01.ipynb", [], teacher)
    '01.ipynb'
    """
    if name in teacher:
        return name
    shared = {notebook: len(set(ids) & set(found_ids)) for notebook, ids in teacher.items()}
    best = max(shared, key=shared.get, default="")
    return best if best and shared[best] else ""


#: The teacher's notebooks of this repository (when the package is used from a clone).
REPOSITORY_NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
