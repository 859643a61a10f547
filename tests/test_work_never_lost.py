"""The learner alone: work that is never lost (issue 23), on real files.

- JupyterLab open on learn/ (told by its runtime file, as Jupyter writes it, with a live
  pid): a build writes the course's new version beside a notebook, never under it.
  (tests/test_make_lab.py does it with a real JupyterLab started by `make lab`.)
- A build stopped half-way leaves no half notebook and marks nothing as changed; a notebook
  that cannot be read is kept aside and built again.
- Two builds at once take turns; two kernels recording progress at once keep every record;
  every unreadable progress file is kept under a name of its own, with its readable ids.
- A learn/ that cannot be written gets a one-line message, not a traceback.

The tests use only the build's and the progress record's public behaviour (and
``self_study._record``, what a correct check calls), so they ran on the old code too: there
they fail.
"""

from __future__ import annotations

import builtins
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from quatlesson.course.editions import build_learner_edition, cells_digest, edition_text
from quatlesson.exercises import check, self_study

ROOT = Path(__file__).resolve().parent.parent
SAMPLE = ROOT / "tests" / "data" / "sample_exercises.ipynb"
NOTEBOOKS = [f"0{number}_sample.ipynb" for number in range(1, 6)]
SUBPROCESS_SECONDS = 300  # generous: the machine may be busy with other tests


@pytest.fixture(autouse=True)
def no_jupyter_running(monkeypatch, tmp_path):
    """Jupyter's runtime folder of these tests: empty, unless a test writes a server's file."""
    runtime = tmp_path / "runtime"
    runtime.mkdir()
    monkeypatch.setenv("JUPYTER_RUNTIME_DIR", str(runtime))
    monkeypatch.setattr(self_study, "_said", set())
    return runtime


@pytest.fixture
def course(tmp_path) -> Path:
    """A course of five small notebooks in a notebooks/ of its own."""
    folder = tmp_path / "notebooks"
    folder.mkdir()
    for name in NOTEBOOKS:
        shutil.copy(SAMPLE, folder / name)
    return folder


@pytest.fixture
def learn(course, tmp_path) -> Path:
    """The learner's edition of ``course``, built once."""
    folder = tmp_path / "learn"
    build_learner_edition(course, folder)
    return folder


def change_the_course(course: Path, text: str) -> None:
    """A `git pull`: every notebook of the course gets a new first cell."""
    for path in sorted(course.glob("*.ipynb")):
        notebook = json.loads(path.read_text(encoding="utf-8"))
        notebook["cells"].insert(0, {"cell_type": "markdown", "metadata": {}, "source": text})
        path.write_text(json.dumps(notebook, indent=1), encoding="utf-8")


def course_updates(learn: Path) -> list[str]:
    return sorted(path.name for path in learn.glob("*course-update*"))


def assert_every_notebook_is_the_courses(course: Path, learn: Path) -> None:
    """Each notebook in learn/ has the course's cells, and the build record says so."""
    built = json.loads((learn / ".quatlesson" / "built.json").read_text(encoding="utf-8"))
    for path in sorted(course.glob("*.ipynb")):
        wanted = cells_digest(edition_text(path.read_text(encoding="utf-8"), edition="learner")[0])
        on_disk = cells_digest((learn / path.name).read_text(encoding="utf-8"))
        assert on_disk == wanted, f"{path.name} is not the course's version"
        assert built[path.name] == {"written": wanted, "course": wanted}, path.name


def summary_of(lines: list[str]) -> str:
    return lines[-1].split(", ", 1)[1]


# ----- JupyterLab open on learn/ -----------------------------------------------------------


def write_server_file(runtime: Path, root_dir: Path, pid: int) -> Path:
    """The runtime file a Jupyter server writes while it runs (as jupyter_server 2 does)."""
    info = {"base_url": "/", "pid": pid, "port": 8888, "root_dir": str(root_dir)}
    info |= {"url": "http://127.0.0.1:8888/", "token": "0" * 48, "version": "2.14.0"}
    path = runtime / f"jpserver-{pid}.json"
    path.write_text(json.dumps(info, indent=2), encoding="utf-8")
    return path


