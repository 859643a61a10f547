"""`make notebooks` is deterministic: re-running a notebook gives back the stored file.

Each notebook is copied to a temporary folder and re-run there with the same tool
(tools/execute_notebooks.py); the result must equal the stored notebook byte for byte,
figures and widget state included. One thing may differ: a timing cell (tagged
``nbval-ignore-output`` and printing only text), whose measured time varies by design.
Tracebacks are stored cut to their last line, so they are compared too, and no stored
output may name a file path of the machine that ran it.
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
    """The notebook without what may differ: measured times."""
    notebook = json.loads(text)
    for cell in notebook["cells"]:
        if is_timing_cell(cell):
            cell["outputs"] = "(a measured time)"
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


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_stored_output_names_a_path_of_the_machine_that_ran_it(path):
    """A student, or a deck posted from the notebook, must not see the author's folders."""
    tool = load_tool()
    for number, cell in enumerate(json.loads(path.read_text(encoding="utf-8"))["cells"]):
        text = json.dumps(cell.get("outputs", []), ensure_ascii=False)
        found = tool.INSTALL_PATH.search(text)
        assert found is None, f"{path.name}, cell {number}: {found.group(0)}"


def test_the_executor_cuts_tracebacks_and_paths():
    import nbformat

    cell = nbformat.v4.new_code_cell("q.rotate(p)")
    frames = ["\x1b[36mFile /work/main/quatlesson/quaternion.py:667\x1b[39m", "ValueError: no"]
    cell.outputs = [
        nbformat.v4.new_output("error", ename="ValueError", evalue="no", traceback=frames),
        nbformat.v4.new_output("stream", name="stderr", text="/home/ann/x/y.py:3: Warning"),
    ]
    notebook = nbformat.v4.new_notebook(cells=[cell])
    tool = load_tool()
    tool.shorten_tracebacks(notebook)
    tool.hide_install_paths(notebook)
    assert cell.outputs[0].traceback == ["ValueError: no"]
    assert cell.outputs[1].text == "y.py:3: Warning"


@pytest.mark.parametrize("arguments", [["--help"], []])
def test_the_executor_says_how_to_call_it(arguments, capsys):
    with pytest.raises(SystemExit) as stopped:
        load_tool().main(arguments)
    assert "Usage: python tools/execute_notebooks.py notebooks/*.ipynb" in capsys.readouterr().out
    assert stopped.value.code == (0 if arguments else 2)


def test_the_executor_names_what_is_no_notebook_before_running_any(tmp_path):
    with pytest.raises(SystemExit, match=r"not a notebook file: .*missing\.ipynb"):
        load_tool().main([str(NOTEBOOKS[0]), str(tmp_path / "missing.ipynb")])
