"""Running notebooks in a fresh kernel and reading what they show: shared by the tests of
the editions (test_student_version.py, test_editions.py)."""

from __future__ import annotations

import json
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent
# The course's notebooks. 00_start_here is always expected, so that an empty folder fails
# instead of passing without testing anything.
START_HERE = ROOT / "notebooks" / "00_start_here.ipynb"
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb")) or [START_HERE]
NOT_ANSWERED = "… Not answered yet."
CORRECT = "✓ Correct"


def run_notebook(notebook: dict, folder: Path) -> dict:
    """Run every cell in a fresh kernel working in ``folder``; errors are recorded, not raised."""
    # reads() also joins a source stored as a list of lines, which nbclient needs as text
    node = nbformat.reads(json.dumps(notebook), as_version=4)
    NotebookClient(
        node,
        timeout=300,
        kernel_name="python3",
        allow_errors=True,
        record_timing=False,
        resources={"metadata": {"path": str(folder)}},
    ).execute()
    return node


def tagged(cell: dict, tag: str) -> bool:
    return tag in cell.get("metadata", {}).get("tags", [])


def errors_by_cell(notebook: dict) -> dict[int, str]:
    """{cell index: exception name} for the cells whose run ended in an error, except the
    cells tagged raises-exception (they fail in every edition, by design)."""
    found = {}
    for index, cell in enumerate(notebook["cells"]):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error" and not tagged(cell, "raises-exception"):
                found[index] = f"{output['ename']}: {output['evalue']}"
    return found


def shown_text(cell: dict) -> str:
    """The plain text a cell's outputs show (printed text and text/plain results)."""
    return "".join(
        "".join(output.get("data", {}).get("text/plain", "")) + "".join(output.get("text", ""))
        for output in cell.get("outputs", [])
    )
