r"""Text from a submission, made safe to show, and the math of the checkers' messages.

Nothing from a submission reaches the teacher raw: names, notes and messages lose their
control characters and are cut to a bounded length (:func:`plain_text`), a CSV cell a
spreadsheet would run as a formula starts with ``'`` (:func:`spreadsheet_safe`), a page
escapes everything (:func:`html_text`), and a file named after a student has a name made
of their name's letters and digits only (:func:`file_name_for`).

Examples
--------
>>> print(spreadsheet_safe("=HYPERLINK()"))
'=HYPERLINK()
>>> print(plain_text("Zo\x1b[31më"))
Zoë
>>> file_name_for("../../etc/passwd", set())
'etc-passwd'
"""

from __future__ import annotations

import html
import re
import unicodedata

NAME_LIMIT, MESSAGE_LIMIT = 100, 2000  # characters shown of a name, of a message


# ----- text from a submission, made safe to show -----------------------------------------

# A terminal's escape sequences: ESC [ ... (colours, cursor moves), ESC ] ... BEL or ESC \
# (a window title, a link), and ESC followed by one character.
ESCAPE_SEQUENCE = re.compile(r"\x1b\[[0-?]*[ -/]*[@-~]|\x1b\][^\x07\x1b]*(\x07|\x1b\\)?|\x1b.?")
LINE_BREAKS = "\t\n\r\v\f\x1c\x1d\x1e\x1f\x85\u2028\u2029"
# Control characters, format characters (bidi overrides, zero-width ones) and lone
# surrogates (left by a file name that is not UTF-8, which no terminal can print).
HIDDEN = ("Cc", "Cf", "Cs")


def plain_text(text: str, limit: int = NAME_LIMIT) -> str:
    r"""``text`` from a submission as it may be shown: escape sequences and control and
    format characters removed (line breaks and tabs become spaces), at most ``limit``
    characters (a longer one is cut, ending in "…"). Letters of any language are kept.

    Examples
    --------
    >>> plain_text("ann\rben\x1b]0;a title\x07 \u202eZoë 李")
    'ann ben Zoë 李'
    >>> plain_text("x" * 10_000_000, limit=5)
    'xxxx…'
    """
    start = text[: limit * 10]  # only the start can be shown: a 10 MB name is not read whole
    shown = "".join(_plain_character(character) for character in ESCAPE_SEQUENCE.sub("", start))
    if len(shown) > limit or len(start) < len(text):
        return shown[: limit - 1] + "…"
    return shown


def _plain_character(character: str) -> str:
    if character in LINE_BREAKS:
        return " "
    return "" if unicodedata.category(character) in HIDDEN else character


def html_text(text: str, limit: int = MESSAGE_LIMIT) -> str:
    """``text`` from a submission for the report: plain (:func:`plain_text`), then escaped,
    quotes too, so that it is safe inside an element and inside an attribute.

    Examples
    --------
    >>> html_text('"><script>')
    '&quot;&gt;&lt;script&gt;'
    """
    return html.escape(plain_text(text, limit), quote=True)


FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def spreadsheet_safe(text: str, limit: int = MESSAGE_LIMIT) -> str:
    r"""Text for a CSV cell: plain (:func:`plain_text`), and with a leading ``'`` when a
    spreadsheet would run it as a formula, that is when it starts with ``=``, ``+``, ``-``,
    ``@``, a tab or a carriage return (OWASP's advice on CSV injection). A file name such
    as ``=cmd.ipynb`` is the student's choice.

    Examples
    --------
    >>> print(spreadsheet_safe("@SUM(1)"), spreadsheet_safe("\tx"), spreadsheet_safe("Zoë"))
    '@SUM(1) ' x Zoë
    """
    cell = plain_text(text, limit)
    if text.startswith(FORMULA_STARTS) or cell.lstrip().startswith(FORMULA_STARTS):
        return "'" + cell
    return cell


# ----- a file named after a student -------------------------------------------------------

#: Names Windows keeps for devices: no file may be called so, whatever its extension.
DEVICE_NAMES = {"con", "prn", "aux", "nul", *(f"com{n}" for n in range(10)),
                *(f"lpt{n}" for n in range(10))}  # fmt: skip


def file_name_for(student: str, taken: set[str], limit: int = 60) -> str:
    """A file name (without extension) for a student's own page: the letters and digits
    of their name (of any script), the rest turned into ``-``, at most ``limit``
    characters, never a device's name, and not one in ``taken`` (compared regardless of
    case, for the file systems that ignore it), which it is added to.

    A student's name is their choice (a file name or a folder name they gave): no ``/``,
    ``..``, leading dot or control character survives.

    Examples
    --------
    >>> taken = set()
    >>> [file_name_for(name, taken) for name in ["Zoë 李", "zoë-李", "CON", "\u202e.."]]
    ['Zoë-李', 'zoë-李-2', 'student-CON', 'student']
    """
    plain = unicodedata.normalize("NFC", plain_text(student, limit))
    name = re.sub(r"[^\w]+", "-", plain).strip("-")[:limit].strip("-") or "student"
    if name.casefold() in DEVICE_NAMES:
        name = f"student-{name}"
    candidate, number = name, 2
    while candidate.casefold() in taken:
        candidate, number = f"{name}-{number}", number + 1
    taken.add(candidate.casefold())
    return candidate


# ----- the math of a message -------------------------------------------------------------

#: A power as the checkers write one: ``e^{i·120°}``, ``e^(iπ/2)``, ``q^(1/60)``.
POWER = re.compile(r"(\b[A-Za-z0-9]+|\))\^(\{[^{}&<>]{1,40}\}|\([^()&<>]{1,40}\))")
MATH_TOKEN = re.compile(r"\d+(?:\.\d+)?|\w|\S")


def math_html(escaped: str) -> str:
    """Escaped text (from :func:`html_text`) with each power written as the checkers write
    one, ``e^{iθ}``, shown as math: MathML, which every current browser draws itself, so
    the page needs no script and no other file (and a student's page can be sent as it is).

    Examples
    --------
    >>> print(math_html("by e^{iπ/2}."))
    by <math><msup><mi>e</mi><mrow><mi>i</mi><mi>π</mi><mo>/</mo><mn>2</mn></mrow></msup></math>.
    """
    return POWER.sub(_power, escaped)


def _power(found: re.Match) -> str:
    base, exponent = found.group(1), found.group(2)[1:-1]
    if base == ")":  # (…)^x: the bracket's content is not parsed; only the power is shown
        return f"<math><msup><mo>)</mo>{_math_row(exponent)}</msup></math>"
    return f"<math><msup>{_math_row(base)}{_math_row(exponent)}</msup></math>"


def _math_row(text: str) -> str:
    tokens = MATH_TOKEN.findall(text)
    elements = [_math_element(token) for token in tokens]
    return elements[0] if len(elements) == 1 else f"<mrow>{''.join(elements)}</mrow>"


def _math_element(token: str) -> str:
    if token[0].isdigit():
        return f"<mn>{token}</mn>"
    return f"<mi>{token}</mi>" if token.isalpha() else f"<mo>{token}</mo>"
