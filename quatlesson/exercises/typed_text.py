"""Reading numbers as a student types them: ``'√2/2'``, ``'1/√2'``, ``'sqrt(3)/2'``,
``'½'``, ``'2π/9'``, ``'cos(30°)'``, and sums of such numbers with the units ``i``, ``j``,
``k``: ``'√2/2 + √2/2 k'``, ``'π/6 j'``, ``'0.707 + 0.707j'``.

The text is read once, left to right, by a small recursive-descent parser (a cursor that
only moves forward), so the time taken is linear in the text's length whatever was typed.
Text longer than ``MAX_CHARS`` is not read at all; that also bounds how deep brackets nest.

What a number may be made of:

* decimal numbers ``2``, ``0.707``, ``1e-3``, and the vulgar fractions ``½``, ``¾``...;
* ``π`` or ``pi``; ``√x`` or ``sqrt(x)``; ``cos(…)``, ``sin(…)`` and ``tan(…)`` of an angle
  in radians, or in degrees with ``°`` (``cos(30°)``);
* products and quotients, ``*`` or ``·`` optional before ``π``, ``√``, a bracket or a
  function (``2π/9``, ``3√3/2``); sums and signs; brackets.

Examples
--------
>>> read_number_text("√2/2") == math.sqrt(2) / 2
True
>>> read_number_text("2π/9") == 2 * math.pi / 9
True
>>> read_terms("π/6 j", "ijk") == [(math.pi / 6, "j")]
True
>>> read_number_text("2 3") is None
True
"""

from __future__ import annotations

import math
import re
import unicodedata

#: The longest text read. No number, quaternion or angle of the course is near it.
MAX_CHARS = 300

