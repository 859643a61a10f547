"""How the test suite shares the machine's cores (``make test`` runs pytest-xdist).

``make test`` starts one pytest worker per core with ``--dist loadgroup``. A test may go
to any worker, except that the tests of one group always run together, in order, on one:

- the cells of one notebook, as nbval checks them (they run in one kernel, top to bottom);
- the browser tests (tests/browser/), in four groups by what they share (see
  :func:`xdist_group_of`): each group's worker starts one Chromium, and one JupyterLab if
  its tests need one.

A test module can keep its own tests together with ``pytest.mark.xdist_group("name")``.
"""

from __future__ import annotations

import pytest


def browser_group(item: pytest.Item) -> str:
    """The group of a browser test, by the fixtures it uses (``item.fixturenames`` holds
    every fixture a test needs, also through other fixtures)."""
    fixtures = set(item.fixturenames)
    if "made_lab" in fixtures:
        return "browser-make"  # `make lab` and `make teach` start servers of their own
    if "ran_notebook" in fixtures:
        return "browser-teacher"  # the runs of the teacher's notebooks, shared by two tests
    if "jupyter_lab" in fixtures:
        return "browser-lab"  # the learner's edition, RISE and Presentation Mode
    return "browser-static"  # static decks: a browser and files, no server


def xdist_group_of(item: pytest.Item) -> str | None:
    """The group a test must run in, or None when any worker may take it."""
    if any(item.iter_markers("xdist_group")):
        return None  # the test's module chose its group
    if item.get_closest_marker("browser"):
        return browser_group(item)
    if item.path.suffix == ".ipynb":
        return item.path.name
    return None


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Mark the notebooks' cells and the browser tests with their xdist group."""
    for item in items:
        group = xdist_group_of(item)
        if group is not None:
            item.add_marker(pytest.mark.xdist_group(group))
