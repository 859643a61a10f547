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


def main(arguments: list[str] | None = None) -> None:
    """Set the limits given on the command line, then run ipykernel with the rest of it."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--memory-mb", type=int, required=True)
    parser.add_argument("--file-mb", type=int, required=True)
    parser.add_argument("--cpu-seconds", type=int, required=True)
    parser.add_argument("--output-mb", type=float, default=0)
    limits, kernel_arguments = parser.parse_known_args(arguments)
    set_limits(limits.memory_mb, limits.file_mb, limits.cpu_seconds)
    os.environ[OUTPUT_CAP_VARIABLE] = str(int(limits.output_mb * 1_000_000))
    kernel_arguments += ["--IPKernelApp.outstream_class=" + __name__ + ".CappedOutStream"]
    from ipykernel.kernelapp import launch_new_instance

    launch_new_instance(argv=kernel_arguments)


if __name__ == "__main__":
    main(sys.argv[1:])
