"""Reading a student's answer: the helpers every exercise module uses.

A student may type anything: a ``Quaternion``, a tuple, list or numpy array, a complex
number, a string such as ``'-k'``, ``None``, NaN... Each reader here takes that answer and
returns either the value in one standard form, or a ``Feedback`` saying what kind of answer
is expected. A judge then stays short::

    @exercise("my-id", task="...", accepts="...", mistakes="...")
    def judge_my_id(answer):
        # An answer that is not a quaternion: verdict gives back the reader's Feedback.
        return verdict(read_quaternion(answer), EXPECTED, "praise, may show the answer",
                       MISTAKES, "a hint that does not give the answer", same_up_to_sign)

    MISTAKES = [(WRONG_VALUE, mistake("the full angle", "q uses half the angle: ...")), ...]

What is here:

* readers: :func:`read_quaternion` (Quaternion, 4 numbers, text ``'1 + 2i'``, a real),
  :func:`read_vector3` (3 numbers or a pure quaternion), :func:`read_point2d` (complex or
  2 numbers), :func:`read_angle` (a number, ``'90°'``, ``'pi/2'``: an :class:`Angle`),
  :func:`read_axis_angle` (``(axis, angle)``), :func:`read_numbers`, :func:`read_number`,
  :func:`read_turned_point` (the point ``q p q*``, naming ``q p`` without ``q*``);
* comparing: :func:`close`, :func:`same_up_to_sign` (a rotation and its ``-q``),
  :func:`is_unit`, :func:`looks_like_quaternion`;
* messages: :func:`expected` (wrong kind of answer), :func:`mistake` (a named mistake),
  :func:`find_mistake` and :func:`verdict` (match the known mistakes),
  :func:`pure_quaternion_note`, :func:`describe`.

Beware: a ``Feedback`` that is not correct is falsy, so never write
``find_mistake(...) or Feedback(...)``; pass ``otherwise=`` (or use :func:`verdict`).

Numbers are compared with an absolute tolerance, ``TOLERANCE``, loose enough for the
rounded ``0.707`` of the lecture (``√2/2 = 0.70711``) and tight enough to tell mistakes apart.

Examples
--------
>>> from quatlesson import Quaternion
>>> print(read_quaternion("1 + 2i - k"))
1 + 2i - k
>>> print(read_quaternion("abc"))  # doctest: +ELLIPSIS
✗ Not yet. Expected a quaternion, e.g. ...; got the text 'abc', which does not read as a quaternion.
>>> quarter_turn = Quaternion.from_axis_angle((0, 0, 1), 1.5708)
>>> same_up_to_sign(Quaternion(0.707, 0, 0, 0.707), -quarter_turn)
True
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from numbers import Real

import numpy as np

from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.typed_text import read_number_and_pi, read_number_text, read_terms
from quatlesson.quaternion import Quaternion

#: Largest difference between two numbers that still counts as equal in a checker.
TOLERANCE = 1e-3

_EXAMPLE_QUATERNION = "Quaternion(1, 2, 3, 4), (1, 2, 3, 4) or '1 + 2i + 3j + 4k'"


# ----- describing what the student gave ----------------------------------------------------


def describe(answer: object) -> str:
    """A short phrase naming what ``answer`` is, for use in a message.

    Examples
    --------
    >>> describe(None)
    'nothing (None)'
    >>> describe([1, 2, 3])
    'a list of 3 numbers'
    >>> describe([[1, 2], [3, 4]])
    'a list of lists'
    >>> describe(float("nan"))
    'NaN (not a number)'
    """
    if answer is None:
        return "nothing (None)"
    if isinstance(answer, (bool, np.bool_)):
        return f"the boolean {bool(answer)}"
    if isinstance(answer, str):
        return "an empty string" if not answer.strip() else f"the text {_shorten(answer)!r}"
    if isinstance(answer, Quaternion):
        return f"the quaternion {answer}"
    if isinstance(answer, (complex, np.complexfloating)):
        return f"the complex number {complex(answer)}"
    if _is_real(answer):
        return "NaN (not a number)" if math.isnan(answer) else f"the number {answer}"
    if isinstance(answer, dict):
        return f"a dict with keys {sorted(map(str, answer))}" if answer else "an empty dict"
    if isinstance(answer, np.ndarray):
        return f"a numpy array of shape {answer.shape}"
    if isinstance(answer, (list, tuple)):
        return _describe_sequence(answer)
    return f"an object of type {type(answer).__name__}"


def _describe_sequence(items: list | tuple) -> str:
    kind = type(items).__name__
    if not items:
        return f"an empty {kind}"
    if all(isinstance(item, (list, tuple, np.ndarray)) for item in items):
        return f"a {kind} of {kind}s" if kind == "list" else f"a {kind} of sequences"
    if all(_is_real(item) for item in items):
        count = len(items)
        return f"a {kind} of {count} number{'s' if count != 1 else ''}"
    return f"a {kind} of {len(items)} items"


def _is_sequence(value: object) -> bool:
    """A tuple, list or numpy array with a length (not a 0-d array)."""
    return isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim > 0)


def _shorten(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _is_real(value: object) -> bool:
    return isinstance(value, (Real, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )


def _plain(value: object) -> object:
    """What numpy gives for one value, as Python's own: a numpy scalar such as
    ``np.float64(2.0)``, or a 0-d array such as ``np.array(2.0)``, becomes ``2.0``.

    Examples
    --------
    >>> _plain(np.array(32)), _plain(np.float64(0.5)), _plain([1, 2])
    (32, 0.5, [1, 2])
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    return value.item() if isinstance(value, np.generic) else value


def _plain_number(value: object) -> object:
    """:func:`_plain`, and an array holding one value (shape (1,), (1, 1)...) as that value:
    what ``u[None] @ v[:, None]`` or ``sum(keepdims=True)`` give for a number."""
    if isinstance(value, np.ndarray) and value.size == 1:
        return _plain(value.reshape(-1)[0])
    return _plain(value)


def _flat(answer: object) -> object:
    """A sequence as the list of its items, each :func:`_plain_number`: a numpy array with
    at most one side longer than 1 (shape (3,), (1, 3), (3, 1)), a list of lists of that
    shape (``[[1, 2, 3]]``), or a tuple or list. Anything else is returned unchanged (a
    numpy array of a wrong shape, such as (2, 3), stays an array).

    Examples
    --------
    >>> _flat(np.array([[1.0, 2.0, 3.0]]))
    [1.0, 2.0, 3.0]
    >>> _flat((np.array(1), np.float64(2), 3))
    [1, 2.0, 3]
    >>> _flat(np.zeros((2, 3))).shape
    (2, 3)
    """
    if isinstance(answer, (list, tuple)) and _all_sequences(answer):
        try:
            as_array = np.array(answer, dtype=object)
        except (ValueError, TypeError):  # ragged, such as ((1, 2), (3, 4, 5))
            return list(answer)
        answer = as_array if as_array.ndim > 1 else answer
    if isinstance(answer, np.ndarray) and answer.ndim > 0:
        if sum(side > 1 for side in answer.shape) > 1:
            return answer
        answer = answer.reshape(-1)
    if isinstance(answer, (list, tuple, np.ndarray)):
        return [_plain_number(item) for item in answer]
    return answer


