"""`make notebooks` is deterministic: re-running a notebook gives back the stored file.

Each notebook is copied to a temporary folder and re-run there with the same tool
(tools/execute_notebooks.py); the result must equal the stored notebook byte for byte,
figures and widget state included. Two things may differ: a timing cell (tagged
``nbval-ignore-output`` and printing only text), whose measured time varies by design,
and the traceback of an error shown on purpose, which names the files where the package
is installed on this machine.
"""

from __future__ import annotations

import importlib.util
import json
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def load_tool():
    spec = importlib.util.spec_from_file_location(
        "execute_notebooks", ROOT / "tools" / "execute_notebooks.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def is_timing_cell(cell: dict) -> bool:
    tags = cell.get("metadata", {}).get("tags", [])
    outputs = cell.get("outputs", [])
    return (
        "nbval-ignore-output" in tags
        and bool(outputs)
        and all(output["output_type"] == "stream" for output in outputs)
    )


def comparable(text: str) -> dict:
    """The notebook without what may differ: measured times and tracebacks' file paths."""
    notebook = json.loads(text)
    for cell in notebook["cells"]:
        if is_timing_cell(cell):
            cell["outputs"] = "(a measured time)"
        for output in cell.get("outputs", []):
            if isinstance(output, dict) and output.get("output_type") == "error":
                output["traceback"] = "(depends on where the package is installed)"
    return notebook


def test_there_are_notebooks():
    assert (ROOT / "notebooks" / "00_start_here.ipynb") in NOTEBOOKS


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: path.name)
def test_re_running_a_notebook_gives_back_the_stored_file(path, tmp_path):
    copy = tmp_path / path.name
    shutil.copy(path, copy)
    load_tool().execute(copy)
    stored, fresh = path.read_text(encoding="utf-8"), copy.read_text(encoding="utf-8")
    assert comparable(fresh) == comparable(stored), (
        f"{path.name} changes when it is re-run: run `make notebooks` and commit the result "
        "(or find what is not deterministic: an unseeded random number, a time, a set's order)"
    )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_a_stored_notebook_does_not_depend_on_the_python_version(path):
    """Re-run on 3.12 or 3.13, a notebook must come back as stored: no version in it."""
    language = json.loads(path.read_text(encoding="utf-8"))["metadata"].get("language_info", {})
    assert "version" not in language, f"{path.name} stores Python {language.get('version')}"


def test_the_executor_forgets_the_running_python_version():
    import nbformat

    notebook = nbformat.v4.new_notebook()
    notebook.metadata["language_info"] = {"name": "python", "version": "3.13.0"}
    load_tool().forget_python_version(notebook)
    assert notebook.metadata["language_info"] == {"name": "python"}


def test_the_executor_stores_no_slide_type_dash(tmp_path):
    """jupyterlab-slideshow hides a cell typed "-": make notebooks stores none (see the tool)."""
    import nbformat

    cells = [nbformat.v4.new_markdown_cell("# Title"), nbformat.v4.new_code_cell("1 + 1")]
    cells.append(nbformat.v4.new_markdown_cell("Later"))
    for cell, slide_type in zip(cells, ["slide", "-", "fragment"]):
        cell.metadata["slideshow"] = {"slide_type": slide_type}
    cells[1].metadata["tags"] = ["keep-me"]
    path = tmp_path / "demo.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=cells), path)
    load_tool().execute(path)
    stored = json.loads(path.read_text(encoding="utf-8"))["cells"]
    assert [cell["metadata"] for cell in stored] == [
        {"slideshow": {"slide_type": "slide"}},
        {"tags": ["keep-me"]},
        {"slideshow": {"slide_type": "fragment"}},
    ]
    assert stored[1]["outputs"][0]["data"]["text/plain"] == "2"


def test_only_the_slide_type_dash_is_dropped():
    dash, skip = {"slide_type": "-", "other": 1}, {"slide_type": "skip"}
    notebook = {"cells": [{"metadata": {"slideshow": dash}}, {"metadata": {"slideshow": skip}}]}
    notebook["cells"].append({"metadata": {}})
    assert load_tool().drop_default_slide_types(notebook) == 1
    assert [cell["metadata"] for cell in notebook["cells"]] == [
        {"slideshow": {"other": 1}},
        {"slideshow": {"slide_type": "skip"}},
        {},
    ]
