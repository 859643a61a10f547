"""A fresh virtual environment for a test, made in a second: no pip run, no download.

It sees the course venv's packages (numpy, matplotlib, pip...) through a ``.pth`` file,
but not the repository's own ``quatlesson``: the editable install's ``.pth`` lives in the
course venv's site-packages, and Python reads ``.pth`` files only in its own.
"""

from __future__ import annotations

import subprocess
import sys
import sysconfig
from pathlib import Path


def fresh_venv(folder: Path) -> tuple[Path, Path]:
    """Make a venv in ``folder``; return its ``python`` and its site-packages folder."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(folder)], check=True)
    python = folder / "bin" / "python"
    site = subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
        capture_output=True, text=True, check=True,
    ).stdout.strip()  # fmt: skip
    # The course venv's packages after the fresh venv's own.
    Path(site, "course_venv.pth").write_text(sysconfig.get_path("purelib") + "\n")
    return python, Path(site)