def _all_sequences(items: list | tuple) -> bool:
    return bool(items) and all(isinstance(item, (list, tuple, np.ndarray)) for item in items)


#: The longest text read as an answer. No number, quaternion or angle of the course is
#: near it, and refusing longer text up front keeps every reader quick, whatever was typed.
MAX_TEXT_CHARS = 300


def _too_long(answer: object) -> bool:
    return isinstance(answer, str) and len(answer) > MAX_TEXT_CHARS


def too_long(text: str, what: str, example: str) -> Feedback:
    """The ``Feedback`` for a text answer longer than ``MAX_TEXT_CHARS``, which is not read.

    Examples
    --------
    >>> print(too_long("1" * 1000, "a number", "1.5"))
    ✗ Not yet. An answer of 1,000 characters is too long to read: type a number itself, e.g. 1.5.
    """
    return Feedback(
        False,
        f"An answer of {len(text):,} characters is too long to read: type {what} itself, "
        f"e.g. {example}.",
    )


def expected(what: str, example: str, answer: object, why: str = "") -> Feedback:
    """The ``Feedback`` for an answer of the wrong kind: what was expected, what was given.

    Examples
    --------
    >>> print(expected("a point (x, y, z)", "(1, 0, 2)", "abc"))
    ✗ Not yet. Expected a point (x, y, z), e.g. (1, 0, 2); got the text 'abc'.
    """
    reason = f", {why}" if why else ""
    return Feedback(False, f"Expected {what}, e.g. {example}; got {describe(answer)}{reason}.")


def mistake(looks_like: str, how_to_think: str) -> Feedback:
    """The ``Feedback`` for a recognised mistake: name it, then say how to think about it.

    Say what the mistake *is*, never what the right answer is.

    Examples
    --------
    >>> print(mistake("the full angle", "q = cos(θ/2) + sin(θ/2)(axis): half the angle."))
    ✗ Not yet. This looks like the full angle. q = cos(θ/2) + sin(θ/2)(axis): half the angle.
    """
    return Feedback(False, f"This looks like {looks_like}. {how_to_think}", mistake=looks_like)


def find_mistake(
    value: object,
    known_mistakes: list[tuple[object, Feedback]],
    same: Callable[[object, object], bool] | None = None,
    otherwise: Feedback | None = None,
) -> Feedback | None:
    """The ``Feedback`` of the first known mistake whose wrong value matches ``value``.

    Returns ``otherwise`` (``None`` by default) when no known mistake matches. Pass the
    general "not yet" message there rather than writing ``find_mistake(...) or feedback``:
    a ``Feedback`` that is not correct is falsy, so ``or`` would skip the mistake found.

    Parameters
    ----------
    value : object
        The student's answer, already read (a Quaternion, an array, a complex number...).
    known_mistakes : list of (wrong value, Feedback) pairs
        What each classic mistake produces, computed the way the student would compute it.
    same : callable, optional
        How to compare, ``close`` by default (``same_up_to_sign`` for rotations).
    otherwise : Feedback, optional
        What to return when the answer matches no known mistake.

    Examples
    --------
    >>> wrong_way = mistake("a turn the wrong way", "Check the sign of the angle.")
    >>> print(find_mistake(2 - 1j, [(2 - 1j, wrong_way)]))
    ✗ Not yet. This looks like a turn the wrong way. Check the sign of the angle.
    >>> find_mistake(5j, [(2 - 1j, wrong_way)]) is None
    True
    >>> print(find_mistake(5j, [(2 - 1j, wrong_way)], otherwise=Feedback(False, "Try again.")))
    ✗ Not yet. Try again.
    """
    same = close if same is None else same
    for wrong_value, feedback in known_mistakes:
        if same(value, wrong_value):
            return feedback
    return otherwise


def verdict(
    value: object,
    right: object,
    praise: str,
    known_mistakes: list[tuple[object, Feedback]],
    hint: str,
    same: Callable[[object, object], bool] | None = None,
) -> Feedback:
    """The usual end of a judge: correct, a named mistake, or a hint.

    Parameters
    ----------
    value : object
        The student's answer, already read; or the ``Feedback`` of a reader that could not
        read it, which is given back as it is (so ``verdict(read_point2d(answer), ...)``
        needs no check of its own).
    right : object
        The expected value.
    praise : str
        The message when ``value`` is right (it may show the answer).
    known_mistakes : list of (wrong value, Feedback) pairs
        As for :func:`find_mistake`.
    hint : str
        The message for any other wrong value: how to think, never the answer.
    same : callable, optional
        How to compare, ``close`` by default.

    Examples
    --------
    >>> print(verdict(4, 4, "2 + 2 = 4.", [], "Add again."))
    ✓ Correct. 2 + 2 = 4.
    >>> print(verdict(5, 4, "2 + 2 = 4.", [], "Add again."))
    ✗ Not yet. Add again.
    >>> print(verdict(read_number("four"), 4, "2 + 2 = 4.", [], "Add again."))
    ✗ Not yet. Expected a number, e.g. 1.5; got the text 'four'.
    """
    if isinstance(value, Feedback):
        return value
    same = close if same is None else same
    if same(value, right):
        return Feedback(True, praise)
    return find_mistake(value, known_mistakes, same, otherwise=Feedback(False, hint))


#: How far each part of a rounded answer may be from the exact one: half of 0.01, what
#: rounding to 2 decimals leaves. Within ``TOLERANCE`` (3 decimals or more) it is accepted.
ROUNDING = 0.005


def rounded_too_far(value: object, right: object, either_sign: bool = False) -> Feedback | None:
    """The verdict on the right answer rounded to 2 decimals (every part within
    ``ROUNDING`` of ``right``, or of ``-right`` if ``either_sign``), or ``None``.

    Such an answer's norm is off from 1 only because of the rounding: the message says so,
    rather than advising to divide by the norm, and says what precision is accepted.

    Examples
    --------
    >>> quarter_z = Quaternion(math.sqrt(0.5), 0, 0, math.sqrt(0.5))
    >>> print(rounded_too_far(Quaternion(0.71, 0, 0, 0.71), quarter_z))  # doctest: +ELLIPSIS
    ✗ Not yet. This looks like the right answer, rounded too far. Each part is within 0.005 ...
    >>> rounded_too_far(Quaternion(0.7, 0, 0, 0.7), quarter_z) is None
    True
    """
    if not (close(value, right, ROUNDING) or (either_sign and close(value, -right, ROUNDING))):
        return None
    return mistake(
        "the right answer, rounded too far",
        f"Each part is within {ROUNDING} of the exact value: it is right, but rounded"
        f"{_norm_from_rounding(value)}. Parts within {TOLERANCE} are accepted: keep 3 "
        "decimals or more, or compute it exactly (math.sqrt(2) / 2, math.cos(...)).",
    )


