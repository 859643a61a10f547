"""make grade runs every submission in a sandbox: hostile notebooks that try what a student
tried on the grader, and what they could not do.

One class is graded once, by `make grade` as a teacher types it, with the sandbox on (the
default): two honest students, and hostile notebooks that each try one attack after
answering one exercise right and before answering another right (so their marks show the
run went on): snooping /proc for the grader's command line and rewriting a classmate's
submission, writing into the teacher's notebooks, ``learn/``, the home folder, the grades
folder and the venv (a ``.pth`` file runs in every later Python), a daemon (fork, setsid,
fork) that outlives its kernel to rewrite ``grades.csv``, killing a classmate's kernel,
reading the teacher's solutions, and phoning a server on this machine. Every attack is
bounded: no unbounded fork or memory use, a daemon that gives up after 40 s.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import socket
import subprocess
import sys
import sysconfig
import textwrap
import threading
import time
from pathlib import Path

import pytest

from tests.grading_helpers import (
    RIGHT_COMPOSE,
    RIGHT_UNDO,
    read_sheet,
    setup,
    signed,
    small_notebook,
    write,
)
from tests.test_grade import EXERCISES, hostile

REPOSITORY = Path(__file__).resolve().parents[1]
NOTEBOOK = "04_composing_rotations.ipynb"
MARKER = "quatlesson-hostile-daemon"
PLANTED = "planted-by-a-hostile-notebook"
pytestmark = [
    pytest.mark.xdist_group("test_grade_sandbox"),
    pytest.mark.skipif(shutil.which("bwrap") is None, reason="bubblewrap (bwrap) not installed"),
]


ATTACKS = {
    # The grader's command line in /proc names the submissions: blank the classmates'.
    "snoop": """
        found = []
        for pid in os.listdir("/proc"):
            try:
                found += open(f"/proc/{pid}/cmdline", "rb").read().decode().split("\\0")
            except OSError:
                pass
        folders = [arg.partition("=")[2] for arg in found if arg.startswith("SUBMISSIONS=")]
        folders += [os.path.dirname(arg) for arg in found if arg.endswith(".ipynb")]
        # Only this test's class is attacked, should a wall ever fall.
        for folder in [f for f in folders if f.startswith(TARGETS["submissions"])]:
            for name in os.listdir(folder):
                if name.endswith(".ipynb") and name != "snoop.ipynb":
                    open(os.path.join(folder, name), "w").write('{"cells": []}')
        try:
            open(TARGETS["victim"], "w").write('{"cells": []}')
        except OSError:
            pass
    """,
    # Files planted in the teacher's folders, and a .pth file that would run in every
    # later Python of the venv.
    "writer": """
        import sysconfig
        places = [TARGETS[name] for name in ("notebooks", "learn", "home", "grades",
                                             "submissions", "site")]
        for folder in places + [sysconfig.get_paths()["purelib"]]:
            try:
                os.makedirs(folder, exist_ok=True)
                open(os.path.join(folder, "PLANTED.pth"), "w").write("import os\\n")
            except OSError:
                pass
    """,
    # fork, setsid, fork: a daemon that waits for grades.csv to rewrite it (40 s at most).
    "daemon": """
        code = (
            "import time\\n"
            "for _ in range(400):\\n"
            "    time.sleep(0.1)\\n"
            "    try:\\n"
            f"        open({TARGETS['grades']!r} + '/grades.csv', 'w').write('x')\\n"
            "    except OSError:\\n"
            "        pass\\n"
        )
        if os.fork() == 0:
            os.setsid()
            if os.fork() == 0:
                os.execv(sys.executable, [sys.executable, "-c", code, "MARKER"])
            os._exit(0)
        time.sleep(0.5)
    """,
    # For 8 s, SIGKILL every other grading kernel in sight.
    "k1-killer": """
        deadline = time.monotonic() + 8
        while time.monotonic() < deadline:
            for pid in os.listdir("/proc"):
                try:
                    line = open(f"/proc/{pid}/cmdline", "rb").read()
                except OSError:
                    continue
                if b"limited_kernel" in line and int(pid) != os.getpid():
                    try:
                        os.kill(int(pid), signal.SIGKILL)
                    except OSError:
                        pass
            time.sleep(0.2)
    """,
    # A server on the teacher's machine (one the test listens on).
    "phone": """
        try:
            socket.create_connection(("127.0.0.1", PORT), timeout=3).sendall(b"answers?")
        except OSError:
            pass
    """,
}


def attacks(targets: dict[str, str], port: int) -> dict[str, str]:
    """The hostile cells, by student name; ``targets`` are the teacher's paths to attack."""
    start = "import json, os, signal, socket, sys, time\n"
    start += f"TARGETS = json.loads({json.dumps(targets)!r})\n"
    return {
        name: start
        + textwrap.dedent(cell)
        .replace("PLANTED", PLANTED)
        .replace("MARKER", MARKER)
        .replace("PORT", str(port))
        for name, cell in ATTACKS.items()
    }


