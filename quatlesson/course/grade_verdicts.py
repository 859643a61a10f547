"""Judging one submission: run it, then give each exercise its verdict from ``check``.

The answer of each exercise comes from the student's kernel as JSON
(:mod:`quatlesson.course.grade_probe`) and is judged here, in the grader's process, by the
course's own ``check``: what the notebook itself printed plays no part. Each ``check`` has
``CHECK_SECONDS`` to give its verdict. What the notebook changed of the checking, and a ✓
stored in the file that its run here did not print, are flagged for the teacher (the
grade is still the one its own answers earn).

Where the teacher's notebook declares variants, each answer to an exercise with variants
is judged on the submitter's own numbers (:func:`~quatlesson.exercises.variants.copying.
judge_for_student`), the numbers are kept beside the verdicts, and a ``student = ...``
line naming someone else is flagged.

Examples
--------
>>> from quatlesson.exercises import check
>>> verdict_of("compose", check("compose", ...)).status
'not answered'
"""

from __future__ import annotations

import dataclasses
import functools
import json
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from quatlesson.course.grade_kernel import Limits, Run, run_notebook
from quatlesson.course.grade_probe import CORRECT_MARK, Unreadable, read_answer_json
from quatlesson.course.grade_submissions import (
    NotANotebook,
    Submission,
    exercise_calls,
    judged_on_variants,
    matching_notebook,
    read_code_cells,
    read_notebook_bytes,
    student_line,
)
from quatlesson.exercises import Feedback, check
from quatlesson.exercises.variants import has_variants, variant_of
from quatlesson.exercises.variants.copying import judge_for_student, student_line_flag
from quatlesson.exercises.variants.judging import numbers_text


@dataclass(frozen=True)
class Verdict:
    """The grade of one exercise: right or not, the message for the student, the mistake
    named (if any) and its status: ``answered``, ``not answered``, ``error``, ``missing``,
    ``not run`` or ``unreadable``."""

    correct: bool
    message: str
    status: str = "answered"
    mistake: str | None = None


@dataclass
class Graded:
    """One submitted file, graded: the teacher's notebook it is a copy of, its verdicts,
    the notes on what went wrong and the flags for the teacher."""

    student: str
    file: str
    notebook: str = ""
    verdicts: dict[str, Verdict] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    seconds: float = 0.0
    #: What the teacher should look at: what the notebook changed of the checking, ticks
    #: stored in the file that its run did not print.
    flags: list[str] = field(default_factory=list)
    #: Where the notebook declares variants: the student's numbers, per exercise with
    #: variants (as :func:`~quatlesson.exercises.variants.judging.numbers_text`), and the
    #: answers to those exercises as the kernel sent them (JSON), to look for copies.
    numbers: dict[str, str] = field(default_factory=dict)
    answers: dict[str, str] = field(default_factory=dict)


#: The longest the course's ``check`` may take over one answer, in seconds.
CHECK_SECONDS = 10.0


# ----- judging ---------------------------------------------------------------------------


def verdict_of(exercise_id: str, feedback: Feedback) -> Verdict:
    """The verdict of the course's checker, as the grade records it.

    Examples
    --------
    >>> verdict_of("x", Feedback(True, "Right.")).correct
    True
    """
    status = "answered" if feedback.answered else "not answered"
    return Verdict(feedback.correct, feedback.message, status, feedback.mistake)


