"""Writing a learner's files so that nothing is ever lost.

The learner's edition (``learn/``) is written by ``make lab`` and by every kernel that
records progress, sometimes at the same moment, and a build can be stopped half-way. So:

- a file is written whole or not at all (:func:`write_atomically`): a temporary file of a
  name of its own, in the same folder, then one ``os.replace``;
- one writer at a time (:func:`locked`): a lock file in ``learn/.quatlesson/``, held with
  ``fcntl.flock`` on Linux and macOS (Windows has no ``fcntl``: there nothing is locked);
- a file that cannot be read is kept aside under a name of its own (:func:`keep_aside`,
  :func:`free_name`), never over another one kept before.
"""

from __future__ import annotations

import os
import secrets
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

try:
    import fcntl
except ImportError:  # Windows
    fcntl = None

PARTIAL = ".partial"  # the end of a temporary file's name, while it is being written


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` whole or not at all.

    The text goes to a temporary file in the same folder (a hidden name of its own, so two
    writers never share one), which then takes the place of ``path`` in one step. A reader,
    or a writer killed half-way, leaves the old file or the new one, never half of one.
    (It is not flushed to the disk: that protects against a power cut only, and costs
    tens of milliseconds a file on a busy disk.)

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = Path(folder) / "notes.txt"
    ...     write_atomically(path, "first\\n")
    ...     write_atomically(path, "second\\n")
    ...     print(path.read_text().strip(), [p.name for p in Path(folder).iterdir()])
    second ['notes.txt']
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(f".{path.name}.{os.getpid()}-{secrets.token_hex(4)}{PARTIAL}")
    try:
        with open(partial, "x", encoding="utf-8") as file:
            file.write(text)
        os.replace(partial, path)
    except BaseException:
        partial.unlink(missing_ok=True)
        raise


def write_if_changed(path: Path, text: str) -> bool:
    """Write ``text`` to ``path`` (atomically) unless it holds that text already.

    Returns True when it wrote. A folder that needs no change is not written to at all.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = Path(folder) / "notes.txt"
    ...     print(write_if_changed(path, "hello"), write_if_changed(path, "hello"))
    True False
    """
    try:
        if path.read_text(encoding="utf-8") == text:
            return False
    except (OSError, ValueError):
        pass  # missing or unreadable: write it
    write_atomically(path, text)
    return True


@contextmanager
def locked(lock_file: Path, waiting: str = "") -> Iterator[None]:
    """Hold the lock ``lock_file`` while the ``with`` block runs; another holder waits.

    Parameters
    ----------
    lock_file : Path
        The lock, created if missing; its content does not matter.
    waiting : str
        Said on stderr when another process holds the lock and this one waits for it.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     with locked(Path(folder) / "build.lock"):
    ...         print("only one build at a time here")
    only one build at a time here
    """
    if not lock_file.exists():
        lock_file.parent.mkdir(parents=True, exist_ok=True)
        lock_file.touch()
    with open(lock_file, "rb") as handle:  # read-only: a read-only folder can be locked too
        if fcntl is None:
            yield
            return
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if waiting:
                print(waiting, file=sys.stderr)
            fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def free_name(path: Path, mark: str) -> Path:
    """``NAME<mark>.SUFFIX`` beside ``path``, or ``NAME<mark>-2.SUFFIX`` if taken, and so on.

    Examples
    --------
    >>> free_name(Path("/no/such/folder/progress.json"), ".unreadable").name
    'progress.unreadable.json'
    """
    number = 1
    while True:
        numbered = mark if number == 1 else f"{mark}-{number}"
        candidate = path.with_name(f"{path.stem}{numbered}{path.suffix}")
        if not candidate.exists():
            return candidate
        number += 1


def keep_aside(path: Path, mark: str) -> Path:
    """Rename ``path`` to a free name (:func:`free_name`) beside it, and return that name.

    Call it holding the folder's lock (:func:`locked`), so that no other writer takes the
    same name at the same moment.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     broken = Path(folder) / "progress.json"
    ...     _ = broken.write_text("{not json")
    ...     print(keep_aside(broken, ".unreadable").name)
    ...     _ = broken.write_text("{not json either")
    ...     print(keep_aside(broken, ".unreadable").name)
    progress.unreadable.json
    progress.unreadable-2.json
    """
    aside = free_name(path, mark)
    path.rename(aside)
    return aside
