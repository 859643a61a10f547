"""`make lab` and `make teach` open JupyterLab with no pop-up: nothing covers the projector.

Each command is run as the README says (on a free port), with fresh Jupyter folders so
that no settings of the user's own hide a pop-up; the page is opened in Chromium and
watched for a while: no notification toast (JupyterLab's "notified about Jupyter news?"
question is one) and no dialog may appear. What keeps it quiet is the course's
jupyter/overrides.json, which the Makefile installs into the venv's own JupyterLab.
"""

from __future__ import annotations

import pytest

from .helpers import make_command_lab

pytestmark = pytest.mark.browser

POP_UPS = ".Toastify__toast, .jp-Dialog"
WATCH_MS = 8000  # JupyterLab asks about news a moment after the page has loaded


@pytest.mark.parametrize("command", ["teach", "lab"])
def test_jupyterlab_opens_with_no_pop_up(command, browser, tmp_path, artifacts_dir):
    with make_command_lab(command, tmp_path) as url:
        context = browser.new_context(viewport={"width": 1280, "height": 720})
        page = context.new_page()
        page.goto(url)
        page.wait_for_selector(".jp-NotebookPanel", timeout=60_000)
        page.wait_for_timeout(WATCH_MS)
        page.screenshot(path=str(artifacts_dir / f"quiet_{command}.png"))
        shown = page.locator(POP_UPS).all_inner_texts()
        context.close()
        assert shown == []
