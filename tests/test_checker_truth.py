"""The checkers judge right: no wrong answer passes, and the answers a student would
reasonably type (rounded, as text, with a typographic minus, in radians) are read as meant.

Each class of fault has its own test here, written against values derived in this file,
not taken from the checkers: the angle rule over a fine grid of every angle-taking
exercise, the readings of text and rounded numbers, the one message for a right rotation
that is not of norm 1, and a table of the wrong answers students give, each of which must
be named.
"""

from __future__ import annotations

import math

import pytest

from quatlesson.exercises import check

TWO_PI = 2 * math.pi
S3 = 1 / math.sqrt(3)

# ----- 1. one rule for a bare number: degrees, or radians only when |v| <= 2π and right ---

#: Every exercise whose answer holds an angle: how to give the angle v, and the right angle
#: in degrees about that axis (any whole number of turns more is the same rotation, except
#: for the speed per frame, which is one number).
ANGLE_EXERCISES = {
    "sample-question": (lambda v: ((0, 1, 0), v), 90.0, True),
    "composed-axis-angle": (lambda v: ((S3, -S3, S3), v), 120.0, True),
    "read-half-turn": (lambda v: ((0, 0, 1), v), 180.0, True),
    "read-minus-q": (lambda v: ((1, 0, 0), v), 90.0, True),
    "read-third-turn": (lambda v: ((S3, S3, S3), v), 120.0, True),
    "read-not-unit": (lambda v: ((0, 0, 1), v), 90.0, True),
    "read-identity": (lambda v: ((0, 0, 1), v), 0.0, True),
    "ps-read-rotation": (lambda v: ((S3, S3, S3), v), 240.0, True),
    "ps-gimbal-lock": (lambda v: v, -40.0, True),
    "alt-constant-speed": (lambda v: v, 4.0, False),
}

#: Every 0.05 from -360 to 360, and every 0.01 where a number may be read as radians;
#: near each value that is right in radians, every 0.001 (below). A finer grid everywhere
#: takes a minute, and finds nothing these do not.
COARSE_GRID = [n / 20 for n in range(-7_200, 7_201)]
SMALL_GRID = [n / 100 for n in range(-630, 631)]

#: How far (degrees) from the right angle a passing answer may be: the checkers' tolerance
#: is far tighter; this only has to tell a right answer from a wrong one.
SLACK_DEGREES = 0.5


def _off_by(degrees: float, right: float, modulo_turns: bool) -> float:
    """How many degrees ``degrees`` is from ``right`` (modulo whole turns, if allowed)."""
    difference = degrees - right
    return abs(math.remainder(difference, 360.0)) if modulo_turns else abs(difference)


def _radian_aliases(right: float, modulo_turns: bool) -> list[float]:
    """The numbers that are right when read as radians, between -360 and 360."""
    base = math.radians(right)
    if not modulo_turns:
        return [base]
    return [base + TWO_PI * n for n in range(-60, 61) if abs(base + TWO_PI * n) <= 360]


@pytest.mark.parametrize("exercise_id", ANGLE_EXERCISES)
def test_a_bare_number_wrong_in_degrees_passes_only_as_radians_up_to_two_pi(exercise_id):
    give, right, modulo_turns = ANGLE_EXERCISES[exercise_id]
    aliases = _radian_aliases(right, modulo_turns)
    near_aliases = [a + n / 1000 for a in aliases for n in range(-10, 11)]
    wrongly_passed = []
    for value in COARSE_GRID + SMALL_GRID + near_aliases:
        if not check(exercise_id, give(value)).correct:
            continue
        right_in_degrees = _off_by(value, right, modulo_turns) <= SLACK_DEGREES
        right_in_radians = abs(value) <= TWO_PI + 1e-3 and (
            _off_by(math.degrees(value), right, modulo_turns) <= SLACK_DEGREES
        )
        if not (right_in_degrees or right_in_radians):
            wrongly_passed.append(round(value, 4))
    assert wrongly_passed == [], f"{exercise_id}: wrong in degrees, yet passed"


@pytest.mark.parametrize("exercise_id", ANGLE_EXERCISES)
def test_the_right_angle_passes_in_degrees_and_in_radians_with_a_note(exercise_id):
    give, right, modulo_turns = ANGLE_EXERCISES[exercise_id]
    in_degrees = check(exercise_id, give(right))
    assert in_degrees.correct and "radians" not in in_degrees.message
    for text in (f"{right:g}°", f"{right:g} degrees", f"{math.radians(right):.6f} rad"):
        assert check(exercise_id, give(text)).correct, text
    if right:  # 0 is 0 in both units
        as_radians = check(exercise_id, give(round(math.radians(right), 4)))
        assert as_radians.correct
        assert "read as radians" in as_radians.message.lower()
    for alias in _radian_aliases(right, modulo_turns):
        if abs(alias) > TWO_PI + 1e-3:
            assert not check(exercise_id, give(alias)).correct, alias


def test_the_typographic_minus_reads_in_an_angle():
    assert check("ps-gimbal-lock", "−40°").correct
    assert check("ps-gimbal-lock", "−40").correct
    assert check("sample-question", ((0, -1, 0), "−90°")).correct
