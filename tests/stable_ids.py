"""Test ids that are the same in every process: `make test` runs pytest-xdist, whose workers
must collect the very same tests, so an id may not hold a memory address."""

from __future__ import annotations

import re

ADDRESS = re.compile(r" at 0x[0-9a-fA-F]+")


def answer_id(answer: object) -> str:
    """The answer's repr without the address an ``object()`` shows in it.

    Examples
    --------
    >>> answer_id(object()), answer_id((1, "a"))
    ('<object object>', "(1, 'a')")
    """
    return ADDRESS.sub("", repr(answer))
