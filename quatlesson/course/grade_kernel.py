"""Running one submitted notebook, top to bottom, in a fresh kernel with limits.

The notebook is copied into a scratch folder of its own, which is the kernel's working
folder, and deleted afterwards; nothing else is copied there. The kernel
(:mod:`quatlesson.course.limited_kernel`) has a memory limit and a minimal environment (no
tokens or passwords of the teacher's). From outside, the grader limits each cell's time,
the whole notebook's time and the size of the output it may send. After each exercise cell
that ran without an error, a probe cell (:mod:`quatlesson.course.grade_probe`) sends the
answer's value as JSON. What the notebook prints is never believed, and stored outputs are
never read: only errors, and the probe's JSON, are kept.

Examples
--------
>>> limits = Limits(cell_seconds=5)
>>> limits.cell_seconds, limits.memory_mb
(5, 2048)
"""

from __future__ import annotations

import json
import os
import queue
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from quatlesson.course.grade_probe import (
    ANSWER_MIME,
    CORRECT_MARK,
    FLAGS_MIME,
    read_flags_json,
    recorder_code,
    recording_code,
    tampering_probe_code,
)
from quatlesson.course.grade_sandbox import sandbox_command
from quatlesson.course.grade_submissions import exercise_calls
from quatlesson.course.limited_kernel import OUTPUT_CUT, WALL_MARK

KERNEL_NAME = "quatlesson-grader"

#: The only variables of the teacher's environment the kernel gets.
KEPT_ENVIRONMENT = ("PATH", "HOME", "LANG", "LC_ALL", "LC_CTYPE", "TZ")


@dataclass(frozen=True)
class Limits:
    """How much one submission may take: time per cell and per notebook (seconds), memory
    (MB of address space), output (MB sent by the kernel) and the size of a file it writes."""

    cell_seconds: float = 60
    notebook_seconds: float = 300
    memory_mb: int = 2048
    output_mb: float = 20
    file_mb: int = 100


@dataclass
class Run:
    """What running one notebook gave: per exercise id, the JSON of the answer recorded or
    the error its cell raised, and the exercises whose ``check`` call never ran; the notes
    on what went wrong; how long it took; for each code cell run, whether it printed the
    course's ✓; and the flags for the teacher (what the notebook changed of the checking).
    """

    answers: dict[str, str] = field(default_factory=dict)
    errors: dict[str, str] = field(default_factory=dict)
    not_reached: set[str] = field(default_factory=set)
    notes: list[str] = field(default_factory=list)
    stopped: str = ""
    seconds: float = 0.0
    ticked: list[bool] = field(default_factory=list)
    flags: list[str] = field(default_factory=list)

    def record(self, exercise_ids: list[str], error: str, answers: dict[str, str]) -> None:
        """Keep what one exercise cell gave, for each of its exercises: the error the cell
        raised; else the answer recorded (the last one recorded in the notebook counts);
        else, when none was ever recorded, that its ``check`` call did not run.

        Examples
        --------
        >>> run = Run()
        >>> run.record(["compose"], "", {"compose": "1"})
        >>> run.record(["compose", "undo-composition"], "", {})  # if False: check(...)
        >>> run.answers, run.not_reached
        ({'compose': '1'}, {'undo-composition'})
        """
        for id in exercise_ids:
            self.not_reached.discard(id)
            if error:
                self.answers.pop(id, None)
                self.errors[id] = error
            elif id in answers:
                self.errors.pop(id, None)
                self.answers[id] = answers[id]
            elif id not in self.answers and id not in self.errors:
                self.not_reached.add(id)


class Stopped(Exception):
    """The notebook had to be stopped (time, output, a dead kernel); the message says why."""