def rounded_note(value: object) -> str:
    """A note for a right answer of norm 1 given rounded (its norm a little off 1), to
    append to the praise; ``""`` for an answer not rounded.

    Examples
    --------
    >>> print(rounded_note(Quaternion(0.707, 0, 0, 0.707)))  # doctest: +NORMALIZE_WHITESPACE
    (Rounded, so |q| = 0.9998, not 1: within 0.001 a part, accepted. Normalise a rounded q
    before turning points with it.)
    >>> rounded_note(Quaternion(0, 1, 0, 0))
    ''
    """
    symbol = "|q|" if isinstance(value, Quaternion) else "|z|"
    norm = float(np.linalg.norm(_components(value)))
    if f"{norm:.4f}" == "1.0000":  # exact, or so nearly that the note would say |q| = 1
        return ""
    return (
        f" (Rounded, so {symbol} = {norm:.4f}, not 1: within {TOLERANCE} a part, accepted. "
        f"Normalise a rounded {symbol[1]} before turning points with it.)"
    )


def _norm_from_rounding(value: object) -> str:
    if not isinstance(value, (Quaternion, complex)):
        return ""
    symbol = "|q|" if isinstance(value, Quaternion) else "|z|"
    norm = float(np.linalg.norm(_components(value)))
    if abs(norm - 1) <= 1e-6:
        return ""
    return f", and that alone makes {symbol} = {norm:.4f}, not 1 (nothing to divide away)"


def not_of_norm_one(q: Quaternion, right: Quaternion | None = None) -> Feedback:
    """The verdict, the same in every rotation checker, on the right rotation given by a
    quaternion whose norm is not 1 (such as ``2 q``, or ``1 + k`` for 90° about z).

    When ``right`` (the exact answer) is given and ``q`` is it rounded to 2 decimals, the
    verdict is :func:`rounded_too_far`'s instead: there is no norm to divide away.

    Examples
    --------
    >>> print(not_of_norm_one(Quaternion(1, 0, 0, 1)))  # doctest: +ELLIPSIS
    ✗ Not yet. This looks like the right rotation, but not of norm 1. |q| = 1.414: a ...
    >>> not_of_norm_one(Quaternion(0, 0.71, 0.71, 0), Quaternion(0, 0.6, 0.8, 0)).mistake
    'the right rotation, but not of norm 1'
    """
    rounded = None if right is None else rounded_too_far(q, right, either_sign=True)
    if rounded is not None:
        return rounded
    return mistake("the right rotation, but not of norm 1", _norm_one_advice(q))


def _norm_one_advice(q: Quaternion) -> str:
    return (
        f"|q| = {q.norm():.4g}: a rotation quaternion has norm 1 (otherwise q p q* also "
        "scales every point by |q|²), so divide by its norm: q / |q|, or q.normalized()."
    )


def rotation_verdict(
    q: Quaternion | Feedback,
    right: Quaternion,
    praise: str,
    known_mistakes: list[tuple[object, Feedback]],
    hint: str,
    minus_note: str = "",
) -> Feedback:
    """:func:`verdict` for an answer that is a rotation: ``right`` or ``-right`` is correct,
    and a quaternion not of norm 1 is judged by its direction ``q / |q|`` too.

    As for :func:`verdict`, ``q`` may be the ``Feedback`` of a reader that could not read
    the answer: it is given back as it is. ``minus_note`` is added to the praise of an
    answer that is ``-right``, to tell the student that ``-q`` is the same rotation.

    The order: correct (``-q`` counts; a rounded answer's praise says it was rounded);
    a named mistake; the right answer rounded to 2 decimals (:func:`rounded_too_far`);
    the right rotation but not of norm 1 (:func:`not_of_norm_one`); a named mistake not
    of norm 1 (its message then also says to normalise); the identity, which turns
    nothing; else the hint.

    Examples
    --------
    >>> quarter_z = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)
    >>> rotation_verdict(-quarter_z, quarter_z, "Yes.", [], "No.").correct
    True
    >>> rotation_verdict(2 * quarter_z, quarter_z, "Yes.", [], "No.").mistake
    'the right rotation, but not of norm 1'
    >>> print(rotation_verdict(Quaternion(1), quarter_z, "Yes.", [], "No."))  # doctest: +ELLIPSIS
    ✗ Not yet. This looks like the identity (no turn at all). ...
    >>> print(rotation_verdict(-quarter_z, quarter_z, "Yes.", [], "No.", " (-q is q.)"))
    ✓ Correct. Yes. (-q is q.)
    """
    if isinstance(q, Feedback):
        return q
    if same_up_to_sign(q, right):
        note = minus_note if close(q, -right) else ""
        return Feedback(True, praise + note + rounded_note(q))
    known = find_mistake(q, known_mistakes, same_up_to_sign)
    if known is not None:  # a Feedback of a mistake is falsy: compare with None
        return known
    rounded = rounded_too_far(q, right, either_sign=True)
    if rounded is not None:  # right to 2 decimals, its norm off 1 only by the rounding
        return rounded
    norm = q.norm()
    unit = q / norm if norm > 0 else q
    if abs(norm - 1) > TOLERANCE and norm > 0:
        if same_up_to_sign(unit, right):
            return not_of_norm_one(q, right)
        known = find_mistake(unit, known_mistakes, same_up_to_sign)
        if known is not None:
            return Feedback(False, f"{known.message} Also, {_norm_one_advice(q)}", known.mistake)
    if same_up_to_sign(unit, Quaternion(1)):
        return mistake(
            "the identity (no turn at all)",
            "±1 leaves every point where it is. (cos θ/2 = ±1 comes from a whole number of "
            "turns, such as the full angle 360° put where half of it belongs.) " + hint,
        )
    if abs(norm - 1) > TOLERANCE:
        hint += f" (Your quaternion's norm is {norm:.4g}; a rotation quaternion has norm 1.)"
    return Feedback(False, hint)


# ----- numbers ------------------------------------------------------------------------------


