"""Benchmark of the quatlesson core against scipy's ``Rotation``, side by side.

Run it as a script (it is not a test: timings depend on the machine)::

    .venv/bin/python benchmarks/bench_core.py

It measures three things, each against a target, and prints PASS or MISS:

1. rotating 1,000,000 points by one quaternion, ``q.rotate(points)`` against
   ``Rotation.apply``: quatlesson no slower than scipy (time ratio at most 1);
2. composing 10,000 quaternions one by one in a Python loop, ``q * total`` against
   scipy's ``r * total`` on single rotations: quatlesson at least 5 times faster;
3. the time ``import quatlesson`` adds over a bare ``import numpy``: each fresh
   interpreter imports numpy, then times ``import quatlesson``; under 30 ms. Measured
   twice: with bytecode cached, as on a student's machine after the first import (the
   cache goes to a temporary folder, not the project), and with
   ``PYTHONDONTWRITEBYTECODE=1`` (set on the course's build machine), where every
   import compiles quatlesson from source again.

Times 1 and 2 are the best of several repeats (``time.perf_counter``), the two
libraries taking turns so that a busy moment of the machine hits both alike; import
times are the median and the minimum over fresh interpreters.

Measured on 2026-12-14 (03:24-03:27 UTC), Linux x86-64, 2 cores, Python 3.11.7,
numpy 2.4.6 (OpenBLAS 0.3.31), scipy 1.17.1; three runs, load average 1.2-1.6 (other jobs
on the machine). Under heavy load (5-11) the rotate ratio ranged from 0.74 to 1.30::

    task                              quatlesson          scipy             ratio    target
    rotate 1,000,000 points           1.62-2.79 ms        1.62-2.73 ms      0.99-1.02x  <= 1x: tie
    compose 10,000 one by one         11.2-22.3 ms        148-270 ms        12.1-13.3x  >= 5x: PASS
                                      (1.1-2.2 us each)   (15-27 us each)
    import quatlesson after numpy     median 2.4-3.1 ms (bytecode cached)     < 30 ms: PASS
                                      median 8.7-11.6 ms (no bytecode cache)  < 30 ms: PASS

Rotating points is memory-bound: both read 24 MB and write 24 MB, so a tie is the limit;
``rotate`` gets there with one BLAS product ``(M @ p.T).T`` (``p @ M.T`` took twice as long).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion

POINTS = 1_000_000
COMPOSITIONS = 10_000
IMPORT_RUNS = 15


def best_times(ours: Callable[[], object], theirs: Callable[[], object], repeats: int):
    """The shortest of ``repeats`` runs of each action, in seconds, taking turns."""
    best_ours = best_theirs = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        ours()
        middle = time.perf_counter()
        theirs()
        end = time.perf_counter()
        best_ours = min(best_ours, middle - start)
        best_theirs = min(best_theirs, end - middle)
    return best_ours, best_theirs


def to_scipy(q: Quaternion) -> Rotation:
    """The same rotation in scipy, which stores the scalar last: [x, y, z, w]."""
    return Rotation.from_quat([q.x, q.y, q.z, q.w])


def bench_rotate_points(rng: np.random.Generator) -> tuple[float, float]:
    """Seconds to rotate POINTS points by one rotation: (quatlesson, scipy)."""
    points = rng.normal(size=(POINTS, 3))
    q = Quaternion.from_axis_angle((1, 2, 3), 0.7)
    r = to_scipy(q)
    assert np.allclose(q.rotate(points), r.apply(points))
    return best_times(lambda: q.rotate(points), lambda: r.apply(points), repeats=25)


def bench_compose(rng: np.random.Generator) -> tuple[float, float]:
    """Seconds to compose COMPOSITIONS rotations one by one: (quatlesson, scipy)."""
    axes = rng.normal(size=(COMPOSITIONS, 3))
    angles = rng.uniform(0, np.pi, size=COMPOSITIONS)
    quaternions = [Quaternion.from_axis_angle(a, t) for a, t in zip(axes, angles)]
    rotations = [to_scipy(q) for q in quaternions]

    def compose_quatlesson() -> Quaternion:
        total = Quaternion(1.0, 0.0, 0.0, 0.0)
        for q in quaternions:
            total = q * total
        return total

    def compose_scipy() -> Rotation:
        total = Rotation.identity()
        for r in rotations:
            total = r * total
        return total

    assert np.allclose(compose_quatlesson().to_matrix(), compose_scipy().as_matrix())
    return best_times(compose_quatlesson, compose_scipy, repeats=5)


def import_seconds(environment: dict[str, str]) -> tuple[float, float]:
    """In a fresh interpreter: seconds for ``import numpy``, then for ``import quatlesson``.

    The second figure is what quatlesson adds over numpy (which it imports first thing).
    """
    code = (
        "import time; start = time.perf_counter(); import numpy; "
        "middle = time.perf_counter(); import quatlesson; end = time.perf_counter(); "
        "print(middle - start, end - middle)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        env=environment,
    )
    numpy_seconds, extra_seconds = (float(word) for word in result.stdout.split())
    return numpy_seconds, extra_seconds


def verdict(passed: bool) -> str:
    return "PASS" if passed else "MISS"


def rotate_verdict(ratio: float) -> str:
    """PASS at most 1x; a ratio up to 1.05x is a tie within the noise of the timing."""
    if ratio <= 1.0:
        return "PASS"
    return "TIE (within 5%, MISS)" if ratio <= 1.05 else "MISS"


def milliseconds(seconds: float) -> str:
    return f"{seconds * 1e3:7.2f} ms"


def report_rotate(rng: np.random.Generator) -> None:
    ours, theirs = bench_rotate_points(rng)
    ratio = ours / theirs
    print(f"1. rotate {POINTS:,} points by one quaternion (best of 25)")
    print(f"   quatlesson q.rotate(points)   {milliseconds(ours)}")
    print(f"   scipy r.apply(points)         {milliseconds(theirs)}")
    print(
        f"   quatlesson / scipy            {ratio:7.2f}x the time"
        f"   target <= 1.00x   {rotate_verdict(ratio)}"
    )


def report_compose(rng: np.random.Generator) -> None:
    ours, theirs = bench_compose(rng)
    speedup = theirs / ours
    print(f"2. compose {COMPOSITIONS:,} rotations one by one in a Python loop (best of 5)")
    print(
        f"   quatlesson q * total          {milliseconds(ours)}"
        f"  ({ours / COMPOSITIONS * 1e6:.2f} us each)"
    )
    print(
        f"   scipy r * total               {milliseconds(theirs)}"
        f"  ({theirs / COMPOSITIONS * 1e6:.2f} us each)"
    )
    print(
        f"   quatlesson is                 {speedup:7.1f}x faster"
        f"      target >= 5x      {verdict(speedup >= 5)}"
    )


def report_import(title: str, environment: dict[str, str]) -> None:
    import_seconds(environment)  # a first run fills the bytecode cache, if there is one
    runs = [import_seconds(environment) for _ in range(IMPORT_RUNS)]
    numpy_times = [numpy_seconds for numpy_seconds, _ in runs]
    extra_times = [extra_seconds for _, extra_seconds in runs]
    extra = statistics.median(extra_times)
    print(f"   {title}")
    print(
        f"     import numpy                median {milliseconds(statistics.median(numpy_times))}"
        f", min {milliseconds(min(numpy_times))}"
    )
    print(
        f"     then import quatlesson      median {milliseconds(extra)}"
        f", min {milliseconds(min(extra_times))}   target < 30 ms   {verdict(extra < 0.030)}"
    )


def main() -> None:
    rng = np.random.default_rng(0)
    print(
        f"quatlesson core against scipy {scipy.__version__} Rotation "
        f"(numpy {np.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} cores)"
    )
    print()
    report_rotate(rng)
    print()
    report_compose(rng)
    print()
    print(f"3. import time in fresh interpreters ({IMPORT_RUNS} runs each)")
    with tempfile.TemporaryDirectory() as cache:
        cached = dict(os.environ, PYTHONPYCACHEPREFIX=cache)
        cached.pop("PYTHONDONTWRITEBYTECODE", None)
        report_import("bytecode cached (a student's machine)", cached)
    uncached = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    report_import("PYTHONDONTWRITEBYTECODE=1 (quatlesson compiled at every import)", uncached)


if __name__ == "__main__":
    main()
