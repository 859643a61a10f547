"""The pictures tell the truth: what 04, 06, 07 and 08 draw is inside the axes, the gimbal
of 07 could be built, the slerp circle of 06 is whole, 08's increment arrows stick out of
the F, and no figure of a notebook repeats another under a different title.

The figures of 06, 07 and 08 are the notebooks' own: their code cells run here, in this
process (not in a kernel), and every figure a cell shows is collected.
"""

from __future__ import annotations

import functools
import json
import re
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from matplotlib.collections import PathCollection  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from mpl_toolkits.mplot3d import Axes3D  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Path3DCollection  # noqa: E402

from quatlesson import Quaternion  # noqa: E402
from quatlesson.sphere import stereographic  # noqa: E402
from quatlesson.widgets.gimbal_rings import gimbal_rings_frame  # noqa: E402
from quatlesson.widgets.increments import increments_frame  # noqa: E402
from quatlesson.widgets.sphere import sphere_frame, sphere_picture  # noqa: E402

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
SLACK = 1e-9


# ----- a general check: everything drawn is inside the axes' limits -----------------------


def _limits(ax) -> list[tuple[float, float]]:
    names = "xyz" if isinstance(ax, Axes3D) else "xy"
    return [sorted(getattr(ax, f"get_{name}lim")()) for name in names]


def _drawn_points(ax) -> list[tuple[str, np.ndarray]]:
    """(what, points of shape (N, d)) for each line, dot, segment and text of ``ax``, in
    data coordinates."""
    three_d = isinstance(ax, Axes3D)
    found = []
    for line in ax.lines:
        if line.get_visible():
            data = line.get_data_3d() if three_d else line.get_data()
            found.append((f"line {line.get_label()!r}", np.column_stack(data).astype(float)))
    for collection in ax.collections:
        if not collection.get_visible():
            continue
        if isinstance(collection, Path3DCollection):
            points = np.column_stack(collection._offsets3d)
        elif isinstance(collection, Line3DCollection):
            points = np.concatenate([np.asarray(s, float) for s in collection._segments3d])
        elif isinstance(collection, PathCollection) and not three_d:
            points = np.asarray(collection.get_offsets(), float)
        else:
            continue  # a surface or a polygon: checked through the lines around it
        found.append((f"{type(collection).__name__} {collection.get_label()!r}", points))
    for text in ax.texts:
        if text.get_visible() and text.get_text().strip():
            where = text.get_position_3d() if three_d else text.get_position()
            if three_d or text.get_transform() == ax.transData:
                found.append((f"text {text.get_text()!r}", np.array([where], float)))
    return found


def drawn_outside_limits(figure: Figure) -> list[str]:
    """What a figure draws outside its axes' limits, in words (empty when all is inside).

    NaN points (a line's deliberate breaks) are not drawn and are left out.
    """
    problems = []
    for index, ax in enumerate(figure.axes):
        limits = np.array(_limits(ax))
        for what, points in _drawn_points(ax):
            points = points[~np.isnan(points).any(axis=1)]
            low = points < limits[:, 0] - SLACK
            high = points > limits[:, 1] + SLACK
            outside = points[(low | high).any(axis=1)]
            if len(outside):
                problems.append(f"axes {index} ({ax.get_title()!r}): {what} at {outside[0]}")
    return problems


def test_the_check_sees_a_point_outside_the_axes():
    figure = sphere_picture({"far": [Quaternion.from_axis_angle((1, 0, 0), 340, degrees=True)]})
    figure.axes[0].text(9, 0, 0, "far away")
    assert any("far away" in problem for problem in drawn_outside_limits(figure))


# ----- the notebooks' own figures ------------------------------------------------------------


