"""`make lab` and `make teach` open JupyterLab with no pop-up: nothing covers the projector.

Each command is run as the README says (on a free port), with fresh Jupyter folders so
that no settings of the user's own hide a pop-up; the page is opened in Chromium and
watched for a while: no notification toast (JupyterLab's "notified about Jupyter news?"
question is one) and no dialog may appear. What keeps it quiet is the course's
jupyter/overrides.json, which the Makefile installs into the venv's own JupyterLab.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPOSITORY / "tests"))

from test_make_lab import free_port, wait_for_address  # noqa: E402

pytestmark = pytest.mark.browser

POP_UPS = ".Toastify__toast, .jp-Dialog"
WATCH_MS = 8000  # JupyterLab asks about news a moment after the page has loaded


@pytest.mark.parametrize("command", ["teach", "lab"])
def test_jupyterlab_opens_with_no_pop_up(command, browser, tmp_path, artifacts_dir):
    port = free_port()
    fresh = {name: str(tmp_path / name.lower()) for name in ("JUPYTER_CONFIG_DIR",
             "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR", "IPYTHONDIR")}  # fmt: skip
    log = tmp_path / "lab.log"
    with log.open("w") as output:
        server = subprocess.Popen(
            ["make", "--no-print-directory", command, f"LAB_ARGS=--port={port} --no-browser"],
            cwd=REPOSITORY,
            env=dict(os.environ, **fresh),
            stdout=output,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    try:
        _, token = wait_for_address(log, server)
        context = browser.new_context(viewport={"width": 1280, "height": 720})
        page = context.new_page()
        page.goto(f"http://127.0.0.1:{port}/lab/tree/00_start_here.ipynb?reset&token={token}")
        page.wait_for_selector(".jp-NotebookPanel", timeout=60_000)
        page.wait_for_timeout(WATCH_MS)
        page.screenshot(path=str(artifacts_dir / f"quiet_{command}.png"))
        shown = page.locator(POP_UPS).all_inner_texts()
        context.close()
        assert shown == []
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=60)
