"""No exercise's answer is in sight before the exercise, and no hint gives it away.

For each exercise of notebooks/*.ipynb, every output stored above its cell (printed text
and text/plain results) is read in the forms a student could copy from it: the whole text,
each line, each piece between "=" or ":" or wide gaps, each number, each tuple or list
literal (numpy's printed arrays too), each (vector, number) pair on a line, and the
"name = value" pairs as a dict. Each form goes to the exercise's own checker: none may be
correct. The outputs of exercise cells themselves are not read: the learner's and the
student's editions clear them. Every hint is read the same way.
"""

from __future__ import annotations

import ast
import json
import re

import pytest
from notebook_runs import NOTEBOOKS, shown_text

from quatlesson.course.editions import exercise_cells, solution_cells
from quatlesson.exercises.hints import HINTS
from quatlesson.exercises.registry import check

NUMBER = r"[-+−]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
NUMBER_RE = re.compile(NUMBER)
BRACKETS = re.compile(r"[\(\[][^\(\)\[\]]*[\)\]]")
NESTED = re.compile(r"[\(\[](?:[^\(\)\[\]]|[\(\[][^\(\)\[\]]*[\)\]])*[\)\]]")
PAIR = re.compile(r"([A-Za-z][\w²⁻¹*]*)\s*=\s*([^=\s]+)")


def number(text: str) -> float | int:
    text = text.replace("−", "-")
    value = float(text)
    return int(value) if value.is_integer() and "." not in text else value


def literal(text: str) -> object | None:
    """A bracketed piece as Python reads it, or as numpy prints an array ([1. 0. 0.])."""
    cleaned = text.replace("−", "-")
    try:
        return ast.literal_eval(cleaned)
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
        pass
    numbers = NUMBER_RE.findall(cleaned)
    if numbers and re.fullmatch(rf"[\(\[]\s*(?:{NUMBER}[\s,]*)+[\)\]]", cleaned):
        return [number(found) for found in numbers]
    return None


def pieces(line: str) -> list[str]:
    """The parts of a line between '=', ':' or two spaces or more."""
    return [part.strip() for part in re.split(r"=|:|\s{2,}", line) if part.strip()]


def answer_forms(text: str) -> list[object]:
    """Everything in ``text`` a student could copy as an answer (see the module docstring).

    >>> forms = answer_forms("u . v = 32\\nu x v = [-3.  6. -3.]")
    >>> 32 in forms and [-3.0, 6.0, -3.0] in forms
    True
    >>> {"ij": "k", "ji": "-k"} in answer_forms("ij = k     ji = -k")
    True
    """
    forms: list[object] = [text, text.strip()]
    for line in text.splitlines():
        forms.append(line.strip())
        forms += pieces(line)
        for piece in pieces(line):
            try:
                forms.append(complex(piece.replace(" ", "").replace("i", "j")))
            except ValueError:
                pass
        values = [literal(found) for found in NESTED.findall(line) + BRACKETS.findall(line)]
        forms += [value for value in values if value is not None]
        # a vector, then a number after it on the same line: (axis, angle)
        for found in BRACKETS.finditer(line):
            vector = literal(found.group())
            after = NUMBER_RE.search(line, found.end())
            if vector is not None and after:
                forms.append((vector, number(after.group())))
    forms += [number(found) for found in NUMBER_RE.findall(text)]
    pairs = dict(PAIR.findall(text))
    if pairs:
        forms += [pairs, list(pairs.values())]
    return forms


def passing_forms(exercise: str, text: str) -> list[object]:
    """The forms read from ``text`` that the exercise's checker says are correct."""
    return [form for form in answer_forms(text) if check(exercise, form).correct]


def test_the_reader_finds_what_a_student_could_copy():
    assert 32 in passing_forms("dot-product", "u . v = 32")
    assert [-3.0, 6.0, -3.0] in passing_forms("cross-product", "u x v = [-3.  6. -3.]\n")
    assert passing_forms("ij-products", "ij = k  ji = -k\njk = i  kj = -i\nki = j  ik = -j\n")
    assert passing_forms("q1-plus-q2", "q1 + q2 = 4 + 2i + 4j")
    assert passing_forms("sample-question", "axis (0, 1, 0), angle 90°")
    assert not passing_forms("dot-product", "u . v = 31, u x v = (30, 2)")


def answers_in_sight(path) -> list[str]:
    """'(notebook, cell, exercise): output' for each output above an exercise that passes."""
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    cleared = set(solution_cells({"cells": cells}))
    found = []
    for exercise, at in exercise_cells({"cells": cells}).items():
        for index in range(at):
            text = shown_text(cells[index])
            if index in cleared or not text:
                continue
            for form in passing_forms(exercise, text)[:1]:
                found.append(
                    f"({path.name}, cell {index}, {exercise}): shows {form!r} above the "
                    f"exercise in cell {at}"
                )
    return found


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_no_output_above_an_exercise_shows_its_answer(path):
    found = answers_in_sight(path)
    assert not found, (
        "an answer is in sight before its exercise (ask for it before showing it, or show "
        "a different example):\n" + "\n".join(found)
    )


@pytest.mark.parametrize("exercise", sorted(HINTS))
def test_no_hint_gives_the_answer(exercise):
    for number_, step in enumerate(HINTS[exercise], start=1):
        assert not passing_forms(exercise, step), f"hint {number_} of {exercise!r} gives it away"
