"""Finding the submissions to grade, reading them safely, and finding their exercises.

A folder of submissions is either flat (``alice.ipynb``, ``bob.ipynb``: a student is a
file's stem) or nbgrader's layout, ``submitted/<student>/<assignment>/*.ipynb`` (a student
is the folder's name). A file is opened only if it is a regular file: a link, a named pipe
or a device gets a row saying so, and so does a file or folder that cannot be read.

An exercise cell is a code cell that calls ``check("<id>", answer)``, found in the cell's
syntax tree (so comments, layout and ``print(check(...))`` change nothing); the exercises a
notebook should have are those of the teacher's notebook it is a copy of (the one with the
same file name, or else the one with which it shares the most exercises), so a deleted
exercise cell still counts, as 0.

Examples
--------
>>> exercise_calls('answer = 1\\ncheck("rotate-2d", answer)')
[('rotate-2d', 'answer')]
"""

from __future__ import annotations

import ast
import json
import os
import re
import stat
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from quatlesson.course.editions import declares_variants

#: A submission larger than this is not read (no notebook of the course comes close).
MAX_NOTEBOOK_BYTES = 50 * 1024 * 1024

#: Files that nbgrader and Jupyter put beside submissions, which are not submissions.
NOT_SUBMISSIONS = {"timestamp.txt", ".ipynb_checkpoints", ".DS_Store", "grading.toml"}

#: The file nbgrader writes beside each collected assignment: when it was handed in.
TIMESTAMP_FILE = "timestamp.txt"

#: What a submission that is a link gets, instead of being read.
A_LINK = "a link, not a notebook: hand in the notebook itself"


class NotANotebook(ValueError):
    """A submitted file that cannot be read as a notebook; the message says why."""


@dataclass(frozen=True)
class Submission:
    """One submitted file: whose it is, where, why it could not be found (if so), and
    when it was handed in, when nbgrader's ``timestamp.txt`` says so."""

    student: str
    path: Path
    problem: str = ""
    handed_in: datetime | None = None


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
    try:
        entries = _entries(folder)
    except OSError as error:
        raise FileNotFoundError(
            f"the folder of submissions {folder} could not be read ({_reason(error)})"
        ) from None
    found = []
    for entry in entries:
        if _is_folder(entry):  # nbgrader: <student>/<assignment>/*.ipynb, or <student>/*.ipynb
            found += _student_folder(Path(entry.path))
        else:
            found.append(Submission(Path(entry.name).stem, Path(entry.path)))
    return found


def _entries(folder: Path) -> list[os.DirEntry]:
    """The entries of ``folder`` that may be submissions, in name order."""
    with os.scandir(folder) as scanned:
        entries = [entry for entry in scanned if entry.name not in NOT_SUBMISSIONS]
    return sorted((e for e in entries if not e.name.startswith(".")), key=lambda e: e.name)


def _is_folder(entry: os.DirEntry) -> bool:
    """A real folder: a link to one is not followed (it is a submission, refused as a link)."""
    try:
        return entry.is_dir(follow_symlinks=False)
    except OSError:
        return False


def _student_folder(folder: Path) -> list[Submission]:
    """The notebooks of one student's folder and of its assignment folders; the folder
    itself (which then gets a row saying why) when it has none or cannot be read."""
    try:
        entries = _entries(folder)
        notebooks = [Path(e.path) for e in entries if e.name.endswith(".ipynb")]
        for assignment in (Path(e.path) for e in entries if _is_folder(e)):
            notebooks += [Path(e.path) for e in _entries(assignment) if e.name.endswith(".ipynb")]
    except OSError as error:
        problem = f"this folder could not be read ({_reason(error)})"
        return [Submission(folder.name, folder, problem)]
    found = [Submission(folder.name, path, "", read_timestamp(path.parent)) for path in notebooks]
    return found or [Submission(folder.name, folder)]  # its row says it has no notebook