def _code_cells(notebook: Path) -> list[tuple[str, bool]]:
    """(source, whether it raises by design) of each code cell, magics left out."""
    cells = json.loads(notebook.read_text())["cells"]
    sources = []
    for cell in cells:
        tags = cell.get("metadata", {}).get("tags", [])
        source = "".join(cell["source"])
        if cell["cell_type"] != "code":
            continue
        if re.fullmatch(r"\s*\w+_widget\(.*\)\s*", source):
            continue  # a live widget: its first frame is drawn by the frame cells too
        lines = [line for line in source.splitlines() if not line.startswith("%")]
        sources.append(("\n".join(lines), "raises-exception" in tags))
    return sources


@functools.cache
def notebook_figures(name: str) -> list[Figure]:
    """Every figure the notebook's cells show, in order, from running them here (once a
    notebook: the tests share the run)."""
    shown: list[Figure] = []
    namespace: dict = {"__name__": "__notebook__"}
    for source, raises in _code_cells(next(NOTEBOOKS.glob(f"{name}_*.ipynb"))):
        try:
            exec(compile(source, name, "exec"), namespace)  # noqa: S102
        except Exception:
            if not raises:
                raise
        namespace["show_figure"] = shown.append
        namespace["print"] = lambda *args, **kwargs: None
    return shown


@pytest.fixture(scope="module", params=["06", "07", "08"])
def figures(request):
    return request.param, notebook_figures(request.param)


def test_everything_drawn_is_inside_the_axes(figures):
    name, shown = figures
    assert shown, f"{name} shows no figure"
    problems = [f"figure {n}: {p}" for n, f in enumerate(shown) for p in drawn_outside_limits(f)]
    assert not problems, f"{name} draws outside its axes:\n" + "\n".join(problems)


# ----- no figure repeats another under another title ---------------------------------------


WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def stored_figure_descriptions(notebook: Path) -> list[str]:
    """The described text (the image's alt text) of each figure stored in the notebook,
    leaving out a live widget's stored first frame (tests/test_no_picture_twice.py sees
    that the cell below a widget does not draw it again)."""
    found = []
    for cell in json.loads(notebook.read_text())["cells"]:
        outputs = cell.get("outputs", [])
        if any(WIDGET_VIEW in output.get("data", {}) for output in outputs):
            continue
        for output in outputs:
            html = "".join(output.get("data", {}).get("text/html", ""))
            found += re.findall(r'<img [^>]*alt="([^"]*)"', html)
    return found


@pytest.mark.parametrize("name", ["04", "06", "07", "08"])
def test_no_figure_of_a_notebook_repeats_another(name):
    descriptions = stored_figure_descriptions(next(NOTEBOOKS.glob(f"{name}_*.ipynb")))
    assert descriptions, f"{name} stores no described figure"
    repeated = {d for d in descriptions if descriptions.count(d) > 1}
    assert not repeated, f"{name} draws the same picture twice: {repeated}"


# ----- 07: a gimbal that could be built ------------------------------------------------------


def plane_normal(points: np.ndarray) -> np.ndarray:
    """The normal of the plane a drawn circle lies in (its points' least direction)."""
    return np.linalg.svd(points - points.mean(axis=0))[2][-1]


def distance_to_circle(point: np.ndarray, circle: np.ndarray) -> float:
    """How far ``point`` is from the circle through the drawn points (centred at 0)."""
    normal = plane_normal(circle)
    radius = float(np.linalg.norm(circle, axis=1).mean())
    height = float(point @ normal)
    across = np.linalg.norm(point - height * normal)
    return float(np.hypot(height, across - radius))


OUTSIDE = {"pitch": "yaw", "roll": "pitch"}


@pytest.mark.parametrize("angles", [(0, 0, 0), (30, 30, 20), (40, 60, -25), (-70, 90, 10)])
def test_each_rings_pivots_lie_on_the_ring_outside_it(angles):
    view = gimbal_rings_frame(*angles)
    for inner, outer in OUTSIDE.items():
        circle = view.rings[outer]
        radius = np.linalg.norm(circle, axis=1).mean()
        for end in (radius * view.axes[inner], -radius * view.axes[inner]):
            assert distance_to_circle(end, circle) < 1e-9, (inner, outer)
    # the outer ring's own pivots, on the vertical z axis, sit on the fixed frame
    frame_radius = np.linalg.norm(view.frame, axis=1).mean()
    for end in view.pivots["yaw"]:
        assert distance_to_circle(end, view.frame) < 1e-9
        assert np.allclose(np.abs(end), [0, 0, frame_radius])
    view.close()


