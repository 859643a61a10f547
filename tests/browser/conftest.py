"""Fixtures for tests that drive the course in a real JupyterLab, in headless Chromium.

Mark such tests with ``pytest.mark.browser`` (declared in pyproject.toml). When Debian's
``/usr/bin/chromium`` is missing they are skipped, and the end of the pytest run says so in
one line with the command that enables them. Playwright drives that Chromium; its own
browser downloads (``playwright install``) are never used.

Fixtures (all general; ``tests/browser/test_rise.py`` reuses them):

``lab_root`` (session)
    A temporary copy of ``notebooks/`` (or of ``$QUATLESSON_NOTEBOOKS``) without the slide
    type ``"-"`` (as ``make notebooks`` stores them: jupyterlab-slideshow leaves such a cell
    out), and the learner's edition built from it in ``lab_root / "learn"``, as `make lab`
    builds it: the folder the server serves. Running notebooks there never changes the
    repository's stored notebooks. ``quatlesson`` imports from the venv's install, so the
    kernels find it from any folder.
``jupyter_lab`` (session)
    One JupyterLab server for the whole run, serving ``lab_root``:
    a :class:`helpers.JupyterLab` with ``url``, ``token``, ``root_dir``, ``lab_url(path)``,
    ``rise_url(path)``, ``url_for(url_path)``, ``api(method, path)``, ``shutdown_kernels()``,
    ``log_tail()``. The app is exposed to pages as ``window.jupyterapp``.
``browser`` (session)
    One headless Chromium (a Playwright ``Browser``).
``browser_context`` (session)
    One Playwright ``BrowserContext`` (1280x900 pages, 30 s default timeout), so the
    browser's cache keeps JupyterLab's scripts between tests.
``page`` (function)
    A fresh Playwright ``Page`` in that context, closed after the test.
``lab_session`` (session)
    One page with JupyterLab loaded once (a :class:`helpers.LabSession`): notebooks open
    in it as tabs, one at a time.
``open_notebook`` (function)
    ``open_notebook("01_complex_numbers.ipynb")`` opens that notebook of ``lab_root`` in
    the lab session's page and returns a :class:`helpers.NotebookInLab` whose kernel is
    idle. After the test it is closed and the server's kernels are shut down.
``ran_notebook`` (function)
    ``ran_notebook("01_complex_numbers.ipynb")``: that notebook opened with a fresh kernel
    and run with Run > Run All Cells. It stays open after the test: the next test asking
    for the same notebook gets the same run (the browser tests are ordered by notebook).
``artifacts_dir`` (session)
    Where screenshots go: ``$QUATLESSON_ARTIFACTS`` or ``/tmp/quatlesson-browser-artifacts``,
    outside the repository.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest

from quatlesson.course.editions import build_learner_edition

from .helpers import (
    CHROMIUM,
    INSTALL_HINT,
    LEARNER_FOLDER,
    NOTEBOOKS,
    REPOSITORY,
    WATCH_MS,
    LabSession,
    copy_notebooks,
    launch_chromium,
    start_jupyter_lab,
    watch_make_command_lab,
)

sys.path.insert(0, str(REPOSITORY / "tools"))
from execute_notebooks import drop_default_slide_types  # noqa: E402

SKIP_REASON = (
    f"browser tests skipped: {CHROMIUM} not found; to run them install Chromium: `{INSTALL_HINT}`"
)
# Where screenshots go (see ``artifacts_dir``).
ARTIFACTS = Path(os.environ.get("QUATLESSON_ARTIFACTS", "/tmp/quatlesson-browser-artifacts"))


def browser_missing() -> str | None:
    """Why the browser tests cannot run here, or None when they can."""
    if not CHROMIUM.exists():
        return SKIP_REASON
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return (
            "browser tests skipped: the `playwright` package is not installed"
            " (pip install -e '.[test]')"
        )
    return None


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Skip every ``browser``-marked test when Chromium (or Playwright) is missing."""
    reason = browser_missing()
    if reason:
        for item in items:
            if item.get_closest_marker("browser"):
                item.add_marker(pytest.mark.skip(reason=reason))


