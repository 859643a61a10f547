"""The verdict a checker gives: correct or not yet, with a message that helps."""

from __future__ import annotations

import html
from dataclasses import dataclass


@dataclass(frozen=True)
class Feedback:
    """A checker's verdict on one answer.

    Shown in a notebook as a green ✓ or a red ✗ line; as plain text it reads the same.

    Examples
    --------
    >>> print(Feedback(True, "That is the point (-2, 1)."))
    ✓ Correct. That is the point (-2, 1).
    >>> bool(Feedback(False, "Try again."))
    False
    >>> print(Feedback(False, "Replace ... by your answer.", answered=False))
    … Not answered yet. Replace ... by your answer.
    """

    correct: bool
    message: str
    #: The short name of the classic mistake the answer looks like, when one was recognised
    #: ("the full angle"): what a grade report counts across a class.
    mistake: str | None = None
    #: False when no answer was given yet (the exercise cell still says ``answer = ...``).
    answered: bool = True

    def __str__(self) -> str:
        mark = self._mark()
        return f"{mark} {self.message}".strip()

    def _mark(self) -> str:
        if self.correct:
            return "✓ Correct."
        return "✗ Not yet." if self.answered else "… Not answered yet."

    def __repr__(self) -> str:
        return str(self)

    def __bool__(self) -> bool:
        return self.correct

    def _repr_html_(self) -> str:
        colour = "#1a7f37" if self.correct else ("#cf222e" if self.answered else "#6e7781")
        mark = self._mark()
        return (
            f'<div style="color: {colour}; font-weight: bold;">{mark} '
            f'<span style="font-weight: normal;">{html.escape(self.message)}</span></div>'
        )
