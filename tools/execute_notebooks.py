"""Re-run notebooks in place, top to bottom in a fresh kernel, storing their outputs.

Used by ``make notebooks``. The result is deterministic, so running it twice changes
nothing: cell timings are not recorded, consecutive pieces of printed output are joined
(how a kernel splits them depends on timing), and the random ids ipywidgets gives its
widget models are replaced by ids numbered in a fixed order: widgets in the order the
cells display them, then the widgets each one refers to.

It also drops every cell's ``metadata.slideshow`` entry whose ``slide_type`` is ``"-"``
("stays with the cell before it"): nbconvert and RISE read a missing entry the same way,
and jupyterlab-slideshow, the live slides of ``make teach``, hides a cell typed ``"-"``.

Nothing stored names the machine that ran it: the traceback of an error shown on purpose
(a ``raises-exception`` cell) is kept to its last line, ``Name: message`` (all that nbval
compares, and all the text points to), and any other file path in an output is cut to the
file's name. The slide builder applies the same two cuts to any other notebook it is given.

Usage: python tools/execute_notebooks.py notebooks/*.ipynb
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

from quatlesson.course.kernels import UnixSocketKernelManager

WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"
MODEL_REFERENCE = re.compile(r"IPY_MODEL_([0-9a-f]{32})")


def execute(path: Path) -> None:
    """Run the notebook at ``path`` in a fresh kernel and store it with its outputs."""
    notebook = nbformat.read(path, as_version=4)
    client = NotebookClient(
        notebook,
        timeout=300,
        kernel_name="python3",
        kernel_manager_class=UnixSocketKernelManager,
        record_timing=False,
        resources={"metadata": {"path": str(path.parent)}},
    )
    client.execute()
    forget_python_version(notebook)
    drop_default_slide_types(notebook)
    shorten_tracebacks(notebook)
    hide_install_paths(notebook)
    for cell in notebook.cells:
        if cell.cell_type == "code":
            cell.outputs = join_streams(cell.outputs)
    text = json.dumps(notebook, indent=1, ensure_ascii=False)
    text = renumber_widget_ids(text, widget_order(notebook), prefix=path.stem)
    # Sorting the keys after renumbering puts the widget state in the new ids' order.
    text = json.dumps(json.loads(text), indent=1, ensure_ascii=False, sort_keys=True)
    path.write_text(text + "\n", encoding="utf-8")
    nbformat.validate(nbformat.read(path, as_version=4))


def shorten_tracebacks(notebook: nbformat.NotebookNode) -> int:
    """Cut every error output to its last line, ``Name: message``; return how many.

    An error shown on purpose (a ``raises-exception`` cell) is there for its message; the
    frames above it fill the slide and name files of the machine that ran it.

    Example
    -------
    >>> cell = nbformat.v4.new_code_cell("1 / 0")
    >>> cell.outputs = [nbformat.v4.new_output("error", ename="ZeroDivisionError",
    ...     evalue="division by zero", traceback=["frame 1", "frame 2", "ZeroDivisionError: ..."])]
    >>> shorten_tracebacks(nbformat.v4.new_notebook(cells=[cell])), cell.outputs[0].traceback
    (1, ['ZeroDivisionError: division by zero'])
    """
    shortened = 0
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error":
                output["traceback"] = [f"{output['ename']}: {output['evalue']}"]
                shortened += 1
    return shortened


# A file path on the machine that ran the notebook (a warning names where it was raised).
INSTALL_PATH = re.compile(r"""(?:/work|/root|/home|/Users|/opt|/usr)/[^\s'"<>:]*/([^/\s'"<>:]+)""")
# A picture embedded in HTML (an <img>'s data: address): base64 may hold "/usr/..." by chance.
EMBEDDED = re.compile(r"(data:[\w/+.-]+;base64,[A-Za-z0-9+/=]+)")


def without_install_paths(text: str) -> tuple[str, int]:
    """``text`` with each file path cut to the file's name, and how many were cut; the
    base64 data of embedded pictures is left as it is.

    Example
    -------
    >>> without_install_paths('/usr/lib/a.py <img src="data:image/png;base64,/usr/b/c=">')
    ('a.py <img src="data:image/png;base64,/usr/b/c=">', 1)
    """
    parts = EMBEDDED.split(text)  # the embedded pictures are the odd parts
    hidden = 0
    for index in range(0, len(parts), 2):
        parts[index], found = INSTALL_PATH.subn(r"\1", parts[index])
        hidden += found
    return "".join(parts), hidden


