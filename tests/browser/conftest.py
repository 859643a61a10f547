"""Fixtures for tests that drive the course in a real JupyterLab, in headless Chromium.

Mark such tests with ``pytest.mark.browser`` (declared in pyproject.toml). When Debian's
``/usr/bin/chromium`` is missing they are skipped, and the end of the pytest run says so in
one line with the command that enables them. Playwright drives that Chromium; its own
browser downloads (``playwright install``) are never used.

Fixtures (all general; ``tests/browser/test_rise.py`` reuses them):

``lab_root`` (session)
    A temporary copy of ``notebooks/`` (or of ``$QUATLESSON_NOTEBOOKS``): the folder the
    server serves. Running notebooks there never changes the repository's stored
    notebooks. ``quatlesson`` imports from the venv's editable install, so the kernels
    find it from any folder.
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
``open_notebook`` (function)
    ``open_notebook("01_complex_numbers.ipynb")`` opens that notebook of ``lab_root`` in
    ``page`` and returns a :class:`helpers.NotebookInLab` whose kernel is idle. After the
    test every kernel of the server is shut down, so each test starts from a fresh one.
``artifacts_dir`` (session)
    Where screenshots go: ``$QUATLESSON_ARTIFACTS`` or ``/tmp/quatlesson-browser-artifacts``,
    outside the repository.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from .helpers import (
    CHROMIUM,
    INSTALL_HINT,
    NOTEBOOKS,
    NotebookInLab,
    copy_notebooks,
    launch_chromium,
    start_jupyter_lab,
)

SKIP_REASON = (
    f"browser tests skipped: {CHROMIUM} not found; to run them install Chromium: `{INSTALL_HINT}`"
)
SKIPPED = pytest.StashKey[int]()
ARTIFACTS = pytest.StashKey[Path]()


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
    marked = [item for item in items if item.get_closest_marker("browser")]
    config.stash[SKIPPED] = len(marked) if reason else 0
    if reason:
        for item in marked:
            item.add_marker(pytest.mark.skip(reason=reason))


def pytest_terminal_summary(terminalreporter, exitstatus, config: pytest.Config) -> None:
    """Say in one clear line that the browser tests were skipped, and how to enable them."""
    skipped = config.stash.get(SKIPPED, 0)
    if skipped:
        terminalreporter.write_line(f"{skipped} {browser_missing()}", yellow=True, bold=True)
    artifacts = config.stash.get(ARTIFACTS, None)
    if artifacts is not None:
        terminalreporter.write_line(f"browser test screenshots: {artifacts}/")


@pytest.fixture(scope="session")
def lab_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A scratch copy of notebooks/, served by ``jupyter_lab``."""
    return copy_notebooks(NOTEBOOKS, tmp_path_factory.mktemp("lab") / "notebooks")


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


@pytest.fixture
def open_notebook(page, jupyter_lab):
    """Open a notebook of ``lab_root`` in JupyterLab; its kernels are shut down afterwards."""

    def opener(path: str) -> NotebookInLab:
        notebook = NotebookInLab(page, jupyter_lab, path)
        notebook.open()
        return notebook

    yield opener
    jupyter_lab.shutdown_kernels()


@pytest.fixture(scope="session")
def artifacts_dir(pytestconfig: pytest.Config) -> Path:
    """Folder for screenshots and other artefacts of the browser tests (outside the repo)."""
    folder = Path(os.environ.get("QUATLESSON_ARTIFACTS", "/tmp/quatlesson-browser-artifacts"))
    folder.mkdir(parents=True, exist_ok=True)
    pytestconfig.stash[ARTIFACTS] = folder
    return folder
