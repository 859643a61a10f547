"""`make lab` and `make teach` open JupyterLab with no pop-up: nothing covers the projector.

Each command is run as the README says (on a free port), with fresh Jupyter folders so
that no settings of the user's own hide a pop-up (only a deck left presenting is in them:
test_live_slides.py reads the same page, see ``made_lab`` in conftest.py); the page is
opened in Chromium and watched for a while: no notification toast (JupyterLab's "notified
about Jupyter news?" question is one) and no dialog may appear. What keeps it quiet is the
course's jupyter/overrides.json, which the Makefile installs into the venv's own JupyterLab.
"""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.browser


@pytest.mark.parametrize("command", ["teach", "lab"])
def test_jupyterlab_opens_with_no_pop_up(command, made_lab):
    assert made_lab(command)["pop_ups"] == []
