"""Tests that drive the course in JupyterLab in headless Chromium (see conftest.py)."""
