"""Print the table of exercises: ``python -m quatlesson.exercises > docs/exercises.md``."""

import quatlesson.exercises  # noqa: F401  (registers every exercise)
from quatlesson.exercises.registry import exercise_table

print(exercise_table(), end="")
