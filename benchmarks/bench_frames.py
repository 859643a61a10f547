"""How long one frame of each widget view takes: the update plus a full redraw to PNG.

A slider feels immediate when a frame takes well under 100 ms for a 2D view and under
150 ms for a 3D one. For each view this script moves it through a series of values and
times, per frame, ``view.update(**values)`` followed by a complete Agg render to PNG at
the widgets' resolution (exactly what an inline widget does on each slider step).

It prints, per frame: the median and best wall-clock time, and the median CPU time of
this process; and, as "live", the median time of the frame a widget really sends while its
slider moves (only what moved redrawn on a kept background, saved as JPEG: see
``quatlesson/widgets/live.py``). On a busy machine the wall clock includes waiting for a
processor; the CPU time is closer to what the frame costs. The first line is a yardstick:
matplotlib's simplest figure (one line, default axes) drawn the same way, so a view's
figures can be read relative to what any matplotlib figure costs on this machine today.

Usage: python benchmarks/bench_frames.py

To add a view, append one line to VIEWS: a name, "2D" or "3D", a function making the
view (anything with ``.figure`` and ``.update(**values)``), and the values to step through.
"""

from __future__ import annotations

import statistics
import time

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from quatlesson import Quaternion  # noqa: E402
from quatlesson.plotting import figure_png, plot_rotation  # noqa: E402
from quatlesson.widgets import PICTURE_DPI, plane_frame, products_frame  # noqa: E402
from quatlesson.widgets.animation import path_frame, step_angle_frame  # noqa: E402
from quatlesson.widgets.composition import composition_frame  # noqa: E402
from quatlesson.widgets.gimbal import gimbal_frame  # noqa: E402
from quatlesson.widgets.gimbal_rings import gimbal_rings_frame  # noqa: E402
from quatlesson.widgets.increments import increments_frame  # noqa: E402
from quatlesson.widgets.live import LivePicture  # noqa: E402
from quatlesson.widgets.rotation import reading_frame, rotation_frame  # noqa: E402
from quatlesson.widgets.sphere import sphere_frame  # noqa: E402
from quatlesson.widgets.vectors import dot_cross_frame  # noqa: E402

TARGET_MS = {"2D": 100.0, "3D": 150.0}

ANGLES = range(0, 360, 10)

VIEWS = [
    (
        "01 plane (angle slider)",
        "2D",
        lambda: plane_frame(0, degrees=True),
        [{"angle": a} for a in ANGLES],
    ),
    (
        "02 products (8 sliders)",
        "2D",
        lambda: products_frame((1, 2, 0, 0), (3, 0, 4, 0)),
        [{"p": (1, n % 5, 0, 0), "q": (3, 0, 4, n % 3)} for n in range(36)],
    ),
    (
        "plotting.plot_rotation (3D F + axis)",
        "3D",
        lambda: plot_rotation(Quaternion(1, 0, 0, 0)),
        [{"q": Quaternion.from_axis_angle((1, 1, 0), a, degrees=True)} for a in ANGLES],
    ),
    (
        "00 dot and cross products",
        "3D",
        lambda: dot_cross_frame(0),
        [{"angle": a % 180} for a in ANGLES],
    ),  # noqa: E501
    (
        "03 axis-angle (F, point, arc)",
        "3D",
        lambda: rotation_frame(30, 20, 0),
        [{"azimuth": 30, "elevation": 20, "angle": a} for a in ANGLES],
    ),  # noqa: E501
    (
        "05 reading (4 sliders)",
        "3D",
        lambda: reading_frame(1, 0, 0, 0),
        [{"w": 1.0, "x": 0.0, "y": (a % 100) / 100, "z": 0.5} for a in ANGLES],
    ),  # noqa: E501
    (
        "04 composition (two panels)",
        "3D",
        lambda: composition_frame("x", 90, "y", 0),
        [{"axis1": "x", "angle1": 90, "axis2": "y", "angle2": a} for a in ANGLES],
    ),  # noqa: E501
    (
        "06 step angle (Play, 10 frames/s)",
        "3D",
        lambda: step_angle_frame(0),
        [{"frame": n} for n in range(37)],
    ),  # noqa: E501
    (
        "06 the 3-sphere (two panels)",
        "3D",
        lambda: sphere_frame(0),
        [{"angle": 2 * a - 360, "azimuth": 30, "elevation": 30} for a in ANGLES],
    ),
    (
        "07 path (Play, 10 frames/s)",
        "3D",
        lambda: path_frame("Euler angles", 0),
        [{"method": "Euler angles", "frame": n} for n in range(51)],
    ),  # noqa: E501
    (
        "07 gimbal (3 sliders)",
        "3D",
        lambda: gimbal_frame(0, 90, 0),
        [{"yaw": a, "pitch": 90, "roll": 0} for a in ANGLES],
    ),  # noqa: E501
    (
        "07 gimbal rings (3 sliders)",
        "3D",
        lambda: gimbal_rings_frame(0, 0, 0),
        [{"yaw": 30, "pitch": (a % 180) - 90, "roll": a - 180} for a in ANGLES],
    ),
    (
        "08 increments, local vs global (two panels)",
        "3D",
        lambda: increments_frame(60, 0),
        [{"tilt": 60, "turn": a - 180} for a in ANGLES],
    ),
]