def pytest_terminal_summary(terminalreporter, exitstatus, config: pytest.Config) -> None:
    """Say in one clear line that the browser tests were skipped, and how to enable them.

    Read from the test reports, which the main process has also when pytest-xdist's
    workers ran the tests (they, not it, collect them).
    """
    reports = [
        report
        for outcome in ("passed", "failed", "skipped", "error", "xfailed")
        for report in terminalreporter.stats.get(outcome, [])
        if getattr(report, "nodeid", "").startswith("tests/browser/")
    ]
    reason = browser_missing()
    skipped = [r for r in reports if r.skipped and reason and reason in str(r.longrepr)]
    if skipped:
        terminalreporter.write_line(f"{len(skipped)} {reason}", yellow=True, bold=True)
    if len(skipped) < len(reports):
        terminalreporter.write_line(
            f"browser test screenshots (of failing tests; QUATLESSON_SCREENSHOTS=all for every"
            f" notebook): {ARTIFACTS}/"
        )


@pytest.fixture(scope="session")
def lab_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A scratch copy of notebooks/ and the learner's edition, served by ``jupyter_lab``."""
    root = copy_notebooks(NOTEBOOKS, tmp_path_factory.mktemp("lab") / "notebooks")
    for path in root.glob("*.ipynb"):
        notebook = json.loads(path.read_text(encoding="utf-8"))
        if drop_default_slide_types(notebook):
            path.write_text(json.dumps(notebook, indent=1), encoding="utf-8")
    build_learner_edition(REPOSITORY / "notebooks", root / LEARNER_FOLDER)
    return root


@pytest.fixture(scope="session")
def jupyter_lab(lab_root: Path, tmp_path_factory: pytest.TempPathFactory):
    """One JupyterLab server for the session, serving ``lab_root``."""
    lab = start_jupyter_lab(lab_root, tmp_path_factory.mktemp("jupyterlab-state"))
    yield lab
    lab.stop()


@pytest.fixture(scope="session")
def browser():
    """One headless Chromium for the session."""
    reason = browser_missing()
    if reason:
        pytest.skip(reason)
    from playwright.sync_api import sync_playwright

    playwright = sync_playwright().start()
    chromium = launch_chromium(playwright)
    yield chromium
    chromium.close()
    playwright.stop()


@pytest.fixture(scope="session")
def browser_context(browser):
    """One browser context for the session: JupyterLab's scripts are cached across tests."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    context.set_default_timeout(30_000)
    yield context
    context.close()


@pytest.fixture
def page(browser_context):
    """A fresh page (tab), closed after the test."""
    tab = browser_context.new_page()
    yield tab
    tab.close()


@pytest.fixture(scope="session")
def lab_session(browser_context, jupyter_lab):
    """One page with JupyterLab for the notebooks of every test, one open at a time."""
    session = LabSession(browser_context, jupyter_lab, viewport={"width": 1280, "height": 900})
    yield session
    session.close()


@pytest.fixture
def open_notebook(lab_session):
    """Open a notebook of ``lab_root`` in JupyterLab; it is closed after the test."""
    yield lab_session.open
    lab_session.close()


@pytest.fixture
def ran_notebook(lab_session):
    """A notebook of ``lab_root`` after Run All; the next test may share the run."""
    return lab_session.run


@pytest.fixture(scope="session")
def made_lab(browser, artifacts_dir, tmp_path_factory):
    """``made_lab("lab")``: what the page of `make lab` (or "teach") showed, watched once.

    See :func:`helpers.watch_make_command_lab`. Each command is run once for the session:
    the tests of its quiet page and of its slideshow read the same watch.
    """
    seen = {}

    def watch(command: str) -> dict:
        if command not in seen:
            folder = tmp_path_factory.mktemp(f"make-{command}")
            screenshot = artifacts_dir / f"quiet_{command}.png"
            # `make teach` reopens the deck left presenting: give it time on a busy machine.
            wait = 30_000 if command == "teach" else WATCH_MS
            seen[command] = watch_make_command_lab(browser, command, folder, screenshot, wait)
        return seen[command]

    return watch


@pytest.fixture(scope="session")
def artifacts_dir() -> Path:
    """Folder for screenshots and other artefacts of the browser tests (outside the repo)."""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS
