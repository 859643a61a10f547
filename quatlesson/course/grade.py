"""Grade a class's homework: ``python -m quatlesson.course.grade SUBMISSIONS [--grades DIR]``.

``make grade SUBMISSIONS=path/to/folder`` runs this. Every submitted notebook is run top to
bottom in a fresh kernel of its own, with limits (:mod:`quatlesson.course.grade_kernel`);
after each exercise cell the answer's value is sent to the grader as JSON, and the course's
own ``check`` judges it here, in the grader's process. So a student who redefines
``check``, changes ``quatlesson`` in their kernel or pastes the teacher's ✓ outputs gains
nothing, and a notebook that loops, floods, crashes or is no notebook at all gets a row that
says so. The results go to ``grades/`` (:mod:`quatlesson.course.grade_report`):
``grades.csv`` (1 or 0 per exercise, the total) and ``report.html`` (the class's mistakes,
named, and each student's feedback); existing files there are never overwritten.

Examples
--------
>>> print(_bar(3, 6, "alice"))
[###############...............] 3/6 alice
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from pathlib import Path

from quatlesson.course import grade_report
from quatlesson.course.grade_kernel import Limits, write_kernel_spec
from quatlesson.course.grade_submissions import (
    REPOSITORY_NOTEBOOKS,
    NotANotebook,
    Submission,
    find_submissions,
    teacher_exercises,
)
from quatlesson.course.grade_verdicts import Graded, grade_submission

# ----- a whole class ---------------------------------------------------------------------


def grade_all(
    submissions: list[Submission],
    teacher: dict[str, list[str]],
    limits: Limits,
    jobs: int = 2,
    progress=None,
) -> list[Graded]:
    """Grade every submission, ``jobs`` kernels at a time; results in submission order.

    ``progress(done, total, graded)`` is called as each one finishes.
    """
    results: dict[int, Graded] = {}
    with tempfile.TemporaryDirectory(prefix="quatlesson-kernels-") as folder:
        spec = write_kernel_spec(Path(folder), limits)
        # Worker processes of our own (started fresh, not forked): each one runs its kernels.
        with ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn")) as pool:
            futures = {
                pool.submit(grade_submission, submission, teacher, limits, spec): number
                for number, submission in enumerate(submissions)
            }
            for future in as_completed(futures):
                results[futures[future]] = future.result()
                if progress:
                    progress(len(results), len(submissions), results[futures[future]])
    return [results[number] for number in range(len(submissions))]


def progress_bar(done: int, total: int, graded: Graded, stream=sys.stderr) -> None:
    r"""Print a one-line progress bar (redrawn in place in a terminal), the student's name
    shown as :func:`~quatlesson.course.grade_report.plain_text`.

    Examples
    --------
    >>> import io
    >>> stream = io.StringIO()
    >>> progress_bar(1, 2, Graded("\x1b[2Jann", "ann.ipynb"), stream)
    >>> stream.getvalue()
    '[###############...............] 1/2 ann\n'
    """
    line = _bar(done, total, graded.student)
    if stream.isatty():
        stream.write("\r" + line[:100].ljust(100) + ("\n" if done == total else ""))
    else:
        stream.write(line + "\n")
    stream.flush()


def _bar(done: int, total: int, label: str, width: int = 30) -> str:
    # The label is a student's name, their choice: no escape sequence reaches the terminal.
    filled = width * done // max(total, 1)
    name = grade_report.plain_text(label, limit=60)
    return f"[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {name}"


def main(arguments: list[str] | None = None) -> int:
    """The command line; returns the exit status."""
    options = _parser().parse_args(arguments)
    limits = Limits(
        cell_seconds=options.cell_seconds,
        notebook_seconds=options.notebook_seconds,
        memory_mb=options.memory_mb,
        output_mb=options.output_mb,
    )
    try:
        teacher = teacher_exercises(Path(options.notebooks))
        submissions = find_submissions(Path(options.submissions))
    except (FileNotFoundError, NotANotebook) as error:
        print(f"grade: {error}", file=sys.stderr)
        return 1
    if not submissions:
        print(f"grade: no submissions in {options.submissions}", file=sys.stderr)
        return 1
    started = time.monotonic()
    print(f"Grading {len(submissions)} submissions, {options.jobs} at a time...", file=sys.stderr)
    graded = grade_all(submissions, teacher, limits, options.jobs, progress_bar)
    written = grade_report.write_reports(graded, teacher, Path(options.grades))
    print(grade_report.summary(graded, teacher, time.monotonic() - started, written))
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m quatlesson.course.grade",
        description="Grade submitted notebooks: grades.csv and report.html in --grades.",
    )
    parser.add_argument("submissions", help="folder of submitted notebooks (flat or nbgrader's)")
    parser.add_argument("--grades", default="grades", help="where to write (default: grades)")
    parser.add_argument(
        "--notebooks",
        default=str(REPOSITORY_NOTEBOOKS),
        help="the teacher's notebooks, which say what exercises to expect",
    )
    parser.add_argument("--jobs", type=int, default=2, help="kernels at a time (default 2)")
    parser.add_argument("--cell-seconds", type=float, default=60, help="per cell (default 60)")
    parser.add_argument("--notebook-seconds", type=float, default=300, help="(default 300)")
    parser.add_argument("--memory-mb", type=int, default=2048, help="per kernel (default 2048)")
    parser.add_argument("--output-mb", type=float, default=20, help="per notebook (default 20)")
    return parser


if __name__ == "__main__":
    sys.exit(main())
