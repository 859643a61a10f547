"""The student's edition of the notebooks: now built by :mod:`quatlesson.course.editions`.

This module keeps the old names and the old command working::

    python -m quatlesson.student_version notebooks student

which is ``python -m quatlesson.course.editions student notebooks student``
(what ``make student`` runs). New code imports from ``quatlesson.course.editions``.

Examples
--------
>>> print(student_version_text('{"cells": []}'))
{"cells": []}
"""

from __future__ import annotations

import sys

from quatlesson.course import editions
from quatlesson.course.editions import (  # noqa: F401  (the old names, kept)
    BEGIN,
    END,
    STUB,
    SolutionMarkerError,
    has_solution,
    remove_solutions,
    solution_cells,
)
from quatlesson.course.editions import write_student_edition as write_student_versions


def make_student_notebook(notebook: dict, name: str = "notebook") -> dict:
    """Remove the solutions from a notebook dict, in place, and return it (see
    :func:`quatlesson.course.editions.make_edition_notebook`).

    Examples
    --------
    >>> make_student_notebook({"cells": []})
    {'cells': []}
    """
    editions.make_edition_notebook(notebook, name)
    return notebook


def student_version_text(text: str, name: str = "notebook") -> str:
    """The student's edition of a notebook file's text, in the same JSON layout."""
    return editions.edition_text(text, name)[0]


def main(arguments: list[str] | None = None) -> int:
    """Command line: ``python -m quatlesson.student_version SOURCE_DIR TARGET_DIR``."""
    arguments = sys.argv[1:] if arguments is None else arguments
    return editions.main(["student", *arguments])


__all__ = [
    "BEGIN",
    "END",
    "STUB",
    "SolutionMarkerError",
    "has_solution",
    "make_student_notebook",
    "remove_solutions",
    "solution_cells",
    "student_version_text",
    "write_student_versions",
]

if __name__ == "__main__":
    sys.exit(main())