def hand_in_times(submissions: list[Submission]) -> dict[str, datetime]:
    """When each student handed in, where nbgrader's ``timestamp.txt`` says (their latest).

    Examples
    --------
    >>> hand_in_times([Submission("ann", Path("a.ipynb"), "", datetime(2026, 12, 20))])
    {'ann': datetime.datetime(2026, 12, 20, 0, 0)}
    """
    times: dict[str, datetime] = {}
    for submission in submissions:
        if submission.handed_in:
            earlier = times.get(submission.student, submission.handed_in)
            times[submission.student] = max(earlier, submission.handed_in)
    return times


def read_timestamp(folder: Path) -> datetime | None:
    """When nbgrader says the assignment in ``folder`` was handed in: its ``timestamp.txt``
    (``2026-12-20 22:15:03.123456 UTC``; a time without a zone is UTC, as in nbgrader), or
    ``None`` when there is none or it cannot be read.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = (Path(folder) / "timestamp.txt").write_text("2026-12-20 22:15:03.5 UTC")
    ...     print(read_timestamp(Path(folder)))
    2026-12-20 22:15:03.500000+00:00
    """
    try:
        text = _read_regular_file(folder / TIMESTAMP_FILE, suffix=".txt")[:100].decode()
    except (OSError, NotANotebook, UnicodeDecodeError):
        return None
    return parse_time(text)


def parse_time(text: str) -> datetime | None:
    """A time as nbgrader or a teacher writes it, with its zone (UTC when none is given);
    ``None`` when it is not one.

    Examples
    --------
    >>> print(parse_time("2026-12-20T23:59:00+01:00"), parse_time("2026-12-20 22:00 UTC"))
    2026-12-20 23:59:00+01:00 2026-12-20 22:00:00+00:00
    >>> parse_time("last Tuesday") is None
    True
    """
    text = text.strip().removesuffix("UTC").removesuffix("GMT").strip()
    try:
        time = datetime.fromisoformat(text)
    except ValueError:
        return None
    return time if time.tzinfo else time.replace(tzinfo=UTC)


def _reason(error: OSError) -> str:
    """What went wrong, in the system's words (``Permission denied``)."""
    return error.strerror or type(error).__name__


# ----- reading one -------------------------------------------------------------------------


def read_cells(path: Path) -> list[dict]:
    """Every cell of the notebook at ``path`` (each a dict, as stored), in order.

    Raises :class:`NotANotebook`, saying what is wrong.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = (Path(folder) / "x.ipynb").write_text('{"cells": [{"cell_type": "code"}]}')
    ...     read_cells(Path(folder) / "x.ipynb")
    [{'cell_type': 'code'}]
    """
    try:
        notebook = json.loads(read_notebook_bytes(path).decode("utf-8"))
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
    return [cell for cell in cells if isinstance(cell, dict)]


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
    return [_source(cell) for cell in read_cells(path) if _is_code(cell)]


def read_notebook_bytes(path: Path) -> bytes:
    """The bytes of the submitted file at ``path``, read only if it is a regular file.

    A link (even to a notebook), a folder, a named pipe or a device is not opened for
    reading, and a file larger than ``MAX_NOTEBOOK_BYTES`` is not read to its end. Raises
    :class:`NotANotebook`, saying what the file is or what went wrong (never ``OSError``).

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     link = Path(folder) / "x.ipynb"
    ...     link.symlink_to("/dev/zero")
    ...     try:
    ...         read_notebook_bytes(link)
    ...     except NotANotebook as problem:
    ...         print(problem)
    a link, not a notebook: hand in the notebook itself
    """
    try:
        return _read_regular_file(path)
    except OSError as error:
        raise NotANotebook(f"not read: {_reason(error)}") from None


