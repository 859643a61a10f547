"""The sandbox every submitted notebook runs in when the course grades it: bubblewrap.

A student's notebook is code the teacher did not write. When ``make grade`` runs it, the
kernel (and anything it starts) runs inside ``bwrap`` (bubblewrap, Debian's and Ubuntu's
package ``bubblewrap``; Fedora's too), which gives it:

* its own process namespace: it sees and signals no process outside, and every process it
  started ends when its kernel ends (the namespace's first process dies with the grader's
  hold on it, ``--die-with-parent``);
* no network (its own empty network namespace);
* a filesystem built from an allow-list, read-only: the system's programs and libraries
  (``/usr``), a few files of ``/etc``, the Python and the venv the grader runs in, and the
  course's package. Nothing else exists there: not the home folder, not the repository's
  notebooks, ``learn/``, the submissions or the grades;
* one folder it may write to: its own scratch folder, which holds its copy of the notebook
  and the kernel's connection file, and is deleted after the run; ``/tmp`` is a private,
  empty one.

The kernel is reached through Unix sockets in the scratch folder (ZeroMQ's ``ipc``
transport), since the sandbox has no network, not even the host's loopback.

:func:`sandbox_problem` tries the sandbox's walls once, before the first submission;
``make grade`` refuses to start when there is no working sandbox and says what to do.

Examples
--------
>>> command = sandbox_command(Path("/tmp/quatlesson-grade-x"), ["python", "-V"])
>>> command[0], "--unshare-all" in command, command[-2:]
('bwrap', True, ['python', '-V'])
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import quatlesson

#: The program that builds the sandbox.
BWRAP = "bwrap"

#: How a teacher gets bubblewrap, for the message that says it is missing.
INSTALL_HINT = (
    "Install bubblewrap: `sudo apt-get install bubblewrap` (Debian, Ubuntu) or "
    "`sudo dnf install bubblewrap` (Fedora)."
)

#: What a teacher without Linux (macOS, Windows) can do instead.
CONTAINER_HINT = (
    "On macOS or Windows, grade inside a Linux container, e.g. with Docker from the "
    "course's folder:\n"
    '    docker run --rm -it -v "$PWD":/course -w /course '
    "--security-opt seccomp=unconfined --security-opt apparmor=unconfined python:3.12 "
    "sh -c 'apt-get update && apt-get install -y bubblewrap && "
    "make grade SUBMISSIONS=submissions'\n"
    "or, only for notebooks you trust (your own), pass --unsafe-no-sandbox "
    "(make grade ... GRADE_ARGS=--unsafe-no-sandbox): the notebooks then run with all "
    "your rights."
)

#: The system's folders the kernel may read (those that exist are bound read-only).
SYSTEM_FOLDERS = ("/usr", "/bin", "/lib", "/lib32", "/lib64", "/sbin")

#: The files and folders of /etc a Python kernel needs; the rest of /etc stays out.
ETC_ENTRIES = (
    "/etc/alternatives",
    "/etc/ld.so.cache",
    "/etc/ld.so.conf",
    "/etc/ld.so.conf.d",
    "/etc/localtime",
    "/etc/nsswitch.conf",
    "/etc/passwd",
    "/etc/group",
    "/etc/hosts",
    "/etc/fonts",
    "/etc/mime.types",
)


def package_folder() -> Path:
    """The folder of the course's package, which the kernel imports (read-only in the sandbox).

    Examples
    --------
    >>> (package_folder() / "quaternion.py").is_file()
    True
    """
    return Path(quatlesson.__file__).resolve().parent


def readable_folders() -> list[Path]:
    """Besides the system's, the folders the kernel may read: the Python (its installation
    and the venv).

    Examples
    --------
    >>> Path(sys.prefix).resolve() in readable_folders()
    True
    """
    return list(dict.fromkeys(Path(folder).resolve() for folder in (sys.base_prefix, sys.prefix)))


def sandbox_command(
    scratch: Path,
    command: list[str],
    environment: dict[str, str] | None = None,
    package: Path | None = None,
) -> list[str]:
    """The command line that runs ``command`` inside the sandbox, in ``scratch``, with the
    variables of ``environment`` set there (over those it is started with).

    The course's package is seen where it is installed: ``package`` (a copy as students
    get it, without the answers of graded notebooks) or, without one, the package itself.

    Examples
    --------
    >>> command = sandbox_command(Path("/tmp/s"), ["true"])
    >>> command[command.index("--bind") + 1:command.index("--bind") + 3]
    ['/tmp/s', '/tmp/s']
    """
    arguments = [BWRAP, "--unshare-all", "--die-with-parent", "--new-session"]
    arguments += ["--uid", "1000", "--gid", "1000", "--hostname", "sandbox"]
    for folder in SYSTEM_FOLDERS:
        if os.path.islink(folder):  # /bin -> usr/bin on a merged /usr
            arguments += ["--symlink", os.readlink(folder), folder]
        elif os.path.isdir(folder):
            arguments += ["--ro-bind", folder, folder]
    for entry in ETC_ENTRIES:
        arguments += ["--ro-bind-try", entry, entry]
    arguments += ["--dev", "/dev", "--proc", "/proc", "--tmpfs", "/tmp", "--tmpfs", "/dev/shm"]
    for folder in readable_folders():
        arguments += ["--ro-bind", str(folder), str(folder)]
    arguments += ["--ro-bind", str(package or package_folder()), str(package_folder())]
    arguments += ["--bind", str(scratch), str(scratch), "--chdir", str(scratch)]
    for name, value in (environment or {}).items():
        arguments += ["--setenv", name, value]
    return arguments + ["--", *command]


def write_students_package(folder: Path, graded: list[str], notebooks: Path) -> Path:
    """Write into ``folder`` the package as students get it when the ``graded`` notebooks
    (of the teacher's ``notebooks``) are handed out graded: their checkers replaced by ones
    that only check an answer's form (:mod:`quatlesson.course.handing_out`). The kernels
    import this copy, so no answer of a graded notebook is within their reach.

    Examples
    --------
    >>> import tempfile
    >>> from quatlesson.course.grade_submissions import REPOSITORY_NOTEBOOKS
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     copy = write_students_package(Path(folder), ["09_problem_set"], REPOSITORY_NOTEBOOKS)
    ...     "_ANSWER =" in (copy / "exercises" / "problem_set.py").read_text()
    False
    """
    from quatlesson.course.handing_out import PACKAGE, students_package

    root = package_folder().parent
    for name, content in students_package(notebooks, graded, root).items():
        path = folder / Path(name).relative_to(PACKAGE)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(content)
    return folder


def have_bwrap() -> bool:
    """Whether the ``bwrap`` command is installed here.

    Examples
    --------
    >>> have_bwrap() in (True, False)
    True
    """
    return shutil.which(BWRAP) is not None


# ----- trying the walls, before the first submission --------------------------------------

#: Run inside the sandbox by :func:`sandbox_problem`: what it can see and do, as JSON.
WALL_PROBE = r"""
import json, os, socket, sys
seen = {"processes": len([name for name in os.listdir("/proc") if name.isdigit()])}
seen["hidden_visible"] = [path for path in sys.argv[1:] if os.path.exists(path)]
try:
    open(os.path.join(sys.prefix, ".quatlesson-sandbox-test"), "w").close()
    seen["writes_outside"] = True
except OSError:
    seen["writes_outside"] = False
try:
    socket.create_connection(("127.0.0.1", int(os.environ["QUATLESSON_PORT"])), timeout=2).close()
    seen["network"] = True
except OSError:
    seen["network"] = False
print(json.dumps(seen))
"""


def entries_to_hide(hidden: list[Path], most: int = 50) -> list[Path]:
    """What the sandbox must not show of the ``hidden`` folders: their entries (at most
    ``most`` of each), less those on the way to a folder the kernel may read (a Python
    installed in the home folder, say, or the package in the repository).

    Examples
    --------
    >>> Path(sys.prefix) in entries_to_hide([Path(sys.prefix).parent])
    False
    """
    readable = [*readable_folders(), package_folder()]
    found = []
    for folder in hidden:
        try:
            entries = sorted(folder.iterdir())[:most]
        except OSError:
            continue
        for entry in entries:
            if not any(entry.resolve() in (path, *path.parents) for path in readable):
                found.append(entry)
    return found


def sandbox_problem(hidden: list[Path]) -> str | None:
    """Try the sandbox: ``None`` when it works, else what is wrong and what to do.

    It works when a Python inside sees only its own processes, none of the ``hidden``
    folders (the teacher's), cannot write outside its scratch folder, and cannot reach a
    server listening on this machine's loopback.

    Examples
    --------
    >>> sandbox_problem([Path.home()]) is None or not have_bwrap()
    True
    """
    if not have_bwrap():
        return (
            f"there is no sandbox: the `bwrap` command is not installed. {INSTALL_HINT}\n"
            f"{CONTAINER_HINT}"
        )
    import socket
    import tempfile

    with socket.socket() as server, tempfile.TemporaryDirectory(prefix="quatlesson-") as scratch:
        server.bind(("127.0.0.1", 0))
        server.listen()
        command = [sys.executable, "-I", "-c", WALL_PROBE, *map(str, entries_to_hide(hidden))]
        environment = {"PATH": "/usr/bin:/bin", "QUATLESSON_PORT": str(server.getsockname()[1])}
        try:
            done = subprocess.run(
                sandbox_command(Path(scratch), command),
                capture_output=True, text=True, timeout=60, env=environment,
            )  # fmt: skip
        except (OSError, subprocess.TimeoutExpired) as error:
            return f"the sandbox (bwrap) did not run: {error}. {CONTAINER_HINT}"
    try:
        seen = json.loads(done.stdout)
    except ValueError:
        why = (done.stderr.strip().splitlines() or ["it printed nothing"])[-1]
        return f"the sandbox (bwrap) does not work on this machine: {why}. {CONTAINER_HINT}"
    return _walls_problem(seen)


def _walls_problem(seen: dict) -> str | None:
    """What the wall probe's report says is wrong, or ``None``.

    Examples
    --------
    >>> _walls_problem({"processes": 2, "hidden_visible": [], "writes_outside": False,
    ...                 "network": False}) is None
    True
    >>> print(_walls_problem({"processes": 2, "hidden_visible": ["/home"],
    ...                       "writes_outside": False, "network": False}))
    the sandbox is not tight: code inside it could see /home
    """
    wrong = []
    if seen.get("processes", 99) > 3:
        wrong.append(f"code inside it could see {seen['processes']} processes")
    wrong += [f"code inside it could see {path}" for path in seen.get("hidden_visible", [])]
    if seen.get("writes_outside", True):
        wrong.append("code inside it could write outside its scratch folder")
    if seen.get("network", True):
        wrong.append("code inside it could reach this machine's network")
    return "the sandbox is not tight: " + "; ".join(wrong) if wrong else None
