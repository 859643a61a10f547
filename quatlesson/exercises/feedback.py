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
    """

    correct: bool
    message: str

    def __str__(self) -> str:
        mark = "✓ Correct." if self.correct else "✗ Not yet."
        return f"{mark} {self.message}".strip()

    def __repr__(self) -> str:
        return str(self)

    def __bool__(self) -> bool:
        return self.correct

    def _repr_html_(self) -> str:
        colour = "#1a7f37" if self.correct else "#cf222e"
        mark = "✓ Correct." if self.correct else "✗ Not yet."
        return (
            f'<div style="color: {colour}; font-weight: bold;">{mark} '
            f'<span style="font-weight: normal;">{html.escape(self.message)}</span></div>'
        )