@pytest.mark.parametrize("pitch", [90, -90])
def test_at_gimbal_lock_the_outer_and_middle_rings_lie_in_one_plane(pitch):
    view = gimbal_rings_frame(35, pitch, 20)
    outer, middle = (plane_normal(view.rings[name]) for name in ("yaw", "pitch"))
    assert abs(outer @ middle) == pytest.approx(1, abs=1e-9)
    assert "lie in one plane" in view.readout()
    view.close()


def test_away_from_lock_the_outer_and_middle_rings_are_apart():
    view = gimbal_rings_frame(35, 30, 20)
    outer, middle = (plane_normal(view.rings[name]) for name in ("yaw", "pitch"))
    assert np.degrees(np.arccos(abs(outer @ middle))) == pytest.approx(60, abs=1e-6)
    assert "lie in one plane" not in view.readout()
    view.close()


# ----- 06: the slerp's whole great circle ----------------------------------------------------


def test_06_draws_the_whole_great_circle_slerp_runs_on():
    (sphere,) = [f for f in notebook_figures("06") if f.axes[0].get_title().startswith("unit")]
    ax = sphere.axes[0]
    names = [text.get_text() for text in ax.get_legend().get_texts()]
    (circle,) = [line for line in ax.lines if "great circle" in line.get_label()]
    (arc,) = [line for line in ax.lines if line.get_label().startswith("slerp")]
    assert "great circle" in " ".join(names)
    points = np.column_stack(circle.get_data_3d())
    assert not np.isnan(points).any() and np.allclose(points[0], points[-1])  # whole, closed
    start = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    end = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    for q in (start, end, -start, -end):
        assert np.linalg.norm(points - stereographic(q), axis=1).min() < 0.05
    # the slerp's arc lies on that circle
    arc_points = np.column_stack(arc.get_data_3d())
    on_circle = [np.linalg.norm(points - p, axis=1).min() for p in arc_points]
    assert max(on_circle) < 0.05


def test_a_point_off_the_sphere_view_is_said_to_be_off_it():
    view = sphere_frame(300)
    assert "off the picture" in view.readout()
    assert np.abs(view.path[~np.isnan(view.path).any(axis=1)]).max() <= 2.5 + SLACK
    view.close()


# ----- 08: the increments' axes stick out of the F -------------------------------------------


def _on_screen(ax, points: np.ndarray) -> np.ndarray:
    """Where 3D points land on the drawn picture (the axes' 2D projection)."""
    from mpl_toolkits.mplot3d import proj3d

    ax.figure.canvas.draw()
    x, y, _ = proj3d.proj_transform(*np.asarray(points, float).T, ax.get_proj())
    return np.column_stack([x, y])


@pytest.mark.parametrize("tilt, turn", [(60, 90), (30, 45), (90, 90)])
def test_the_increment_axes_tips_lie_outside_the_F(tilt, turn):
    view = increments_frame(tilt, turn)
    for scene, arrow in ((view.local_scene, view.local_axis), (view.world_scene, view.world_axis)):
        f_corners = np.vstack([scene.rotated_vertices, view.start.rotate(scene.solid.vertices)])
        low, high = f_corners.min(axis=0), f_corners.max(axis=0)
        assert ((arrow.end < low) | (arrow.end > high)).any(), "the tip is inside the F's box"
        screen = _on_screen(scene.ax, np.vstack([f_corners, arrow.end]))
        f_low, f_high = screen[:-1].min(axis=0), screen[:-1].max(axis=0)
        tip = screen[-1]
        assert ((tip < f_low) | (tip > f_high)).any(), "the tip is drawn inside the F"
    view.close()
