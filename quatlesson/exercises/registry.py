"""The list of exercises, and ``check``, which judges an answer and never raises."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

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
    try:
        return found.judge(answer)
    except Exception as error:  # a checker must never crash on a student's answer
        return Feedback(
            False,
            f"The checker could not read this answer ({type(error).__name__}: {error}). "
            f"Expected: {found.accepts}.",
        )