def hide_install_paths(notebook: nbformat.NotebookNode) -> int:
    """Replace each file path in the text outputs by the file's name alone; return how many.

    Example
    -------
    >>> cell = nbformat.v4.new_code_cell("warn()")
    >>> cell.outputs = [nbformat.v4.new_output("stream", name="stderr",
    ...     text="/home/ann/.venv/lib/site-packages/numpy/linalg.py:9: Warning")]
    >>> hide_install_paths(nbformat.v4.new_notebook(cells=[cell])), cell.outputs[0].text
    (1, 'linalg.py:9: Warning')
    """
    hidden = 0
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            texts = output.get("data", output)
            for key in ("text", "text/plain", "text/html"):
                if isinstance(texts.get(key), str):
                    texts[key], found = without_install_paths(texts[key])
                    hidden += found
    return hidden


def forget_python_version(notebook: nbformat.NotebookNode) -> None:
    """Drop the running Python's version from the notebook's metadata.

    The kernel writes it (e.g. "3.11.7") into ``language_info``; stored, it would make a
    re-run on Python 3.12 or 3.13 differ from the course as committed, for no reader's gain.
    """
    notebook.metadata.get("language_info", {}).pop("version", None)


def drop_default_slide_types(notebook: dict) -> int:
    """Remove each cell's slide type ``"-"`` from its metadata; return how many were removed.

    ``"-"`` means "on the slide of the cell before", which is also what nbconvert's decks
    and RISE make of a cell with no slide type. jupyterlab-slideshow (the live slides of
    ``make teach``) shows a cell with no slide type on the slide before, but leaves a cell
    typed ``"-"`` out of the slides altogether. So the notebooks store no ``"-"``: every
    slide tool then reads them the same way. Other slide types, and any other key of a
    cell's ``slideshow`` entry, are kept.

    Example
    -------
    >>> notebook = {"cells": [{"metadata": {"slideshow": {"slide_type": "slide"}}},
    ...                       {"metadata": {"slideshow": {"slide_type": "-"}, "tags": []}}]}
    >>> drop_default_slide_types(notebook)
    1
    >>> [cell["metadata"] for cell in notebook["cells"]]
    [{'slideshow': {'slide_type': 'slide'}}, {'tags': []}]
    """
    removed = 0
    for cell in notebook["cells"]:
        slideshow = cell.get("metadata", {}).get("slideshow", {})
        if slideshow.get("slide_type") == "-":
            del slideshow["slide_type"]
            removed += 1
            if not slideshow:
                del cell["metadata"]["slideshow"]
    return removed


def join_streams(outputs: list) -> list:
    """Join consecutive stdout (or stderr) outputs into one, as a reader sees them."""
    joined: list = []
    for output in outputs:
        previous = joined[-1] if joined else None
        if (
            output.get("output_type") == "stream"
            and previous is not None
            and previous.get("output_type") == "stream"
            and previous.get("name") == output.get("name")
        ):
            previous["text"] += output["text"]
        else:
            joined.append(output)
    return joined


def widget_order(notebook: nbformat.NotebookNode) -> list[str]:
    """Every widget model id, in a fixed order: displayed ones, then what they refer to."""
    state = notebook.metadata.get("widgets", {}).get(WIDGET_STATE, {}).get("state", {})
    displayed = [
        output["data"][WIDGET_MIME]["model_id"]
        for cell in notebook.cells
        if cell.cell_type == "code"
        for output in cell.outputs
        if WIDGET_MIME in output.get("data", {})
    ]
    # Models no cell displays still need a fixed place: order them by their content.
    undisplayed = sorted(
        (model_id for model_id in state if model_id not in displayed),
        key=lambda model_id: MODEL_REFERENCE.sub("", json.dumps(state[model_id], sort_keys=True)),
    )
    order: list[str] = []
    queue = displayed + undisplayed
    while queue:
        model_id = queue.pop(0)
        if model_id in order:
            continue
        order.append(model_id)
        model = json.dumps(state.get(model_id, {}), sort_keys=True)
        queue[:0] = MODEL_REFERENCE.findall(model)
    return order


def renumber_widget_ids(text: str, order: list[str], prefix: str) -> str:
    """Replace each widget model id in ``text`` by a stable one, given by its place in ``order``."""
    tag = prefix.encode().hex()[:16].ljust(16, "0")
    stable = {model_id: f"{tag}{number:016x}" for number, model_id in enumerate(order)}
    for old, new in stable.items():
        text = text.replace(old, new)
    return text


def main(paths: list[str]) -> None:
    """Execute each notebook named in ``paths``; say how to call it when none is named,
    and which name is no notebook, before running any."""
    if not paths or paths[0] in {"-h", "--help"}:
        print(__doc__.strip().splitlines()[-1])
        raise SystemExit(0 if paths else 2)
    missing = [name for name in paths if not (name.endswith(".ipynb") and Path(name).is_file())]
    if missing:
        raise SystemExit(f"not a notebook file: {', '.join(missing)} (give .ipynb files)")
    for name in paths:
        print(f"executing {name}", flush=True)
        execute(Path(name))


if __name__ == "__main__":
    main(sys.argv[1:])
