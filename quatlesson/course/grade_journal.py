"""Results that survive: each submission's result is written as soon as it is known.

``make grade`` appends one line of JSON per graded submission to ``results.jsonl`` in the
grades folder, and flushes it to the disk, before it grades the next one. So a crash, a
kill or Ctrl-C of the grader loses nothing, and a second run with the same folders picks
up where the first one stopped: a submission whose file is byte for byte the one graded
before, against the same exercises, keeps its result and is not run again. Delete
``results.jsonl`` to grade everything afresh (after changing a checker, say).

The journal lives in the grades folder, which no submission's sandbox can see.

Examples
--------
>>> import tempfile
>>> from quatlesson.course.grade_verdicts import Verdict
>>> with tempfile.TemporaryDirectory() as folder:
...     journal = Journal(Path(folder) / "results.jsonl")
...     graded = Graded("ann", "ann.ipynb", "09.ipynb", {"x": Verdict(True, "Right.")})
...     journal.record("key-1", graded)
...     Journal(Path(folder) / "results.jsonl").earlier["key-1"] == graded
True
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
from pathlib import Path

from quatlesson.course.grade_verdicts import Graded, Verdict

#: The journal's file name, in the grades folder.
JOURNAL_NAME = "results.jsonl"


def submission_key(content: bytes, student: str, name: str, teacher: dict) -> str:
    """What makes two gradings the same: the student, the file's name and bytes, the
    exercises expected (the teacher's notebooks' ids) and the notebooks with variants.

    Examples
    --------
    >>> submission_key(b"{}", "ann", "a.ipynb", {}) == submission_key(b"{}", "ann", "a.ipynb", {})
    True
    >>> submission_key(b"{}", "ann", "a.ipynb", {}) == submission_key(b"{ }", "ann", "a.ipynb", {})
    False
    """
    digest = hashlib.sha256()
    for part in (student.encode("utf-8", "replace"), name.encode("utf-8", "replace"), content):
        digest.update(len(part).to_bytes(8, "big") + part)
    digest.update(json.dumps(teacher, sort_keys=True).encode())
    # Which notebooks judge each student on their own variant (see grade_submissions).
    digest.update(json.dumps(sorted(getattr(teacher, "with_variants", []))).encode())
    return digest.hexdigest()


def graded_as_data(graded: Graded) -> dict:
    """A graded submission as plain JSON data (see :func:`graded_from_data`).

    Examples
    --------
    >>> graded_as_data(Graded("ann", "ann.ipynb"))["student"]
    'ann'
    """
    return dataclasses.asdict(graded)


def graded_from_data(data: dict) -> Graded:
    """A graded submission back from :func:`graded_as_data`'s data.

    Examples
    --------
    >>> graded = Graded("ann", "a.ipynb", "09.ipynb", {"x": Verdict(False, "No.", mistake="m")})
    >>> graded_from_data(graded_as_data(graded)) == graded
    True
    """
    fields = {field.name for field in dataclasses.fields(Graded)}
    values = {name: value for name, value in data.items() if name in fields}
    values["verdicts"] = {id: Verdict(**verdict) for id, verdict in data["verdicts"].items()}
    return Graded(**values)


class Journal:
    """The grades folder's ``results.jsonl``: the results of earlier runs (``earlier``, by
    :func:`submission_key`), and :meth:`record` to add one for good."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.earlier: dict[str, Graded] = {}
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            text = ""
        # A run killed while writing leaves a last line without its end: start a new one.
        self.line_start = "\n" if text and not text.endswith("\n") else ""
        lines = text.splitlines()
        for line in lines:
            try:
                entry = json.loads(line)
                self.earlier[entry["key"]] = graded_from_data(entry["graded"])
            except (ValueError, KeyError, TypeError):
                continue  # a line cut short when a run was killed: that one is graded again

    def record(self, key: str, graded: Graded) -> None:
        """Append one result and flush it to the disk before going on."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        line = self.line_start + json.dumps({"key": key, "graded": graded_as_data(graded)}) + "\n"
        self.line_start = ""
        with open(self.path, "a", encoding="utf-8") as journal:
            journal.write(line)
            journal.flush()
            os.fsync(journal.fileno())
