"""`make lab` itself: it serves the course on localhost, with a token, also as root.

The test runs the README's command (on a free port, so it never meets a teacher's own
server) in a fresh copy of the repository, reads the address with its token from the
server's log as a user would, asks the server for notebook 00, and stops it.
`make lab` opens the learner's edition (learn/, built on the first run); a second
`make lab` keeps what the learner changed. `make teach` opens notebooks/.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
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


def fresh_copy(target: Path) -> Path:
    """The repository's files as a fresh clone has them (tracked, and new but not ignored),
    with its already built .venv linked in, so `make` does not set it up again."""
    listed = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
        cwd=ROOT,
        capture_output=True,
        check=True,
        text=True,
    ).stdout.split("\0")
    for name in filter(None, listed):
        if (ROOT / name).is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, target / name)  # keeps times: the venv stays current
    # The venv running these tests (.venv, or another one given as make test VENV=...).
    (target / ".venv").symlink_to(Path(sys.prefix))
    return target


def start(target: str, folder: Path, log: Path) -> tuple[subprocess.Popen, int, str]:
    """Run `make <target>` in ``folder``; return the server, its port and its token."""
    port = free_port()
    environment = dict(os.environ, JUPYTER_RUNTIME_DIR=str(log.parent / "runtime"))
    with log.open("w") as output:
        server = subprocess.Popen(
            ["make", "--no-print-directory", target, f"LAB_ARGS=--port={port} --no-browser"],
            cwd=folder,
            env=environment,
            stdout=output,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    served_port, token = wait_for_address(log, server)
    assert served_port == port
    return server, port, token


def stop(server: subprocess.Popen) -> None:
    os.killpg(server.pid, signal.SIGTERM)
    server.wait(timeout=60)


def served_folder(log: Path) -> str:
    return log.read_text().split("Serving notebooks from local directory:")[1].split()[0]


def test_make_lab_serves_the_learners_edition_on_localhost_with_a_token(tmp_path):
    clone = fresh_copy(tmp_path / "clone")
    log = tmp_path / "lab.log"
    server, port, token = start("lab", clone, log)
    try:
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
        assert "learn: the learner's edition, " in log.read_text()
        assert Path(served_folder(log)).resolve() == (clone / "learn").resolve()
        # the learner's edition: an exercise cell holds no solution
        opened = get_json(f"{base}/api/contents/00_start_here.ipynb?token={token}")
        sources = ["".join(cell["source"]) for cell in opened["content"]["cells"]]
        assert any("answer = ..." in source for source in sources)
        assert not any("### BEGIN SOLUTION" in source for source in sources)
    finally:
        stop(server)


def test_a_second_make_lab_keeps_the_learners_edit_and_puts_the_course_update_beside(
    tmp_path,
):
    clone = fresh_copy(tmp_path / "clone")
    server, *_ = start("lab", clone, tmp_path / "first.log")
    stop(server)
    mine = clone / "learn" / "00_start_here.ipynb"
    notebook = json.loads(mine.read_text(encoding="utf-8"))
    notebook["cells"][0]["source"] = "My own notes, not to be lost."
    mine.write_text(json.dumps(notebook), encoding="utf-8")
    course = clone / "notebooks" / "00_start_here.ipynb"
    changed = json.loads(course.read_text(encoding="utf-8"))  # a `git pull` changes it too
    changed["cells"].append({"cell_type": "markdown", "metadata": {}, "source": "New."})
    course.write_text(json.dumps(changed), encoding="utf-8")
    log = tmp_path / "second.log"
    server, *_ = start("lab", clone, log)
    stop(server)
    assert json.loads(mine.read_text(encoding="utf-8")) == notebook
    assert "beside it: 00_start_here.course-update.ipynb" in log.read_text()
    assert (clone / "learn" / "00_start_here.course-update.ipynb").exists()


def test_make_teach_serves_the_teachers_edition(tmp_path):
    clone = fresh_copy(tmp_path / "clone")
    log = tmp_path / "teach.log"
    server, port, token = start("teach", clone, log)
    try:
        opened = get_json(f"http://127.0.0.1:{port}/api/contents/00_start_here.ipynb?token={token}")
        assert Path(served_folder(log)).resolve() == (clone / "notebooks").resolve()
        sources = ["".join(cell["source"]) for cell in opened["content"]["cells"]]
        assert any("### BEGIN SOLUTION" in source for source in sources)
        assert not (clone / "learn").exists()
    finally:
        stop(server)
