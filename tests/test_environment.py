"""The three install routes (pip, conda, Binder) must install the same pinned packages."""

from __future__ import annotations

import re
import subprocess
import sys
import tomllib
from pathlib import Path

import yaml

from quatlesson.course.student_repo import HELD_BACK

ROOT = Path(__file__).resolve().parent.parent


def normalise(name: str) -> str:
    """PyPI's rule: case, '-', '_' and '.' do not matter in a package name."""
    return re.sub(r"[-_.]+", "-", name).lower()


def pyproject_packages() -> set[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    names = list(project["dependencies"])
    for extra in project["optional-dependencies"].values():
        names += extra
    return {normalise(re.split(r"[<>=!~\[; ]", name)[0]) for name in names}


def constraint_pins() -> dict[str, str]:
    pins = {}
    for line in (ROOT / "constraints.txt").read_text().splitlines():
        if "==" in line:
            name, version = line.split("==")
            pins[normalise(name)] = version.strip()
    return pins


def environment_pins() -> dict[str, str]:
    """Package -> version from environment.yml, both its conda part and its pip part."""
    environment = yaml.safe_load((ROOT / "environment.yml").read_text())
    pins = {}
    for entry in environment["dependencies"]:
        if isinstance(entry, dict):
            for requirement in entry["pip"]:
                name, version = requirement.split("==")
                pins[normalise(name)] = version
        elif "=" in entry:
            name, version = entry.split("=")
            pins[normalise(name)] = version
    pins.pop("python", None)
    return pins


def test_environment_lists_the_same_packages_as_pyproject():
    assert set(environment_pins()) == pyproject_packages() | set(HELD_BACK)


def test_environment_pins_the_versions_of_constraints():
    pins = constraint_pins()
    for name, version in environment_pins().items():
        assert pins.get(name) == version, (
            f"{name}: environment.yml {version}, constraints.txt {pins.get(name)}"
        )


def test_every_package_of_pyproject_is_pinned():
    missing = pyproject_packages() - set(constraint_pins())
    assert not missing, f"add pins for {sorted(missing)} to constraints.txt"


def test_environment_python_matches_requires_python():
    environment = yaml.safe_load((ROOT / "environment.yml").read_text())
    python = [
        e for e in environment["dependencies"] if isinstance(e, str) and e.startswith("python=")
    ]
    assert python == ["python=3.11"]
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["requires-python"] == ">=3.11"


def test_reading_a_notebook_builds_no_iri_grammar():
    """nbformat imports jsonschema; from 4.24 on, that builds rfc3987-syntax's grammar, a
    second of work in every JupyterLab start and every process that reads a notebook."""
    code = "import sys, nbformat, jupyter_server.serverapp; print('rfc3987_syntax' in sys.modules)"
    imported = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert imported.stdout.strip() == "False", imported.stderr[-2000:]