_NUMBER = re.compile(r"(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
_VULGAR_FRACTIONS = {char: unicodedata.numeric(char) for char in "½⅓⅔¼¾⅕⅖⅗⅘⅙⅚⅛⅜⅝⅞"}
_FUNCTIONS = {"sqrt": math.sqrt, "cos": math.cos, "sin": math.sin, "tan": math.tan}
_DEGREE_WORDS = ("°", "degrees", "degree", "deg")
#: What may follow a number with no ``*`` between them: ``2π``, ``3√3``, ``2(1/3)``.
_IMPLICIT_PRODUCT_STARTS = ("π", "pi", "√", "(", *_FUNCTIONS, *_VULGAR_FRACTIONS)


class _NotANumber(Exception):
    """Raised inside the parser where the text stops reading as a number."""


class _Cursor:
    """The text being read and how far it has been read; it only moves forward."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.at = 0
        self.used_pi = False

    def skip_spaces(self) -> None:
        while self.at < len(self.text) and self.text[self.at].isspace():
            self.at += 1

    def peek(self) -> str:
        self.skip_spaces()
        return self.text[self.at] if self.at < len(self.text) else ""

    def looking_at(self, word: str) -> bool:
        """True if the text goes on with ``word`` (any case), after any spaces."""
        self.skip_spaces()
        return self.text[self.at : self.at + len(word)].lower() == word

    def take(self, word: str) -> bool:
        """Move past ``word`` (any case) if the text goes on with it."""
        if self.looking_at(word):
            self.at += len(word)
            return True
        return False

    def at_end(self) -> bool:
        self.skip_spaces()
        return self.at == len(self.text)


def _tidied(text: str) -> str:
    """The typographic minus (as the notebooks print it) as ``-``; ``×`` and ``·`` as ``*``."""
    return text.replace("−", "-").replace("×", "*").replace("·", "*")


def _sum(cursor: _Cursor) -> float:
    value = _product(cursor)
    while cursor.peek() in ("+", "-"):
        sign = -1.0 if cursor.text[cursor.at] == "-" else 1.0
        cursor.at += 1
        value += sign * _product(cursor)
    return value


def _product(cursor: _Cursor) -> float:
    value = _signed_factor(cursor)
    while True:
        before_star = cursor.at
        if cursor.take("*"):
            if not _factor_follows(cursor):  # '0.5*j': the '*' belongs to the unit
                cursor.at = before_star
                return value
            value *= _signed_factor(cursor)
        elif cursor.take("/"):
            divisor = _signed_factor(cursor)
            if divisor == 0:
                raise _NotANumber
            value /= divisor
        elif any(cursor.looking_at(start) for start in _IMPLICIT_PRODUCT_STARTS):
            value *= _factor(cursor)
        else:
            return value


def _factor_follows(cursor: _Cursor) -> bool:
    char = cursor.peek()
    return bool(char) and (
        char.isdigit() or char in ".+-" or any(map(cursor.looking_at, _IMPLICIT_PRODUCT_STARTS))
    )


def _signed_factor(cursor: _Cursor) -> float:
    sign = 1.0
    while cursor.peek() in ("+", "-"):
        sign = -sign if cursor.text[cursor.at] == "-" else sign
        cursor.at += 1
    return sign * _factor(cursor)


def _factor(cursor: _Cursor) -> float:
    cursor.skip_spaces()
    number = _NUMBER.match(cursor.text, cursor.at)
    if number:
        cursor.at = number.end()
        return float(number[0])
    char = cursor.peek()
    if char in _VULGAR_FRACTIONS:
        cursor.at += 1
        return _VULGAR_FRACTIONS[char]
    if cursor.take("π") or cursor.take("pi"):
        cursor.used_pi = True
        return math.pi
    if cursor.take("√"):
        return _root(_factor(cursor))
    for name, function in _FUNCTIONS.items():
        if cursor.take(name):
            return _apply(function, _bracketed(cursor, angle=name != "sqrt"))
    if cursor.take("("):
        value = _sum(cursor)
        if not cursor.take(")"):
            raise _NotANumber
        return value
    raise _NotANumber


def _bracketed(cursor: _Cursor, angle: bool) -> float:
    """The value in the brackets after a function's name; for an angle, ``°`` says degrees."""
    if not cursor.take("("):
        raise _NotANumber
    value = _sum(cursor)
    if angle and any(cursor.take(word) for word in _DEGREE_WORDS):
        value = math.radians(value)
    if not cursor.take(")"):
        raise _NotANumber
    return value


def _root(value: float) -> float:
    if value < 0:
        raise _NotANumber
    return math.sqrt(value)


def _apply(function, value: float) -> float:
    try:
        return function(value)
    except (ValueError, OverflowError) as error:
        raise _NotANumber from error


def _finite(value: float) -> float:
    if not math.isfinite(value):
        raise _NotANumber
    return value


def read_number_text(text: str) -> float | None:
    """The number that ``text`` writes, or ``None`` if it does not write one.

    Examples
    --------
    >>> read_number_text("1/√2") == 1 / math.sqrt(2)
    True
    >>> read_number_text("−½"), read_number_text("cos(60°)") == math.cos(math.pi / 3)
    (-0.5, True)
    >>> read_number_text("two") is None
    True
    """
    reading = read_number_and_pi(text)
    return None if reading is None else reading[0]


def read_number_and_pi(text: str) -> tuple[float, bool] | None:
    """The number that ``text`` writes and whether it used ``π``; ``None`` if no number.

    Examples
    --------
    >>> read_number_and_pi("-2*pi/9") == (-2 * math.pi / 9, True)
    True
    >>> read_number_and_pi("40")
    (40.0, False)
    """
    if len(text) > MAX_CHARS:
        return None
    cursor = _Cursor(_tidied(text))
    try:
        value = _finite(_sum(cursor))
    except (_NotANumber, OverflowError, ZeroDivisionError):
        return None
    return (value, cursor.used_pi) if cursor.at_end() else None


def read_terms(text: str, units: str) -> list[tuple[float, str]] | None:
    """The signed terms of ``text``, each a number and its unit (one of ``units``, or ``""``
    for a term with none); ``None`` if the text is not such a sum.

    A unit alone is the number 1 times it (``'-k'``); ``*`` before a unit is optional.

    Examples
    --------
    >>> read_terms("1 + 2i - k", "ijk")
    [(1.0, ''), (2.0, 'i'), (-1.0, 'k')]
    >>> read_terms("√2/2 + √2/2 k", "ijk") == [(math.sqrt(2) / 2, ""), (math.sqrt(2) / 2, "k")]
    True
    >>> read_terms("i j", "ijk") is None
    True
    """
    if len(text) > MAX_CHARS:
        return None
    cursor = _Cursor(_tidied(text))
    terms = []
    try:
        while not cursor.at_end() or not terms:
            terms.append(_term(cursor, units, first=not terms))
    except (_NotANumber, OverflowError, ZeroDivisionError):
        return None
    return terms


def _term(cursor: _Cursor, units: str, first: bool) -> tuple[float, str]:
    sign = 1.0
    if cursor.peek() in ("+", "-"):
        sign = -1.0 if cursor.text[cursor.at] == "-" else 1.0
        cursor.at += 1
    elif not first:
        raise _NotANumber  # two terms with no sign between them, such as '1 2'
    unit = _unit(cursor, units)
    if unit:
        return sign, unit
    value = _finite(_product(cursor))
    cursor.take("*")
    return sign * value, _unit(cursor, units)


def _unit(cursor: _Cursor, units: str) -> str:
    char = cursor.peek()
    if char and char in units:
        cursor.at += 1
        return char
    return ""
