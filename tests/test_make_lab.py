"""`make lab` itself: it serves the course on localhost, with a token, also as root.

The test runs the README's command (on a free port, so it never meets a teacher's own
server) in a fresh copy of the repository, reads the address with its token from the
server's log as a user would, asks the server for notebook 00, and stops it.
`make lab` opens the learner's edition (learn/, built on the first run), its address
being notebook 00's own page (not the Launcher); a second `make lab` keeps what the learner
changed, and one started while the first is still open writes the course's updates beside
the notebooks that JupyterLab serves, never under them. `make teach` opens notebooks/.

Written for a busy machine, with other tests running at once (make test runs two pytest
workers, and the browser tests start servers and kernels of their own): each test works in
its own copy, a port another process took in the meantime means a new port rather than a
failure, every wait is generous, and a server is always stopped, with all its processes.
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
# The address a server prints: JupyterLab's page, or (make lab) notebook 00's page in it.
ADDRESS = re.compile(r"http://127\.0\.0\.1:(\d+)/lab(?:/tree/[^?\s]+)?\?token=([0-9a-f]+)")
START_PAGE = "/lab/tree/00_start_here.ipynb?token="


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


# Time for `make lab` to print its address, and for the server to answer, on a loaded
# machine (unloaded: 3 s and a few ms).
START_SECONDS = 240
ANSWER_SECONDS = 120
# What Jupyter says, and does, when the port it was given is taken (it was free when
# free_port() chose it, but any process may take it before Jupyter binds it).
PORT_TAKEN = "is not available"
STARTS = 3


def wait_for_address(log: Path, server: subprocess.Popen) -> tuple[int, str] | None:
    """The port and token ``make`` printed; None when it stopped because its port was taken."""
    deadline = time.monotonic() + START_SECONDS
    while time.monotonic() < deadline:
        text = log.read_text(errors="replace")
        found = ADDRESS.search(text)
        if found:
            return int(found.group(1)), found.group(2)
        if server.poll() is not None:
            if PORT_TAKEN in text:
                return None
            raise AssertionError("make stopped:\n" + text[-3000:])
        time.sleep(0.5)
    raise AssertionError("make printed no address in time:\n" + log.read_text()[-3000:])


def answers(server: subprocess.Popen, port: int, token: str) -> bool:
    """Whether the server that printed its address answers; False if it stopped first.

    A server stopped by a signal no test sent (seen once in CI: SIGTERM 5 ms after it
    printed its address, from some process signalling the process group it once had: on a
    machine with 32,768 process ids, they come round again within minutes) is started
    again, not taken for a fault of `make`."""
    deadline = time.monotonic() + ANSWER_SECONDS
    while time.monotonic() < deadline and server.poll() is None:
        try:
            get_json(f"http://127.0.0.1:{port}/api/status?token={token}")
            return True
        except (urllib.error.URLError, ConnectionError):
            time.sleep(0.2)
    return False


def get_json(url: str) -> dict:
    with urllib.request.urlopen(url, timeout=ANSWER_SECONDS) as response:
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
            try:
                shutil.copy2(ROOT / name, target / name)  # keeps times: the venv stays current
            except FileNotFoundError:
                pass  # a new file deleted since it was listed: a clone would not have it
    # The venv running these tests (.venv, or another one given as make test VENV=...).
    (target / ".venv").symlink_to(Path(sys.prefix))
    return target


def make_environment(**variables: str) -> dict[str, str]:
    """This process's environment for a `make` in a copy, with ``variables`` added.

    Under `make test` the tests run inside make, whose command-line variables reach every
    make started below it through MAKEFLAGS: `make test VENV=.venv-newest` would make the
    copy's `make lab` look for .venv-newest, which the copy does not have. So the copy's
    make starts afresh, as a user's would.
    """
    environment = {
        name: value
        for name, value in os.environ.items()
        if name not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES")
    }
    return environment | variables


def start(target: str, folder: Path, log: Path) -> tuple[subprocess.Popen, int, str]:
    """Run `make <target>` in ``folder``; return the server, its port and its token.

    The port is chosen here and given in LAB_ARGS, as a teacher would; if another process
    took it before Jupyter could, Jupyter stops (no other port is tried, so the test knows
    which port to expect) and `make` runs again on a new one; so it does if the server stops
    before it answers (see :func:`answers`)."""
    environment = make_environment(JUPYTER_RUNTIME_DIR=str(log.parent / "runtime"))
    for _ in range(STARTS):
        port = free_port()
        arguments = f"LAB_ARGS=--port={port} --ServerApp.port_retries=0 --no-browser"
        with log.open("w") as output:
            server = subprocess.Popen(
                # STAMP= : the copy's .venv is the real one, linked; were pyproject.toml newer
                # than its stamp, make would reinstall it, editable, from this scratch copy.
                ["make", "--no-print-directory", target, arguments, "STAMP="],
                cwd=folder,
                env=environment,
                stdout=output,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )
        try:
            address = wait_for_address(log, server)
        except BaseException:
            stop(server)
            raise
        if address is not None and answers(server, port, address[1]):
            served_port, token = address
            assert served_port == port
            return server, port, token
        stop(server)
    raise AssertionError(
        f"make {target}: {STARTS} starts in a row found the port taken or the server stopped:"
        f"\n{log.read_text()}"
    )


def stop(server: subprocess.Popen) -> None:
    """Stop `make` and every process it started (the server, its kernels), and wait for them."""
    group = server.pid
    try:
        os.killpg(group, signal.SIGTERM)
    except ProcessLookupError:
        return  # all gone already
    deadline = time.monotonic() + ANSWER_SECONDS
    while time.monotonic() < deadline:
        server.poll()  # reaps make itself, so that its group can empty
        try:
            os.killpg(group, 0)
        except ProcessLookupError:
            return
        time.sleep(0.2)
    os.killpg(group, signal.SIGKILL)
    server.wait(timeout=ANSWER_SECONDS)


def served_folder(log: Path) -> str:
    return log.read_text().split("Serving notebooks from local directory:")[1].split()[0]


def test_make_lab_serves_the_learners_edition_on_localhost_with_a_token(tmp_path):
    clone = fresh_copy(tmp_path / "clone")
    log = tmp_path / "lab.log"
    server, port, token = start("lab", clone, log)
    try:
        base = f"http://127.0.0.1:{port}"
        assert f"{base}{START_PAGE}{token}" in log.read_text()  # the address to click
        notebook = get_json(f"{base}/api/contents/00_start_here.ipynb?content=0&token={token}")
        assert notebook["type"] == "notebook"
        page_url = f"{base}/lab/tree/00_start_here.ipynb?token={token}"
        with urllib.request.urlopen(page_url, timeout=ANSWER_SECONDS) as page:
            assert page.status == 200
        # Without the token the server refuses: it is not open to anyone on the machine.
        try:
            urllib.request.urlopen(
                f"{base}/api/contents/00_start_here.ipynb", timeout=ANSWER_SECONDS
            )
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


def edit_first_cell(path: Path, text: str) -> dict:
    """Give the notebook at ``path`` a new first cell (the learner, or a `git pull`)."""
    notebook = json.loads(path.read_text(encoding="utf-8"))
    notebook["cells"].insert(0, {"cell_type": "markdown", "metadata": {}, "source": text})
    path.write_text(json.dumps(notebook), encoding="utf-8")
    return notebook


def wait_for_server_file(runtime: Path) -> None:
    """Jupyter writes its jpserver-<pid>.json just after printing its address."""
    deadline = time.monotonic() + START_SECONDS
    while not list(runtime.glob("jpserver-*.json")):
        assert time.monotonic() < deadline, f"no server file in {runtime}"
        time.sleep(0.2)


def test_a_second_make_lab_with_the_first_still_open_writes_every_update_beside(tmp_path):
    """The learner's edit is kept, and so is a notebook left untouched on disk: the first
    JupyterLab may hold unsaved edits of it. Once that JupyterLab is stopped, the build
    refreshes the untouched one in place."""
    clone = fresh_copy(tmp_path / "clone")
    first, *_ = start("lab", clone, tmp_path / "first.log")
    try:
        wait_for_server_file(tmp_path / "runtime")
        learn = clone / "learn"
        mine = edit_first_cell(learn / "00_start_here.ipynb", "My own notes, not to be lost.")
        untouched = (learn / "01_complex_numbers.ipynb").read_bytes()
        for name in ("00_start_here.ipynb", "01_complex_numbers.ipynb"):  # a `git pull`
            edit_first_cell(clone / "notebooks" / name, "New in the course.")
        log = tmp_path / "second.log"
        second, *_ = start("lab", clone, log)
        stop(second)
    finally:
        stop(first)
    said = log.read_text()
    assert json.loads((learn / "00_start_here.ipynb").read_text(encoding="utf-8")) == mine
    assert "has your changes, so the course's new version of it is beside it: " in said
    assert "00_start_here.course-update.ipynb" in said
    assert (learn / "01_complex_numbers.ipynb").read_bytes() == untouched
    assert "01_complex_numbers.ipynb may be open in the JupyterLab serving learn" in said
    assert (learn / "01_complex_numbers.course-update.ipynb").exists()
    # Both JupyterLabs stopped: the untouched notebook is refreshed, the learner's kept.
    build = [str(clone / ".venv" / "bin" / "python"), "-m", "quatlesson.course.editions"]
    environment = make_environment(JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"))
    rebuilt = subprocess.run(
        [*build, "learner", "notebooks", "learn"],
        cwd=clone,
        env=environment,
        capture_output=True,
        text=True,
        check=True,
        timeout=START_SECONDS,
    )
    assert rebuilt.stdout.endswith("(1 refreshed)\n"), rebuilt.stdout
    assert "New in the course." in (learn / "01_complex_numbers.ipynb").read_text("utf-8")
    assert json.loads((learn / "00_start_here.ipynb").read_text(encoding="utf-8")) == mine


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
