"""An answer's value, carried from a student's kernel to the grader as plain JSON.

The grader never believes what a submission prints. After each exercise cell it runs a
small cell of its own in the student's kernel (:func:`probe_code`) that turns the answer
into plain data with :func:`plain_data` and sends it as JSON. The grader reads it back
with :func:`from_plain_data` and judges it with the course's ``check``, in its own process.

JSON carries no code, so nothing the student made can run in the grader. On the kernel's
side only exact built-in types, numpy arrays and numbers, and the course's ``Quaternion``
are read; their components are read as numbers, and no method the student could have
written (``__repr__``, ``__float__``, ``__eq__``...) is ever called. Anything else becomes
a short description, which the grader shows as "an answer of type ...".

Examples
--------
>>> from quatlesson import Quaternion
>>> data = plain_data((Quaternion(1, 0, 0, 0), 1j, [1.5, None]))
>>> data["items"][0]
{'type': 'quaternion', 'components': [1, 0, 0, 0]}
>>> from_plain_data(data)[1]
1j
"""

from __future__ import annotations

import json

#: The MIME type of the display message the probe cell sends.
ANSWER_MIME = "text/x-quatlesson-answer"

#: Largest answer sent across, in characters of JSON: a bigger one is described instead.
MAX_ANSWER_CHARS = 1_000_000


def plain_data(value: object, depth: int = 0) -> object:
    """``value`` as plain JSON data: numbers, text, lists, and tagged dicts for the rest.

    Runs inside the student's kernel, so it imports nothing from quatlesson (the student
    may have changed it there) and finds numpy and ``Quaternion`` only if already loaded.

    Examples
    --------
    >>> plain_data(2 + 1j)
    {'type': 'complex', 'real': 2.0, 'imag': 1.0}
    >>> plain_data(...)
    {'type': 'ellipsis'}
    >>> class Sneaky:
    ...     def __repr__(self):
    ...         raise RuntimeError("never called")
    >>> plain_data(Sneaky())
    {'type': 'other', 'description': 'an answer of type Sneaky'}
    """
    import sys

    kind = type(value)
    if value is None or kind in (bool, int, float, str):
        return value
    if value is Ellipsis:
        return {"type": "ellipsis"}
    if kind is complex:
        return {"type": "complex", "real": value.real, "imag": value.imag}
    if depth > 20:
        return {"type": "other", "description": "an answer nested too deep"}
    if kind is list:
        return [plain_data(item, depth + 1) for item in value[:10_000]]
    if kind is tuple:
        return {"type": "tuple", "items": [plain_data(item, depth + 1) for item in value[:10_000]]}
    if kind is dict:
        pairs = list(dict.items(value))[:10_000]
        items = [[plain_data(k, depth + 1), plain_data(v, depth + 1)] for k, v in pairs]
        return {"type": "dict", "items": items}
    fractions = sys.modules.get("fractions")
    if fractions is not None and kind is fractions.Fraction:
        return value.numerator / value.denominator
    course = sys.modules.get("quatlesson.quaternion")
    if course is not None and kind is getattr(course, "Quaternion", None):
        parts = [object.__getattribute__(value, name) for name in "wxyz"]
        return {"type": "quaternion", "components": [plain_data(part, depth + 1) for part in parts]}
    numpy = sys.modules.get("numpy")
    if numpy is not None and kind is numpy.ndarray and value.size <= 10_000:
        if value.dtype.kind in "biufc":
            return {"type": "array", "items": plain_data(value.tolist(), depth + 1)}
    if numpy is not None and kind.__module__ == "numpy" and isinstance(value, numpy.generic):
        if value.dtype.kind in "biufc":
            return plain_data(value.item(), depth + 1)
    return {"type": "other", "description": f"an answer of type {kind.__name__}"[:200]}


def answer_json(value: object) -> str:
    """The JSON text the probe sends: :func:`plain_data` of ``value``, never raising.

    Examples
    --------
    >>> answer_json([1, float("nan")])
    '[1, NaN]'
    """
    try:
        text = json.dumps(plain_data(value))
    except Exception as error:  # noqa: BLE001 (a strange answer must not stop the probe)
        text = json.dumps({"type": "other", "description": f"unreadable ({type(error).__name__})"})
    if len(text) > MAX_ANSWER_CHARS:
        text = json.dumps({"type": "other", "description": "an answer too large to read"})
    return text