def _read_regular_file(path: Path, suffix: str = ".ipynb") -> bytes:
    _refuse_unless_regular(path, os.lstat(path).st_mode, suffix)  # what it is, before opening
    # Not following a link, and not waiting for a writer if it became a pipe meanwhile.
    flags = os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC
    descriptor = os.open(path, flags)
    try:
        _refuse_unless_regular(path, os.fstat(descriptor).st_mode, suffix)  # what was opened
        content = _read_at_most(descriptor, MAX_NOTEBOOK_BYTES + 1)
    finally:
        os.close(descriptor)
    if len(content) > MAX_NOTEBOOK_BYTES:
        raise NotANotebook(f"not read: larger than {MAX_NOTEBOOK_BYTES // 2**20} MB")
    return content


def _refuse_unless_regular(path: Path, mode: int, suffix: str = ".ipynb") -> None:
    if stat.S_ISLNK(mode):
        raise NotANotebook(A_LINK)
    if stat.S_ISDIR(mode):
        raise NotANotebook("no notebook (.ipynb) in this folder")
    if path.suffix != suffix:
        raise NotANotebook(f"not a notebook: a {path.suffix or 'plain'} file, not .ipynb")
    if not stat.S_ISREG(mode):
        kind = "a named pipe" if stat.S_ISFIFO(mode) else "a device or socket"
        raise NotANotebook(f"not a notebook: {kind}, not a file")


def _read_at_most(descriptor: int, size: int) -> bytes:
    chunks, left = [], size
    while left > 0:
        chunk = os.read(descriptor, min(left, 1 << 20))
        if not chunk:
            break
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)


def _is_code(cell: dict) -> bool:
    return cell.get("cell_type") == "code"


def _source(cell: dict) -> str:
    source = cell.get("source", "")
    if isinstance(source, list):
        return "".join(line for line in source if isinstance(line, str))
    return source if isinstance(source, str) else ""


@dataclass(frozen=True)
class CheckCall:
    """One ``check("<id>", answer)`` call of a cell: the exercise id, the answer's source,
    and where the answer is, as offsets ``start`` and ``end`` in the cell's UTF-8 bytes."""

    exercise_id: str
    answer: str
    start: int
    end: int


def check_calls(code: str) -> list[CheckCall]:
    """Every call of ``check`` in ``code`` whose exercise id is written out as text, in the
    order of the code.

    Read from the cell's syntax tree, so a comment, a ``;``, ``print(check(...))``,
    ``x = check(...)``, keyword arguments and any layout are all the same call. A cell that
    is not valid Python has none (it raises an error when run anyway).

    Examples
    --------
    >>> call, = check_calls('print(check(exercise_id="compose", answer=q))  # done')
    >>> call.exercise_id, call.answer, call.start, call.end
    ('compose', 'q', 42, 43)
    >>> check_calls("check(name, 1)"), check_calls("check('compose', ")
    ([], [])
    """
    try:
        tree = ast.parse(code)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return []  # ValueError: a null character; RecursionError: nested too deep
    source = code.encode("utf-8", "surrogatepass")
    starts = _line_starts(source)
    found = [_check_call(node, source, starts) for node in ast.walk(tree) if _is_check(node)]
    return sorted((call for call in found if call is not None), key=lambda call: call.start)


def exercise_calls(code: str) -> list[tuple[str, str]]:
    """The ``(exercise id, answer's source)`` of each ``check("<id>", answer)`` of a cell.

    Examples
    --------
    >>> exercise_calls("check('compose', q_y * q_x)  # my answer")
    [('compose', 'q_y * q_x')]
    >>> exercise_calls("print('no check here')")
    []
    """
    return [(call.exercise_id, call.answer) for call in check_calls(code)]


def _is_check(node: ast.AST) -> bool:
    """A call of ``check`` or ``something.check``."""
    if not isinstance(node, ast.Call):
        return False
    function = node.func
    return (isinstance(function, ast.Name) and function.id == "check") or (
        isinstance(function, ast.Attribute) and function.attr == "check"
    )


