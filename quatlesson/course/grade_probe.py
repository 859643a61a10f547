"""An answer's value, carried from a student's kernel to the grader as plain JSON.

The grader never believes what a submission prints. Before the notebook's first cell it
runs a cell of its own in the student's kernel (:func:`recorder_code`) that defines a
recorder, and it runs each exercise cell with the answer of each ``check("<id>", answer)``
handed to the recorder on its way (:func:`recording_code`). The recorder turns the value
the cell computed into plain data with :func:`plain_data`, sends it as JSON, and gives the
value back unchanged, so the cell runs as it was written, once. The grader reads the JSON
back with :func:`from_plain_data` and judges it with the course's ``check``, in its own
process. After the last cell, :func:`tampering_probe_code` reports what the notebook
changed in the course's functions, for the teacher to see.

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

import ast
import inspect
import json
from pathlib import Path

from quatlesson.course.grade_submissions import check_calls

#: The MIME type of the display message the probe cell sends.
ANSWER_MIME = "text/x-quatlesson-answer"

#: The MIME type of the display message that reports what the notebook changed.
FLAGS_MIME = "text/x-quatlesson-flags"

#: Largest answer sent across, in characters of JSON: a bigger one is described instead.
MAX_ANSWER_CHARS = 1_000_000

#: The name of the grader's recorder in the student's kernel.
RECORDER = "__quatlesson_answer__"

#: What the course's ``check`` prints for a right answer (see ``Feedback``).
CORRECT_MARK = "✓ Correct."

#: The most flags kept for one notebook, and the longest one.
MAX_FLAGS, MAX_FLAG_CHARS = 20, 300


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


def recorder_code() -> str:
    """The code of the grader's first cell in a kernel, which defines the recorder,
    ``__quatlesson_answer__(exercise_id, value)``: it sends the value as JSON (with
    :func:`answer_json`) in a display message of type ``ANSWER_MIME`` whose metadata names
    the exercise, and returns the value unchanged.

    Examples
    --------
    >>> "publish_display_data" in recorder_code()
    True
    """
    functions = inspect.getsource(plain_data) + "\n" + inspect.getsource(answer_json)
    return (
        "def __quatlesson_recorder():\n"
        "    import json\n"
        "    from IPython.display import publish_display_data\n"
        + _indent(functions)
        + f"    MAX_ANSWER_CHARS = {MAX_ANSWER_CHARS}\n"
        + "    def record(exercise_id, value):\n"
        + f"        data = {{{ANSWER_MIME!r}: answer_json(value)}}\n"
        + f"        publish_display_data(data, {{{ANSWER_MIME!r}: {{'exercise': exercise_id}}}})\n"
        + "        return value\n"
        + "    return record\n"
        + f"{RECORDER} = __quatlesson_recorder()\n"
        + "del __quatlesson_recorder\n"
    )


def recording_code(code: str) -> str:
    r"""``code`` with the answer of each ``check("<id>", answer)`` handed to the recorder
    on its way: ``check("<id>", __quatlesson_answer__('<id>', (answer)))``.

    Only text is added, inside lines, so every line keeps its number (a student's
    traceback points at the right line). Code with no such call is returned unchanged.

    Examples
    --------
    >>> print(recording_code('q = q_y * q_x\nprint(check("compose", q))  # mine'))
    q = q_y * q_x
    print(check("compose", __quatlesson_answer__('compose', (q))))  # mine
    """
    calls = check_calls(code)
    if not calls:
        return code
    source = code.encode("utf-8", "surrogatepass")
    # Closing before opening at one offset; from the end, so that nested calls nest.
    insertions = [(call.end, 0, b"))") for call in calls]
    insertions += [(call.start, 1, _recorder_opening(call.exercise_id)) for call in calls]
    pieces, done = [], 0
    for offset, _, text in sorted(insertions):
        pieces += [source[done:offset], text]
        done = offset
    recording = b"".join([*pieces, source[done:]]).decode("utf-8", "surrogatepass")
    return recording if _parses(recording) else code


def _recorder_opening(exercise_id: str) -> bytes:
    return f"{RECORDER}({exercise_id!r}, (".encode()


def _parses(code: str) -> bool:
    try:
        ast.parse(code)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return False
    return True


def tampering_probe_code() -> str:
    """The code of the grader's last cell in a kernel: it sends, as a JSON list of
    sentences (``FLAGS_MIME``), what the notebook changed of the course's checking: the
    name ``check`` no longer the course's, or a function of a ``quatlesson`` module (or an
    exercise's judge) replaced by one defined in the notebook.

    Examples
    --------
    >>> "publish_display_data" in tampering_probe_code()
    True
    """
    package = str(Path(__file__).resolve().parents[1])
    return (
        "def __quatlesson_tampering():\n"
        "    import json\n"
        "    from IPython.display import publish_display_data\n"
        + _indent(inspect.getsource(tampering_seen))
        + f"    MAX_FLAGS = {MAX_FLAGS}\n"
        + "    try:\n"
        + f"        seen = tampering_seen(get_ipython().user_ns, {package!r})\n"
        + "    except BaseException as error:\n"
        + "        seen = [f'the grader could not look at the kernel ({type(error).__name__})']\n"
        + f"    publish_display_data({{{FLAGS_MIME!r}: json.dumps(seen)}})\n"
        + "__quatlesson_tampering()\n"
        + "del __quatlesson_tampering\n"
    )


def tampering_seen(namespace: dict, package: str) -> list[str]:
    """What the notebook whose variables are ``namespace`` changed in the course's
    checking, in sentences for the teacher; ``package`` is the folder of ``quatlesson``.

    Runs inside the student's kernel (see :func:`tampering_probe_code`). A function
    counts as the course's when its code comes from a file of the package; anything
    defined in the notebook (a function, a class, an object of one) found in a module of
    ``quatlesson`` is a change.

    Examples
    --------
    >>> import quatlesson.exercises
    >>> from quatlesson.exercises import check
    >>> tampering_seen({"check": check}, str(Path(quatlesson.__file__).parent))
    []
    >>> tampering_seen({"check": print}, str(Path(quatlesson.__file__).parent))
    ['the name check in the notebook is not the course’s check (it was redefined)']
    """
    import sys

    def of_the_course(function):
        code = getattr(function, "__code__", None)
        return code is not None and code.co_filename.startswith(package)

    def of_the_notebook(value):
        return "__main__" in (getattr(value, "__module__", None), type(value).__module__)

    seen = []
    if "check" in namespace and not of_the_course(namespace["check"]):
        seen.append("the name check in the notebook is not the course’s check (it was redefined)")
    for name, module in sorted(sys.modules.items()):
        if name == "quatlesson" or name.startswith("quatlesson."):
            for attribute, value in sorted(vars(module).items()):
                if of_the_notebook(value):
                    seen.append(f"{name}.{attribute} was replaced by the notebook")
    registry = sys.modules.get("quatlesson.exercises.registry")
    for exercise in getattr(registry, "_EXERCISES", {}).values():
        if not of_the_course(getattr(exercise, "judge", None)):
            seen.append(f"the judge of the exercise {exercise.id} was replaced")
    return seen[:MAX_FLAGS]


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


def read_flags_json(text: str) -> list[str]:
    """The flags sent by :func:`tampering_probe_code`, from their JSON text. Never raises.

    Examples
    --------
    >>> read_flags_json('["the name check was redefined"]')
    ['the name check was redefined']
    >>> read_flags_json('{"not": "a list"}')
    ['the grader could not read what the kernel said of its changes']
    """
    try:
        flags = json.loads(text)
    except (ValueError, RecursionError):
        flags = None
    if not isinstance(flags, list) or not all(isinstance(flag, str) for flag in flags):
        return ["the grader could not read what the kernel said of its changes"]
    return [flag[:MAX_FLAG_CHARS] for flag in flags[:MAX_FLAGS]]
