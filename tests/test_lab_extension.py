"""The course's JupyterLab extension, jupyter/labextensions/quatlesson-access, in place.

It is written by hand and shipped prebuilt: a package.json naming one script, which
JupyterLab's page loads as a federated extension. What it does in the page (names for the
slider handles, the Play buttons and the live pictures) is tested in the browser, by
``check_accessibility`` in tests/browser/test_notebooks_in_lab.py. Here, fast: its files
make an extension JupyterLab accepts; `make` (before lab, teach, present, test) and
Binder's postBuild copy it where JupyterLab finds it; and this Python's JupyterLab, the
one the browser tests and `make lab` start, gives it to the page, enabled.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from jupyter_core.paths import jupyter_path
from jupyterlab_server.config import get_federated_extensions, get_page_config
from test_make_lab import make_environment

ROOT = Path(__file__).resolve().parents[1]
NAME = "quatlesson-access"
SOURCE = ROOT / "jupyter" / "labextensions" / NAME
# Where JupyterLab looks for it under a Python's prefix (make's venv, Binder's image).
LABEXTENSIONS = Path("share", "jupyter", "labextensions")
# The commands that start JupyterLab, or the tests that do.
LAB_COMMANDS = ("lab", "teach", "present", "test", "test-notebook")


def files_of(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder``, by its path relative to it, with its bytes."""
    return {
        path.relative_to(folder).as_posix(): path.read_bytes()
        for path in sorted(folder.rglob("*"))
        if path.is_file()
    }


def package() -> dict:
    return json.loads((SOURCE / "package.json").read_text(encoding="utf-8"))


def make(venv: Path, *arguments: str) -> subprocess.CompletedProcess:
    """`make ARGUMENTS` in the repository with ``venv`` as its VENV, never setting it up."""
    return subprocess.run(
        ["make", "--no-print-directory", f"VENV={venv}", "-o", f"{venv}/.installed", *arguments],
        cwd=ROOT,
        env=make_environment(),
        capture_output=True,
        text=True,
        check=True,
    )


def test_its_package_json_makes_an_extension_jupyterlab_accepts():
    described = package()
    assert described["name"] == NAME
    assert re.fullmatch(r"\d+\.\d+\.\d+", described["version"])
    build = described["jupyterlab"]["_build"]
    assert build["extension"] == "./extension"
    assert set(files_of(SOURCE)) == {"package.json", build["load"]}
    found = get_federated_extensions([str(SOURCE.parent)])
    assert found[NAME]["jupyterlab"]["_build"] == build


def test_its_script_defines_the_container_the_page_asks_for():
    script = (SOURCE / package()["jupyterlab"]["_build"]["load"]).read_text(encoding="utf-8")
    assert f'const EXTENSION = "{NAME}";' in script
    assert "window._JUPYTERLAB[EXTENSION] = {" in script
    # Without __esModule JupyterLab reads the module itself as the one plugin.
    assert "__esModule: true, default: [plugin]" in script


def test_its_script_is_named_by_its_content():
    """A browser may keep a script it has loaded under an unchanged name: a new name each
    time its content changes (as webpack names the extensions it builds)."""
    load = package()["jupyterlab"]["_build"]["load"]
    digest = hashlib.sha256((SOURCE / load).read_bytes()).hexdigest()[:20]
    named = f"static/remoteEntry.{digest}.js"
    assert load == named, (
        f"the script changed: in {SOURCE.relative_to(ROOT)}, rename it (git mv {load} "
        f"{named}) and write its new name in package.json's jupyterlab._build.load"
    )


def test_make_copies_it_where_the_venvs_jupyterlab_finds_it(tmp_path):
    venv = tmp_path / "venv"
    installed = venv / LABEXTENSIONS / NAME
    make(venv, str(installed))
    assert files_of(installed) == files_of(SOURCE)
    assert list(get_federated_extensions([str(venv / LABEXTENSIONS)])) == [NAME]
    assert "is up to date" in make(venv, str(installed)).stdout


@pytest.mark.parametrize("command", LAB_COMMANDS)
def test_every_command_starting_jupyterlab_installs_it_first(command, tmp_path):
    venv = tmp_path / "venv"
    planned = make(venv, "-n", command).stdout
    assert f"cp -R jupyter/labextensions/{NAME}" in planned
    assert f"mv {venv / LABEXTENSIONS}/.{NAME}.copy {venv / LABEXTENSIONS / NAME}" in planned


def run_post_build(folder: Path, prefix: Path) -> subprocess.CompletedProcess:
    """Binder's postBuild, run in ``folder`` for the Python at ``prefix`` (pip left out)."""
    shutil.copy(ROOT / "postBuild", folder / "postBuild")
    stubs = folder / "stubs"
    stubs.mkdir()
    (stubs / "python").write_text("#!/bin/sh\nexit 0\n", encoding="utf-8")  # pip install .
    (stubs / "python").chmod(0o755)
    environment = os.environ | {
        "PATH": f"{stubs}{os.pathsep}{os.environ['PATH']}",
        "NB_PYTHON_PREFIX": str(prefix),  # repo2docker's notebook environment
    }
    return subprocess.run(
        ["bash", "postBuild"], cwd=folder, env=environment, capture_output=True, text=True
    )


def test_binders_post_build_copies_it_where_jupyterlab_finds_it(tmp_path):
    folder = tmp_path / "repository"
    shutil.copytree(SOURCE, folder / SOURCE.relative_to(ROOT))
    done = run_post_build(folder, tmp_path / "prefix")
    assert done.returncode == 0, done.stderr
    assert files_of(tmp_path / "prefix" / LABEXTENSIONS / NAME) == files_of(SOURCE)


def test_a_copy_of_the_course_without_it_builds_and_says_so(tmp_path):
    folder = tmp_path / "hand-out"
    folder.mkdir()
    done = run_post_build(folder, tmp_path / "prefix")
    assert done.returncode == 0, done.stderr
    assert f"no jupyter/labextensions/{NAME} here" in done.stderr
    assert not (tmp_path / "prefix" / LABEXTENSIONS / NAME).exists()


@pytest.mark.parametrize("config", [None, "jupyter/learner"], ids=["teach", "lab"])
def test_this_pythons_jupyterlab_gives_it_to_the_page_enabled(config, monkeypatch):
    """The JupyterLab of the browser tests and of make lab (with the learner's settings)."""
    if config:
        monkeypatch.setenv("JUPYTER_CONFIG_PATH", str(ROOT / config))
    installed = Path(sys.prefix) / LABEXTENSIONS / NAME
    found = get_federated_extensions(jupyter_path("labextensions")).get(NAME, {})
    same = Path(found.get("ext_path", "")) == installed and files_of(installed) == files_of(SOURCE)
    assert same, f"{installed} is not the repository's extension: make {installed} (make test does)"
    page = get_page_config(jupyter_path("labextensions"))
    [entry] = [entry for entry in page["federated_extensions"] if entry["name"] == NAME]
    assert entry["load"] == package()["jupyterlab"]["_build"]["load"]
    assert not {NAME, f"{NAME}:names"} & set(page["disabledExtensions"])
