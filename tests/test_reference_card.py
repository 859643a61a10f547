"""docs/reference_card.md: every package call printed on the card gives the value printed
beside it. The card's ```python blocks are read in order as one doctest (so a name set in
one block is known in the next) and run."""

from __future__ import annotations

import doctest
import re
from pathlib import Path

CARD = Path(__file__).resolve().parents[1] / "docs" / "reference_card.md"
BLOCK = re.compile(r"```python\n(.*?)```", re.DOTALL)


def card_examples() -> doctest.DocTest:
    blocks = BLOCK.findall(CARD.read_text(encoding="utf-8"))
    return doctest.DocTestParser().get_doctest(
        "\n".join(blocks), {}, "reference card", str(CARD), 0
    )


def test_every_call_on_the_card_prints_the_value_printed_on_the_card():
    test = card_examples()
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    failures: list[str] = []
    runner.run(test, out=failures.append)
    assert runner.failures == 0, "".join(failures)


def test_the_card_covers_each_topic_with_at_least_one_checked_call():
    text = CARD.read_text(encoding="utf-8")
    topics = [
        "Axis–angle → q",
        "Reading q",
        "Rotating a point",
        "Composition",
        "Inverse",
        "Slerp",
        "Matrix",
        "Euler angles",
        "Scalar last",
    ]
    sections = re.split(r"\n\*\*", text)
    for topic in topics:
        section = next((s for s in sections if s.startswith(topic)), None)
        assert section is not None, f"the card has no section {topic!r}"
        assert "```python\n>>> " in section, f"{topic!r} has no checked example"
    assert len(card_examples().examples) >= 20


def test_the_card_fits_one_printed_page():
    # Printed from HTML at 10 pt (code 8.5 pt), the card's 103 lines filled one A4 page
    # in Chromium; a card much longer than that would not.
    assert len(CARD.read_text(encoding="utf-8").splitlines()) <= 110