class SimplestFigure:
    """The yardstick: one line in default axes, the size of a 2D view."""

    def __init__(self) -> None:
        self.figure = plt.figure(figsize=(4.5, 4.5))
        (self.line,) = self.figure.add_subplot().plot([0, 1], [0, 1])

    def update(self, slope: float) -> None:
        self.line.set_ydata([0, slope])


def time_view(make, steps: list[dict]) -> tuple[float, float, float, float, float]:
    """(first frame, median frame, best frame, median CPU per frame, median live frame), ms.

    A frame is drawn in full (``figure_png``, a still picture); a live frame is what a
    widget sends while its slider moves (``LivePicture.jpeg``, on a kept background).
    """
    start = time.perf_counter()
    view = make()
    figure_png(view.figure, dpi=PICTURE_DPI)
    first = (time.perf_counter() - start) * 1000
    times, cpu_times, live_times = [], [], []
    live = LivePicture(view.figure, dpi=PICTURE_DPI)
    for values in steps:
        start, cpu_start = time.perf_counter(), time.process_time()
        view.update(**values)
        figure_png(view.figure, dpi=PICTURE_DPI)
        times.append((time.perf_counter() - start) * 1000)
        cpu_times.append((time.process_time() - cpu_start) * 1000)
        start = time.perf_counter()
        view.update(**values)
        live.jpeg()
        live_times.append((time.perf_counter() - start) * 1000)
    plt.close(view.figure)
    medians = (statistics.median(times), min(times), statistics.median(cpu_times))
    return first, *medians, statistics.median(live_times[1:])


def report(name: str, kind: str, timings: tuple[float, float, float, float, float]) -> None:
    first, median, best, cpu, live = timings
    target = TARGET_MS.get(kind)
    verdict = (
        "" if target is None else f"  < {target:.0f} ms: {'ok' if median < target else 'SLOW'}"
    )
    print(
        f"{name:40} {kind:4} {first:7.1f}ms {median:7.1f}ms {best:7.1f}ms {cpu:7.1f}ms"
        f" {live:7.1f}ms{verdict}"
    )


def main() -> None:
    print(
        f"{'view':40} {'kind':4} {'first':>9} {'median':>9} {'best':>9} {'CPU':>9}"
        f" {'live':>9}  target"
    )
    yardstick = [{"slope": n / 36} for n in range(36)]
    report("yardstick: simplest matplotlib figure", "-", time_view(SimplestFigure, yardstick))
    for name, kind, make, steps in VIEWS:
        report(name, kind, time_view(make, steps))


if __name__ == "__main__":
    main()
