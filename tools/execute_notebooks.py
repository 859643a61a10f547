"""Re-run notebooks in place, top to bottom in a fresh kernel, storing their outputs.

Used by ``make notebooks``. The result is deterministic, so running it twice changes
nothing: cell timings are not recorded, and the random ids ipywidgets gives its widget
models are replaced by ids numbered in order of appearance.

Usage: python tools/execute_notebooks.py notebooks/*.ipynb
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

WIDGET_ID = re.compile(r"\b[0-9a-f]{32}\b")


def execute(path: Path) -> None:
    """Run the notebook at ``path`` in a fresh kernel and store it with its outputs."""
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(
        notebook,
        timeout=300,
        kernel_name="python3",
        record_timing=False,
        resources={"metadata": {"path": str(path.parent)}},
    )
    client.execute()
    text = json.dumps(notebook, indent=1, ensure_ascii=False, sort_keys=True)
    text = renumber_widget_ids(text, prefix=path.stem)
    path.write_text(text + "\n", encoding="utf-8")
    nbformat.validate(nbformat.read(path, as_version=4))


def renumber_widget_ids(text: str, prefix: str) -> str:
    """Replace each random 32-hex widget model id by a stable one, consistently."""
    stable: dict[str, str] = {}
    tag = prefix.encode().hex()[:16].ljust(16, "0")

    def replace(match: re.Match) -> str:
        old = match.group(0)
        if old not in stable:
            stable[old] = f"{tag}{len(stable):016x}"
        return stable[old]

    return WIDGET_ID.sub(replace, text)


def main(paths: list[str]) -> None:
    for name in paths:
        print(f"executing {name}", flush=True)
        execute(Path(name))


if __name__ == "__main__":
    main(sys.argv[1:])
