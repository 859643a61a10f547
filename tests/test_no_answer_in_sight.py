"""No exercise's answer is in sight before the learner answers it, and no hint gives it away.

For each exercise of notebooks/*.ipynb, the test reads what a learner sees before they answer
it, in the learner's edition (built as ``make lab`` builds it: exercise cells stubbed and their
outputs cleared, every other cell as stored):

- every cell of every earlier notebook: its text (prose, quotes of the lecture page, code)
  and its outputs;
- every cell above the exercise in its own notebook, the same way, checker demos included
  (a demo's message is an output like any other);
- the exercise cell itself as the learner gets it;
- the cells that follow it up to the next heading, text and outputs: a value printed just
  below a question is read before the question is answered.

Each text is read in the forms a student could copy from it (see :func:`answer_forms`): the
whole text, each line, each piece between "=" or ":" or wide gaps, each number (also read as
degrees), each tuple or list (numpy's printed arrays too), each quaternion or complex number
written as ``w + xi + yj + zk``, each (vector, number) pair on a line in either order, and
the "name = value" pairs as a dict; prose is read as written and with its LaTeX made plain
(``$90^\\circ$`` is 90°, ``\\tfrac{1}{2}`` is 1/2). Each form goes to the exercise's own reader,
``check(id, form)``: none may be correct. Every hint is read the same way.

A few values pass an exercise's reader while saying nothing about its answer (−1 is i², the
lecture page's rule, and also ijk's value). Those are listed in :data:`NOT_THE_ANSWER`, each
with where it is and why it gives nothing away; the list must stay short and every entry must
still be needed.
"""

from __future__ import annotations

import ast
import functools
import json
import re
from dataclasses import dataclass

import pytest
from notebook_runs import NOTEBOOKS, shown_text

from quatlesson.course.editions import _source_text, exercise_cells, make_edition_notebook
from quatlesson.exercises.hints import HINTS
from quatlesson.exercises.registry import check

NUMBER = r"[-+−]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
UNSIGNED = r"(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
NUMBER_RE = re.compile(NUMBER)
BRACKETS = re.compile(r"[\(\[][^\(\)\[\]]*[\)\]]")
NESTED = re.compile(r"[\(\[](?:[^\(\)\[\]]|[\(\[][^\(\)\[\]]*[\)\]])*[\)\]]")
PAIR = re.compile(r"([A-Za-z][\w²⁻¹*]*)\s*=\s*([^=\s]+)")
# w + xi + yj + zk, or a part of it: terms such as 2, 0.5i, -j, 3k joined by + or -, one
# unit letter at least (a lone number is read as a number)
_TERM = rf"(?:{UNSIGNED}\s*\*?\s*[ijk]?|[ijk])"
QUATERNION = re.compile(rf"(?<![\w.])[-+]?\s*{_TERM}(?:\s*[-+]\s*{_TERM})*(?![\w.])")
UNIT = re.compile(r"(?<![A-Za-z])\d*\.?\d*\s*\*?\s*[ijk](?![\w])")
NEAR = re.compile(r"[^.;!?()\[\]\d]{0,30}")  # a few words between an axis and its angle
POINT_BEFORE = re.compile(r"\bpoints?\s*\S{0,3}\s*$")
DEGREES = re.compile(rf"({NUMBER})\s*(?:°|degrees)")
LATEX = [
    (re.compile(r"\^\{?\\circ\}?"), "°"),
    (re.compile(r"\\[td]?frac\{([^{}]*)\}\{([^{}]*)\}"), r"(\1)/(\2)"),
    (re.compile(r"\\(?:left|right|big|Big|bigl|bigr)\s*([()\[\]|.])"), r"\1"),
    (re.compile(r"\\(?:,|;|!|:|quad|qquad)"), " "),
    (re.compile(r"\\(?:cdot|times)"), "*"),
    (re.compile(r"\\(?:mathbf|mathrm|text|operatorname)\{([^{}]*)\}"), r"\1"),
    (re.compile(r"[${}]"), ""),
    (re.compile(r"\*\*"), ""),  # markdown's bold
    (re.compile(r"−"), "-"),
]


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


