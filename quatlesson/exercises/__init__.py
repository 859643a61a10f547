"""Exercise checkers: ``check(exercise_id, answer)`` returns a ``Feedback``; ``hint(id)``,
``solution(id)``, ``progress()`` and ``another(id)`` (a new variant of a problem with
numbers of its own) help a student working alone (see ``self_study``).

Each part of the course registers its exercises in a module of its own here; importing
this package imports them all.

Examples
--------
>>> from quatlesson.exercises import check
>>> check("no-such-exercise", 42).correct
False
"""

# Importing each part's module registers its exercises, in the order of the course
# (which is the order of the table in docs/exercises.md).
# isort: off
from quatlesson.exercises import start  # noqa: F401  (notebook 00)
from quatlesson.exercises import basics  # noqa: F401  (the lecture page's own exercises)
from quatlesson.exercises import complex_numbers, ijk  # noqa: F401  (notebooks 01, 02)
from quatlesson.exercises import rotating, composing, reading  # noqa: F401  (03, 04, 05)
from quatlesson.exercises import animating, alternatives  # noqa: F401  (notebooks 06 and 07)
from quatlesson.exercises import practice  # noqa: F401  (notebook 08)
from quatlesson.exercises import problem_set  # noqa: F401  (notebook 09)

# isort: on
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.practice_variants import use_student
from quatlesson.exercises.registry import Exercise, all_exercises, exercise
from quatlesson.exercises.self_study import another, check, hint, progress, solution

__all__ = [
    "Exercise",
    "Feedback",
    "all_exercises",
    "another",
    "check",
    "exercise",
    "hint",
    "progress",
    "solution",
    "use_student",
]