def write_kernel_spec(
    folder: Path, limits: Limits, sandbox: Path | None = None, package: Path | None = None
) -> Path:
    """Write the kernel spec of the limited kernel into ``folder``; return ``folder``.

    With ``sandbox`` (a scratch folder), the kernel runs inside the sandbox
    (:mod:`quatlesson.course.grade_sandbox`), able to write only there, and sees the
    course's package as ``package`` (the students' copy), if given.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     spec = write_kernel_spec(Path(folder), Limits(), sandbox=Path("/tmp/s"))
    ...     argv = json.loads((spec / KERNEL_NAME / "kernel.json").read_text())["argv"]
    >>> argv[0], "--memory-mb" in argv
    ('bwrap', True)
    """
    argv = [sys.executable, "-m", "quatlesson.course.limited_kernel"]
    argv += ["--memory-mb", str(limits.memory_mb), "--file-mb", str(limits.file_mb)]
    argv += ["--output-mb", str(limits.output_mb)]
    # CPU time as a last resort: the grader stops the notebook at its wall-clock limit.
    argv += ["--cpu-seconds", str(int(limits.notebook_seconds) + 30), "-f", "{connection_file}"]
    if sandbox is not None:
        # Inside, the kernel's parent is the sandbox's first process, not the grader:
        # ipykernel must not take that for its parent's death (the sandbox sees to that).
        argv = sandbox_command(sandbox, argv, {"JPY_PARENT_PID": "1"}, package)
    spec = {"argv": argv, "display_name": "quatlesson grader", "language": "python"}
    (folder / KERNEL_NAME).mkdir(parents=True, exist_ok=True)
    (folder / KERNEL_NAME / "kernel.json").write_text(json.dumps(spec, indent=1))
    return folder