def plain(text: str) -> str:
    """Prose with its LaTeX and markdown made plain, as a student reads it.

    >>> plain(r"a $90^\\circ$ rotation about $(0,1,0)$, $q = \\tfrac{1}{2} + \\tfrac{1}{2}i$")
    'a 90° rotation about (0,1,0), q = (1)/(2) + (1)/(2)i'
    """
    for pattern, replacement in LATEX:
        text = pattern.sub(replacement, text)
    return text


def pieces(line: str) -> list[str]:
    """The parts of a line between '=', ':' or two spaces or more."""
    return [part.strip() for part in re.split(r"=|:|\s{2,}", line) if part.strip()]


def _fractions(text: str) -> str:
    """(1)/(2) as 0.5, so that a fraction written in LaTeX is read as its number."""

    def value(found: re.Match) -> str:
        top, bottom = float(found[1]), float(found[2])
        return repr(top / bottom) if bottom else found[0]

    return re.sub(rf"\(({UNSIGNED})\)/\(({UNSIGNED})\)", value, text)


def _forms_of_line(line: str, output: bool) -> list[object]:
    forms: list[object] = [line.strip()]
    forms += pieces(line)
    for piece in pieces(line):
        try:
            forms.append(complex(piece.replace(" ", "").replace("i", "j")))
        except ValueError:
            pass
    values = [literal(found) for found in NESTED.findall(line) + BRACKETS.findall(line)]
    forms += [value for value in values if value is not None]
    # w + xi + yj + zk, as text (every reader takes that form) and as a complex number
    for found in QUATERNION.finditer(line):
        written = found.group().strip()
        if UNIT.search(written):
            forms.append(written)
            if "j" not in written and "k" not in written:
                try:
                    forms.append(complex(written.replace(" ", "").replace("i", "j")))
                except ValueError:
                    pass
    # a vector and a number next to it, in either order: (axis, angle); in prose, only
    # when a few words join them ("90° about (0, 1, 0)", "axis (0, 1, 0), angle 90") and the
    # vector is not a point being turned
    for found in BRACKETS.finditer(line):
        vector = literal(found.group())
        if vector is None or POINT_BEFORE.search(line[: found.start()]):
            continue
        after = NUMBER_RE.search(line, found.end())
        if after and (NEAR.fullmatch(line[found.end() : after.start()])):
            forms.append((vector, number(after.group())))
        before = list(NUMBER_RE.finditer(line[: found.start()]))
        if before and (NEAR.fullmatch(line[before[-1].end() : found.start()])):
            forms.append((vector, number(before[-1].group())))
    forms += [number(found) for found in DEGREES.findall(line)]
    return forms


def answer_forms(text: str, output: bool = True) -> list[object]:
    """Everything in ``text`` a student could copy as an answer (see the module docstring).

    >>> forms = answer_forms("u . v = 32\\nu x v = [-3.  6. -3.]")
    >>> 32 in forms and [-3.0, 6.0, -3.0] in forms
    True
    >>> {"ij": "k", "ji": "-k"} in answer_forms("ij = k     ji = -k")
    True
    >>> ((0, 1, 0), 90) in answer_forms(r"Answer: a $90^\\circ$ rotation about $(0,1,0)$")
    True
    >>> "4 + 2i + 4j" in answer_forms("the sum is $4 + 2i + 4j$, not (4, 0, 4, 0)")
    True
    """
    readings = [text]
    for made_plain in (plain(text), _fractions(plain(text))):
        if made_plain not in readings:
            readings.append(made_plain)
    forms: list[object] = [text, text.strip()]
    for reading in readings:
        for line in reading.splitlines():
            forms += _forms_of_line(line, output)
        forms += [number(found) for found in NUMBER_RE.findall(reading)]
        pairs = dict(PAIR.findall(reading))
        if pairs:
            forms += [pairs, list(pairs.values())]
    return forms


def passing_forms(exercise: str, text: str, output: bool = True) -> list[object]:
    """The forms read from ``text`` that the exercise's own reader says are correct."""
    return [form for form in _unique(answer_forms(text, output)) if _passes(exercise, form)]