def read_numbers(answer: object, count: int, what: str, example: str) -> np.ndarray | Feedback:
    """Read exactly ``count`` finite real numbers from a tuple, list or numpy array.

    Parameters
    ----------
    answer : object
        What the student gave.
    count : int
        How many numbers are expected.
    what, example : str
        How to name the expected answer in a message, e.g. ``"a point (x, y, z)"`` and
        ``"(1, 0, 2)"``.

    Returns
    -------
    numpy.ndarray or Feedback
        The numbers as a float array of shape ``(count,)``, or why they could not be read.

    Examples
    --------
    >>> read_numbers((1, 2), 2, "a point (x, y)", "(1, 2)")
    array([1., 2.])
    >>> print(read_numbers([1, 2, 3], 2, "a point (x, y)", "(1, 2)"))
    ✗ Not yet. Expected a point (x, y), e.g. (1, 2); got a list of 3 numbers, not 2 numbers.
    """
    if _too_long(answer):
        return too_long(answer, what, example)
    if isinstance(answer, str):
        values = _numbers_from_text(answer)
        if values is None:
            return expected(what, example, answer)
    else:
        items = _flat(_plain(answer))
        if isinstance(items, np.ndarray):
            return expected(what, example, answer, f"not of shape ({count},): give {count} numbers")
        if not isinstance(items, list):
            return expected(what, example, answer)
        # Text items such as '−0.5' are numbers too (copied from the notebook's prose).
        values = [_number_or_item(item) for item in items]
        if not all(_is_real(item) for item in values):
            return expected(what, example, answer, _why_not_numbers(values))
        values = [float(v) for v in values]
    if len(values) != count:
        return expected(what, example, answer, _not_count(answer, count))
    if not all(math.isfinite(v) for v in values):
        return expected(what, example, answer, "which contains NaN or infinity")
    return np.array(values, dtype=float)


def _not_count(answer: object, count: int) -> str:
    if isinstance(answer, np.ndarray):
        return f"not of shape ({count},): give {count} numbers"
    return f"not {count} numbers"


def _number_or_item(item: object) -> object:
    """The number a text item such as ``'−2'`` stands for, or the item unchanged."""
    if isinstance(item, str) and parse_number(item) is not None:
        return parse_number(item)
    return item


def _why_not_numbers(items: list) -> str:
    if any(isinstance(item, (list, tuple, np.ndarray)) for item in items):
        return "which is nested: give one flat sequence of numbers"
    if any(isinstance(item, Quaternion) for item in items):
        return "which contains quaternions: give the numbers themselves"
    if any(isinstance(item, (complex, np.complexfloating)) for item in items):
        return "which contains complex numbers: give real numbers"
    if any(isinstance(item, str) for item in items):
        return "which contains text: write the numbers without quotes"
    return "which is not all real numbers"


def read_number(answer: object, what: str = "a number", example: str = "1.5") -> float | Feedback:
    """Read one finite real number, or text of one: ``'32'``, ``'−2'`` (the typographic
    minus, as the notebooks print it), ``'1/5'``.

    Examples
    --------
    >>> read_number(3)
    3.0
    >>> read_number("−2")
    -2.0
    >>> print(read_number(float("nan")))
    ✗ Not yet. Expected a number, e.g. 1.5; got NaN (not a number).
    """
    if _too_long(answer):
        return too_long(answer, what, example)
    number = parse_number(answer) if isinstance(answer, str) else _plain_number(answer)
    if _is_real(number) and math.isfinite(number):
        return float(number)
    if isinstance(answer, np.ndarray):
        return expected(what, example, answer, "not one number (shape (), (1,) or (1, 1))")
    return expected(what, example, answer)


def read_whole_number(
    answer: object, what: str = "a whole number", example: str = "1234"
) -> float | Feedback:
    """Read a whole number, as :func:`read_number` reads a number: ``9009``, ``9009.0``,
    ``np.int64(9009)`` or ``'9009'``; ``9009.4`` is refused, saying it is not whole.

    Examples
    --------
    >>> read_whole_number(9009.0)
    9009.0
    >>> print(read_whole_number(9009.4, "a count", "12"))
    ✗ Not yet. Expected a count, e.g. 12; got the number 9009.4, which is not a whole number.
    """
    number = read_number(answer, what, example)
    if isinstance(number, Feedback) or abs(number - round(number)) <= WHOLE_NUMBER_SLACK:
        return number
    return expected(what, example, number, "which is not a whole number")


#: How far from a whole number a float may be and still be read as it (round-off only).
WHOLE_NUMBER_SLACK = 1e-9


def parse_number(text: str) -> float | None:
    """Read text such as ``'32'``, ``' -0.707 '``, ``'−2'``, ``'1/5'``, ``'√2/2'``,
    ``'1/√2'``, ``'sqrt(3)/2'``, ``'½'``, ``'π/6'`` or ``'cos(30°)'``; ``None`` if it is not
    one number (see :mod:`quatlesson.exercises.typed_text`).

    Examples
    --------
    >>> parse_number("−0.5"), parse_number("1/4"), parse_number("two")
    (-0.5, 0.25, None)
    >>> parse_number("√2/2") == math.sqrt(2) / 2, parse_number("½")
    (True, 0.5)
    """
    return read_number_text(text)


def _numbers_from_text(text: str) -> list[float] | None:
    """The numbers of text such as ``'(0, 1, 2)'``, ``'[−2, 1]'`` or ``'0 1 2'``."""
    inside = text.strip().strip("()[]")
    parts = inside.split(",") if "," in inside else inside.split()
    numbers = [parse_number(part) for part in parts]
    return None if not numbers or None in numbers else numbers


# ----- quaternions -------------------------------------------------------------------------


def parse_quaternion(text: str) -> Quaternion | None:
    """Read text such as ``'1 + 2i - 3j + 4k'``, ``'-k'``, ``'0.707 + 0.707*j'``,
    ``'√2/2 + √2/2 k'`` or ``'π/6 j'``.

    Terms may repeat (``'2i + 3i'`` is ``5i``), numbers may be written as the student types
    them (``'(1/2)i'``, ``'½i'``, ``'1/√2 k'``: see :mod:`quatlesson.exercises.typed_text`),
    and ``*`` between a number and its unit is optional. Returns ``None`` if the text does
    not read as a quaternion.

    Examples
    --------
    >>> print(parse_quaternion("-k"))
    -k
    >>> print(parse_quaternion("2i + 3i"))
    5i
    >>> print(parse_quaternion("½ + ½i + ½j - ½k"))
    0.5 + 0.5i + 0.5j - 0.5k
    >>> parse_quaternion("i j") is None
    True
    """
    terms = read_terms(text, "ijk")
    if terms is None:
        return None
    parts = {"": 0.0, "i": 0.0, "j": 0.0, "k": 0.0}
    for number, unit in terms:
        parts[unit] += number
    return Quaternion(parts[""], parts["i"], parts["j"], parts["k"])


