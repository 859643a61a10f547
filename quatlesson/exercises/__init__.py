"""Exercise checkers: ``check(exercise_id, answer)`` returns a ``Feedback``.

Each part of the course registers its exercises in a module of its own here; importing
this package imports them all.

Examples
--------
>>> from quatlesson.exercises import check
>>> check("no-such-exercise", 42).correct
False
"""

# Importing each part's module registers its exercises.
from quatlesson.exercises import basics  # noqa: F401
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import Exercise, all_exercises, check, exercise
from quatlesson.exercises import basics  # noqa: F401 (the lecture page's own exercises)
from quatlesson.exercises import composing, reading, rotating  # noqa: F401 (notebooks 03-05)

__all__ = ["Exercise", "Feedback", "all_exercises", "check", "exercise"]
