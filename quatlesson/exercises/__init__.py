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
from quatlesson.exercises import basics, composing, reading, rotating  # noqa: F401
from quatlesson.exercises import alternatives, problem_set  # noqa: F401  (notebooks 06, 07)
from quatlesson.exercises import complex_numbers, ijk  # noqa: F401  (notebooks 01, 02)
from quatlesson.exercises import start  # noqa: F401  (notebook 00)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import Exercise, all_exercises, check, exercise

__all__ = ["Exercise", "Feedback", "all_exercises", "check", "exercise"]