def a_finished_process() -> int:
    """The pid of a process that has run and is gone (a server killed without cleaning up)."""
    finished = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    return int(finished.stdout)


def test_with_jupyterlab_open_on_learn_a_course_update_goes_beside_not_under_it(
    course, learn, no_jupyter_running
):
    before = {name: (learn / name).read_bytes() for name in NOTEBOOKS}
    server = write_server_file(no_jupyter_running, learn, os.getpid())
    change_the_course(course, "New in the course.")
    lines = build_learner_edition(course, learn)
    assert {name: (learn / name).read_bytes() for name in NOTEBOOKS} == before
    assert course_updates(learn) == [
        name.replace(".ipynb", ".course-update.ipynb") for name in NOTEBOOKS
    ]
    first = lines[0]
    assert "open in the JupyterLab serving" in first and f"process {os.getpid()}" in first
    assert first.endswith("run make lab again once that JupyterLab is stopped to have it in place")
    assert summary_of(lines) == "5 notebooks (5 updated beside)"
    # Still open: the same copies are named again, no second copy is written.
    assert summary_of(build_learner_edition(course, learn)) == "5 notebooks (5 updated beside)"
    assert len(course_updates(learn)) == 5
    # JupyterLab stopped (its file removed): untouched notebooks are refreshed in place.
    server.unlink()
    assert summary_of(build_learner_edition(course, learn)) == "5 notebooks (5 refreshed)"
    assert_every_notebook_is_the_courses(course, learn)


@pytest.mark.parametrize("root", ["learn", "a folder holding it"])
def test_a_server_on_learn_or_a_folder_holding_it_counts(root, course, learn, no_jupyter_running):
    write_server_file(no_jupyter_running, learn if root == "learn" else learn.parent, os.getpid())
    change_the_course(course, "New in the course.")
    assert summary_of(build_learner_edition(course, learn)) == "5 notebooks (5 updated beside)"


@pytest.mark.parametrize("server", ["on another folder", "gone", "a half-written file"])
def test_a_server_elsewhere_or_gone_does_not_count(server, course, learn, no_jupyter_running):
    if server == "on another folder":
        write_server_file(no_jupyter_running, course, os.getpid())
    elif server == "gone":
        write_server_file(no_jupyter_running, learn, a_finished_process())
    else:
        (no_jupyter_running / "jpserver-1.json").write_text('{"pid": ', encoding="utf-8")
    change_the_course(course, "New in the course.")
    assert summary_of(build_learner_edition(course, learn)) == "5 notebooks (5 refreshed)"
    assert course_updates(learn) == []


# ----- a build stopped half-way, a notebook that cannot be read ---------------------------


class BuildStopped(Exception):
    """The build was stopped (Ctrl-C, a kill, a full disk) in the middle of a write."""


