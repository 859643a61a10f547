"""The list of exercises, and ``check``, which judges an answer and never raises."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from quatlesson.exercises.feedback import Feedback

Judge = Callable[[object], Feedback]


@dataclass(frozen=True)
class Exercise:
    """One exercise: its id, what it asks, what it accepts, the mistakes it names."""

    id: str
    task: str
    accepts: str
    mistakes: str
    judge: Judge


_EXERCISES: dict[str, Exercise] = {}


def exercise(id: str, *, task: str, accepts: str, mistakes: str) -> Callable[[Judge], Judge]:
    """Register the decorated function as the judge of exercise ``id``.

    The judge takes the student's answer, whatever it is, and returns a ``Feedback``.

    Examples
    --------
    >>> @exercise("demo-two", task="type 2", accepts="2", mistakes="none")
    ... def judge_two(answer):
    ...     return Feedback(answer == 2, "Two it is." if answer == 2 else "Not two.")
    >>> check("demo-two", 2).correct
    True
    >>> _ = _EXERCISES.pop("demo-two")  # tidy up: this one was only an example
    """

    def register(judge: Judge) -> Judge:
        if id in _EXERCISES:
            raise ValueError(f"exercise id {id!r} is registered twice")
        _EXERCISES[id] = Exercise(id, task, accepts, mistakes, judge)
        return judge

    return register


def all_exercises() -> list[Exercise]:
    """Every registered exercise, in the order they were registered."""
    return list(_EXERCISES.values())


def check(exercise_id: str, answer: object) -> Feedback:
    """Judge ``answer`` to exercise ``exercise_id``. Never raises.

    Examples
    --------
    >>> check("no-such-exercise", 1).correct
    False
    """
    found = _EXERCISES.get(exercise_id) if isinstance(exercise_id, str) else None
    if found is None:
        known = ", ".join(sorted(_EXERCISES))
        return Feedback(False, f"There is no exercise {exercise_id!r}. Known ids: {known}.")
    return judged(exercise_id, found.judge, answer, found.task)


def judged(exercise_id: str, judge: Judge, answer: object, task: str) -> Feedback:
    """``judge(answer)``, as every checker gives it (``check`` and the variants' judges):
    ``answer = ...`` is not answered yet, and a judge that raises or gives no verdict
    gets a message naming the ``task``. Never raises.

    Examples
    --------
    >>> print(judged("demo", lambda answer: 1 / answer, 0, "type 2"))  # doctest: +ELLIPSIS
    ✗ Not yet. The checker could not read this answer (ZeroDivisionError: ...). The exercise: type 2
    >>> judged("demo", lambda answer: None, 2, "type 2").message
    "The checker of 'demo' gave no verdict (a bug in it)."
    """
    if answer is Ellipsis:
        return not_answered_yet()
    try:
        feedback = judge(answer)
    except Exception as error:  # noqa: BLE001 (a checker must never crash on an answer)
        # Not the `accepts` text here: it may show the answer.
        return Feedback(
            False,
            f"The checker could not read this answer ({type(error).__name__}: {error}). "
            f"The exercise: {task}",
        )
    if not isinstance(feedback, Feedback):
        return Feedback(False, f"The checker of {exercise_id!r} gave no verdict (a bug in it).")
    return feedback


def not_answered_yet() -> Feedback:
    """The verdict on an exercise cell still holding ``answer = ...``: not an error.

    Examples
    --------
    >>> print(not_answered_yet())  # doctest: +ELLIPSIS
    … Not answered yet. Replace the ... after `answer =` ...
    """
    return Feedback(
        False,
        "Replace the ... after `answer =` by your answer, then run the cell again.",
        answered=False,
    )


TABLE_COMMAND = "python -m quatlesson.exercises > docs/exercises.md"


def exercise_table() -> str:
    """The table of every registered exercise, in Markdown, as kept in docs/exercises.md.

    Regenerate the file with ``python -m quatlesson.exercises > docs/exercises.md``.

    Examples
    --------
    >>> import quatlesson.exercises
    >>> print(exercise_table().splitlines()[0])
    # Exercises and their checkers
    """
    lines = [
        "# Exercises and their checkers",
        "",
        (
            "Every exercise of the course, with what its checker accepts and the mistakes it "
            "recognises and names. In a notebook: `from quatlesson.exercises import check`, "
            "then `check(exercise_id, answer)`."
        ),
        "",
        (
            "An exercise with *own numbers* has variants: the task below is the one of the "
            "teacher's edition (the fixed variant); each student of a notebook that declares "
            "variants gets their own numbers (the seed rule: docs/teaching.md), a learner "
            "gets new ones with `another(exercise_id)`, and the checker names the same "
            "mistakes of every variant."
        ),
        "",
        f"Generated from the registry: `{TABLE_COMMAND}` (do not edit by hand).",
        "",
        "| id | module | task | own numbers | accepts | mistakes it names |",
        "|---|---|---|---|---|---|",
    ]
    from quatlesson.exercises.variants import has_variants  # it registers with this module

    for found in all_exercises():
        module = found.judge.__module__.rsplit(".", 1)[-1]
        own = "yes" if has_variants(found.id) else ""
        cells = [f"`{found.id}`", module, found.task, own, found.accepts, found.mistakes]
        lines.append("| " + " | ".join(_table_cell(cell) for cell in cells) + " |")
    return "\n".join(lines) + "\n"


def _table_cell(text: str) -> str:
    """One Markdown table cell: a pipe would end the cell, a newline the row."""
    return " ".join(text.split()).replace("|", "\\|")