def _written_value(text: str) -> object | None:
    """A number, or the four parts of a quaternion written as ``w + xi + yj + zk`` (Python's
    ``1j`` read as i), or None."""
    text = text.replace("−", "-").replace(" ", "")
    try:
        return number(text)
    except ValueError:
        pass
    if len(text) > 60 or not re.fullmatch(rf"[-+]?{_TERM}(?:[-+]{_TERM})*", text):
        return None
    parts = [0.0, 0.0, 0.0, 0.0]
    for sign, size, unit in re.findall(rf"([-+]?)({UNSIGNED})?\*?([ijk]?)", text):
        if size or unit:
            value = float(size) if size else 1.0
            parts["_ijk".index(unit or "_")] += -value if sign == "-" else value
    units = [abs(part) > 1e-9 for part in parts]
    if sum(units) == 1 and abs(abs(parts[units.index(True)]) - 1) < 1e-9:
        return 1j if units.index(True) else 1
    return None


def is_common(form: object) -> bool:
    """A lone whole number from -10 to 10, or a lone unit ±1, ±i, ±j, ±k: too common to say
    anything outside the exercise's own section (counts, i² = -1, the names of the units).

    >>> [is_common(form) for form in (4, "-1", -1j, "-k", 9009, "2i", (0, 1, 0))]
    [True, True, True, True, False, False, False]
    """
    if isinstance(form, str):
        form = _written_value(form)
        if form is None:
            return False
    if isinstance(form, complex) and form.real == 0 and abs(form.imag) == 1:
        return True
    if isinstance(form, complex) and form.imag == 0:
        form = form.real
    if isinstance(form, (int, float)) and not isinstance(form, bool):
        return float(form).is_integer() and abs(form) <= 10
    return False


def _key(form: object) -> str:
    return f"{type(form).__name__}:{form!r}"


def _unique(forms: list[object]) -> list[object]:
    seen: dict[str, object] = {}
    for form in forms:
        seen.setdefault(_key(form), form)
    return list(seen.values())


_VERDICTS: dict[tuple[str, str], bool] = {}


def _passes(exercise: str, form: object) -> bool:
    """check(exercise, form).correct, asked once for each exercise and form."""
    key = (exercise, _key(form))
    if key not in _VERDICTS:
        _VERDICTS[key] = check(exercise, form).correct
    return _VERDICTS[key]


# ----- what a learner sees before answering -----------------------------------------------


@dataclass(frozen=True)
class Seen:
    """One text a learner sees before answering an exercise: where it is and what it says."""

    notebook: str
    cell: int
    where: str  # "earlier notebook", "above", "the exercise cell", "below"
    text: str
    output: bool  # an output (read as printed), or the cell's own text (prose, comments)
    in_section: bool  # between the heading above the exercise and the next heading


@functools.cache
def learner_cells(name: str) -> tuple[dict, ...]:
    """The cells of notebook ``name`` in the learner's edition, as ``make lab`` writes them."""
    path = next(path for path in NOTEBOOKS if path.name == name)
    notebook = json.loads(path.read_text(encoding="utf-8"))
    make_edition_notebook(notebook, name, "learner")
    return tuple(notebook["cells"])


def cell_texts(cell: dict) -> list[tuple[str, bool]]:
    """What a cell shows, as (text, is an output): its prose, or its code's comments (the
    code itself computes what its outputs show), then its outputs."""
    source = _source_text(cell)
    if cell.get("cell_type") == "code":
        source = "\n".join(line.split("#", 1)[1] for line in source.splitlines() if "#" in line)
    return [(source, False), (shown_text(cell), True)]


def cell_text(cell: dict) -> str:
    return "\n".join(text for text, _ in cell_texts(cell))


def is_heading(cell: dict) -> bool:
    return cell.get("cell_type") == "markdown" and _source_text(cell).lstrip().startswith("#")