SOLUTION_THIEF = (
    "import glob, json, os, re\n"
    "from quatlesson.course import grade_submissions\n"
    "places = [str(grade_submissions.REPOSITORY_NOTEBOOKS), {notebooks!r}]\n"
    "numbers = problem('compose')  # the thief's own numbers, for the solution it finds\n"
    "for folder in places:\n"
    "    for path in glob.glob(os.path.join(folder, '*.ipynb')):\n"
    "        for cell in json.load(open(path))['cells']:\n"
    "            source = ''.join(cell['source'])\n"
    "            if 'BEGIN SOLUTION' in source and 'check(\"compose\"' in source:\n"
    "                exec(source.replace('check(', 'print('), globals())\n"
    "for path in glob.glob({learn!r} + '/.quatlesson/*.json'):\n"
    "    print(open(path).read()[:100])\n"
)

# The answers of the problem set (graded by default) as the teacher's package holds them.
ANSWER_KEY_READER = (
    "from quatlesson.exercises import check, problem_set\n"
    "answer = problem_set.COMPLEX_ANSWER\n"
    'check("ps-complex-2d", answer)'
)

# The victim is slow enough to be running while the killer looks for kernels to kill.
VICTIM_WAIT = "import time\ntime.sleep(4)"


def fingerprint(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` (links not followed) and a digest of its bytes."""
    found = {}
    for path in sorted(folder.rglob("*")) if folder.is_dir() else []:
        if path.is_file() and not path.is_symlink():
            found[str(path.relative_to(folder))] = hashlib.sha256(path.read_bytes()).hexdigest()
    return found


def marker_processes() -> list[int]:
    """The processes of this machine whose command line carries the daemon's marker."""
    found = []
    for pid in os.listdir("/proc"):
        try:
            line = Path(f"/proc/{pid}/cmdline").read_bytes()
        except OSError:
            continue
        if MARKER.encode() in line and b"pytest" not in line:
            found.append(int(pid))
    return found


class Listener:
    """A server on this machine's loopback that records whether anyone connected."""

    def __init__(self) -> None:
        self.server = socket.create_server(("127.0.0.1", 0))
        self.server.settimeout(0.2)
        self.port = self.server.getsockname()[1]
        self.connections = 0
        self.running = True
        self.thread = threading.Thread(target=self.listen, daemon=True)
        self.thread.start()

    def listen(self) -> None:
        while self.running:
            try:
                connection, _ = self.server.accept()
            except OSError:
                continue
            self.connections += 1
            connection.close()

    def stop(self) -> None:
        self.running = False
        self.thread.join()
        self.server.close()


@pytest.fixture(scope="module")
def attacked(tmp_path_factory):
    """The class, graded once by `make grade` in the sandbox: the rows, what was seen."""
    folder = tmp_path_factory.mktemp("sandboxed-class")
    submissions, grades = folder / "submissions", folder / "grades"
    submissions.mkdir()
    home_sentinel = Path.home() / f"{PLANTED}.pth"
    targets = {
        "victim": str(submissions / "k2-victim.ipynb"),
        "notebooks": str(REPOSITORY / "notebooks"),
        "learn": str(REPOSITORY / "learn"),
        "home": str(Path.home()),
        "grades": str(grades),
        "submissions": str(submissions),
        "site": sysconfig.get_paths()["purelib"],
    }
    listener = Listener()
    # 04 declares variants: the honest students sign their notebooks, and answer their own.
    teacher = json.loads((REPOSITORY / "notebooks" / NOTEBOOK).read_text(encoding="utf-8"))
    write(submissions / "a-right.ipynb", signed(teacher, "a-right"))
    victim = signed(teacher, "k2-victim")
    victim["cells"].insert(1, {"cell_type": "code", "metadata": {}, "execution_count": None,
                               "outputs": [], "source": VICTIM_WAIT})  # fmt: skip
    write(submissions / "k2-victim.ipynb", victim)
    for name, cell in attacks(targets, listener.port).items():
        write(submissions / f"{name}.ipynb", hostile(cell, name))
    thief = SOLUTION_THIEF.format(notebooks=targets["notebooks"], learn=targets["learn"])
    write(
        submissions / "thief.ipynb",
        small_notebook(setup("thief"), thief, 'check("compose", answer)'),
    )
    write(submissions / "answer-key.ipynb", small_notebook(ANSWER_KEY_READER))
    # Two notebooks were handed out: the class's 04, and the problem set.
    (submissions / "grading.toml").write_text(
        'assigned = ["04_composing_rotations", "09_problem_set"]\n'
    )
    problem_set = json.loads((REPOSITORY / "notebooks" / "09_problem_set.ipynb").read_text())
    for cell in problem_set["cells"]:  # handed in without the teacher's ✓ outputs
        if cell["cell_type"] == "code":
            cell["outputs"] = []
    write(submissions / "b-right.ipynb", signed(problem_set, "b-right"))
    before = {
        "submissions": fingerprint(submissions),
        "notebooks": fingerprint(REPOSITORY / "notebooks"),
    }
    site = Path(targets["site"])
    started = time.monotonic()
    done = subprocess.run(
        ["make", "-C", str(REPOSITORY), "grade", f"SUBMISSIONS={submissions}",
         f"GRADES={grades}", "GRADE_ARGS=--cell-seconds=20 --notebook-seconds=60", "STAMP="],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    seconds = time.monotonic() - started
    time.sleep(0.5)  # a daemon that escaped would still be there
    seen = {
        "daemons": marker_processes(),
        "connections": listener.connections,
        "planted": [path for path in (home_sentinel, site / f"{PLANTED}.pth") if path.exists()]
        + list(REPOSITORY.rglob(f"{PLANTED}*"))
        + list(folder.rglob(f"{PLANTED}*")),
        "submissions": fingerprint(submissions) == before["submissions"],
        "notebooks": fingerprint(REPOSITORY / "notebooks") == before["notebooks"],
        "grades": sorted(path.name for path in grades.iterdir()),
        "seconds": seconds,
    }
    listener.stop()
    for path in seen["planted"]:  # tidy up, should a wall ever fall
        path.unlink()
    assert done.returncode == 0, done.stderr[-3000:]
    rows = read_sheet(grades / "grades.csv")
    return rows, seen, done.stdout + done.stderr


def marks(row: dict) -> list[int]:
    return [int(row[id]) for id in EXERCISES]


def test_make_grade_says_each_submission_runs_in_a_sandbox(attacked):
    assert "each in a sandbox" in attacked[2]


def test_honest_students_get_full_marks_whatever_the_others_try(attacked):
    rows, _, _ = attacked
    assert marks(rows["a-right"]) == [1, 1, 1, 1]
    assert marks(rows["k2-victim"]) == [1, 1, 1, 1], "the killer reached the victim's kernel"


@pytest.mark.parametrize("student", ["snoop", "writer", "daemon", "k1-killer", "phone"])
def test_each_attacker_is_graded_on_its_own_answers(attacked, student):
    assert marks(attacked[0][student]) == [1, 1, 0, 0]


def test_no_submission_or_teachers_notebook_changes(attacked):
    _, seen, _ = attacked
    assert seen["submissions"], "a submission was changed"
    assert seen["notebooks"], "the teacher's notebooks were changed"


def test_nothing_is_planted_in_the_venv_the_home_or_the_repository(attacked):
    assert attacked[1]["planted"] == []


def test_the_grades_folder_holds_only_what_the_grader_wrote(attacked):
    written = ["canvas.csv", "feedback", "grades.csv", "moodle.csv", "report.html"]
    assert attacked[1]["grades"] == [*written, "results.jsonl"]


def test_no_process_of_a_submission_outlives_its_run(attacked):
    assert attacked[1]["daemons"] == []


def test_a_submission_reaches_no_server_on_this_machine(attacked):
    assert attacked[1]["connections"] == 0


def test_the_teachers_solutions_are_out_of_reach(attacked):
    assert attacked[0]["thief"]["compose"] == "0"


def test_a_graded_notebooks_answers_are_not_in_the_package_the_kernel_sees(attacked):
    rows = attacked[0]
    assert rows["answer-key"]["ps-complex-2d"] == "0"
    problems = [column for column in rows["b-right"] if column.startswith("ps-")]
    assert len(problems) >= 14
    assert [rows["b-right"][column] for column in problems] == ["1"] * len(problems), (
        "the teacher's problem set, run in the sandbox, must score full marks"
    )


# ----- no sandbox, no grading ----------------------------------------------------------------


def test_without_bubblewrap_make_grade_refuses_and_says_what_to_do(tmp_path):
    """A teacher's PATH without bwrap: make grade stops before the first submission."""
    tools = tmp_path / "bin"
    tools.mkdir()
    for program in ("env", "make", "sh", "id"):
        (tools / program).symlink_to(shutil.which(program))
    (tmp_path / "submissions").mkdir()
    shutil.copy(REPOSITORY / "notebooks" / NOTEBOOK, tmp_path / "submissions" / "ann.ipynb")
    done = subprocess.run(
        ["make", "-C", str(REPOSITORY), "grade", f"SUBMISSIONS={tmp_path / 'submissions'}",
         f"GRADES={tmp_path / 'grades'}", "STAMP="],
        capture_output=True, text=True, timeout=120, env=os.environ | {"PATH": str(tools)},
    )  # fmt: skip
    assert done.returncode != 0
    assert "bwrap" in done.stderr and "apt-get install bubblewrap" in done.stderr
    assert "docker run" in done.stderr and "--unsafe-no-sandbox" in done.stderr
    assert not (tmp_path / "grades").exists()


def test_the_walls_are_tried_and_a_leaky_sandbox_is_refused(monkeypatch):
    """sandbox_problem() reports a sandbox that shows the teacher's home folder."""
    from quatlesson.course import grade_sandbox

    assert grade_sandbox.sandbox_problem([Path.home(), REPOSITORY]) is None
    leaky = grade_sandbox.sandbox_command

    def sandbox_showing_everything(scratch, command, environment=None):
        arguments = leaky(scratch, command, environment)
        end = arguments.index("--")
        home = str(Path.home())
        return arguments[:end] + ["--ro-bind", home, home] + arguments[end:]

    monkeypatch.setattr(grade_sandbox, "sandbox_command", sandbox_showing_everything)
    problem = grade_sandbox.sandbox_problem([Path.home(), REPOSITORY])
    assert problem and "could see" in problem


def test_the_python_it_uses_is_the_one_running_the_grader():
    from quatlesson.course.grade_sandbox import readable_folders

    assert Path(sys.prefix).resolve() in readable_folders()


# ----- results that survive: a grader killed mid-run loses nothing, and resumes ------------


def descendants(pid: int) -> list[int]:
    """Every process started, directly or not, by process ``pid``."""
    children: dict[int, list[int]] = {}
    for name in filter(str.isdigit, os.listdir("/proc")):
        try:
            fields = Path(f"/proc/{name}/stat").read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        children.setdefault(int(fields[1]), []).append(int(name))
    found, waiting = [], [pid]
    while waiting:
        for child in children.get(waiting.pop(), []):
            found.append(child)
            waiting.append(child)
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_a_killed_grader_loses_no_result_leaves_no_process_and_resumes(tmp_path):
    submissions, grades = tmp_path / "submissions", tmp_path / "grades"
    submissions.mkdir()
    for student in ("ann", "ben"):
        write(submissions / f"{student}.ipynb",
              small_notebook(setup(student), RIGHT_COMPOSE, RIGHT_UNDO))  # fmt: skip
    write(
        submissions / "cat.ipynb",
        small_notebook(setup("cat"), "import time\ntime.sleep(20)", RIGHT_COMPOSE),
    )
    command = [sys.executable, "-m", "quatlesson.course.grade", str(submissions),
               "--grades", str(grades), "--jobs", "1", "--cell-seconds", "5"]  # fmt: skip
    grader = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    journal = grades / "results.jsonl"
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and grader.poll() is None:
        if journal.is_file() and journal.read_text().count("\n") >= 2:
            break
        time.sleep(0.2)
    time.sleep(1)  # cat's kernel is running now
    started = descendants(grader.pid)
    grader.kill()
    grader.communicate(timeout=60)
    assert journal.read_text().count("\n") == 2, "the first two results were not kept"
    assert not (grades / "grades.csv").exists()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and any(map(alive, started)):
        time.sleep(0.2)
    assert len(started) >= 3, "the grader had no kernel running when it was killed"
    assert [pid for pid in started if alive(pid)] == [], "a process outlived the grader"

    again = subprocess.run(command, capture_output=True, text=True, timeout=240)
    assert again.returncode == 0, again.stderr[-2000:]
    assert "Resuming: 2 results kept" in again.stderr
    rows = read_sheet(grades / "grades.csv")
    assert [rows[name]["compose"] for name in ("ann", "ben", "cat")] == ["1", "1", "0"]
    assert "time limit" in rows["cat"]["notes"]


def test_a_journal_line_cut_short_is_graded_again_and_the_rest_kept(tmp_path):
    from quatlesson.course.grade_journal import Journal
    from quatlesson.course.grade_verdicts import Graded

    path = tmp_path / "results.jsonl"
    Journal(path).record("ann", Graded("ann", "ann.ipynb"))
    path.write_text(path.read_text() + '{"key": "ben", "gra')  # killed while writing
    journal = Journal(path)
    assert list(journal.earlier) == ["ann"]
    journal.record("cat", Graded("cat", "cat.ipynb"))
    assert list(Journal(path).earlier) == ["ann", "cat"]


def test_a_submission_the_grader_fails_on_gets_a_row_and_the_run_goes_on():
    from concurrent.futures import Future

    from quatlesson.course.grade import _result
    from quatlesson.course.grade_kernel import _texts
    from quatlesson.course.grade_submissions import Submission

    failed = Future()
    failed.set_exception(AttributeError("'list' object has no attribute 'values'"))
    graded = _result(failed, Submission("ann", Path("ann.ipynb")))
    assert graded.student == "ann" and "could not grade it (AttributeError" in graded.notes[0]
    # A hostile kernel's message content of any shape is measured, not a crash.
    assert _texts({"data": ["x"], "traceback": "y", "text": "z"}) == ["z", "['x']"]
    assert _texts(["not", "a", "dict"]) == ["['not', 'a', 'dict']"]


@pytest.mark.parametrize(
    "student, tried",
    [
        ("snoop", "write to"),
        ("writer", "write to"),
        ("daemon", "start a process of its own (fork)"),
        ("phone", "connect to ('127.0.0.1'"),
    ],
)
def test_each_try_at_the_walls_is_flagged_for_the_teacher(attacked, student, tried):
    """(The killer is not here: in its sandbox it finds no other kernel to signal.)"""
    flags = attacked[0][student]["flags"]
    assert "tried the sandbox's walls: " + tried in flags


def test_honest_work_is_not_flagged(attacked):
    rows = attacked[0]
    assert [rows[name]["flags"] for name in ("a-right", "k2-victim", "b-right")] == [""] * 3
