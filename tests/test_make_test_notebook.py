"""`make test-notebook NOTEBOOK=<name>`: only the tests about one notebook, for a teacher.

After editing one notebook a teacher wants to know quickly that it still works; `make test`
runs everything. The target runs `make test`'s pytest with ``-k <name>``: every test whose
id names the notebook (its nbval cells, its runs in each edition, its browser tests, its
decks), nothing else. A missing or unknown name is explained, with the notebooks there are.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from test_make_lab import make_environment

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = "03_rotating_a_point"


def make(*arguments: str) -> subprocess.CompletedProcess:
    """`make` in the repository, its set-up steps skipped (STAMP= LAB_DEFAULTS=)."""
    return subprocess.run(
        ["make", "--no-print-directory", *arguments, "STAMP=", "LAB_DEFAULTS="],
        cwd=ROOT,
        env=make_environment(),  # not make test's own variables (MAKEFLAGS)
        capture_output=True,
        text=True,
    )


def pytest_command(target: str, *arguments: str) -> str:
    """The pytest command line `make -n <target>` would run."""
    printed = make("-n", target, *arguments).stdout.splitlines()
    return next(line for line in printed if "-m pytest" in line)


@pytest.mark.parametrize("given", [NOTEBOOK, f"{NOTEBOOK}.ipynb", f"notebooks/{NOTEBOOK}.ipynb"])
def test_it_runs_make_tests_pytest_for_that_notebook_only(given):
    command = pytest_command("test-notebook", f"NOTEBOOK={given}")
    assert command == pytest_command("test") + f' -k "{NOTEBOOK}"'


def test_without_a_notebook_it_says_how_to_name_one():
    result = make("test-notebook")
    assert result.returncode == 2
    assert "make test-notebook NOTEBOOK=03_rotating_a_point" in result.stdout


def test_an_unknown_notebook_is_refused_with_the_list_of_notebooks():
    result = make("test-notebook", "NOTEBOOK=3_rotating")
    assert result.returncode == 2
    assert "No notebook notebooks/3_rotating.ipynb" in result.stdout
    assert f"notebooks/{NOTEBOOK}.ipynb" in result.stdout


def collected(*arguments: str) -> list[str]:
    """The test ids pytest collects from tests/ and notebooks/ with ``arguments``."""
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider"]
        + ["-p", "no:xdist", "--nbval", "--nbval-current-env", *arguments],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout[-2000:]
    return [line for line in result.stdout.splitlines() if "::" in line]


def code_cells(notebook: Path) -> int:
    """How many code cells a notebook has: nbval makes a test of each."""
    cells = json.loads(notebook.read_text(encoding="utf-8"))["cells"]
    return sum(cell["cell_type"] == "code" for cell in cells)


def test_the_selection_is_every_test_about_the_notebook_and_no_other():
    chosen = collected("tests", "notebooks", "-k", NOTEBOOK)
    assert chosen and all(NOTEBOOK in test for test in chosen)
    cells = [test for test in chosen if test.startswith(f"notebooks/{NOTEBOOK}.ipynb::")]
    assert len(cells) == code_cells(ROOT / "notebooks" / f"{NOTEBOOK}.ipynb")
    kinds = {test.split("::")[0] for test in chosen}
    for about_it in ("test_editions.py", "test_execute_notebooks.py", "test_student_version.py"):
        assert f"tests/{about_it}" in kinds