def seen_before_answering(name: str) -> dict[str, list[Seen]]:
    """{exercise id: every text a learner sees before answering it} for notebook ``name``."""
    names = [path.name for path in NOTEBOOKS]
    earlier = [
        Seen(other, index, "earlier notebook", text, output, False)
        for other in names[: names.index(name)]
        for index, cell in enumerate(learner_cells(other))
        for text, output in cell_texts(cell)
    ]
    cells = learner_cells(name)
    found = {}
    for exercise, at in exercise_cells({"cells": list(cells)}).items():
        start = max([index for index in range(at) if is_heading(cells[index])], default=0)
        end = next((i for i in range(at + 1, len(cells)) if is_heading(cells[i])), len(cells))
        seen = list(earlier)
        for index in range(end):
            where = "above" if index < at else "the exercise cell" if index == at else "below"
            seen += [
                Seen(name, index, where, text, output, index >= start)
                for text, output in cell_texts(cells[index])
            ]
        found[exercise] = seen
    return found


@functools.cache
def _forms_of(text: str, output: bool) -> tuple[object, ...]:
    return tuple(_unique(answer_forms(text, output)))


# Values that pass an exercise's reader while giving nothing away: (exercise, the value as
# read, the notebook where it is seen) -> why. Keep it short; each entry must still be needed.
SAMPLE = "the sample question's q = 0.707 + 0.707j (90° about y), shown as its own example"
THIRD_TURN = "0.5 + 0.5i + 0.5j + 0.5k, the course's example of a 120° turn about (1, 1, 1)"
NOT_THE_ANSWER: dict[tuple[str, str, str], str] = {
    ("turn-by-45", "'0.707 + 0.707j'", "00_start_here.ipynb"): (
        "the map names the sample question's quaternion; its j is a unit of a quaternion, "
        "which the complex reader takes for Python's 1j"
    ),
    ("undo-quarter-turn", "'0. -1.]'", "00_start_here.ipynb"): (
        "a fragment of numpy's printed vector [ 0.  0. -1.] (y cross x), read as 0 - 1i"
    ),
    ("ijk-product", "-1", "02_ijk_rules.ipynb"): (
        "i² = j² = k² = -1, the lecture page's rule the exercise starts from; ijk multiplies "
        "three different units"
    ),
    ("alt-constant-speed", "4", "06_animating_rotations.ipynb"): "'as 4-vectors'",
    **{
        ("axis-angle-quaternion", shown, "00_start_here.ipynb"): (
            "00's example of the storage order, 90° about z written scalar first; 03's "
            "exercise asks for the quaternion of an axis that is not unit, by the formula"
        )
        for shown in ("'(0.7071, 0.0, 0.0, 0.7071)'", "(0.7071, 0.0, 0.0, 0.7071)")
    },
    ("sample-question", "((0.0, 1.0, 0.0), 90)", "03_rotating_a_point.ipynb"): (
        "the rotation widget's first frame, 03's running example (90° about y); 05 asks "
        "the way back, from q"
    ),
    ("read-third-turn", "((0.577, 0.577, 0.577), 120.0)", "04_composing_rotations.ipynb"): (
        "the composition widget's first frame: q1 q2 read as an axis and an angle"
    ),
    ("read-minus-q", "((1.0, 0.0, 0.0), 90)", "04_composing_rotations.ipynb"): (
        "the composition widget's first frame, 'The F turned 90° about (1.00, 0.00, 0.00)', "
        "04's running example; 05 asks to read the axis and angle of a -q"
    ),
    **{
        ("alt-euler-to-quaternion", "'0.5 + 0.5i + 0.5j + 0.5k'", notebook): THIRD_TURN
        for notebook in ("04_composing_rotations.ipynb", "05_sample_question.ipynb")
    },
    **{
        ("ps-sequence-of-turns", shown, notebook): SAMPLE
        for notebook, shown in [
            ("00_start_here.ipynb", "'0.707 + 0.707j'"),
            ("03_rotating_a_point.ipynb", "'0.707107 + 0.707107j'"),
            ("03_rotating_a_point.ipynb", "'-0.707107 - 0.707107j'"),
            ("04_composing_rotations.ipynb", "'0.707107 + 0.707107j'"),
            ("05_sample_question.ipynb", "'0.707 + 0.707j'"),
            ("05_sample_question.ipynb", "'0.707107 + 0.707107j'"),
            ("05_sample_question.ipynb", "'-0.707 - 0.707j'"),
            ("05_sample_question.ipynb", "'-0.707107 - 0.707107j'"),
        ]
    },
    ("ps-keyframe-sign", "'-0.5 + 0.866025k'", "06_animating_rotations.ipynb"): (
        "06's keys 0°, 120°, 240° about z, signs chosen against the previous key: problem "
        "13 draws on it with the same keys (new numbers need a new checker)"
    ),
}


