r"""Marks as the teacher gives them: points per exercise, partial credit, the deadline.

``make grade`` reads a small grading file, ``grading.toml``, from the folder of
submissions (or the one given with ``--grading``). Every part is optional; without the file
each exercise is worth 1 point, right or not, and there is no deadline::

    # grading.toml, beside the submissions
    deadline = 2026-12-20T23:59:00+01:00     # a TOML date-time; without a zone it is UTC
    assigned = ["09_problem_set"]            # the notebooks handed out (else: what most handed in)
    title = "Problem set"                    # the column's name in the learning platform

    [points]                                 # by exercise id; others are worth 1
    ps-inverse = 2
    ps-read-rotation = 3

    [partial.ps-read-rotation]               # a share of the exercise's points, by mistake
    "the right rotation, but not of norm 1" = 0.5

    [handed_in]                              # for a folder of files: when each came in
    alice = 2026-12-20T22:15:00+01:00

A mistake is named as the report names it (its "named mistakes" of each exercise, and the
``mistakes`` column of ``docs/exercises.md``): the checker's ``Feedback.mistake``.

Examples
--------
>>> grading = grading_from_text('[points]\nps-inverse = 2\n[partial.ps-inverse]\n"q itself" = 0.5')
>>> grading.out_of("ps-inverse"), grading.out_of("compose")
(2.0, 1.0)
>>> from quatlesson.course.grade_verdicts import Verdict
>>> grading.points("ps-inverse", Verdict(False, "...", mistake="q itself"))
1.0
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from datetime import UTC, date, datetime
from pathlib import Path

from quatlesson.course.grade_verdicts import Verdict

#: The grading file's name, in the folder of submissions.
GRADING_FILE = "grading.toml"


class GradingFileError(ValueError):
    """A grading file that cannot be used; the message says where and why."""


@dataclass(frozen=True)
class Grading:
    """What the teacher set: points per exercise (1 when not set), partial credit by named
    mistake (a share of the points), the deadline, each student's hand-in time for a
    folder of files, the notebooks assigned and the assignment's title."""

    points_by_exercise: dict[str, float] = field(default_factory=dict)
    partial: dict[str, dict[str, float]] = field(default_factory=dict)
    deadline: datetime | None = None
    handed_in: dict[str, datetime] = field(default_factory=dict)
    assigned: tuple[str, ...] = ()
    title: str = ""

    def out_of(self, exercise_id: str) -> float:
        """The exercise's points.

        Examples
        --------
        >>> Grading().out_of("compose")
        1.0
        """
        return float(self.points_by_exercise.get(exercise_id, 1))

    def points(self, exercise_id: str, verdict: Verdict) -> float:
        """The points ``verdict`` earns: all of them when right, the share set for its
        named mistake when the teacher gave one, else none.

        Examples
        --------
        >>> Grading().points("compose", Verdict(True, "Right."))
        1.0
        """
        if verdict.correct:
            return self.out_of(exercise_id)
        share = self.partial.get(exercise_id, {}).get(verdict.mistake or "", 0.0)
        return share * self.out_of(exercise_id) if verdict.status == "answered" else 0.0

    def is_late(self, handed_in: datetime | None) -> bool:
        """Whether a time of handing in is after the deadline (never, without one).

        Examples
        --------
        >>> Grading(deadline=datetime(2026, 12, 20, tzinfo=UTC)).is_late(
        ...     datetime(2026, 12, 21, tzinfo=UTC))
        True
        """
        return bool(self.deadline and handed_in and handed_in > self.deadline)


def grading_for(submissions: Path, given: str | None = None) -> Grading:
    """The grading file ``given``, else ``grading.toml`` in the folder of ``submissions``
    (or in the nbgrader course folder above ``submitted/``), else the defaults.

    Examples
    --------
    >>> grading_for(Path("no-such-folder")) == Grading()
    True
    """
    if given:
        return read_grading(Path(given))
    for folder in (submissions, submissions.parent if submissions.name == "submitted" else None):
        if folder is not None and (folder / GRADING_FILE).is_file():
            return read_grading(folder / GRADING_FILE)
    return Grading()


def read_grading(path: Path) -> Grading:
    """The grading file at ``path``; raises :class:`GradingFileError` saying what is wrong."""
    try:
        return grading_from_text(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise GradingFileError(f"{path}: not read ({error})") from None
    except GradingFileError as error:
        raise GradingFileError(f"{path}: {error}") from None


def grading_from_text(text: str) -> Grading:
    """A grading file's content, checked (see the module's description for its keys).

    Examples
    --------
    >>> grading_from_text("deadline = 2026-12-20T23:59:00").deadline.tzname()
    'UTC'
    >>> grading_from_text("[points]\\ncompose = -1")
    Traceback (most recent call last):
    ...
    quatlesson.course.grade_points.GradingFileError: [points] compose: a number of points, 0 or more
    """
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise GradingFileError(f"not TOML ({error})") from None
    unknown = set(data) - {"deadline", "assigned", "title", "points", "partial", "handed_in"}
    if unknown:
        raise GradingFileError(f"unknown keys {sorted(unknown)}")
    return Grading(
        points_by_exercise=_numbers(data.get("points", {}), "[points]"),
        partial={id: _numbers(shares, f"[partial.{id}]", most=1.0)
                 for id, shares in _table(data.get("partial", {}), "[partial]").items()},
        deadline=_time(data.get("deadline"), "deadline"),
        handed_in={name: _time(when, f"[handed_in] {name}")
                   for name, when in _table(data.get("handed_in", {}), "[handed_in]").items()},
        assigned=tuple(_notebook_name(name) for name in data.get("assigned", [])),
        title=str(data.get("title", "")),
    )  # fmt: skip


def _table(value: object, where: str) -> dict:
    if not isinstance(value, dict):
        raise GradingFileError(f"{where}: a table of keys and values")
    return value


def _numbers(table: object, where: str, most: float | None = None) -> dict[str, float]:
    checked = {}
    for key, value in _table(table, where).items():
        number_ok = isinstance(value, int | float) and not isinstance(value, bool)
        if not number_ok or value < 0 or (most is not None and value > most):
            wanted = (
                "a number of points, 0 or more" if most is None else f"a share from 0 to {most:g}"
            )
            raise GradingFileError(f"{where} {key}: {wanted}")
        checked[key] = float(value)
    return checked


def _time(value: object, where: str) -> datetime | None:
    if value is None:
        return None
    if isinstance(value, date) and not isinstance(value, datetime):
        raise GradingFileError(f"{where}: a date and a time (2026-12-20T23:59:00+01:00)")
    if not isinstance(value, datetime):
        raise GradingFileError(f"{where}: a TOML date-time, 2026-12-20T23:59:00+01:00, unquoted")
    return value if value.tzinfo else value.replace(tzinfo=UTC)


def _notebook_name(name: object) -> str:
    """``09_problem_set`` or ``09_problem_set.ipynb``: the notebook's file name."""
    text = str(name)
    return text if text.endswith(".ipynb") else text + ".ipynb"