def _check_call(call: ast.Call, source: bytes, starts: list[int]) -> CheckCall | None:
    exercise_id = _argument(call, 0, "exercise_id")
    answer = _argument(call, 1, "answer")
    if not (isinstance(exercise_id, ast.Constant) and isinstance(exercise_id.value, str)):
        return None
    if answer is None:
        return None
    start = starts[answer.lineno - 1] + answer.col_offset
    end = starts[answer.end_lineno - 1] + answer.end_col_offset
    text = source[start:end].decode("utf-8", "surrogatepass")
    return CheckCall(exercise_id.value, text, start, end)


def _argument(call: ast.Call, position: int, keyword: str) -> ast.expr | None:
    """The argument of ``call`` at ``position`` or named ``keyword``, if it is plain to see."""
    if any(isinstance(argument, ast.Starred) for argument in call.args[: position + 1]):
        return None  # check(*arguments): which one is which is not known before running
    if position < len(call.args):
        return call.args[position]
    return next((named.value for named in call.keywords if named.arg == keyword), None)


def _line_starts(source: bytes) -> list[int]:
    """The offset of each line's start, the lines ending as Python's parser ends them."""
    return [0] + [found.end() for found in re.finditer(rb"\r\n|\r|\n", source)]


# ----- the student's line -------------------------------------------------------------------


def student_line(cells: list[str]) -> object:
    """What the submission's ``student = ...`` line says (the first such line of its code
    cells, read from the syntax tree, never run); ``None`` when there is none, it says
    ``None``, or it is not written out as a constant.

    Examples
    --------
    >>> student_line(["import math", 'student = "Bob"  # write your name', "use_student(student)"])
    'Bob'
    >>> student_line(["student = None"]), student_line(["student = input()"]), student_line([])
    (None, None, None)
    >>> student_line(["%matplotlib inline\\nstudent = 'bob'"])  # IPython's %magics left out
    'bob'
    """
    for code in cells:
        plain = "\n".join(
            "" if line.lstrip().startswith(("%", "!")) else line for line in code.splitlines()
        )
        try:
            tree = ast.parse(plain)
        except (SyntaxError, ValueError, RecursionError, MemoryError):
            continue
        for node in tree.body:
            if isinstance(node, ast.Assign) and [
                getattr(target, "id", None) for target in node.targets
            ] == ["student"]:
                return node.value.value if isinstance(node.value, ast.Constant) else None
    return None


# ----- the teacher's notebooks: which exercises to expect ----------------------------------


class TeacherExercises(dict):
    """The exercise ids of each teacher's notebook, by file name (a ``dict``), and
    ``with_variants``: the notebooks that declare variants, whose students are each judged
    on their own numbers (metadata ``{"quatlesson": {"variants": true}}``).

    Examples
    --------
    >>> TeacherExercises({"09.ipynb": ["ps-inverse"]}, {"09.ipynb"}).with_variants
    frozenset({'09.ipynb'})
    """

    def __init__(self, exercises: dict[str, list[str]], with_variants: object = ()) -> None:
        super().__init__(exercises)
        self.with_variants = frozenset(with_variants)


def judged_on_variants(teacher: dict[str, list[str]], notebook: str) -> bool:
    """True when the teacher's ``notebook`` declares variants (see :class:`TeacherExercises`;
    a plain dict declares none).

    Examples
    --------
    >>> judged_on_variants({"09.ipynb": []}, "09.ipynb")
    False
    """
    return notebook in getattr(teacher, "with_variants", ())


def teacher_exercises(folder: Path) -> TeacherExercises:
    """For each teacher's notebook in ``folder``, by file name, its exercise ids in the
    order of their exercise cells (as the notebook numbers its problems), and which of
    them declare variants.

    Examples
    --------
    >>> from quatlesson.course.grade_submissions import REPOSITORY_NOTEBOOKS
    >>> teacher_exercises(REPOSITORY_NOTEBOOKS)["00_start_here.ipynb"][:2]
    ['dot-product', 'cross-product']
    """
    exercises, with_variants = {}, set()
    for path in _teacher_notebooks(folder):
        named = exercise_headings(read_cells(path))
        if named:
            exercises[path.name] = list(named)
        if _declares_variants(path):
            with_variants.add(path.name)
    return TeacherExercises(exercises, with_variants)


