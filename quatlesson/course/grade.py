"""Grade a class's homework: ``python -m quatlesson.course.grade SUBMISSIONS [--grades DIR]``.

``make grade SUBMISSIONS=path/to/folder`` runs this. Every submitted notebook is run top to
bottom in a fresh kernel of its own, with limits (:mod:`quatlesson.course.grade_kernel`);
after each exercise cell the answer's value is sent to the grader as JSON, and the course's
own ``check`` judges it here, in the grader's process. So a student who redefines
``check``, changes ``quatlesson`` in their kernel or pastes the teacher's ✓ outputs gains
nothing, and a notebook that loops, floods, crashes or is no notebook at all gets a row that
says so. The results go to ``grades/`` (:mod:`quatlesson.course.grade_folder`):
``grades.csv`` (the points of each exercise, the total), ``report.html`` (the class's
scores and mistakes, named), a feedback page per student and the marks for Canvas and
Moodle; a second run updates them in place, keeping the previous sheet beside them. The
points and the deadline come from ``grading.toml`` (:mod:`quatlesson.course.grade_points`).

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
from multiprocessing import active_children, get_context
from pathlib import Path

from quatlesson.course import grade_folder, grade_text
from quatlesson.course.grade_journal import JOURNAL_NAME, Journal, submission_key
from quatlesson.course.grade_kernel import Limits, prepare_font_cache
from quatlesson.course.grade_points import GradingFileError, grading_for
from quatlesson.course.grade_report import class_sheet, summary
from quatlesson.course.grade_sandbox import sandbox_problem, write_students_package
from quatlesson.course.grade_submissions import (
    REPOSITORY_NOTEBOOKS,
    NotANotebook,
    Submission,
    exercise_names,
    expected_errors,
    find_submissions,
    hand_in_times,
    read_notebook_bytes,
    teacher_exercises,
)
from quatlesson.course.grade_verdicts import Graded, expected_errors_dropped, grade_submission
from quatlesson.course.handing_out import (
    GRADED_BY_DEFAULT,
    add_choice_options,
    graded_notebooks,
)

# ----- a whole class ---------------------------------------------------------------------


def grade_all(
    submissions: list[Submission],
    teacher: dict[str, list[str]],
    limits: Limits,
    jobs: int = 2,
    progress=None,
    sandboxed: bool = True,
    on_result=None,
    graded_notebooks: list[str] | None = None,
    notebooks: Path = REPOSITORY_NOTEBOOKS,
) -> list[Graded]:
    """Grade every submission, ``jobs`` kernels at a time, each in the sandbox unless
    ``sandboxed`` is False; results in submission order.

    In the sandbox the kernels import the package as students got it when the
    ``graded_notebooks`` (of the teacher's ``notebooks``) were handed out graded (None:
    those graded by default), so the answers of those notebooks are out of their reach.

    ``on_result(number, graded)`` is called as each one finishes (to keep it for good),
    then ``progress(done, total, graded)``.
    """
    results: dict[int, Graded] = {}
    with tempfile.TemporaryDirectory(prefix="quatlesson-kernels-") as folder:
        prepare_font_cache(Path(folder) / "fonts")
        if sandboxed:
            graded = list(GRADED_BY_DEFAULT if graded_notebooks is None else graded_notebooks)
            write_students_package(Path(folder) / "package", graded, notebooks)
        # Worker processes of our own (started fresh, not forked): each one runs its kernels,
        # and ends (its kernels with it) if the grader is killed.
        with ProcessPoolExecutor(
            max_workers=jobs, mp_context=get_context("spawn"), initializer=end_with_grader
        ) as pool:
            futures = {
                pool.submit(
                    grade_submission, submission, teacher, limits, Path(folder), sandboxed
                ): number
                for number, submission in enumerate(submissions)
            }
            try:
                for future in as_completed(futures):
                    number = futures[future]
                    results[number] = _result(future, submissions[number])
                    if on_result:
                        on_result(number, results[number])
                    if progress:
                        progress(len(results), len(submissions), results[number])
            except KeyboardInterrupt:  # Ctrl-C: stop now, not after the notebooks running
                pool.shutdown(wait=False, cancel_futures=True)
                for worker in active_children():  # their kernels end with them
                    worker.terminate()
                raise
    return [results[number] for number in range(len(submissions))]


def _result(future, submission: Submission) -> Graded:
    """The graded submission, or, should grading it fail (a bug, a kernel sending what no
    kernel sends), a row saying so: one submission never ends the run."""
    try:
        return future.result()
    except Exception as error:  # noqa: BLE001 (whatever happened, the others are graded)
        graded = Graded(submission.student, submission.path.name)
        graded.notes.append(f"the grader could not grade it ({type(error).__name__}: {error})")
        return graded


def end_with_grader() -> None:
    """Have this process (a grading worker) get SIGTERM when the grader that started it
    dies, however it dies (Linux's ``prctl(PR_SET_PDEATHSIG)``); elsewhere, nothing.

    Its kernel's sandbox dies with it (``bwrap --die-with-parent``), so a grader that is
    killed leaves no process behind.
    """
    if not sys.platform.startswith("linux"):
        return
    import ctypes
    import signal

    set_parent_death_signal = 1  # PR_SET_PDEATHSIG, from <linux/prctl.h>
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(set_parent_death_signal, signal.SIGTERM, 0, 0, 0)


# ----- the submissions, copied once -------------------------------------------------------


def copy_submissions(submissions: list[Submission], folder: Path) -> list[tuple[Submission, bytes]]:
    """Copy each submitted file into ``folder`` (the grader's own), read once, safely; the
    grader then reads only the copies, and never opens an original for writing.

    Returns each submission as graded (the copy, or the original when it could not be read:
    its row then says why) with the bytes read.

    Examples
    --------
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = (Path(folder) / "ann.ipynb").write_text("{}")
    ...     copied = copy_submissions([Submission("ann", Path(folder) / "ann.ipynb")],
    ...                               Path(folder) / "copies")
    ...     copied[0][0].path.parent.parent.name, copied[0][1]
    ('copies', b'{}')
    """
    copied = []
    for number, submission in enumerate(submissions):
        try:
            content = read_notebook_bytes(submission.path)
        except NotANotebook:
            copied.append((submission, b""))
            continue
        copy = folder / str(number) / submission.path.name
        copy.parent.mkdir(parents=True)
        copy.write_bytes(content)
        copied.append((Submission(submission.student, copy), content))
    return copied


# ----- the command ---------------------------------------------------------------------


def progress_bar(done: int, total: int, graded: Graded, stream=sys.stderr) -> None:
    r"""Print a one-line progress bar (redrawn in place in a terminal), the student's name
    shown as :func:`~quatlesson.course.grade_text.plain_text`.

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
    name = grade_text.plain_text(label, limit=60)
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
        names = exercise_names(Path(options.notebooks))
        expected = expected_errors(Path(options.notebooks))
        submissions = find_submissions(Path(options.submissions))
        grading = grading_for(Path(options.submissions), options.grading)
    except (FileNotFoundError, NotANotebook, GradingFileError) as error:
        print(f"grade: {error}", file=sys.stderr)
        return 1
    if not submissions:
        print(f"grade: no submissions in {options.submissions}", file=sys.stderr)
        return 1
    try:
        stems = [path.stem for path in sorted(Path(options.notebooks).glob("*.ipynb"))]
        graded_ones = graded_notebooks(stems, options.graded, options.practice)
    except ValueError as error:
        print(f"grade: {error}", file=sys.stderr)
        return 1
    sandboxed = not options.unsafe_no_sandbox
    if sandboxed:
        problem = sandbox_problem(teachers_folders(options))
        if problem:
            print(f"grade: not grading, {problem}", file=sys.stderr)
            return 2
    else:
        print(UNSAFE_WARNING, file=sys.stderr)
    started = time.monotonic()
    grades = Path(options.grades)
    journal = Journal(grades / JOURNAL_NAME)
    with tempfile.TemporaryDirectory(prefix="quatlesson-submissions-") as copies:
        copied = copy_submissions(submissions, Path(copies))
        keys = [submission_key(data, s.student, s.path.name, teacher) for s, data in copied]
        kept = {n: journal.earlier[key] for n, key in enumerate(keys) if key in journal.earlier}
        to_grade = [n for n in range(len(copied)) if n not in kept]
        if kept:
            print(f"Resuming: {len(kept)} results kept from an earlier run "
                  f"({journal.path}).", file=sys.stderr)  # fmt: skip
        print(f"Grading {len(to_grade)} submissions, {options.jobs} at a time, "
              f"{'each in a sandbox' if sandboxed else 'WITHOUT a sandbox'}...",
              file=sys.stderr)  # fmt: skip

        def keep(number: int, graded: Graded) -> None:
            journal.record(keys[to_grade[number]], graded)

        try:
            graded = grade_all(
                [copied[n][0] for n in to_grade], teacher, limits, options.jobs, progress_bar,
                sandboxed, keep, graded_ones, Path(options.notebooks),
            )  # fmt: skip
        except KeyboardInterrupt:
            print(f"\ngrade: interrupted. The results so far are kept in {journal.path}: run "
                  "the same command again to go on from there.", file=sys.stderr)  # fmt: skip
            return 130
        results = kept | dict(zip(to_grade, graded))
        everyone = [expected_errors_dropped(results[n], copied[n][0], expected)
                    for n in range(len(copied))]  # fmt: skip
    sheet = class_sheet(everyone, teacher, names, grading, hand_in_times(submissions))
    written = grade_folder.write_reports(grades, sheet)
    print(summary(sheet, everyone, time.monotonic() - started, written))
    if kept:
        print(f"{len(kept)} of them were results of an earlier run, kept in {journal.path}; "
              "delete that file to grade every submission again.")  # fmt: skip
    return 0


#: Printed when a teacher grades without the sandbox.
UNSAFE_WARNING = (
    "grade: WARNING: --unsafe-no-sandbox: each notebook runs with all your rights; it can "
    "read and change your files and other students' grades. Use it only for notebooks you trust."
)


def teachers_folders(options: argparse.Namespace) -> list[Path]:
    """The folders a submission's sandbox must not show: the home folder, the course's
    repository (its notebooks, ``learn/``), the teacher's notebooks, the submissions and the
    grades."""
    folders = [Path.home(), REPOSITORY_NOTEBOOKS.parent, Path(options.notebooks)]
    folders += [Path(options.submissions), Path(options.grades)]
    return [folder.resolve() for folder in folders]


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
    parser.add_argument(
        "--grading",
        help="the grading file: points, partial credit, deadline (default: grading.toml in "
        "the folder of submissions, if there is one)",
    )
    parser.add_argument("--jobs", type=int, default=2, help="kernels at a time (default 2)")
    parser.add_argument("--cell-seconds", type=float, default=60, help="per cell (default 60)")
    parser.add_argument("--notebook-seconds", type=float, default=300, help="(default 300)")
    parser.add_argument("--memory-mb", type=int, default=2048, help="per kernel (default 2048)")
    parser.add_argument("--output-mb", type=float, default=20, help="per notebook (default 20)")
    add_choice_options(parser)  # which notebooks were handed out graded, as for make handout
    parser.add_argument(
        "--unsafe-no-sandbox",
        action="store_true",
        help="run the notebooks WITHOUT the sandbox (bubblewrap), with all your rights: only "
        "for notebooks you trust, or inside a container of their own",
    )
    return parser


if __name__ == "__main__":
    sys.exit(main())
