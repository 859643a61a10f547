"""Exercises of notebook 01 beyond the lecture page's own: turning the plane by
multiplying with a complex number, and undoing a turn.

Examples
--------
>>> from quatlesson.exercises import check
>>> check("turn-by-45", 0.7071 + 0.7071j).correct
True
>>> print(check("undo-quarter-turn", 1j))  # doctest: +ELLIPSIS
✗ Not yet. This looks like the same quarter turn again. ...
"""

from __future__ import annotations

import cmath
import math

from quatlesson.exercises.answers import (
    close,
    expected,
    find_mistake,
    mistake,
    read_point2d,
    rounded_note,
    rounded_too_far,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise

_EXAMPLE = "0.5 + 0.866j (Python writes i as j), or cmath.exp(1j * math.pi / 3)"


def _read_complex(answer: object) -> complex | Feedback:
    """A complex number, or a Feedback saying one was expected."""
    z = read_point2d(answer)
    if isinstance(z, Feedback):
        return expected("a complex number", _EXAMPLE, answer)
    return z


# ----- turn-by-45 --------------------------------------------------------------------------

EIGHTH_TURN = cmath.exp(1j * math.pi / 4)

MISTAKES_45 = [
    (
        1 + 1j,
        mistake(
            "1 + i: the right direction, but its length is √2",
            "Multiplying by a complex number of length r turns by its angle and also "
            "stretches every point by r. A pure turn needs length 1: divide by |1 + i|.",
        ),
    ),
    (
        cmath.exp(45j),
        mistake(
            "45 used as radians",
            "cmath.exp(1j * θ) takes θ in radians; 45 radians is more than seven turns. "
            "Convert first with math.radians(45), or write π/4.",
        ),
    ),
    (
        cmath.exp(-1j * math.pi / 4),
        mistake("the turn clockwise", "A positive angle turns counterclockwise: e^(+iθ)."),
    ),
    (
        cmath.exp(1j * math.pi / 8),
        mistake(
            "half the angle (22.5°)",
            "In the plane, multiplying by e^(iθ) once turns by the whole θ. (Quaternions "
            "use half angles, because q appears twice in q p q*: that comes in notebook 03.)",
        ),
    ),
    (1j, mistake("a quarter turn (90°)", "i turns by 90°; 45° is half of that.")),
]


@exercise(
    "turn-by-45",
    task="Give the complex number that turns every point of the plane by 45° "
    "counterclockwise when you multiply by it.",
    accepts="e^(iπ/4) = (√2/2)(1 + i) ≈ 0.7071 + 0.7071j, as a complex number or a pair",
    mistakes="1 + 1j (also stretches by √2); 45 used as radians; the clockwise turn; "
    "half the angle; a quarter turn",
)
def judge_turn_by_45(answer: object) -> Feedback:
    """Judge the complex number of a turn by 45°."""
    z = _read_complex(answer)
    if isinstance(z, Feedback):
        return z
    if close(z, EIGHTH_TURN):
        return Feedback(
            True,
            "e^(iπ/4) = cos 45° + i sin 45° ≈ 0.7071 + 0.7071i: length 1, angle 45°. "
            "Multiplying by it twice gives e^(iπ/2) = i, a quarter turn." + rounded_note(z),
        )
    rounded = rounded_too_far(z, EIGHTH_TURN)
    if rounded is not None:
        return rounded
    return find_mistake(
        z,
        MISTAKES_45,
        otherwise=Feedback(
            False,
            "Not a turn by 45°. The number that turns by θ is e^(iθ) = cos θ + i sin θ, "
            "with θ in radians.",
        ),
    )


# ----- undo-quarter-turn -------------------------------------------------------------------

MISTAKES_UNDO = [
    (
        1j,
        mistake(
            "the same quarter turn again",
            "Multiplying by i twice turns by 180° (i·i = -1). To come back, turn the other way.",
        ),
    ),
    (
        -1 + 0j,
        mistake("a half turn", "-1 = e^(iπ) turns every point by 180°, not back by 90°."),
    ),
    (1 + 0j, mistake("no turn at all", "1 leaves every point where it is, the turned one too.")),
]


@exercise(
    "undo-quarter-turn",
    task="Multiplying by i turns the plane by 90°. Give the complex number that undoes "
    "that turn (multiplying by it brings every turned point back).",
    accepts="-i, written -1j (it is 1/i, the conjugate of i, e^(-iπ/2))",
    mistakes="i again (a half turn in all); -1 (a half turn); 1 (no turn)",
)
def judge_undo_quarter_turn(answer: object) -> Feedback:
    """Judge the number that undoes a quarter turn."""
    z = _read_complex(answer)
    if isinstance(z, Feedback):
        return z
    if close(z, -1j):
        return Feedback(
            True,
            "i·(-i) = -i² = 1, so -i undoes i. It is the conjugate of i: for a number of "
            "length 1 the conjugate is the inverse, as it will be for unit quaternions.",
        )
    return find_mistake(
        z,
        MISTAKES_UNDO,
        otherwise=Feedback(
            False,
            "Not the undoing turn. Look for the number w with i·w = 1, or the turn by -90°.",
        ),
    )