def _declares_variants(path: Path) -> bool:
    try:
        return declares_variants(json.loads(read_notebook_bytes(path)))
    except (NotANotebook, ValueError, AttributeError):
        return False


def exercise_names(folder: Path) -> dict[str, str]:
    """Each exercise id of the teacher's notebooks in ``folder``, with its name as the
    notebook gives it: the heading nearest above its exercise cell ("Problem 4 · Two
    turns, in order").

    Examples
    --------
    >>> from quatlesson.course.grade_submissions import REPOSITORY_NOTEBOOKS
    >>> exercise_names(REPOSITORY_NOTEBOOKS)["ps-composition-order"]
    'Problem 4 · Two turns, in order'
    """
    names = {}
    for path in _teacher_notebooks(folder):
        names |= exercise_headings(read_cells(path))
    return names


def expected_errors(folder: Path) -> dict[str, set[str]]:
    """For each teacher's notebook in ``folder``, the code of its cells tagged
    ``raises-exception``: cells that show an error on purpose, so that the same error in
    a student's copy of the cell is not theirs.

    Examples
    --------
    >>> from quatlesson.course.grade_submissions import REPOSITORY_NOTEBOOKS
    >>> expected_errors(REPOSITORY_NOTEBOOKS)["05_sample_question.ipynb"]
    {'q.rotate((1, 0, 0))'}
    """
    expected = {}
    for path in _teacher_notebooks(folder):
        tagged = {_source(cell).strip() for cell in read_cells(path) if _raises_on_purpose(cell)}
        if tagged:
            expected[path.name] = tagged
    return expected


def _teacher_notebooks(folder: Path) -> list[Path]:
    if not folder.is_dir():
        raise FileNotFoundError(
            f"no teacher's notebooks at {folder}: give the folder of the course's notebooks "
            "with --notebooks"
        )
    return sorted(folder.glob("*.ipynb"))


def _raises_on_purpose(cell: dict) -> bool:
    tags = cell.get("metadata", {}).get("tags", [])
    return _is_code(cell) and isinstance(tags, list) and "raises-exception" in tags


#: A line of markdown that is a heading: ``## Problem 4 · Two turns, in order``.
HEADING = re.compile(r"^#{1,6}\s+(.+?)\s*#*\s*$", re.MULTILINE)


def exercise_headings(cells: list[dict]) -> dict[str, str]:
    """The exercise ids of a notebook's ``cells``, in the order of their exercise cells,
    each with the heading nearest above that cell (its math's ``$`` signs dropped).

    An exercise's cell is the one holding its solution (``### BEGIN SOLUTION``, or the
    student's ``answer = ...``); a cell that only shows how ``check`` works does not count.

    Examples
    --------
    >>> cells = [{"cell_type": "markdown", "source": "## Problem 1 · $q$ and $-q$"},
    ...          {"cell_type": "code", "source": 'check("other", 1)'},
    ...          {"cell_type": "markdown", "source": "## Problem 2 · Order"},
    ...          {"cell_type": "code", "source": 'answer = 2\\ncheck("other", answer)'}]
    >>> exercise_headings(cells)
    {'other': 'Problem 2 · Order'}
    """
    heading, first, solved = "", {}, {}
    for cell in cells:
        source = _source(cell)
        if cell.get("cell_type") == "markdown":
            found = HEADING.findall(source)
            heading = found[-1].replace("$", "") if found else heading
        elif _is_code(cell):
            for id, _ in exercise_calls(source):
                first.setdefault(id, heading)
                if "### BEGIN SOLUTION" in source or ANSWER_LINE.search(source):
                    solved.setdefault(id, heading)
    ordered = list(solved) + [id for id in first if id not in solved]
    return {id: solved.get(id, first[id]) for id in ordered}


#: The student's edition's exercise cell: ``answer = ...``.
ANSWER_LINE = re.compile(r"^answer\s*=", re.MULTILINE)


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