def read_quaternion(answer: object, what: str = "a quaternion") -> Quaternion | Feedback:
    """Read a quaternion from a ``Quaternion``, 4 numbers ``(w, x, y, z)``, a real number,
    or text such as ``'-k'`` or ``'1 + 2i'``.

    A Python complex number is refused with an explanation: Python's ``j`` is the complex
    unit, not the quaternion ``j``.

    Returns
    -------
    Quaternion or Feedback
        The quaternion (components as floats), or why the answer is not one.

    Examples
    --------
    >>> print(read_quaternion((0, 0, 0, -1)))
    -k
    >>> print(read_quaternion("(0.5, −0.5, 0, 0)"))
    0.5 - 0.5i
    >>> print(read_quaternion(0.707 + 0.707j))  # doctest: +ELLIPSIS
    ✗ Not yet. Expected a quaternion, ... Python's j is the complex unit, ...
    """
    if isinstance(answer, Quaternion):
        values = read_numbers(list(answer), 4, what, _EXAMPLE_QUATERNION)
        if isinstance(values, Feedback):
            return expected(what, _EXAMPLE_QUATERNION, answer, "whose parts are not all finite")
        return Quaternion(*values)
    if _too_long(answer):
        return too_long(answer, what, _EXAMPLE_QUATERNION)
    if isinstance(answer, str):
        parsed = parse_quaternion(answer)
        numbers = _numbers_from_text(answer)
        if parsed is None and numbers is not None and len(numbers) == 4:
            return Quaternion(*numbers)  # text such as '(0.707, 0, 0, 0.707)'
        if parsed is None:
            return expected(
                what, _EXAMPLE_QUATERNION, answer, "which does not read as a quaternion"
            )
        return parsed
    answer = _plain_number(answer)  # np.array(-1), np.float64(2): numbers
    if isinstance(answer, Quaternion):  # a 0-d array holding a Quaternion
        return read_quaternion(answer, what)
    if isinstance(answer, (complex, np.complexfloating)):
        return expected(
            what,
            _EXAMPLE_QUATERNION,
            answer,
            "and Python's j is the complex unit, not the quaternion j: "
            "use `from quatlesson import i, j, k` or Quaternion(w, x, y, z)",
        )
    if _is_real(answer):
        number = read_number(answer, what, _EXAMPLE_QUATERNION)
        return number if isinstance(number, Feedback) else Quaternion(number)
    values = read_numbers(answer, 4, what + " (w, x, y, z)", _EXAMPLE_QUATERNION)
    return values if isinstance(values, Feedback) else Quaternion(*values)


def looks_like_quaternion(answer: object) -> bool:
    """True for a ``Quaternion`` or a flat tuple, list or array of 4 real numbers.

    Useful where the expected answer is something else (a point, an axis and angle) but a
    student may well give a quaternion, so that the judge can say so.

    Examples
    --------
    >>> looks_like_quaternion((0, 0, 1, 2)), looks_like_quaternion(((0, 1, 0), 90))
    (True, False)
    """
    if isinstance(_plain(answer), Quaternion):
        return True
    items = _flat(answer) if _is_sequence(answer) else None
    return isinstance(items, list) and len(items) == 4 and all(map(_is_real, items))


def same_up_to_sign(p: Quaternion, q: Quaternion, tol: float = TOLERANCE) -> bool:
    """True when ``p`` is close to ``q`` or to ``-q``: the same rotation.

    Examples
    --------
    >>> same_up_to_sign(Quaternion(0, 0, 0, -1), Quaternion(0, 0, 0, 1))
    True
    """
    # close(p, q) or close(p, -q), reading each one's components once
    a, b = _components(p), _components(q)
    return bool(np.all(np.abs(a - b) <= tol) or np.all(np.abs(a + b) <= tol))


def close(a: object, b: object, tol: float = TOLERANCE) -> bool:
    """True when two quaternions, arrays, complex or real numbers agree within ``tol``
    in every component.

    Examples
    --------
    >>> close((0.707, 0.707), (math.sqrt(0.5), math.sqrt(0.5)))
    True
    >>> close(-2 + 1j, complex(-2, 1.01))
    False
    """
    return bool(np.all(np.abs(_components(a) - _components(b)) <= tol))


def point_tolerance(right: object) -> float:
    """How far a rotated point may be from ``right`` and still count: ``TOLERANCE`` times
    3 times its length (at least ``TOLERANCE``).

    Why it grows with the length: a student who turns a point with the quaternion printed to
    3 decimals (0.707, 0.866, 0.577) has a ``q`` whose norm is off by up to about 0.2 %, and
    ``q p q*`` scales the point by ``|q|²``; the rounded angle turns it a little too. Both
    errors are a fraction of the point's length.

    Examples
    --------
    >>> point_tolerance((0, 0, 0.2)), round(point_tolerance((1, 2, 3)), 4)
    (0.001, 0.0112)
    """
    return TOLERANCE * max(1.0, 3 * float(np.linalg.norm(_components(right))))


def close_point(a: object, b: object) -> bool:
    """:func:`close` for rotated points, within :func:`point_tolerance` of ``b``.

    Examples
    --------
    >>> close_point((1.9988, -2.9982, -0.9994), (2, -3, -1))  # turned with 0.707s
    True
    """
    return close(a, b, point_tolerance(b))


def _components(value: object) -> np.ndarray:
    if isinstance(value, Quaternion):
        return value.to_array()
    if isinstance(value, (complex, np.complexfloating)):
        return np.array([value.real, value.imag])
    return np.asarray(value, dtype=float)


# ----- points and vectors ------------------------------------------------------------------


def read_vector3(
    answer: object, what: str = "a point (x, y, z)", example: str = "(1, 0, 2)"
) -> np.ndarray | Feedback:
    """Read 3 numbers ``(x, y, z)``; a pure quaternion ``xi + yj + zk`` counts as its point.

    Use :func:`pure_quaternion_note` to tell the student, on a correct answer, that the
    point was read from the quaternion's vector part.

    Examples
    --------
    >>> from quatlesson import i, k
    >>> read_vector3(i + 2 * k)
    array([1., 0., 2.])
    >>> read_vector3("(0, −1, 2)")
    array([ 0., -1.,  2.])
    >>> print(read_vector3(Quaternion(1, 1, 0, 2)))  # doctest: +ELLIPSIS
    ✗ Not yet. Expected a point (x, y, z), ... its scalar part is 1, not 0: ...
    """
    answer = _plain(answer)
    if isinstance(answer, Quaternion):
        if answer.w != 0 and not (_is_real(answer.w) and abs(answer.w) <= TOLERANCE):
            return expected(
                what,
                example,
                answer,
                f"but its scalar part is {answer.w:g}, not 0: a point is a pure quaternion "
                "xi + yj + zk",
            )
        return read_numbers(list(answer)[1:], 3, what, example)
    if _too_long(answer):
        return too_long(answer, what, example)
    if isinstance(answer, str) and _numbers_from_text(answer) is None:
        parsed = parse_quaternion(answer)  # text such as 'j + 2k'
        if parsed is not None:
            return read_vector3(parsed, what, example)
    return read_numbers(answer, 3, what, example)


