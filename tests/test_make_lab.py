"""`make lab` itself: it serves the course on localhost, with a token, also as root.

The test runs the README's command (on a free port, so it never meets a teacher's own
server), reads the address with its token from the server's log as a user would, asks
the server for notebook 00, and stops it.
"""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ADDRESS = re.compile(r"http://127\.0\.0\.1:(\d+)/lab\?token=([0-9a-f]+)")


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def wait_for_address(log: Path, server: subprocess.Popen, timeout: float = 120) -> tuple:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = ADDRESS.search(log.read_text(errors="replace"))
        if found:
            return int(found.group(1)), found.group(2)
        assert server.poll() is None, "make lab stopped:\n" + log.read_text()[-3000:]
        time.sleep(0.5)
    raise AssertionError("make lab printed no address in time:\n" + log.read_text()[-3000:])


def get_json(url: str) -> dict:
    with urllib.request.urlopen(url, timeout=30) as response:
        return json.loads(response.read())


def test_make_lab_serves_the_course_on_localhost_with_a_token(tmp_path):
    port = free_port()
    log = tmp_path / "lab.log"
    environment = dict(os.environ, JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"))
    with log.open("w") as output:
        server = subprocess.Popen(
            ["make", "--no-print-directory", "lab", f"LAB_ARGS=--port={port} --no-browser"],
            cwd=ROOT,
            env=environment,
            stdout=output,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    try:
        served_port, token = wait_for_address(log, server)
        assert served_port == port
        base = f"http://127.0.0.1:{port}"
        notebook = get_json(f"{base}/api/contents/00_start_here.ipynb?content=0&token={token}")
        assert notebook["type"] == "notebook"
        with urllib.request.urlopen(f"{base}/lab/tree/00_start_here.ipynb?token={token}") as page:
            assert page.status == 200
        # Without the token the server refuses: it is not open to anyone on the machine.
        try:
            urllib.request.urlopen(f"{base}/api/contents/00_start_here.ipynb", timeout=30)
            refused = False
        except urllib.error.HTTPError as error:
            refused = error.code == 403
        assert refused
        text = log.read_text()
        assert "Serving notebooks from local directory" in text
        assert "notebooks" in text.split("Serving notebooks from local directory:")[1].split()[0]
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=60)