def judge(
    exercise_id: str, run: Run, checker: Callable[[str, object], Feedback] = check
) -> Verdict:
    """Judge one exercise of a notebook that was run: from the probe's JSON, by ``checker``
    (the course's ``check``, or a judge of the student's own variant).

    Examples
    --------
    >>> judge("compose", Run(errors={"compose": "NotImplementedError: "})).status
    'not answered'
    >>> judge("compose", Run(stopped="stopped at code cell 3: the kernel died")).message
    'Not judged: stopped at code cell 3: the kernel died.'
    """
    if exercise_id in run.answers:
        answer = read_answer_json(run.answers[exercise_id])
        if isinstance(answer, Unreadable):
            return Verdict(
                False,
                f"The grader could not read this answer ({answer.description}): give it as "
                "numbers, a tuple or list, or a Quaternion.",
                "unreadable",
            )
        feedback = check_in_time(exercise_id, answer, CHECK_SECONDS, checker)
        if feedback is None:
            return Verdict(False, "The checker took too long to read this answer.", "unreadable")
        return verdict_of(exercise_id, feedback)
    if exercise_id in run.errors:
        error = run.errors[exercise_id]
        if error.startswith("NotImplementedError"):
            return Verdict(False, "Not answered: the cell still raises NotImplementedError.",
                           "not answered")  # fmt: skip
        return Verdict(False, f"The exercise cell raised an error: {error}", "error")
    if exercise_id in run.not_reached:
        return Verdict(
            False,
            f'The check("{exercise_id}", ...) call of the exercise cell did not run (is it '
            "inside an if, a loop or a function that did not run it?): no answer was given.",
            "missing",
        )
    if run.stopped:
        return Verdict(False, f"Not judged: {run.stopped}.", "not run")
    return Verdict(
        False,
        f'No cell of the notebook calls check("{exercise_id}", answer): the exercise cell '
        "was deleted or changed.",
        "missing",
    )


class _TookTooLong(BaseException):
    """Raised by the alarm inside a ``check`` that ran too long. Not an ``Exception``, so
    that the checker's own ``except Exception`` does not turn it into a verdict."""


def check_in_time(
    exercise_id: str,
    answer: object,
    seconds: float = CHECK_SECONDS,
    checker: Callable[[str, object], Feedback] = check,
):
    """The course's ``check`` of ``answer`` (or ``checker``'s), or ``None`` when it took
    over ``seconds``.

    The limit is an alarm signal, which only the main thread of a process receives (each
    grading worker runs its submissions there); in another thread, ``check`` has no limit.

    Examples
    --------
    >>> check_in_time("dot-product", 32).correct
    True
    """
    if threading.current_thread() is not threading.main_thread():
        return checker(exercise_id, answer)

    def stop(signal_number, frame):
        raise _TookTooLong

    previous = signal.signal(signal.SIGALRM, stop)
    try:
        try:
            signal.setitimer(signal.ITIMER_REAL, seconds)
            return checker(exercise_id, answer)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
    except _TookTooLong:  # also when the alarm rang just as check returned
        return None
    finally:
        signal.signal(signal.SIGALRM, previous)


def output_flags(cells: list[str], stored: list[str], ticked: list[bool]) -> list[str]:
    """A flag for each exercise cell whose stored output (``stored``, the file's own) shows
    the course's ✓ while its run by the grader (``ticked``) printed none.

    Examples
    --------
    >>> output_flags(['check("compose", answer)'], ["✓ Correct. Right."], [False])
    ['code cell 1: the file shows ✓ Correct. for compose, which its run here did not print']
    """
    flags = []
    for number, (code, output, printed) in enumerate(zip(cells, stored, ticked), start=1):
        exercise_ids = ", ".join(dict.fromkeys(id for id, _ in exercise_calls(code)))
        if exercise_ids and CORRECT_MARK in output and not printed:
            flags.append(
                f"code cell {number}: the file shows {CORRECT_MARK} for {exercise_ids}, "
                "which its run here did not print"
            )
    return flags


def stored_outputs(path: Path) -> list[str]:
    """The text of each code cell's stored outputs in the notebook at ``path`` (as data,
    for :func:`output_flags`); an empty list when it cannot be read.

    Examples
    --------
    >>> stored_outputs(Path("no-such-notebook.ipynb"))
    []
    """
    try:
        notebook = json.loads(read_notebook_bytes(path))
        return [_output_text(cell) for cell in notebook["cells"] if cell["cell_type"] == "code"]
    except (NotANotebook, ValueError, RecursionError, TypeError, KeyError, AttributeError):
        return []  # not read as a notebook: read_code_cells says why


def _output_text(cell: dict) -> str:
    """Every text and plain-text value of a cell's stored outputs, as one string."""
    texts = []
    for output in cell.get("outputs", []):
        texts.append(_joined(output.get("text", "")))
        texts.append(_joined(output.get("data", {}).get("text/plain", "")))
    return "\n".join(texts)


def _joined(text: object) -> str:
    """Text stored in a notebook, which may be a list of lines."""
    return "".join(map(str, text)) if isinstance(text, list) else str(text)


