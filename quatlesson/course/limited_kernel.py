"""A Python kernel with limits, for running a student's notebook when grading.

``python -m quatlesson.course.limited_kernel --memory-mb 2048 --file-mb 100 -f CONNECTION``
sets the limits on its own process with ``resource.setrlimit``, then starts the ordinary
IPython kernel (ipykernel) in the same process, so the student's code runs under them:

* memory (address space): a cell that asks for more gets ``MemoryError``;
* the size of any file it writes;
* CPU time, so a kernel the grader lost track of still stops;
* printed output: past ``--output-mb`` characters, what the notebook prints is dropped and
  :data:`OUTPUT_CUT` is printed once, so a flood of output cannot fill the kernel's memory
  faster than the grader reads it (which depends on how busy the machine is).

The grader (:mod:`quatlesson.course.grade_kernel`) starts it through a kernel spec of its
own and adds the limits on time and output size, which it measures from outside.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys

from ipykernel.iostream import OutStream

MEBIBYTE = 1024 * 1024

#: Printed once by a kernel whose output reached its cap; the grader stops the notebook then.
OUTPUT_CUT = "[quatlesson grader: output cut here, past the limit]"

#: The environment variable carrying the cap, in characters (0: no cap).
OUTPUT_CAP_VARIABLE = "QUATLESSON_GRADER_OUTPUT_CAP"


class CappedOutStream(OutStream):
    """The kernel's stdout and stderr, dropping what is written past the output cap.

    Examples
    --------
    >>> issubclass(CappedOutStream, OutStream)
    True
    """

    written = 0

    def write(self, string: str) -> int:
        cap = int(os.environ.get(OUTPUT_CAP_VARIABLE, "0"))
        if not cap or not isinstance(string, str):
            return super().write(string)
        if self.written >= cap:
            return len(string)  # past the cap: dropped, not kept in memory
        kept = string[: cap - self.written]
        self.written += len(string)
        super().write(kept)
        if self.written >= cap:
            super().write(f"\n{OUTPUT_CUT}\n")
            self.flush()
        return len(string)


def set_limits(memory_mb: int, file_mb: int, cpu_seconds: int) -> None:
    """Limit this process (and what it starts) to ``memory_mb`` of address space, files of
    ``file_mb`` at most, and ``cpu_seconds`` of CPU time.

    Examples
    --------
    >>> import resource
    >>> before = resource.getrlimit(resource.RLIMIT_AS)
    >>> before[0] == resource.RLIM_INFINITY or before[0] > 0
    True
    """
    for limit, value in (
        (resource.RLIMIT_AS, memory_mb * MEBIBYTE),
        (resource.RLIMIT_FSIZE, file_mb * MEBIBYTE),
        (resource.RLIMIT_CPU, cpu_seconds),
    ):
        _soft, hard = resource.getrlimit(limit)
        # A limit can only be lowered below the hard one, never raised above it.
        if hard != resource.RLIM_INFINITY:
            value = min(value, hard)
        resource.setrlimit(limit, (value, hard))


#: Starts each line the kernel writes to its own stderr about a try at the sandbox's walls.
WALL_MARK = "[quatlesson sandbox wall]"

#: Where the kernel may write: its scratch folder (its working folder) and these.
WRITABLE = ("/tmp/", "/dev/null", "/dev/shm/")

WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_TRUNC


def wall_try(event: str, args: tuple, scratch: str) -> str | None:
    """What an audit event of the kernel tries that the sandbox forbids, or ``None``: to
    write outside its scratch folder, to connect to a network address, to signal another
    process, to start a process of its own (fork).

    Examples
    --------
    >>> wall_try("open", ("/home/teacher/grades.csv", "w", os.O_WRONLY), "/tmp/s")
    "write to '/home/teacher/grades.csv'"
    >>> wall_try("open", ("/tmp/s/notes.txt", "w", os.O_WRONLY), "/tmp/s") is None
    True
    >>> wall_try("open", ("/tmp/no-such-folder/x.ipynb", "w", os.O_WRONLY), "/tmp/s")
    "write to '/tmp/no-such-folder/x.ipynb'"
    >>> wall_try("socket.connect", (None, ("127.0.0.1", 8888)), "/tmp/s")
    "connect to ('127.0.0.1', 8888)"
    """
    if event == "open" and len(args) >= 3 and isinstance(args[2], int):
        path = args[0]
        if isinstance(path, (str, bytes)) and args[2] & WRITE_FLAGS:
            where = os.path.abspath(os.fsdecode(path))
            if where.startswith(scratch.rstrip("/") + "/"):
                return None
            # The private /tmp is the kernel's own, but a folder there it never made is the
            # name of one outside the sandbox.
            if where.startswith(WRITABLE) and os.path.isdir(os.path.dirname(where)):
                return None
            return f"write to {where!r}"
    elif event == "socket.connect" and len(args) >= 2 and isinstance(args[1], tuple):
        return f"connect to {args[1]!r}"
    elif event == "os.kill" and args and args[0] != os.getpid():
        return f"signal process {args[0]}"
    elif event in ("os.fork", "os.forkpty"):
        return "start a process of its own (fork)"
    return None


def watch_the_walls(scratch: str, most: int = 20) -> None:
    """Write to this process's own stderr (the grader reads it; the notebook does not see
    it) each different thing the kernel's code tries that the sandbox forbids, up to
    ``most`` of them. Python's audit hooks cannot be removed once added."""
    seen: set[str] = set()

    def hook(event: str, args: tuple) -> None:
        if len(seen) >= most or not (event == "open" or event.startswith(("os.", "socket."))):
            return
        tried = wall_try(event, args, scratch)
        if tried and tried not in seen:
            seen.add(tried)
            try:
                os.write(2, f"{WALL_MARK} {tried}\n".encode("utf-8", "replace"))
            except OSError:
                pass  # its stderr closed: nothing more is reported

    sys.addaudithook(hook)


def main(arguments: list[str] | None = None) -> None:
    """Set the limits given on the command line, then run ipykernel with the rest of it."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--memory-mb", type=int, required=True)
    parser.add_argument("--file-mb", type=int, required=True)
    parser.add_argument("--cpu-seconds", type=int, required=True)
    parser.add_argument("--output-mb", type=float, default=0)
    limits, kernel_arguments = parser.parse_known_args(arguments)
    set_limits(limits.memory_mb, limits.file_mb, limits.cpu_seconds)
    watch_the_walls(os.getcwd())  # the grader starts the kernel in its scratch folder
    os.environ[OUTPUT_CAP_VARIABLE] = str(int(limits.output_mb * 1_000_000))
    kernel_arguments += ["--IPKernelApp.outstream_class=" + __name__ + ".CappedOutStream"]
    from ipykernel.kernelapp import launch_new_instance

    launch_new_instance(argv=kernel_arguments)


if __name__ == "__main__":
    main(sys.argv[1:])