def pure_quaternion_note(answer: object) -> str:
    """A note for an answer given as a pure quaternion: the point is its vector part.

    Returns an empty string for any other answer, so it can always be appended.

    Examples
    --------
    >>> from quatlesson import j, k
    >>> pure_quaternion_note(j + 2 * k)
    ' (You gave the pure quaternion j + 2k: the point is its vector part, (0, 1, 2).)'
    >>> pure_quaternion_note(Quaternion(0, 2.2e-16, 1, 2))
    ' (You gave the pure quaternion j + 2k: the point is its vector part, (0, 1, 2).)'
    >>> pure_quaternion_note((0, 1, 2))
    ''
    """
    if not isinstance(answer, Quaternion):
        return ""
    x, y, z = (_tidy(v) for v in (answer.x, answer.y, answer.z))
    return (
        f" (You gave the pure quaternion {answer}: the point is its vector part, ({x}, {y}, {z}).)"
    )


def read_turned_point(
    answer: object, one_sided: list[Quaternion], one_sided_mistake: Feedback
) -> tuple[object, np.ndarray | Feedback]:
    """Read the point ``q p q*`` an answer gives: 3 numbers, or a pure quaternion.

    An answer that looks like a quaternion (or text that is not 3 numbers) is read as a
    quaternion first, so that ``q p`` or ``p q*`` alone, one of ``one_sided`` and not even
    a point, is named as ``one_sided_mistake``. Returns the answer as read (the
    ``Quaternion`` when one was given, for :func:`pure_quaternion_note`) and the point, or
    a ``Feedback`` to give back as it is.

    Examples
    --------
    >>> from quatlesson import j, k
    >>> one_side = mistake("q p alone", "Use q p q*.")
    >>> read_turned_point(j + 2 * k, [], one_side)
    (Quaternion(0.0, 0.0, 1.0, 2.0), array([0., 1., 2.]))
    >>> print(read_turned_point((0.5, 0, 1, 2), [Quaternion(0.5, 0, 1, 2)], one_side)[1])
    ✗ Not yet. This looks like q p alone. Use q p q*.
    """
    as_point = read_vector3(answer) if isinstance(answer, str) else None
    if looks_like_quaternion(answer) or isinstance(as_point, Feedback):
        q = read_quaternion(answer, "the rotated point, as (x, y, z) or a pure quaternion")
        if isinstance(q, Feedback):
            return answer, q
        if any(close(q, wrong) for wrong in one_sided):
            return answer, one_sided_mistake
        answer = q
    return answer, read_vector3(answer, "the rotated point (x, y, z)", "(1, 0, 2) or i + 2k")


def _tidy(value: float) -> str:
    """A coordinate to 4 digits, with round-off such as 2.2e-16 shown as 0."""
    value = float(value)
    if abs(value) < 1e-12:
        value = 0.0
    text = f"{value:.4g}"
    return "0" if text == "-0" else text


def is_unit(vector: np.ndarray, tol: float = TOLERANCE) -> bool:
    """True when a vector (or quaternion) has length 1 within ``tol``.

    Examples
    --------
    >>> is_unit(np.array([0, 0.707, 0.707]))
    True
    >>> is_unit(np.array([0, 0.707, 0]))
    False
    """
    return abs(float(np.linalg.norm(_components(vector))) - 1) <= tol


def read_point2d(answer: object) -> complex | Feedback:
    """Read a point of the plane: a complex number ``x + yj`` or two numbers ``(x, y)``.

    Text such as ``'-2+1j'`` or ``'-2 + i'`` is read too; a real number ``x`` is the
    point ``(x, 0)``.

    Examples
    --------
    >>> read_point2d((-2, 1))
    (-2+1j)
    >>> read_point2d("-2 + i")
    (-2+1j)
    """
    what, example = "a point of the plane", "(-1, 3) or the complex number -1 + 3j"
    if _too_long(answer):
        return too_long(answer, what, example)
    answer = _plain_number(answer)  # np.array(-2 + 1j), np.complex128(...): numbers
    if isinstance(answer, (complex, np.complexfloating)):
        z = complex(answer)
        if math.isfinite(z.real) and math.isfinite(z.imag):
            return z
        return expected(what, example, answer, "which contains NaN or infinity")
    if _is_real(answer):
        number = read_number(answer, what, example)
        return number if isinstance(number, Feedback) else complex(number, 0)
    numbers = _numbers_from_text(answer) if isinstance(answer, str) else None
    if numbers is not None and len(numbers) > 1:
        answer = numbers  # text such as '(−2, 1)'
    elif isinstance(answer, str):
        return _parse_complex(answer, what, example)
    if isinstance(answer, Quaternion):
        return expected(what, example, answer, "but a point of the plane has 2 coordinates")
    values = read_numbers(answer, 2, what + " (x, y)", example)
    return values if isinstance(values, Feedback) else complex(values[0], values[1])


def _parse_complex(text: str, what: str, example: str) -> complex | Feedback:
    terms = read_terms(text, "ij")  # 'i' or Python's 'j': the same imaginary unit here
    if terms is not None:
        return complex(sum(n for n, unit in terms if not unit), sum(n for n, unit in terms if unit))
    cleaned = text.replace(" ", "").replace("−", "-").replace("*", "").replace("i", "j")
    cleaned = re.sub(r"(^|[+-])j", r"\g<1>1j", cleaned)
    try:
        z = complex(cleaned)  # Python's own forms, such as '(1+2j)'
    except ValueError:
        return expected(what, example, text, "which does not read as a complex number")
    if math.isfinite(z.real) and math.isfinite(z.imag):
        return z
    return expected(what, example, text, "which contains NaN or infinity")


# ----- angles and axis-angle pairs ---------------------------------------------------------


#: Said by every task that gives rounded numbers (0.707 for √2/2, 0.866 for √3/2).
ROUNDED_NOTE = (
    "The numbers are rounded, so |q| is not exactly 1: normalise first (q.normalized()), "
    "since the package refuses a rotation quaternion that is not of norm 1."
)

#: The rule for a bare number, as the exercise table states it (see :class:`Angle`).
ANGLE_RULE = (
    "a bare number is degrees, and is read as radians only if it is at most 2π in size and "
    "right that way (the verdict then says so)"
)

#: The largest size of a bare number that may be read as radians: one full turn, 2π
#: (with room for a rounded 6.2832). Beyond it a bare number is degrees only.
RADIANS_LIMIT = 2 * math.pi + TOLERANCE