def grade_submission(
    submission: Submission,
    teacher: dict[str, list[str]],
    limits: Limits,
    spec: Path,
    sandboxed: bool = True,
) -> Graded:
    """Read, run (in the sandbox unless ``sandboxed`` is False) and judge one submitted
    file. Never raises for a bad submission."""
    graded = Graded(submission.student, submission.path.name)
    if submission.problem:
        graded.notes.append(f"{submission.path.name}: {submission.problem}")
        return graded
    try:
        cells = read_code_cells(submission.path)
    except NotANotebook as problem:
        graded.notes.append(f"{submission.path.name}: {problem}")
        return graded
    found = [id for code in cells for id, _ in exercise_calls(code)]
    graded.notebook = matching_notebook(submission.path.name, found, teacher)
    if not graded.notebook:
        graded.notes.append(f"{submission.path.name}: no exercise of the course's notebooks")
        return graded
    run = run_notebook(submission.path, cells, limits, spec, sandboxed)
    graded.seconds = run.seconds
    graded.verdicts = {id: judge(id, run) for id in teacher[graded.notebook]}
    graded.notes += [note for note in (run.stopped, *run.notes) if note]
    graded.flags = run.flags + output_flags(cells, stored_outputs(submission.path), run.ticked)
    if judged_on_variants(teacher, graded.notebook):
        judged_on_own_variants(graded, run, teacher[graded.notebook], cells)
    return graded


def judged_on_own_variants(graded: Graded, run: Run, exercise_ids: list[str],
                           cells: list[str]) -> None:  # fmt: skip
    """In place: each exercise of ``exercise_ids`` that has variants judged again, on
    ``graded.student``'s own variant, with their numbers and answers kept; a ``student``
    line of the ``cells`` naming someone else flagged.

    Examples
    --------
    >>> graded = Graded("alice", "09.ipynb")
    >>> run = Run(answers={"ps-inverse": "[0.04, -0.08, -0.08, -0.16]"})
    >>> judged_on_own_variants(graded, run, ["ps-inverse"], ['student = "bob"'])
    >>> graded.verdicts["ps-inverse"].correct, graded.numbers["ps-inverse"] != "q = (1, 2, 2, 4)"
    (False, True)
    >>> graded.flags
    ["the notebook's student line says 'bob', not alice: judged on alice's variant"]
    """
    own = functools.partial(judge_for_student, student=graded.student)
    for exercise_id in filter(has_variants, exercise_ids):
        graded.verdicts[exercise_id] = judge(exercise_id, run, own)
        graded.numbers[exercise_id] = numbers_text(variant_of(exercise_id, graded.student).numbers)
        if exercise_id in run.answers:
            graded.answers[exercise_id] = run.answers[exercise_id]
    flag = student_line_flag(graded.student, student_line(cells))
    if flag:
        graded.flags.append(flag)


def without_expected_errors(graded: Graded, cells: list[str], expected: set[str]) -> Graded:
    """``graded`` without the notes of errors the teacher's notebook shows on purpose: an
    error in a code cell whose code is that of a cell tagged ``raises-exception`` in the
    teacher's notebook (``expected``, as :func:`~quatlesson.course.grade_submissions.
    expected_errors` gives them) is the lesson's, not the student's.

    ``cells`` is the code of each code cell of the submission, in order.

    Examples
    --------
    >>> graded = Graded("ann", "a.ipynb", notes=["code cell 2: ValueError: no axis"])
    >>> without_expected_errors(graded, ["x = 1", "q.rotate(p)"], {"q.rotate(p)"}).notes
    []
    """
    expected_numbers = {n for n, code in enumerate(cells, start=1) if code.strip() in expected}
    prefixes = tuple(f"code cell {number}: " for number in expected_numbers)
    kept = [note for note in graded.notes if not (prefixes and note.startswith(prefixes))]
    return dataclasses.replace(graded, notes=kept)


def expected_errors_dropped(graded: Graded, copy: Submission,
                            expected: dict[str, set[str]]) -> Graded:  # fmt: skip
    """``graded`` without the notes of the errors its teacher's notebook shows on purpose
    (cells tagged ``raises-exception``), read from the submission's ``copy``."""
    try:
        cells = read_code_cells(copy.path)
    except NotANotebook:
        return graded
    return without_expected_errors(graded, cells, expected.get(graded.notebook, set()))
