"""How the test suite shares the machine's cores (``make test`` runs pytest-xdist).

``make test`` starts one pytest worker per core with ``--dist loadgroup``. A test may go
to any worker, except that the tests of one group always run together, in order, on one:

- the cells of one notebook, as nbval checks them (they run in one kernel, top to bottom);
- the browser tests (tests/browser/), in groups by what they share (see
  :func:`browser_group`): each worker that runs browser tests starts one Chromium, and one
  JupyterLab if its tests need one, for all the groups it runs.

A test module can keep its own tests together with ``pytest.mark.xdist_group("name")``.

Every kernel the tests start in this process (nbval's, nbclient's) talks over Unix
sockets (:mod:`quatlesson.course.kernels`): with kernels starting side by side on four
workers, one could lose its TCP port to another process and never start.
"""

from __future__ import annotations

import nbval.kernel
import pytest

from quatlesson.course.kernels import UnixSocketKernelManager


def pytest_configure(config: pytest.Config) -> None:
    """nbval starts its kernels with ``nbval.kernel.KernelManager``: make it ours."""
    nbval.kernel.KernelManager = UnixSocketKernelManager


def notebook_of(item: pytest.Item) -> str:
    """The course notebook a parametrized test is about (its ``name``), or ""."""
    params = getattr(item, "callspec", None)
    name = params.params.get("name", "") if params else ""
    return name if isinstance(name, str) and name.endswith(".ipynb") else ""


def browser_group(item: pytest.Item) -> str:
    """The group of a browser test: its notebook's, or by the fixtures it uses.

    The tests of one course notebook that share its run in JupyterLab (the notebook's
    checks and its live slides) form a group; its other tests (its learner's edition, run
    on its own) form another. The tests about no notebook go by
    the fixtures they use (``item.fixturenames`` holds every fixture a test needs, also
    through other fixtures).
    """
    notebook = notebook_of(item)
    fixtures = set(item.fixturenames)
    if notebook:
        stem = notebook.removesuffix(".ipynb")
        # Those that share the notebook's run (ran_notebook) go to one worker; the others
        # (the learner's edition's) may run beside them, on another.
        return f"browser-{stem}" if "ran_notebook" in fixtures else f"browser-{stem}-own-run"
    if "made_lab" in fixtures:
        return "browser-make"  # `make lab` and `make teach` start servers of their own
    if "jupyter_lab" in fixtures:
        return "browser-lab"  # RISE and Presentation Mode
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


def order_by_notebook(items: list[pytest.Item]) -> None:
    """Put the browser tests of one notebook next to each other, in place.

    Those that share a notebook's run (``ran_notebook``) then come one after the other
    and find it still open; the tests about no notebook keep their order, before them. Of
    one notebook's tests, those of test_notebooks_in_lab.py come first: they check what
    Run All showed before anything was moved.
    """

    def place(item: pytest.Item) -> tuple[str, int]:
        shares_the_run = "ran_notebook" in item.fixturenames
        first = item.path.name == "test_notebooks_in_lab.py"
        return notebook_of(item), 0 if first else 1 if shares_the_run else 2

    places = [index for index, item in enumerate(items) if item.get_closest_marker("browser")]
    browser_items = [items[index] for index in places]
    browser_items.sort(key=place)  # a stable sort: otherwise the modules' order is kept
    for index, item in zip(places, browser_items):
        items[index] = item


def time_rank(item: pytest.Item) -> tuple[int, int]:
    """Where a test goes in the queue: the static decks (every deck of both editions: the
    longest group), the browser tests of each notebook, the bigger notebooks first (they
    take longest: up to a minute and a half), then the other browser tests, then the
    rest. Workers take the groups in this order (make test runs pytest-xdist with
    --no-loadscope-reorder), so the longest start at once and the short ones fill in at
    the end."""
    group = xdist_group_of(item) or ""
    if group == "browser-static":
        return 0, -(10**9)
    notebook = notebook_of(item)
    if group.startswith("browser-") and notebook:
        path = item.config.rootpath / "notebooks" / notebook
        return 0, -(path.stat().st_size if path.exists() else 0)
    return (1, 0) if group.startswith("browser-") else (2, 0)


@pytest.hookimpl(wrapper=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]):
    """Mark the notebooks' cells and the browser tests with their xdist group, let the
    other hooks run (tests/browser/conftest.py skips the browser tests without Chromium),
    put each notebook's browser tests together (:func:`order_by_notebook`), then queue
    the tests longest first (see :func:`time_rank`; a stable sort keeps the order of the
    rest)."""
    ranks = {}
    for item in items:
        ranks[item.nodeid] = time_rank(item)
        group = xdist_group_of(item)
        if group is not None:
            item.add_marker(pytest.mark.xdist_group(group))
    yield
    order_by_notebook(items)
    items.sort(key=lambda item: ranks.get(item.nodeid, (2, 0)))