@dataclass(frozen=True)
class Angle:
    """An angle as the student gave it: a number, and its unit if the student said it.

    ``unit`` is ``"degrees"`` or ``"radians"`` when the answer said so (``'90°'``,
    ``'pi/2'``, ``'1.57 rad'``), ``None`` for a bare number.

    The one rule for a bare number, in every checker: it is degrees. It is read as radians
    only when its size is at most 2π (one turn) *and* it is right that way; the verdict then
    says it was read as radians. So 1.5708 is accepted for 90°, but 457.8 (which is π/2
    plus 72 turns, in radians) is not: a value right only when misread as radians never is.

    Examples
    --------
    >>> Angle(90.0, None).means(math.pi / 2)
    True
    >>> Angle(1.5708, None).means(math.pi / 2)
    True
    >>> Angle(1.5708 + 144 * math.pi, None).means(math.pi / 2)  # 72 turns more, in radians
    False
    >>> Angle(90.0, "radians").means(math.pi / 2)
    False
    >>> Angle(1.5708, None).match(lambda radians: abs(radians - math.pi / 2) < 1e-3)
    ' (Read as radians: 1.5708 rad = 90°.)'
    """

    value: float
    unit: str | None

    def readings(self) -> list[tuple[float, str]]:
        """The angle in radians under each reading the rule allows, degrees first, each with
        the note a verdict adds when that reading is the one that matched."""
        if self.unit == "degrees":
            return [(math.radians(self.value), "")]
        if self.unit == "radians":
            return [(self.value, "")]
        readings = [(math.radians(self.value), "")]
        if abs(self.value) <= RADIANS_LIMIT:
            note = f" (Read as radians: {self.value:.5g} rad = {math.degrees(self.value):.4g}°.)"
            readings.append((self.value, note))
        return readings

    def match(self, test: Callable[[float], bool]) -> str | None:
        """The note of the first reading (in radians) that passes ``test``: ``""`` when it
        is the angle's own unit (or degrees), the "read as radians" note otherwise, and
        ``None`` when no reading passes."""
        for radians, note in self.readings():
            if test(radians):
                return note
        return None

    def means(self, radians: float, tol: float = TOLERANCE) -> bool:
        """True when a reading this rule allows is ``radians`` within ``tol`` (in radians)."""
        return self.match(lambda reading: abs(reading - radians) <= tol) is not None


def rotation_match(axis: np.ndarray, angle: Angle, q: Quaternion) -> str | None:
    """Whether ``(axis, angle)`` is the rotation ``q`` (or ``-q``), the angle read by the
    rule of :class:`Angle`: the note of the reading that matched, or ``None``.

    The axis is normalised here (whether it had to be is the judge's business).

    Examples
    --------
    >>> quarter_turn_z = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)
    >>> rotation_match(np.array([0, 0, 2.0]), Angle(90.0, None), quarter_turn_z)
    ''
    >>> rotation_match(np.array([0, 0, 1.0]), Angle(90.0, "radians"), quarter_turn_z) is None
    True
    """
    return matching_note(answer_rotations(axis, angle), q)


def answer_rotations(axis: np.ndarray, angle: Angle) -> list[tuple[Quaternion, str]]:
    """The rotation ``(axis, angle)`` under each reading of the angle that :class:`Angle`
    allows, degrees first, each with the note of that reading (see :meth:`Angle.readings`).

    Made once per answer, so that comparing it with the right rotation and with every
    known mistake builds no quaternion again.

    Examples
    --------
    >>> [note for _, note in answer_rotations(np.array([0, 0, 2.0]), Angle(3.0, None))]
    ['', ' (Read as radians: 3 rad = 171.9°.)']
    >>> [str(q) for q, _ in answer_rotations(np.array([0, 0, 2.0]), Angle(180, None))]
    ['k']
    """
    unit_axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return [
        (Quaternion.from_axis_angle(unit_axis, radians), note) for radians, note in angle.readings()
    ]


def matching_note(rotations: list[tuple[Quaternion, str]], q: Quaternion) -> str | None:
    """The note of the first of ``rotations`` (from :func:`answer_rotations`) that is the
    rotation ``q`` (or ``-q``), or ``None`` when none is.

    Examples
    --------
    >>> half_turn_z = Quaternion(0, 0, 0, 1)
    >>> matching_note(answer_rotations(np.array([0, 0, 1.0]), Angle(180, None)), half_turn_z)
    ''
    """
    for rotation, note in rotations:
        if same_up_to_sign(rotation, q):
            return note
    return None


#: The words that may end an angle's text, and the unit each says.
_ANGLE_UNITS = (
    ("°", "degrees"),
    ("degrees", "degrees"),
    ("degree", "degrees"),
    ("deg", "degrees"),
    ("radians", "radians"),
    ("radian", "radians"),
    ("rad", "radians"),
)


def read_angle(answer: object) -> Angle | Feedback:
    """Read an angle: a number (degrees; radians only as :class:`Angle` says), or text
    such as ``'90°'``, ``'−90°'``, ``'90 degrees'``, ``'pi/2'``, ``'π/2'`` or ``'1.57 rad'``.

    Examples
    --------
    >>> read_angle("pi/2")
    Angle(value=1.5707963267948966, unit='radians')
    >>> read_angle(90)
    Angle(value=90.0, unit=None)
    """
    what, example = "an angle", "90 (degrees), '90°' or 'pi/2'"
    if _too_long(answer):
        return too_long(answer, what, example)
    if isinstance(answer, str):
        return _parse_angle(answer, what, example)
    number = read_number(answer, what, example)
    return number if isinstance(number, Feedback) else Angle(number, None)


def _parse_angle(text: str, what: str, example: str) -> Angle | Feedback:
    number_text, unit = text.strip(), None
    for word, unit_named in _ANGLE_UNITS:
        if number_text.lower().endswith(word):
            number_text, unit = number_text[: -len(word)], unit_named
            break
    reading = read_number_and_pi(number_text)
    if reading is None:
        return expected(what, example, text, "which does not read as an angle")
    value, used_pi = reading
    return Angle(value, "radians" if used_pi else unit)


