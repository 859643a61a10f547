"""Every link to a notebook, in notebooks/, docs/ and README.md, points to a notebook that
exists: renumbering the course (06 split into 06 and 07, the problem set moved to 09) must
not leave a link behind.

A link is markdown's ``[text](NN_name.ipynb)``, optionally with a folder before the name
(``notebooks/NN_name.ipynb``) or an anchor after it (``NN_name.ipynb#part``).
"""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).parent.parent
NOTEBOOKS = ROOT / "notebooks"
NOTEBOOK_LINK = re.compile(r"\]\(([^)\s]*?([^)/\s]+\.ipynb))(?:#[^)\s]*)?\)")


def notebook_links(text: str) -> list[str]:
    """The notebook file names that markdown links in ``text`` point to.

    >>> notebook_links("see [03](03_rotating_a_point.ipynb#the-f) and [x](a/b.ipynb)")
    ['03_rotating_a_point.ipynb', 'b.ipynb']
    """
    return [match.group(2) for match in NOTEBOOK_LINK.finditer(text)]


def markdown_of(path: Path) -> str:
    """The markdown a reader sees in ``path``: a notebook's markdown cells, or a .md file."""
    if path.suffix == ".ipynb":
        notebook = nbformat.read(path, as_version=4)
        return "\n".join(c.source for c in notebook.cells if c.cell_type == "markdown")
    return path.read_text(encoding="utf-8")


SOURCES = [
    *sorted(NOTEBOOKS.glob("*.ipynb")),
    *sorted((ROOT / "docs").glob("*.md")),
    ROOT / "README.md",
]


def test_the_link_reader_sees_a_broken_link():
    broken = "[06](06_animation_and_alternatives.ipynb)"
    assert notebook_links(broken) == ["06_animation_and_alternatives.ipynb"]
    assert not (NOTEBOOKS / "06_animation_and_alternatives.ipynb").exists()


def test_the_course_links_its_notebooks():
    links = {name for path in SOURCES for name in notebook_links(markdown_of(path))}
    assert {"00_start_here.ipynb", "09_problem_set.ipynb"} <= links


@pytest.mark.parametrize("path", SOURCES, ids=lambda path: path.relative_to(ROOT).as_posix())
def test_every_notebook_link_points_to_a_notebook_that_exists(path):
    missing = [
        name for name in notebook_links(markdown_of(path)) if not (NOTEBOOKS / name).exists()
    ]
    assert not missing, (
        f"{path.relative_to(ROOT)} links to notebooks that do not exist: {missing}; "
        f"the notebooks are {sorted(p.name for p in NOTEBOOKS.glob('*.ipynb'))}"
    )