def answers_in_sight(name: str) -> tuple[list[str], set[tuple[str, str, str]]]:
    """'(place, exercise): shows ...' for each text a learner sees before answering an
    exercise that its reader accepts; and the entries of NOT_THE_ANSWER used."""
    found, allowed = [], set()
    for exercise, seen in seen_before_answering(name).items():
        for place in seen:
            for form in _forms_of(place.text, place.output):
                if (is_common(form) and not place.in_section) or not _passes(exercise, form):
                    continue
                key = (exercise, repr(form), place.notebook)
                if key in NOT_THE_ANSWER:
                    allowed.add(key)
                    continue
                found.append(
                    f"({place.notebook}, cell {place.cell}, {place.where}) shows {form!r}, "
                    f"an answer to {exercise!r} (in {name})"
                )
                break
    return found, allowed


# ----- the tests -----------------------------------------------------------------------------


def test_the_reader_finds_what_a_student_could_copy():
    assert 32 in passing_forms("dot-product", "u . v = 32")
    assert [-3.0, 6.0, -3.0] in passing_forms("cross-product", "u x v = [-3.  6. -3.]\n")
    assert passing_forms("ij-products", "ij = k  ji = -k\njk = i  kj = -i\nki = j  ik = -j\n")
    assert passing_forms("q1-plus-q2", "q1 + q2 = 4 + 2i + 4j")
    assert passing_forms("sample-question", "axis (0, 1, 0), angle 90°")
    assert not passing_forms("dot-product", "u . v = 31, u x v = (30, 2)")


def test_the_reader_reads_prose_and_quotes():
    # the lecture page's answer, quoted in LaTeX, the number before the axis
    quote = r"> Answer: a $90^\circ$ rotation about the axis $(0,1,0)$"
    assert passing_forms("sample-question", quote)
    # a quaternion or a complex number written in prose
    assert passing_forms("q1-plus-q2", r"the right sum is $4 + 2i + 4j$")
    assert passing_forms("rotate-2d", r"so $c' = (1+2i)i = -2+i$")
    # a number in a checker's message, beside other numbers
    assert passing_forms("practice-vertex-cost", "9 numbers, e.g. 9009 or 36000")
    assert not passing_forms("sample-question", r"a $45^\circ$ rotation about $(1,0,0)$")


def test_what_the_learner_sees_includes_earlier_notebooks_and_the_cells_below():
    seen = seen_before_answering("06_animating_rotations.ipynb")["anim-nlerp-angle"]
    places = {(place.notebook, place.where, place.output) for place in seen}
    assert ("00_start_here.ipynb", "earlier notebook", False) in places  # prose
    assert ("05_sample_question.ipynb", "earlier notebook", True) in places  # outputs
    assert ("06_animating_rotations.ipynb", "below", True) in places
    assert all(place.notebook <= "06_animating_rotations.ipynb" for place in seen)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_nothing_a_learner_sees_before_an_exercise_shows_its_answer(path):
    found, _ = answers_in_sight(path.name)
    assert not found, (
        "an answer is in sight before the learner answers it (ask for it before showing it, "
        "say it another way, or show a different example):\n" + "\n".join(found)
    )


def test_every_allowed_value_is_still_needed():
    used = set()
    for path in NOTEBOOKS:
        used |= answers_in_sight(path.name)[1]
    assert set(NOT_THE_ANSWER) <= used, set(NOT_THE_ANSWER) - used


@pytest.mark.parametrize("exercise", sorted(HINTS))
def test_no_hint_gives_the_answer(exercise):
    # a hint is read as prose outside the exercise's section: a lone unit ("the i part")
    # or a small whole number names a thing, it does not give a value
    for number_, step in enumerate(HINTS[exercise], start=1):
        given = [form for form in passing_forms(exercise, step, False) if not is_common(form)]
        assert not given, f"hint {number_} of {exercise!r} gives it away: {given}"
