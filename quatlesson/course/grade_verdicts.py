"""Judging one submission: run it, then give each exercise its verdict from ``check``.

The answer of each exercise comes from the student's kernel as JSON
(:mod:`quatlesson.course.grade_probe`) and is judged here, in the grader's process, by the
course's own ``check``: what the notebook itself printed plays no part.

Examples
--------
>>> from quatlesson.exercises import check
>>> verdict_of("compose", check("compose", ...)).status
'not answered'
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from quatlesson.course.grade_kernel import Limits, Run, run_notebook
from quatlesson.course.grade_probe import Unreadable, read_answer_json
from quatlesson.course.grade_submissions import (
    NotANotebook,
    Submission,
    exercise_calls,
    matching_notebook,
    read_code_cells,
)
from quatlesson.exercises import Feedback, check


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
    """One submitted file, graded: the teacher's notebook it is a copy of, its verdicts."""

    student: str
    file: str
    notebook: str = ""
    verdicts: dict[str, Verdict] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    seconds: float = 0.0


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


def judge(exercise_id: str, run: Run) -> Verdict:
    """Judge one exercise of a notebook that was run: from the probe's JSON, by ``check``.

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
        return verdict_of(exercise_id, check(exercise_id, answer))
    if exercise_id in run.errors:
        error = run.errors[exercise_id]
        if error.startswith("NotImplementedError"):
            return Verdict(False, "Not answered: the cell still raises NotImplementedError.",
                           "not answered")  # fmt: skip
        return Verdict(False, f"The exercise cell raised an error: {error}", "error")
    if run.stopped:
        return Verdict(False, f"Not judged: {run.stopped}.", "not run")
    return Verdict(
        False,
        f'No cell of the notebook calls check("{exercise_id}", answer): the exercise cell '
        "was deleted or changed.",
        "missing",
    )


def grade_submission(
    submission: Submission, teacher: dict[str, list[str]], limits: Limits, spec: Path
) -> Graded:
    """Read, run and judge one submitted file. Never raises for a bad submission."""
    graded = Graded(submission.student, submission.path.name)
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
    run = run_notebook(submission.path, cells, limits, spec)
    graded.seconds = run.seconds
    graded.verdicts = {id: judge(id, run) for id in teacher[graded.notebook]}
    graded.notes += [note for note in (run.stopped, *run.notes) if note]
    return graded
