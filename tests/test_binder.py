"""Binder and JupyterHub (repo2docker): environment.yml, then postBuild installs the package.

repo2docker builds the image from ``environment.yml`` (conda packages and a ``pip:`` list)
and then runs the executable ``postBuild``. That environment.yml pins what pyproject.toml
and constraints.txt pin is tested in tests/test_environment.py; here: postBuild, and that
the package builds into a wheel holding every module (also what `pip install .` installs).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def test_post_build_is_an_executable_script_installing_the_package():
    post_build = ROOT / "postBuild"
    assert os.access(post_build, os.X_OK), "repo2docker runs postBuild only when executable"
    lines = post_build.read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith("#!")
    commands = [line.strip() for line in lines if line.strip() and not line.startswith("#")]
    assert "set -euo pipefail" in commands
    # environment.yml installed every dependency at its pin: pip must not change them.
    # Not editable: a hub mounts the home folder over the repository, hiding its sources.
    assert "python -m pip install --no-deps ." in commands
    assert not any("--editable" in command or " -e " in command for command in commands)


def test_environment_yml_has_the_shape_repo2docker_reads():
    environment = yaml.safe_load((ROOT / "environment.yml").read_text(encoding="utf-8"))
    assert set(environment) >= {"name", "channels", "dependencies"}
    conda = [entry for entry in environment["dependencies"] if isinstance(entry, str)]
    [pip] = [entry["pip"] for entry in environment["dependencies"] if isinstance(entry, dict)]
    assert "pip" in conda, "a pip: section needs pip itself among the conda packages"
    assert all("==" in requirement for requirement in pip)
    assert not any(name.split("=")[0] == "quatlesson" for name in conda + pip), (
        "the course's own package is installed by postBuild, from the repository"
    )


def test_the_package_builds_into_a_wheel_with_every_module(tmp_path):
    source = tmp_path / "source"
    shutil.copytree(ROOT / "quatlesson", source / "quatlesson",
                    ignore=shutil.ignore_patterns("__pycache__"))  # fmt: skip
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, source / name)
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet",
         "--disable-pip-version-check", "--wheel-dir", str(tmp_path / "wheel"), str(source)],
        check=True,
        capture_output=True,
    )  # fmt: skip
    [wheel] = (tmp_path / "wheel").glob("quatlesson-*.whl")
    with zipfile.ZipFile(wheel) as packed:
        shipped = {name for name in packed.namelist() if name.endswith(".py")}
    modules = {p.relative_to(ROOT).as_posix() for p in (ROOT / "quatlesson").rglob("*.py")}
    assert shipped == modules