def probe_code(expression: str) -> str:
    """The code of the grader's cell that sends the value of ``expression`` (e.g. ``answer``).

    Examples
    --------
    >>> "publish_display_data" in probe_code("answer")
    True
    """
    import inspect

    functions = inspect.getsource(plain_data) + "\n" + inspect.getsource(answer_json)
    return (
        "def __quatlesson_probe():\n"
        "    import json\n"
        "    from IPython.display import publish_display_data\n"
        + _indent(functions)
        + f"    MAX_ANSWER_CHARS = {MAX_ANSWER_CHARS}\n"
        + "    try:\n"
        + f"        value = eval({expression!r}, get_ipython().user_ns)\n"
        + "    except BaseException as error:\n"
        + "        text = json.dumps({'type': 'missing', 'description': type(error).__name__})\n"
        + "    else:\n"
        + "        text = answer_json(value)\n"
        + f"    publish_display_data({{{ANSWER_MIME!r}: text}})\n"
        + "__quatlesson_probe()\n"
        + "del __quatlesson_probe\n"
    )


def _indent(code: str) -> str:
    return "".join("    " + line if line.strip() else line for line in code.splitlines(True))


# ----- in the grader's process -------------------------------------------------------------


class Unreadable:
    """What the grader hands to ``check`` for a part of an answer it could not read.

    Examples
    --------
    >>> Unreadable("an answer of type Sneaky")
    <an answer of type Sneaky>
    """

    def __init__(self, description: str) -> None:
        self.description = description

    def __repr__(self) -> str:
        return f"<{self.description}>"


def from_plain_data(data: object) -> object:
    """Rebuild an answer from :func:`plain_data`'s output (parsed JSON): Quaternions, complex
    numbers, numpy arrays and tuples come back as themselves. Never raises.

    Examples
    --------
    >>> from_plain_data({"type": "tuple", "items": [[0, 1, 0], 90]})
    ([0, 1, 0], 90)
    >>> from_plain_data({"type": "array", "items": [1, 2]})
    array([1, 2])
    >>> from_plain_data({"type": "nonsense"})
    <an answer the grader could not read>
    """
    try:
        return _rebuild(data)
    except Exception:  # noqa: BLE001 (whatever came from the kernel, the grader goes on)
        return Unreadable("an answer the grader could not read")


def _rebuild(data: object) -> object:
    import numpy as np

    from quatlesson.quaternion import Quaternion

    if data is None or type(data) in (bool, int, float, str):
        return data
    if type(data) is list:
        return [_rebuild(item) for item in data]
    kind = data.get("type") if type(data) is dict else None
    if kind == "ellipsis":
        return Ellipsis
    if kind == "complex":
        return complex(float(data["real"]), float(data["imag"]))
    if kind == "tuple":
        return tuple(_rebuild(item) for item in data["items"])
    if kind == "dict":
        return {_key(_rebuild(k)): _rebuild(v) for k, v in data["items"]}
    if kind == "quaternion":
        return Quaternion(*(_rebuild(part) for part in data["components"]))
    if kind == "array":
        return np.array(_rebuild(data["items"]))
    if kind == "other":
        return Unreadable(str(data["description"])[:200])
    if kind == "missing":  # the probe could not even find the answer
        return Unreadable(f"no answer ({str(data['description'])[:100]})")
    raise ValueError(f"unknown kind of answer {kind!r}")


def _key(key: object) -> object:
    """A dict key as it was, or its description when it cannot be a key (a list)."""
    try:
        hash(key)
    except TypeError:
        return repr(key)
    return key


def read_answer_json(text: str) -> object:
    """The answer sent by the probe, from its JSON text. Never raises.

    Examples
    --------
    >>> read_answer_json('{"type": "quaternion", "components": [0, 1, 0, 0]}')
    Quaternion(0, 1, 0, 0)
    >>> read_answer_json("not json")
    <an answer the grader could not read>
    """
    try:
        data = json.loads(text)
    except (ValueError, RecursionError):  # includes an integer too long to read
        return Unreadable("an answer the grader could not read")
    return from_plain_data(data)