def kernel_environment(scratch: Path) -> dict[str, str]:
    """The environment of a grading kernel: a few of the teacher's variables, one thread
    for numpy (kernels run side by side), a fixed hash seed, no compiled files written
    (an import of an out-of-date module would write its ``.pyc`` beside it, outside the
    scratch folder: a write the sandbox refuses and flags, and without the sandbox a write
    into the teacher's files), and the scratch folder as its home, for temporary files and
    for IPython's and matplotlib's settings.

    Examples
    --------
    >>> environment = kernel_environment(Path("/tmp/s"))
    >>> environment["HOME"], environment["PYTHONDONTWRITEBYTECODE"]
    ('/tmp/s', '1')
    """
    kept = {name: os.environ[name] for name in KEPT_ENVIRONMENT if name in os.environ}
    threads = {name: "1" for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")}
    folders = {"HOME": scratch, "TMPDIR": scratch, "MPLCONFIGDIR": scratch / MATPLOTLIB_FOLDER}
    folders |= {"IPYTHONDIR": scratch / ".ipython", "JUPYTER_RUNTIME_DIR": scratch}
    fixed = {"PYTHONHASHSEED": "0", "PYTHONDONTWRITEBYTECODE": "1"}
    return kept | threads | fixed | {k: str(v) for k, v in folders.items()}


#: The kernel's matplotlib folder, inside its scratch folder.
MATPLOTLIB_FOLDER = ".matplotlib"


def prepare_font_cache(folder: Path) -> Path:
    """Make matplotlib's font list once, in ``folder``, for every kernel to start from (a
    kernel whose home is a fresh scratch folder would otherwise make it again)."""
    environment = {"MPLCONFIGDIR": str(folder), "PATH": os.environ.get("PATH", "")}
    command = [sys.executable, "-c", "import matplotlib.font_manager"]
    subprocess.run(command, env=environment, capture_output=True, timeout=120, check=False)
    return folder


def run_notebook(
    path: Path, cells: list[str], limits: Limits, spec_folder: Path, sandboxed: bool = True
) -> Run:
    """Run ``cells`` (the code cells of the notebook at ``path``) in a fresh limited kernel,
    in the sandbox unless told otherwise, in a scratch copy of the notebook, and collect
    each exercise's answer or error.

    ``spec_folder`` is the grader's own temporary folder (never visible to a kernel): each
    run writes its kernel spec there, and may find there matplotlib's font list, in
    ``fonts`` (:func:`prepare_font_cache`), and the package as students get it, in
    ``package`` (:func:`~quatlesson.course.grade_sandbox.write_students_package`).
    """
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager

    run = Run()
    started = time.monotonic()
    scratch = Path(tempfile.mkdtemp(prefix="quatlesson-grade-"))
    own_spec = write_kernel_spec(
        Path(tempfile.mkdtemp(prefix="spec-", dir=spec_folder)),
        limits,
        sandbox=scratch if sandboxed else None,
        package=spec_folder / "package" if (spec_folder / "package").is_dir() else None,
    )
    # Unix sockets in the scratch folder: the sandbox has no network, not even loopback.
    manager = KernelManager(
        kernel_name=KERNEL_NAME,
        kernel_spec_manager=KernelSpecManager(kernel_dirs=[str(own_spec)]),
        transport="ipc",
        ip=str(scratch / "kernel"),
        connection_file=str(scratch / "connection.json"),
    )
    try:
        _fill_scratch(scratch, path, spec_folder / "fonts")
        # What the kernel writes to its own stdout is dropped; its stderr is kept, out of
        # its reach, for the tries at the sandbox's walls it reports (limited_kernel).
        with open(own_spec / "kernel-stderr.txt", "wb") as stderr:
            manager.start_kernel(
                cwd=str(scratch),
                env=kernel_environment(scratch),
                stdout=subprocess.DEVNULL,
                stderr=stderr,
            )
        client = manager.client()
        client.start_channels()
        try:
            client.wait_for_ready(timeout=60)
            _run_cells(client, manager, cells, limits, run, started)
        finally:
            client.stop_channels()
    except Stopped as reason:
        run.stopped = str(reason)
    except RuntimeError as error:  # the kernel did not start or died while starting
        run.stopped = f"the kernel did not start ({error})"
    finally:
        # Kills its whole process group; in the sandbox, every process it started dies with it.
        manager.shutdown_kernel(now=True)
        manager.cleanup_resources()
        run.flags += walls_tried(own_spec / "kernel-stderr.txt")
        shutil.rmtree(scratch, ignore_errors=True)  # the student may have emptied it already
        shutil.rmtree(own_spec, ignore_errors=True)
    run.seconds = time.monotonic() - started
    return run


def walls_tried(stderr: Path, most_bytes: int = 65_536) -> list[str]:
    """The flags for the tries at the sandbox's walls the kernel reported on its stderr.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     log = Path(folder) / "stderr.txt"
    ...     _ = log.write_text(f"noise\\n{WALL_MARK} connect to ('127.0.0.1', 80)\\n")
    ...     walls_tried(log)
    ["tried the sandbox's walls: connect to ('127.0.0.1', 80)"]
    """
    try:
        with open(stderr, "rb") as opened:
            text = opened.read(most_bytes).decode("utf-8", "replace")
    except OSError:
        return []
    marked = [line for line in text.splitlines() if line.startswith(WALL_MARK)]
    return [f"tried the sandbox's walls: {line.removeprefix(WALL_MARK).strip()}" for line in marked]


def _fill_scratch(scratch: Path, notebook: Path, fonts: Path) -> None:
    """Put in the scratch folder what the kernel may have: the notebook's copy, and a copy
    of matplotlib's font list when the grader made one."""
    shutil.copyfile(notebook, scratch / notebook.name, follow_symlinks=False)
    (scratch / MATPLOTLIB_FOLDER).mkdir()
    for font_list in fonts.glob("fontlist-*.json") if fonts.is_dir() else []:
        shutil.copyfile(font_list, scratch / MATPLOTLIB_FOLDER / font_list.name)


def _run_cells(client, manager, cells, limits: Limits, run: Run, started: float) -> None:
    """The grader's recorder first, then each cell with its answers recorded, then the
    grader's look at what the notebook changed (:mod:`quatlesson.course.grade_probe`)."""
    budget = _OutputBudget(limits.output_mb)
    where = "the grader's first cell"
    try:
        setup = _execute(client, manager, recorder_code(), _deadline(limits, started), budget)
        if setup.error:
            run.notes.append(f"the grader's recorder did not start: {setup.error}")
        for number, code in enumerate(cells, start=1):
            where = f"code cell {number}"
            deadline = _deadline(limits, started)
            output = _execute(client, manager, recording_code(code), deadline, budget)
            exercise_ids = list(dict.fromkeys(id for id, _ in exercise_calls(code)))
            run.record(exercise_ids, output.error, output.answers)
            run.ticked.append(output.ticked)
            if output.error and not exercise_ids:
                run.notes.append(f"{where}: {output.error}")
        where = "the grader's last cell"
        deadline = _deadline(limits, started)
        run.flags += _execute(client, manager, tampering_probe_code(), deadline, budget).flags
    except Stopped as reason:
        raise Stopped(f"stopped at {where}: {reason}") from None


def _deadline(limits: Limits, started: float) -> float:
    """When the next cell must be done by: its own time limit, or the notebook's."""
    return min(time.monotonic() + limits.cell_seconds, started + limits.notebook_seconds)


@dataclass
class _CellOutput:
    """What the kernel sent while it ran one cell, of what the grader reads."""

    error: str = ""
    answers: dict[str, str] = field(default_factory=dict)
    flags: list[str] = field(default_factory=list)
    ticked: bool = False


class _OutputBudget:
    """Counts the characters of output a kernel sends; past the limit the notebook stops."""

    def __init__(self, megabytes: float) -> None:
        self.left = megabytes * 1_000_000
        self.megabytes = megabytes

    def spend(self, content: dict) -> None:
        self.left -= sum(len(value) for value in _texts(content))
        if self.left < 0:
            self.exhausted()

    def exhausted(self) -> None:
        raise Stopped(f"it printed more than {self.megabytes:g} MB of output")


def _texts(content: object) -> list[str]:
    """The texts of a message's content, whatever shape a hostile kernel gave it."""
    if not isinstance(content, dict):
        return [str(content)]
    traceback, data = content.get("traceback", []), content.get("data", {})
    texts = [content.get("text", "")] + (traceback if isinstance(traceback, list) else [])
    texts += [str(value) for value in data.values()] if isinstance(data, dict) else [str(data)]
    return [text for text in texts if isinstance(text, str)]


def _execute(client, manager, code: str, deadline: float, budget: _OutputBudget) -> _CellOutput:
    """Run ``code``; return its error (as "Name: message", or ""), the answers the recorder
    sent (JSON, by exercise id), the flags the grader's probe sent, and whether it printed
    the course's ✓."""
    message_id = client.execute(code, allow_stdin=False)
    output = _CellOutput()
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            raise Stopped("it ran past the time limit")
        try:
            message = client.get_iopub_msg(timeout=min(left, 0.5))
        except queue.Empty:
            if not manager.is_alive():
                raise Stopped("the kernel died (the code crashed or exited Python)") from None
            continue
        if message["parent_header"].get("msg_id") != message_id:
            continue
        kind, content = message["msg_type"], message["content"]
        budget.spend(content)
        if kind == "stream" and OUTPUT_CUT in content.get("text", ""):
            budget.exhausted()
        if kind == "status" and content.get("execution_state") == "idle":
            return output
        _keep(output, kind, content)


def _keep(output: _CellOutput, kind: str, content: dict) -> None:
    """Keep from one message what the grader reads. The kernel is the student's: any part
    of the message may be of any type."""
    if kind == "error":
        error = f"{content.get('ename', 'Error')}: {content.get('evalue', '')}"
        output.error = error.removesuffix(": ")[:300]
    output.ticked = output.ticked or any(CORRECT_MARK in text for text in _texts(content))
    data = content.get("data")
    if kind != "display_data" or not isinstance(data, dict):
        return
    if isinstance(data.get(FLAGS_MIME), str):
        output.flags += read_flags_json(data[FLAGS_MIME])
    metadata = content.get("metadata")
    about = metadata.get(ANSWER_MIME) if isinstance(metadata, dict) else None
    exercise = about.get("exercise") if isinstance(about, dict) else None
    if isinstance(exercise, str) and isinstance(data.get(ANSWER_MIME), str):
        output.answers[exercise] = data[ANSWER_MIME]
