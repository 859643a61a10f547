"""The code students read is kept tidy: ruff's lint rules and format, as pyproject sets them.

Fix a failure with `.venv/bin/ruff check --fix .` and `.venv/bin/ruff format .`.
"""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def ruff(command: str, *arguments: str) -> subprocess.CompletedProcess:
    # --no-cache: a test writes nothing in the repository (two may run at once, see conftest.py)
    return subprocess.run(
        [sys.executable, "-m", "ruff", command, "--no-cache", *arguments],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )


def test_the_package_tests_tools_and_notebooks_pass_ruff_check():
    result = ruff("check", "--output-format", "concise", ".")
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_package_tests_tools_and_notebooks_are_ruff_formatted():
    result = ruff("format", "--check", ".")
    assert result.returncode == 0, result.stdout + result.stderr