def read_axis_angle(answer: object) -> tuple[np.ndarray, Angle] | Feedback:
    """Read a rotation given as ``(axis, angle)``: 3 numbers, then an angle.

    A dict ``{"axis": ..., "angle": ...}`` works too. The axis is read by
    :func:`read_axis` (a pure quaternion stands for its vector part) and is *not*
    normalised here: whether it must be is the judge's business (see :func:`is_unit`).

    Examples
    --------
    >>> axis, angle = read_axis_angle(((0, 0, 1), 45))
    >>> axis, angle
    (array([0., 0., 1.]), Angle(value=45.0, unit=None))
    >>> read_axis_angle(((0, 0, 0, 1), 45))[0]  # the pure quaternion k: the axis z
    array([0., 0., 1.])
    >>> print(read_axis_angle(((0.7, 0, 0, 0.7), 45)))  # doctest: +ELLIPSIS
    ✗ Not yet. This looks like an axis given as 4 numbers. ...
    """
    what, example = "a rotation as (axis, angle)", "((1, 0, 0), 30)"
    if isinstance(answer, dict) and set(answer) == {"axis", "angle"}:
        answer = (answer["axis"], answer["angle"])
    if isinstance(answer, np.ndarray) and answer.shape == (2,):
        answer = tuple(answer)  # np.array([axis, angle], dtype=object)
    if not isinstance(answer, (list, tuple)) or len(answer) != 2:
        return expected(what, example, answer)
    axis_answer, angle_answer = answer
    if _is_real(axis_answer) and _is_sequence(angle_answer):
        return expected(what, example, answer, "in the other order: the axis comes first")
    axis = read_axis(axis_answer, "an axis (x, y, z) first", example)
    if isinstance(axis, Feedback):
        return axis
    if not np.any(axis):
        return expected(what, example, answer, "but the axis (0, 0, 0) has no direction")
    angle = read_angle(angle_answer)
    return angle if isinstance(angle, Feedback) else (axis, angle)


def read_axis(answer: object, what: str = "an axis (x, y, z)", example: str = "(0, 0, 1)"):
    """Read an axis: 3 numbers, or a pure quaternion, which stands for its vector part:
    ``Quaternion(0, x, y, z)``, ``(0, x, y, z)`` or text such as ``'k'``.

    Four numbers whose first is not 0 are refused with a message: that is a quaternion's
    ``(w, x, y, z)``, not a direction.

    Examples
    --------
    >>> from quatlesson import k
    >>> read_axis(k), read_axis((0, 0, 1, 0))
    (array([0., 0., 1.]), array([0., 1., 0.]))
    >>> print(read_axis((0.7, 0, 0, 0.7)))  # doctest: +ELLIPSIS
    ✗ Not yet. This looks like an axis given as 4 numbers. ...
    """
    answer = _plain(answer)
    items = _flat(answer) if _is_sequence(answer) else None
    if isinstance(items, list) and len(items) == 4 and all(map(_is_real, items)):
        if abs(items[0]) > TOLERANCE:
            return _axis_of_four_numbers()
        answer = Quaternion(0, *items[1:])  # a pure quaternion (0, x, y, z)
    if isinstance(answer, Quaternion) and abs(answer.w) > TOLERANCE:
        return _axis_of_four_numbers()
    return read_vector3(answer, what, example)


def _axis_of_four_numbers() -> Feedback:
    return mistake(
        "an axis given as 4 numbers",
        "An axis is a direction in 3D: 3 numbers (x, y, z). Four numbers (w, x, y, z) "
        "are a quaternion; the axis is the direction of its vector part.",
    )


@functools.lru_cache(maxsize=128)  # the same few right rotations, answer after answer
def axis_angle_slips(right: Quaternion) -> tuple[tuple[Quaternion, Feedback], ...]:
    """The slips any ``(axis, angle)`` answer for the rotation ``right`` may make: the
    inverse rotation (the axis negated with the same angle, or the angle negated), and
    half the angle (the factor 2 of ``w = cos(θ/2)`` forgotten).

    Examples
    --------
    >>> quarter_z = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)
    >>> [feedback.mistake for _, feedback in axis_angle_slips(quarter_z)][0]
    'the rotation the other way (the inverse)'
    """
    axis, angle = right.normalized().to_axis_angle()
    inverse = mistake(
        "the rotation the other way (the inverse)",
        "(-axis, θ) and (axis, -θ) undo (axis, θ). The axis is v / |v| with v = (x, y, z) "
        "as written in q, and the angle turns counterclockwise about it (right-hand rule).",
    )
    half = mistake(
        "half the angle (the factor 2 forgotten)",
        "w = cos(θ/2), so θ is twice the angle whose cosine is w: θ = 2·atan2(|v|, w).",
    )
    return ((right.conjugate(), inverse), (Quaternion.from_axis_angle(axis, angle / 2), half))


@functools.lru_cache(maxsize=128)
def turn_size(right: Quaternion) -> float:
    """The angle (radians, 0 to π) that the rotation ``right`` turns; any norm of ``right``.

    Examples
    --------
    >>> round(math.degrees(turn_size(Quaternion(1, 0, 0, 1))), 6)
    90.0
    """
    return right.normalized().to_axis_angle()[1]


def axis_angle_verdict(
    axis: np.ndarray,
    angle: Angle,
    right: Quaternion,
    praise: str,
    known_mistakes: list[tuple[Quaternion, Feedback]],
    hint: str,
) -> Feedback:
    """:func:`verdict` for an ``(axis, angle)`` answer (as :func:`read_axis_angle` reads
    it) to "what rotation is ``right``?". Every equal pair counts (``(-axis, -angle)``, a
    whole turn more); the axis must be a unit vector; the angle is read by the rule of
    :class:`Angle`, and the verdict says when it was read as radians.

    After the right answer and ``known_mistakes``, it names the slips of
    :func:`axis_angle_slips`, then the right angle about another axis.

    Examples
    --------
    >>> quarter_z = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)
    >>> print(axis_angle_verdict(np.array([0, 0, 1.0]), Angle(1.5708, None), quarter_z,
    ...                          "Right.", [], "No."))
    ✓ Correct. Right. (Read as radians: 1.5708 rad = 90°.)
    >>> axis_angle_verdict(np.array([0, 0, -1.0]), Angle(90, None), quarter_z, "", [], "").mistake
    'the rotation the other way (the inverse)'
    """
    rotations = answer_rotations(axis, angle)
    note = matching_note(rotations, right)
    if note is not None:
        if not is_unit(axis):
            return mistake(
                "the axis not normalised",
                "The direction and angle are right, but give the axis as a unit vector: "
                "divide it by its length (q's vector part is sin(θ/2) times the unit axis).",
            )
        return Feedback(True, praise + note)
    for value, feedback in [*known_mistakes, *axis_angle_slips(right)]:
        note = matching_note(rotations, value)
        if note is not None:
            return Feedback(False, feedback.message + note, feedback.mistake)
    size = turn_size(right)
    if angle.match(lambda radians: _same_turn_size(radians, size)) is not None:
        return mistake(
            "the right angle about another axis",
            "The axis is the direction of q's vector part, v / |v|, signs and all.",
        )
    return Feedback(False, hint)


def _same_turn_size(radians: float, size: float) -> bool:
    """True when a turn by ``radians`` is as large as a turn by ``size`` (either way)."""
    turn = abs(math.remainder(radians, 2 * math.pi))
    return min(abs(turn - size), abs(turn - (2 * math.pi - size))) <= TOLERANCE
