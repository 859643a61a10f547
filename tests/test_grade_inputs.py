"""Homework you can trust: what a hostile student types, hands in or writes, and what an
honest one writes, each read by the grader as it should be.

- Every answer reader reads text in time linear in its length (a text of a million
  characters gets a verdict at once), run in a fresh Python that is stopped if it hangs.
- The exercise calls are found in the syntax tree, and the answer judged is the value the
  kernel computed, once.
- A submitted file is opened only if it is a regular file; whatever it is, it gets a row.
- A checker that runs too long gives a verdict instead of holding the grader up.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[1]

# ----- answer readers: linear in what was typed --------------------------------------------

#: A million characters of each shape on which a backtracking pattern takes long.
LONG = 10**6
SHAPES = {
    "spaces then !": " " * LONG + "!",
    "a number, spaces then !": "1" + " " * LONG + "!",
    "digits then !": "1" * LONG + "!",
    "signs": "+-" * (LONG // 2),
    "opening brackets": "(" * LONG,
    "bracket, spaces, number, spaces, !": "(" + " " * LONG + "1" + " " * LONG + "!",
    "pi, spaces then /": "pi" + " " * LONG + "/",
    "fractions": "1/" * (LONG // 2),
    "dots": "." * LONG,
    "exponents": "1e" * (LONG // 2),
    "terms": "i+" * (LONG // 2),
    "degree signs": "°" * LONG,
}

READERS = """
from quatlesson.exercises import answers, check, all_exercises
text = {text!r}
readers = [answers.read_number, answers.read_quaternion, answers.read_vector3,
           answers.read_point2d, answers.read_angle, answers.read_axis_angle]
for reader in readers:
    assert isinstance(reader(text), answers.Feedback), reader
assert isinstance(answers.read_numbers(text, 3, "three numbers", "(1, 2, 3)"), answers.Feedback)
assert isinstance(answers.read_axis_angle(((0, 0, 1), text)), answers.Feedback)
# The text parsers, on their own, are linear too.
answers.parse_number(text), answers.parse_quaternion(text), answers._numbers_from_text(text)
answers._parse_angle(text, "an angle", "90"), answers._parse_complex(text, "a point", "1j")
for exercise in all_exercises():
    assert not check(exercise.id, text).correct, exercise.id
print("read")
"""


def finishes_in_a_fresh_python(code: str, seconds: float) -> str:
    """Run ``code`` in a new Python; fail the test if it is still running after
    ``seconds`` (a generous bound: a pattern that backtracks takes hours here)."""
    try:
        done = subprocess.run(
            [sys.executable, "-"], input=code,
            capture_output=True, text=True, timeout=seconds, cwd=REPOSITORY,
        )  # fmt: skip
    except subprocess.TimeoutExpired:
        pytest.fail(f"still reading after {seconds} s: a reader is not linear in its input")
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


@pytest.mark.parametrize("shape", SHAPES)
def test_every_reader_answers_a_million_characters_at_once(shape):
    code = READERS.format(text=SHAPES[shape])
    assert finishes_in_a_fresh_python(code, seconds=60).strip() == "read"


def test_a_long_text_answer_is_refused_saying_why():
    from quatlesson.exercises.answers import read_angle

    message = read_angle(" " * 1000 + "90°").message
    assert message.startswith("An answer of 1,003 characters is too long to read")


@pytest.mark.parametrize(
    "text, degrees",
    [("90°", 90), (" - 90 deg ", -90), ("pi / 2", 90), ("π/2", 90), ("2 * pi rad", 360),
     ("1.5708 radians", 90), ("\t45\n degrees", 45), (".5e2", 50)],
)  # fmt: skip
def test_the_angle_reader_still_reads_every_way_of_writing_an_angle(text, degrees):
    import math

    from quatlesson.exercises.answers import read_angle

    angle = read_angle(text)
    radians = angle.value if angle.unit == "radians" else math.radians(angle.value)
    assert math.isclose(math.degrees(radians), degrees, rel_tol=1e-4)


@pytest.mark.parametrize("text", ["pi pi", "1 2", "90 °°", "/2", "deg"])
def test_the_angle_reader_still_refuses_what_is_no_angle(text):
    from quatlesson.exercises.answers import Feedback, read_angle

    assert isinstance(read_angle(text), Feedback)