def stop_the_build_at_the_notebook_write(number: int, monkeypatch) -> None:
    """From now on, the ``number``-th file opened for writing a notebook gets half its text,
    then the build stops. Both ways of opening a file are caught (``open``, ``Path.open``)."""
    real_open = io.open
    opened = []

    class HalfWritten:
        def __init__(self, file):
            self.file = file

        def __enter__(self):
            return self

        def __exit__(self, *stopped):
            self.file.close()

        def write(self, text):
            self.file.write(text[: len(text) // 2])
            self.file.close()
            raise BuildStopped

    def stopping_open(file, mode="r", *arguments, **keywords):
        handle = real_open(file, mode, *arguments, **keywords)
        if ".ipynb" in os.fspath(file) and ("w" in mode or "x" in mode):
            opened.append(file)
            if len(opened) == number:
                return HalfWritten(handle)
        return handle

    monkeypatch.setattr(io, "open", stopping_open)
    monkeypatch.setattr(builtins, "open", stopping_open)


def test_a_build_stopped_half_way_leaves_no_half_notebook_and_marks_nothing_changed(
    course, learn, monkeypatch
):
    change_the_course(course, "First update.")
    with monkeypatch.context() as stopped:
        stop_the_build_at_the_notebook_write(3, stopped)
        with pytest.raises(BuildStopped):
            build_learner_edition(course, learn)
    for name in NOTEBOOKS:
        assert cells_digest((learn / name).read_text(encoding="utf-8")), f"{name} is broken"
    assert not [path.name for path in learn.iterdir() if path.name.endswith(".partial")]
    # The next build finishes the job: nothing is taken for the learner's changes...
    lines = build_learner_edition(course, learn)
    assert course_updates(learn) == [] and not any("unreadable" in line for line in lines)
    assert_every_notebook_is_the_courses(course, learn)
    # ...nor later: the next course update refreshes every notebook in place.
    change_the_course(course, "Second update.")
    assert summary_of(build_learner_edition(course, learn)) == "5 notebooks (5 refreshed)"
    assert course_updates(learn) == []


@pytest.mark.parametrize("broken", [b"", b'{\n "cells": [\n  {'], ids=["0 bytes", "half written"])
def test_a_notebook_that_cannot_be_read_is_kept_aside_and_built_again(broken, course, learn):
    (learn / "02_sample.ipynb").write_bytes(broken)
    lines = build_learner_edition(course, learn)
    assert lines[0] == (
        f"{learn / '02_sample.ipynb'} could not be read as a notebook: it is kept as "
        "02_sample.unreadable.ipynb, and the course's version is back in its place"
    )
    assert (learn / "02_sample.unreadable.ipynb").read_bytes() == broken
    assert summary_of(lines) == "5 notebooks (1 rebuilt)"
    assert_every_notebook_is_the_courses(course, learn)
    (learn / "02_sample.ipynb").write_bytes(broken)  # again: the first copy is kept too
    build_learner_edition(course, learn)
    assert (learn / "02_sample.unreadable-2.ipynb").read_bytes() == broken
    assert (learn / "02_sample.unreadable.ipynb").read_bytes() == broken


# ----- two at once -------------------------------------------------------------------------

SLOW_BUILD = """
import sys, time
from quatlesson.course import editions
one_notebook = editions._update_one
def slowly(*arguments):  # a slow machine: each notebook takes a tenth of a second
    time.sleep(0.1)
    return one_notebook(*arguments)
editions._update_one = slowly
sys.exit(editions.main(["learner", sys.argv[1], sys.argv[2]]))
"""


def run_at_once(scripts: list[list[str]], environment: dict | None = None) -> list:
    """Start every command at once, then wait for each; their CompletedProcess-like results."""
    started = [
        subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=environment
        )
        for command in scripts
    ]
    results = []
    for process in started:
        out, err = process.communicate(timeout=SUBPROCESS_SECONDS)
        results.append((process.returncode, out, err))
    return results


def test_two_builds_at_once_take_turns(course, learn, tmp_path):
    change_the_course(course, "First update.")
    build = [sys.executable, "-c", SLOW_BUILD, str(course), str(learn)]
    results = run_at_once([build, build])
    assert [code for code, _, _ in results] == [0, 0], results
    assert course_updates(learn) == []
    assert_every_notebook_is_the_courses(course, learn)
    change_the_course(course, "Second update.")
    assert summary_of(build_learner_edition(course, learn)) == "5 notebooks (5 refreshed)"
    # The second build waited for the first, then found nothing left to do.
    assert any("waiting for it to finish" in err for _, _, err in results), results
    assert sorted(out.strip().split(", ", 1)[1] for _, out, _ in results) == [
        "5 notebooks (5 refreshed)",
        "5 notebooks (nothing changed)",
    ]


RECORD_MANY = """
import sys, time
from pathlib import Path
from quatlesson.exercises import self_study
progress, ready, name = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3]
(ready / name).touch()
while len(list(ready.iterdir())) < 2:  # start together
    time.sleep(0.01)
for number in range(1000):
    self_study._record(progress, f"{name}-{number}")
"""


@pytest.fixture
def learn_in_memory(course):
    """A learner's edition in /dev/shm where there is one: 2,000 records on a busy disk
    take ten seconds, in memory two; the lock and the files are the same."""
    memory = Path("/dev/shm")
    with tempfile.TemporaryDirectory(dir=memory if memory.is_dir() else None) as folder:
        build_learner_edition(course, Path(folder) / "learn")
        yield Path(folder) / "learn"


def test_two_kernels_recording_progress_at_once_keep_every_record(learn_in_memory, tmp_path):
    learn = learn_in_memory
    progress, ready = learn / "progress.json", tmp_path / "ready"
    ready.mkdir()
    kernels = [
        [sys.executable, "-c", RECORD_MANY, str(progress), str(ready), name]
        for name in ("first", "second")
    ]
    results = run_at_once(kernels)
    assert [(code, out) for code, out, _ in results] == [(0, ""), (0, "")], results
    done = json.loads(progress.read_text(encoding="utf-8"))["done"]
    assert len(done) == 2000
    assert set(done) == {f"{name}-{n}" for name in ("first", "second") for n in range(1000)}
    assert not [path.name for path in learn.iterdir() if "partial" in path.name]


# ----- unreadable progress files ------------------------------------------------------------


def test_every_unreadable_progress_file_is_kept_under_its_own_name(learn, monkeypatch, capsys):
    monkeypatch.chdir(learn)
    progress = learn / "progress.json"
    progress.write_text("{first broken", encoding="utf-8")
    assert check("rotate-2d", -2 + 1j).correct
    progress.write_text("{second broken", encoding="utf-8")
    assert check("dot-product", 32).correct
    assert (learn / "progress.unreadable.json").read_text(encoding="utf-8") == "{first broken"
    assert (learn / "progress.unreadable-2.json").read_text(encoding="utf-8") == "{second broken"
    assert json.loads(progress.read_text(encoding="utf-8")) == {"done": ["dot-product"]}


def test_the_readable_records_of_a_bad_progress_file_are_kept(learn, monkeypatch, capsys):
    monkeypatch.chdir(learn)
    progress = learn / "progress.json"
    bad = '{"done": ["rotate-2d", 5, "sample-question"]}'
    progress.write_text(bad, encoding="utf-8")
    assert check("dot-product", 32).correct
    said = capsys.readouterr().out
    assert "It is kept as progress.unreadable.json. The 2 exercises done" in said
    assert (learn / "progress.unreadable.json").read_text(encoding="utf-8") == bad
    recorded = json.loads(progress.read_text(encoding="utf-8"))
    assert recorded == {"done": ["rotate-2d", "sample-question", "dot-product"]}


# ----- a learn/ that cannot be written -----------------------------------------------------

BUILD = [sys.executable, "-m", "quatlesson.course.editions", "learner"]


def read_only(folder: Path) -> list[str]:
    """The command prefix that runs a command with ``folder`` read-only, or skip the test.

    As root, file modes do not stop a write: there the folder is bound read-only into the
    command's own mount namespace, with bubblewrap."""
    if os.geteuid() != 0:
        for path in [folder, *folder.rglob("*")]:
            path.chmod(path.stat().st_mode & ~0o222)
        return []
    bwrap = shutil.which("bwrap")
    wall = ["--bind", "/", "/", "--dev", "/dev", "--proc", "/proc", "--ro-bind"]
    command = [bwrap, *wall, str(folder), str(folder)] if bwrap else []
    if not bwrap or subprocess.run([*command, "true"], capture_output=True).returncode:
        pytest.skip("running as root without a working bwrap: no way to make a folder read-only")
    return command


def test_a_read_only_learn_gets_a_one_line_message_not_a_traceback(course, tmp_path):
    learn = tmp_path / "learn"
    learn.mkdir()
    result = subprocess.run(
        [*read_only(learn), *BUILD, str(course), str(learn)],
        capture_output=True,
        text=True,
        timeout=SUBPROCESS_SECONDS,
    )
    assert result.returncode == 1
    assert "Traceback" not in result.stderr
    assert len(result.stderr.splitlines()) == 1, result.stderr
    assert result.stderr.startswith(f"editions: cannot write the learner's edition in {learn}: ")
    assert "Read-only file system" in result.stderr or "Permission denied" in result.stderr


def test_a_read_only_learn_with_nothing_to_change_still_builds(course, learn):
    result = subprocess.run(
        [*read_only(learn), *BUILD, str(course), str(learn)],
        capture_output=True,
        text=True,
        timeout=SUBPROCESS_SECONDS,
    )
    assert (result.returncode, result.stderr) == (0, ""), result.stderr
    assert result.stdout.endswith("5 notebooks (nothing changed)\n")
