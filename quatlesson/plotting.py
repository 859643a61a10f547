"""Drawing the course's pictures: the plane, 3D axes, points, arrows and a solid "F".

Every figure of the course is drawn with these functions, so they all look the same:
x is red, y is green, z is blue, every axis is labelled, the aspect is equal and each
figure has a title. Importing this module imports matplotlib (importing ``quatlesson``
does not).

The pieces, from small to large:

* 2D: :func:`plane_axes` (a labelled complex plane), :func:`draw_points_2d`,
  :func:`draw_arrow_2d` (moved by :func:`set_arrow_2d`, read by :func:`arrow_end_2d`),
  :func:`draw_polygon_2d`, :func:`plot_plane` (all of it at once),
  :func:`letter_f_outline` (the asymmetric shape the course turns).
* 3D: :func:`space_axes` (labelled 3D axes), :func:`draw_coordinate_axes`,
  :func:`draw_points_3d` (moved by :func:`set_points_3d`), :func:`draw_vector_3d`
  (an :class:`Arrow3D`),
  :func:`draw_rotation_axis` (a :class:`RotationAxisArrow`), :func:`letter_f_solid`
  (a :class:`Solid` with coloured faces), :func:`draw_solid` (a :class:`SolidArtist`).
* One call for "the object turned by q, with q's axis": :func:`plot_rotation`, which
  returns a :class:`RotationScene`; ``scene.update(q)`` moves its artists in place, which
  is what makes a slider feel immediate.
* :func:`new_figure`: a figure for any backend, shown only when you display it;
  :func:`figure_png`: a figure as PNG bytes (what the widgets and the benchmarks use);
  :func:`as_points_2d` / :func:`as_points_3d`: read points given in any usual form.

Artists are updated in place rather than redrawn: each ``draw_*`` function returns the
artist it made, and each artist class has a ``set_*`` method that moves it.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from dataclasses import dataclass

# pyplot is used only to create figures, so that whichever backend the notebook chose
# (inline or ipympl's widget) gives them their canvas.
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import PathCollection
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrow, Polygon
from mpl_toolkits.mplot3d import Axes3D
from mpl_toolkits.mplot3d.art3d import Line3D, Line3DCollection, Poly3DCollection

from quatlesson.described_figures import (
    figure_description,
    set_description,
    show_with_alt_text,
)
from quatlesson.quaternion import Quaternion

# The colours are Okabe and Ito's, chosen to stay apart for readers with red-green colour
# blindness: tests/test_accessibility.py checks that every pair that must be told apart
# differs by a CIEDE2000 distance of at least 10 under normal vision, protanopia and
# deuteranopia. Colour is never the only cue: axes carry their letters, points and
# arrows their names, the F's faces the words "front" and "back".

#: The colour of each coordinate axis, the same in every figure of the course: x a
#: vermilion red, y a bluish green, z a blue.
AXIS_COLOURS = {"x": "#d55e00", "y": "#009e73", "z": "#0072b2"}

#: The colour of things before a rotation (drawn faint or dashed) and after it.
ORIGINAL_COLOUR = "#7f7f7f"
ROTATED_COLOUR = "#e69f00"

#: The colour of a rotation axis: a reddish purple, never mistaken for x, y or z.
ROTATION_AXIS_COLOUR = "#cc79a7"

#: The colours of the solid F's faces: its front (the side you read the F from), its back,
#: and its edges. Front and back differ, so a half turn that shows the back is visible.
FRONT_COLOUR = "#e69f00"
BACK_COLOUR = "#56b4e9"
SIDE_COLOUR = "#dddddd"
EDGE_COLOUR = "#333333"


# ----- small shared pieces ---------------------------------------------------------------


def new_figure(figsize: tuple[float, float] = (5.0, 5.0)) -> Figure:
    """A new, empty figure that is not shown until you display it.

    It is made through pyplot with interactive mode off, so under ``%matplotlib widget``
    it gets ipympl's canvas (a widget you can display where you want) and under
    ``%matplotlib inline`` it is not printed a second time at the end of the cell.

    With an Agg canvas (``%matplotlib inline``, scripts, tests) pyplot then forgets the
    figure at once: it stays drawable and displayable, but a later cell's ``plt.subplots``
    (whose end-of-cell flush shows every figure pyplot holds) no longer shows it again,
    and it is freed with the view that holds it. An ipympl figure stays with pyplot, which
    keeps its canvas widget alive.

    Examples
    --------
    >>> fig = new_figure((4, 3))
    >>> fig.get_size_inches().tolist()
    [4.0, 3.0]
    >>> fig.canvas.manager is None  # pyplot does not hold it
    True
    >>> plt.close(fig)
    """
    if plt.isinteractive():
        with plt.ioff():
            figure = plt.figure(figsize=figsize)
    else:
        # Already off: plt.ioff() would only unhook pyplot from IPython, and fails once
        # the IPython shell pyplot hooked into is gone (a test's shell, a closed kernel's).
        figure = plt.figure(figsize=figsize)
    if type(figure.canvas) is FigureCanvasAgg:
        # Closing a pyplot figure takes its canvas away: make one pyplot never held.
        plt.close(figure)
        figure = Figure(figsize=figsize)
        FigureCanvasAgg(figure)
    return figure


def figure_png(figure: Figure, dpi: float = 80) -> bytes:
    """Draw ``figure`` completely with the Agg renderer and return it as PNG bytes.

    Examples
    --------
    >>> fig = new_figure((2, 2))
    >>> figure_png(fig)[:4]
    b'\\x89PNG'
    >>> plt.close(fig)
    """
    buffer = io.BytesIO()
    # Light compression: the picture is made on every slider step, and zlib's default
    # level costs more time than it saves in bytes.
    figure.savefig(buffer, format="png", dpi=dpi, pil_kwargs={"compress_level": 1})
    return buffer.getvalue()


def as_points_2d(points: object) -> np.ndarray:
    """Points in the plane as an (N, 2) float array.

    Accepts complex numbers (``1 + 2j`` is the point (1, 2)), one pair ``(x, y)``, or a
    list/array of pairs.

    Examples
    --------
    >>> as_points_2d([1 + 2j, -2 + 1j]).tolist()
    [[1.0, 2.0], [-2.0, 1.0]]
    >>> as_points_2d((1, 2)).tolist()
    [[1.0, 2.0]]
    """
    array = np.asarray(points)
    if np.iscomplexobj(array):
        array = array.reshape(-1)
        return np.column_stack([array.real, array.imag]).astype(float)
    return _point_rows(points, 2, "complex numbers or (x, y) pairs")


def as_points_3d(points: object) -> np.ndarray:
    """Points in space as an (N, 3) float array (one point ``(x, y, z)`` or many).

    Examples
    --------
    >>> as_points_3d((1, 0, 2)).tolist()
    [[1.0, 0.0, 2.0]]
    """
    return _point_rows(points, 3, "(x, y, z) triples")


def _point_rows(points: object, size: int, what: str) -> np.ndarray:
    """``points`` as an (N, ``size``) float array, from one point of ``size`` numbers or
    many; a TypeError or ValueError saying they must be ``what`` when they are not.

    Examples
    --------
    >>> _point_rows((1, 0, 2), 3, "(x, y, z) triples").tolist()
    [[1.0, 0.0, 2.0]]
    >>> _point_rows([(1, 2)], 3, "(x, y, z) triples")
    Traceback (most recent call last):
    ...
    ValueError: points must be (x, y, z) triples, got an array of shape (1, 2)
    """
    try:
        array = np.asarray(points, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"points must be {what}, got {points!r}") from None
    if array.shape == (size,):
        array = array.reshape(1, size)
    if array.ndim != 2 or array.shape[1] != size:
        raise ValueError(f"points must be {what}, got an array of shape {array.shape}")
    return array


def _label_points(ax: Axes, points: np.ndarray, labels: Sequence[str] | None, color: str) -> list:
    """Write each label just above and right of its point; return the Text artists."""
    if labels is None:
        return []
    if len(labels) != len(points):
        raise ValueError(f"got {len(labels)} labels for {len(points)} points")
    return [
        ax.annotate(text, point[:2], xytext=(5, 5), textcoords="offset points", color=color)
        if points.shape[1] == 2
        else ax.text(*point, f" {text}", color=color)
        for point, text in zip(points, labels)
    ]


# ----- the plane -------------------------------------------------------------------------


def plane_axes(
    limit: float = 3.0,
    title: str = "The complex plane",
    ax: Axes | None = None,
    figsize: tuple[float, float] = (5.0, 5.0),
) -> Axes:
    """Axes for the plane: x (real part) in red, y (imaginary part) in green, equal aspect.

    Parameters
    ----------
    limit : float
        Both axes run from ``-limit`` to ``limit``.
    title : str
        The figure's title.
    ax : matplotlib Axes, optional
        Draw into these axes; by default a new figure is made (see :func:`new_figure`).
    figsize : (width, height) in inches
        Size of the new figure.

    Examples
    --------
    >>> ax = plane_axes(limit=2, title="Points")
    >>> ax.get_xlabel(), ax.get_ylabel()
    ('x (real part)', 'y (imaginary part)')
    >>> plt.close(ax.figure)
    """
    if ax is None:
        ax = new_figure(figsize).add_subplot()
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal")
    ax.axhline(0, color=AXIS_COLOURS["x"], linewidth=1)
    ax.axvline(0, color=AXIS_COLOURS["y"], linewidth=1)
    ax.set_xlabel("x (real part)", color=AXIS_COLOURS["x"])
    ax.set_ylabel("y (imaginary part)", color=AXIS_COLOURS["y"])
    # A grid line at every whole number, but a number written only at every other one:
    # each label costs time on every frame of a slider.
    whole = np.arange(-math.floor(limit), math.floor(limit) + 1)
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_ticks(whole[whole % 2 == 0])
        axis.set_ticks(whole, minor=True)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(title)
    return ax


def draw_points_2d(
    ax: Axes,
    points: object,
    labels: Sequence[str] | None = None,
    color: str = ROTATED_COLOUR,
    size: float = 40,
) -> PathCollection:
    """Mark points (complex numbers or (x, y) pairs) as dots, with optional labels.

    Move them later with ``artist.set_offsets(as_points_2d(new_points))``.

    Examples
    --------
    >>> ax = plane_axes()
    >>> dots = draw_points_2d(ax, [1 + 2j], labels=["1 + 2i"])
    >>> dots.get_offsets().tolist()
    [[1.0, 2.0]]
    >>> plt.close(ax.figure)
    """
    xy = as_points_2d(points)
    artist = ax.scatter(xy[:, 0], xy[:, 1], s=size, color=color, zorder=3)
    _label_points(ax, xy, labels, color)
    return artist


def draw_arrow_2d(
    ax: Axes,
    end: object,
    start: object = (0.0, 0.0),
    color: str = ROTATED_COLOUR,
    label: str | None = None,
) -> FancyArrow:
    """An arrow from ``start`` (default the origin) to ``end``, in the plane.

    Move it later with :func:`set_arrow_2d`.

    Examples
    --------
    >>> ax = plane_axes()
    >>> arrow = draw_arrow_2d(ax, -2 + 1j)
    >>> arrow_end_2d(arrow).tolist()
    [-2.0, 1.0]
    >>> plt.close(ax.figure)
    """
    (x0, y0), (x1, y1) = as_points_2d(start)[0], as_points_2d(end)[0]
    arrow = FancyArrow(
        x0,
        y0,
        x1 - x0,
        y1 - y0,
        width=0.02,
        head_width=0.15,
        head_length=0.2,
        length_includes_head=True,
        color=color,
        label=label,
        zorder=3,
    )
    ax.add_patch(arrow)
    arrow.quatlesson_end = np.array([x1, y1])  # remembered for tests and readouts
    return arrow


def set_arrow_2d(arrow: FancyArrow, end: object, start: object = (0.0, 0.0)) -> None:
    """Move an arrow made by :func:`draw_arrow_2d` so it runs from ``start`` to ``end``."""
    (x0, y0), (x1, y1) = as_points_2d(start)[0], as_points_2d(end)[0]
    arrow.set_data(x=x0, y=y0, dx=x1 - x0, dy=y1 - y0)
    arrow.quatlesson_end = np.array([x1, y1])


def arrow_end_2d(arrow: FancyArrow) -> np.ndarray:
    """Where an arrow made by :func:`draw_arrow_2d` points to, as ``[x, y]``."""
    return arrow.quatlesson_end.copy()


def draw_polygon_2d(
    ax: Axes,
    vertices: object,
    color: str = ROTATED_COLOUR,
    label: str | None = None,
    alpha: float = 0.6,
    linestyle: str = "-",
) -> Polygon:
    """A filled polygon through ``vertices`` (complex numbers or (x, y) pairs).

    Move it later with ``polygon.set_xy(as_points_2d(new_vertices))``.

    Examples
    --------
    >>> ax = plane_axes()
    >>> shape = draw_polygon_2d(ax, [0, 1, 1j])
    >>> shape.get_xy()[:3].tolist()
    [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]
    >>> plt.close(ax.figure)
    """
    polygon = Polygon(
        as_points_2d(vertices),
        closed=True,
        facecolor=color,
        edgecolor=color,
        alpha=alpha,
        label=label,
        linestyle=linestyle,
        linewidth=1.5,
        zorder=2,
    )
    ax.add_patch(polygon)
    return polygon


def plot_plane(
    points: object = (),
    arrows: object = (),
    polygons: Sequence[object] = (),
    labels: Sequence[str] | None = None,
    title: str = "The complex plane",
    limit: float = 3.0,
) -> Figure:
    """One call for a plane figure: points (labelled), arrows from the origin, polygons.

    Parameters
    ----------
    points : complex numbers or (x, y) pairs
        Dots to mark, with ``labels`` beside them if given.
    arrows : complex numbers or (x, y) pairs
        Each gets an arrow from the origin.
    polygons : list of vertex lists
        Each is drawn filled, the first in grey, the rest in orange.

    Examples
    --------
    >>> fig = plot_plane(points=[1 + 2j, -2 + 1j], labels=["1 + 2i", "-2 + i"],
    ...                  arrows=[1 + 2j, -2 + 1j], title="Turned by 90 degrees")
    >>> fig.axes[0].get_title()
    'Turned by 90 degrees'
    >>> plt.close(fig)
    """
    ax = plane_axes(limit=limit, title=title)
    for number, vertices in enumerate(polygons):
        draw_polygon_2d(ax, vertices, color=ORIGINAL_COLOUR if number == 0 else ROTATED_COLOUR)
    if len(np.asarray(arrows)):
        for end in as_points_2d(arrows):
            draw_arrow_2d(ax, end)
    if len(np.asarray(points)):
        draw_points_2d(ax, points, labels=labels)
    set_description(ax, plane_description(title, points, arrows, polygons, labels))
    return ax.figure


def _format_pair(point: np.ndarray) -> str:
    return "(" + ", ".join(f"{round(float(c), 3) + 0.0:g}" for c in point) + ")"


def plane_description(
    title: str,
    points: object = (),
    arrows: object = (),
    polygons: Sequence[object] = (),
    labels: Sequence[str] | None = None,
) -> str:
    """The words for a figure of :func:`plot_plane`: its title, points, arrows and shapes.

    Examples
    --------
    >>> plane_description("Turned", [1 + 2j, -2 + 1j], labels=["c", "c'"])
    "Turned. The complex plane with the points c at (1, 2), c' at (-2, 1)."
    """
    parts = []
    if len(np.asarray(points)):
        xy = as_points_2d(points)
        names = labels if labels is not None else [""] * len(xy)
        parts.append(
            "the points "
            + ", ".join(f"{name} at {_format_pair(p)}".lstrip() for name, p in zip(names, xy))
        )
    if len(np.asarray(arrows)):
        ends = ", ".join(_format_pair(end) for end in as_points_2d(arrows))
        parts.append(f"arrows from the origin to {ends}")
    if len(polygons):
        parts.append(f"{len(polygons)} shapes (the first grey, the others orange)")
    shown = " and ".join(parts) if parts else "nothing drawn"
    return f"{title}. The complex plane with {shown}."


def letter_f_outline() -> np.ndarray:
    """The outline of a letter F in the plane, as 10 complex numbers (corners, in order).

    The F has no symmetry at all, so any turn or mirror image of it shows. Its stem runs
    up the y axis and its arms point to +x; it fits inside the unit disc.

    Examples
    --------
    >>> f = letter_f_outline()
    >>> len(f), bool(np.all(abs(f) < 1))
    (10, True)
    """
    corners = [
        (0.0, 0.0),
        (0.3, 0.0),
        (0.3, 0.6),
        (0.75, 0.6),
        (0.75, 0.9),
        (0.3, 0.9),
        (0.3, 1.2),
        (1.0, 1.2),
        (1.0, 1.5),
        (0.0, 1.5),
    ]
    # Centre it on the origin and make it a little smaller than the unit disc.
    return np.array([complex(x - 0.4, y - 0.75) * 0.9 for x, y in corners])


# ----- 3D axes, points and vectors -------------------------------------------------------


def space_axes(
    limit: float = 1.5,
    title: str = "3D space",
    ax: Axes3D | None = None,
    figsize: tuple[float, float] = (5.0, 5.0),
) -> Axes3D:
    """3D axes with x, y, z labelled in red, green, blue, equal aspect, from -limit to limit.

    Examples
    --------
    >>> ax = space_axes(limit=2, title="A point")
    >>> [float(v) for v in ax.get_zlim()], ax.get_zlabel()
    ([-2.0, 2.0], 'z')
    >>> plt.close(ax.figure)
    """
    if ax is None:
        ax = new_figure(figsize).add_subplot(projection="3d")
    # Whole-number ticks only: fewer labels to draw keeps a 3D frame fast.
    ticks = np.arange(-math.floor(limit), math.floor(limit) + 1)
    for name in "xyz":
        getattr(ax, f"set_{name}lim")(-limit, limit)
        getattr(ax, f"set_{name}ticks")(ticks)
        getattr(ax, f"set_{name}label")(name, color=AXIS_COLOURS[name])
        getattr(ax, f"{name}axis").label.set_fontweight("bold")
    ax.set_box_aspect((1, 1, 1))
    ax.set_title(title)
    return ax


def _arrow_segments(start: np.ndarray, end: np.ndarray, head: float = 0.12) -> np.ndarray:
    """The three segments of a 3D arrow: the shaft and two strokes of its head."""
    direction = end - start
    length = float(np.linalg.norm(direction))
    if length == 0:
        return np.array([[start, end]] * 3)
    unit = direction / length
    # Any direction perpendicular to the arrow will do for the head's strokes.
    helper = np.array([0.0, 0.0, 1.0]) if abs(unit[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    side = np.cross(unit, helper)
    side /= np.linalg.norm(side)
    size = min(head, 0.4 * length)
    back = end - size * unit
    return np.array(
        [[start, end], [end, back + 0.5 * size * side], [end, back - 0.5 * size * side]]
    )


class Arrow3D:
    """An arrow in 3D space (a shaft and a head), with an optional label at its tip.

    Made by :func:`draw_vector_3d`; :meth:`set_vector` moves it in place.

    Attributes
    ----------
    lines : Line3DCollection
        The matplotlib artist of the shaft and head.
    text : Text3D or None
        The label at the tip.
    start, end : ndarray
        Where the arrow runs from and to.
    segments : ndarray, shape (3, 2, 3)
        The shaft and the two strokes of the head, as drawn.
    """

    def __init__(
        self,
        ax: Axes3D,
        vector: object,
        origin: object = (0.0, 0.0, 0.0),
        color: str = ROTATED_COLOUR,
        label: str | None = None,
        linestyle: str = "-",
        linewidth: float = 2.0,
    ) -> None:
        self.start = as_points_3d(origin)[0]
        self.end = self.start + as_points_3d(vector)[0]
        self.segments = _arrow_segments(self.start, self.end)
        self.lines = Line3DCollection(
            self.segments,
            colors=color,
            linestyles=linestyle,
            linewidths=linewidth,
        )
        ax.add_collection3d(self.lines)
        self.text = ax.text(*self.end, f" {label}", color=color) if label else None

    def set_vector(self, vector: object, origin: object = (0.0, 0.0, 0.0)) -> None:
        """Move the arrow so it runs from ``origin`` to ``origin + vector``."""
        self.start = as_points_3d(origin)[0]
        self.end = self.start + as_points_3d(vector)[0]
        self.segments = _arrow_segments(self.start, self.end)
        self.lines.set_segments(self.segments)
        if self.text is not None:
            self.text.set_position_3d(self.end)

    def set_visible(self, visible: bool) -> None:
        """Show or hide the arrow and its label."""
        self.lines.set_visible(visible)
        if self.text is not None:
            self.text.set_visible(visible)


def draw_vector_3d(
    ax: Axes3D,
    vector: object,
    origin: object = (0.0, 0.0, 0.0),
    color: str = ROTATED_COLOUR,
    label: str | None = None,
    linestyle: str = "-",
) -> Arrow3D:
    """Draw ``vector`` as an arrow from ``origin`` (default the origin of space).

    Examples
    --------
    >>> ax = space_axes()
    >>> arrow = draw_vector_3d(ax, (1, 0, 2), label="p")
    >>> arrow.end.tolist()
    [1.0, 0.0, 2.0]
    >>> arrow.set_vector((0, 1, 2))
    >>> arrow.end.tolist()
    [0.0, 1.0, 2.0]
    >>> plt.close(ax.figure)
    """
    return Arrow3D(ax, vector, origin=origin, color=color, label=label, linestyle=linestyle)


def draw_coordinate_axes(ax: Axes3D, length: float = 1.0) -> list[Arrow3D]:
    """The x, y and z axes as red, green and blue arrows of ``length``, labelled at the tip.

    Examples
    --------
    >>> ax = space_axes()
    >>> [arrow.end.tolist() for arrow in draw_coordinate_axes(ax, length=1)]
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    >>> plt.close(ax.figure)
    """
    return [
        draw_vector_3d(ax, length * direction, color=AXIS_COLOURS[name], label=name)
        for name, direction in zip("xyz", np.eye(3))
    ]


def draw_points_3d(
    ax: Axes3D,
    points: object,
    labels: Sequence[str] | None = None,
    color: str = ROTATED_COLOUR,
    size: float = 7,
) -> Line3D:
    """Mark 3D points as dots, with optional labels.

    Move them later with :func:`set_points_3d`.

    Examples
    --------
    >>> ax = space_axes()
    >>> dots = draw_points_3d(ax, [(1, 0, 2)], labels=["p"])
    >>> np.array(dots.get_data_3d()).T.tolist()
    [[1.0, 0.0, 2.0]]
    >>> plt.close(ax.figure)
    """
    xyz = as_points_3d(points)
    (line,) = ax.plot(xyz[:, 0], xyz[:, 1], xyz[:, 2], "o", color=color, markersize=size)
    _label_points(ax, xyz, labels, color)
    return line


def set_points_3d(dots: Line3D, points: object) -> None:
    """Move dots made by :func:`draw_points_3d` to new ``points``."""
    xyz = as_points_3d(points)
    dots.set_data_3d(xyz[:, 0], xyz[:, 1], xyz[:, 2])


#: Where along a rotation axis its label is written, in arrow lengths: beyond the tip, since
#: along x, y or z the tip is where that coordinate axis writes its own label.
LABEL_ALONG_AXIS = 1.3


class RotationAxisArrow:
    """The axis of a rotation q, drawn as a purple arrow with the angle written at its tip.

    A dashed line continues it through the origin, since an axis is a whole line. The
    identity has no axis: then the arrow is hidden. Made by :func:`draw_rotation_axis`;
    :meth:`set_rotation` moves it in place to the axis read off q (angle in [0°, 180°]),
    :meth:`set_axis_angle` to an axis and angle as a student set them.
    """

    def __init__(self, ax: Axes3D, q: Quaternion, length: float = 1.3) -> None:
        self.length = length
        self.arrow = Arrow3D(ax, (0, 0, length), color=ROTATION_AXIS_COLOUR, label="axis")
        self.arrow.text.set_verticalalignment("center")
        (self.line,) = ax.plot([0, 0], [0, 0], [0, 0], "--", color=ROTATION_AXIS_COLOUR)
        self.set_rotation(q)

    def set_rotation(self, q: Quaternion) -> None:
        """Point the arrow along ``q``'s axis and write its angle in degrees."""
        self.set_axis_angle(*_axis_angle_or_none(q))

    def set_axis_angle(self, axis: object, angle_degrees: float | None) -> None:
        """Point the arrow along ``axis`` and write ``angle_degrees`` at its tip, as given.

        A view whose sliders set an axis and an angle draws those, so that a turn of -90°
        about a is drawn as -90° about a, as its readout says, and not as the same
        rotation read back off q, 90° about -a. ``axis=None`` hides the arrow.

        Examples
        --------
        >>> from quatlesson import Quaternion
        >>> axis_arrow = draw_rotation_axis(space_axes(), Quaternion(1.0, 0.0, 0.0, 0.0))
        >>> axis_arrow.set_axis_angle((0, 0, 1), -90)
        >>> axis_arrow.axis.tolist(), axis_arrow.arrow.text.get_text()
        ([0.0, 0.0, 1.0], ' axis, -90°')
        >>> plt.close("all")
        """
        visible = axis is not None
        self.arrow.set_visible(visible)
        self.line.set_visible(visible)
        self.axis = None if axis is None else np.asarray(axis, dtype=float)
        self.angle_degrees = 0.0 if angle_degrees is None else float(angle_degrees)
        if not visible:
            return
        tip = self.length * self.axis
        self.arrow.set_vector(tip)
        self.arrow.text.set_position_3d(LABEL_ALONG_AXIS * tip)
        self.line.set_data_3d(*np.column_stack([-tip, np.zeros(3)]))
        self.arrow.text.set_text(f" axis, {self.angle_degrees:.0f}°")


def _axis_angle_or_none(q: Quaternion) -> tuple[np.ndarray | None, float | None]:
    """``q``'s axis and angle in degrees, or (None, None) for a turn of (nearly) nothing."""
    if not isinstance(q, Quaternion):
        raise TypeError(f"expected a Quaternion, got {q!r} of type {type(q).__name__}")
    axis, angle = q.to_axis_angle(degrees=True)
    if angle < 1e-9:
        return None, None
    return axis, angle


def draw_rotation_axis(ax: Axes3D, q: Quaternion, length: float = 1.3) -> RotationAxisArrow:
    """Draw the axis of the rotation ``q`` (hidden if ``q`` turns by nothing).

    Examples
    --------
    >>> from quatlesson import Quaternion
    >>> ax = space_axes()
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> axis_arrow = draw_rotation_axis(ax, q)
    >>> axis_arrow.axis.tolist(), round(axis_arrow.angle_degrees, 6)
    ([0.0, 0.0, 1.0], 90.0)
    >>> plt.close(ax.figure)
    """
    return RotationAxisArrow(ax, q, length=length)


def format_direction(vector: object) -> str:
    """A direction written ``(x, y, z)`` with two decimals, as the figures' titles write it.

    Examples
    --------
    >>> format_direction((0.7071, -1e-17, 0.7071))
    '(0.71, 0.00, 0.71)'
    """
    return "(" + ", ".join(f"{round(float(c), 2) + 0.0:.2f}" for c in np.ravel(vector)) + ")"


def direction_words(vector: object) -> str:
    """A direction as a description says it: ``+x``, ``−z``..., or its coordinates.

    Examples
    --------
    >>> direction_words((0, 0, -1)), direction_words((0.6, 0.8, 0))
    ('−z', '(0.60, 0.80, 0.00)')
    """
    unit = np.asarray(vector, dtype=float) / np.linalg.norm(vector)
    nearest = int(np.argmax(np.abs(unit)))
    if abs(unit[nearest]) > 0.9999:  # within about 1° of an axis
        return ("+" if unit[nearest] > 0 else "−") + "xyz"[nearest]
    return format_direction(unit)


# ----- the solid F -----------------------------------------------------------------------


@dataclass(frozen=True)
class Solid:
    """A solid made of flat faces: corner points and, for each face, its corners' indices.

    Attributes
    ----------
    vertices : ndarray, shape (N, 3)
        The corners.
    faces : tuple of tuples of int
        Each face lists the indices of its corners, in order around it.
    face_colours : tuple of str
        One colour per face.
    edge_colours : tuple of str, optional
        One colour per face for its edges; by default all dark grey.
    face_labels : tuple of (name, point, normal), optional
        Words written on faces, so that they are told apart by more than their colour:
        each is written at ``point``, on the face whose outward direction is ``normal``,
        and shown only while that face looks towards the viewer.
    """

    vertices: np.ndarray
    faces: tuple[tuple[int, ...], ...]
    face_colours: tuple[str, ...]
    edge_colours: tuple[str, ...] | None = None
    face_labels: tuple[tuple[str, tuple[float, ...], tuple[float, ...]], ...] = ()

    def rotated(self, q: Quaternion) -> Solid:
        """The same solid turned by the unit quaternion ``q`` (all corners at once).

        Examples
        --------
        >>> from quatlesson import Quaternion
        >>> q = Quaternion.from_axis_angle((0, 0, 1), 180, degrees=True)
        >>> f = letter_f_solid()
        >>> bool(np.allclose(f.rotated(q).vertices[:, :2], -f.vertices[:, :2]))
        True
        """
        labels = tuple(
            (name, tuple(q.rotate(point)), tuple(q.rotate(normal)))
            for name, point, normal in self.face_labels
        )
        return Solid(
            q.rotate(self.vertices), self.faces, self.face_colours, self.edge_colours, labels
        )

    def scaled(self, factor: float) -> Solid:
        """The same solid made ``factor`` times larger (about the origin).

        Examples
        --------
        >>> letter_f_solid().scaled(2).vertices[0].round(2).tolist()
        [-0.72, -0.3, -1.35]
        """
        labels = tuple(
            (name, tuple(factor * np.asarray(point)), normal)
            for name, point, normal in self.face_labels
        )
        return Solid(
            factor * self.vertices, self.faces, self.face_colours, self.edge_colours, labels
        )

    def polygons(self) -> list[np.ndarray]:
        """The corners of each face, one (n, 3) array per face (what matplotlib draws)."""
        return [self.vertices[list(face)] for face in self.faces]


#: The F's front, cut into three rectangles (stem, top arm, middle arm), as indices into
#: :func:`letter_f_outline`'s corners, 10 being the extra corner above the stem's inner
#: edge. Convex pieces let matplotlib, which sorts whole faces by depth, draw the F
#: without one face wrongly covering another.
_F_PIECES = ((0, 1, 10, 9), (6, 7, 8, 10), (2, 3, 4, 5))


def letter_f_solid(thickness: float = 0.3) -> Solid:
    """A letter F cut from a thick board, standing upright: the course's 3D object.

    The F of :func:`letter_f_outline` stands in the x-z plane (stem along z, arms
    pointing to +x) and is ``thickness`` thick along y. You read it from the front, at
    ``y = -thickness/2`` (orange, labelled "front"); the back is sky blue (labelled
    "back") and the edges are light grey. An F has no symmetry, so every rotation of it
    looks different. The front and the back are each made of three rectangles (listed
    first: front, then back), then come the ten sides.

    Examples
    --------
    >>> f = letter_f_solid()
    >>> f.vertices.shape, len(f.faces)
    ((22, 3), 16)
    >>> f.face_colours[0] == FRONT_COLOUR and f.face_colours[3] == BACK_COLOUR
    True
    >>> [(name, normal) for name, point, normal in f.face_labels]
    [('front', (0.0, -1.0, 0.0)), ('back', (0.0, 1.0, 0.0))]
    """
    outline = letter_f_outline()
    corners = np.append(outline, complex(outline[6].real, outline[9].imag))
    n, m = len(outline), len(corners)
    half = thickness / 2
    front = np.column_stack([corners.real, np.full(m, -half), corners.imag])
    back = np.column_stack([corners.real, np.full(m, half), corners.imag])
    vertices = np.vstack([front, back])
    faces = [piece for piece in _F_PIECES]
    faces += [tuple(m + index for index in reversed(piece)) for piece in _F_PIECES]
    faces += [(a, (a + 1) % n, (a + 1) % n + m, a + m) for a in range(n)]
    pieces = len(_F_PIECES)
    face_colours = (FRONT_COLOUR,) * pieces + (BACK_COLOUR,) * pieces + (SIDE_COLOUR,) * n
    # The rectangles of a face get edges of their own colour, so no seam shows between them.
    edge_colours = face_colours[: 2 * pieces] + (EDGE_COLOUR,) * n
    # The words go on the top arm, the widest part of the F.
    arm = corners[list(_F_PIECES[1])].mean()
    labels = (
        ("front", (arm.real, -half, arm.imag), (0.0, -1.0, 0.0)),
        ("back", (arm.real, half, arm.imag), (0.0, 1.0, 0.0)),
    )
    return Solid(vertices, tuple(faces), face_colours, edge_colours, labels)


def towards_viewer(ax: Axes3D) -> np.ndarray:
    """The unit direction from the centre of ``ax`` towards the viewer (its elev and azim).

    Examples
    --------
    >>> ax = space_axes()
    >>> ax.view_init(elev=90, azim=0)
    >>> towards_viewer(ax).round(6) + 0.0
    array([0., 0., 1.])
    >>> plt.close(ax.figure)
    """
    elevation, azimuth = np.radians(ax.elev), np.radians(ax.azim)
    return np.array(
        [
            np.cos(elevation) * np.cos(azimuth),
            np.cos(elevation) * np.sin(azimuth),
            np.sin(elevation),
        ]
    )


class SolidArtist:
    """A :class:`Solid` drawn in 3D axes, turned by a rotation ``q`` that can change.

    Made by :func:`draw_solid`; :meth:`set_rotation` turns it in place.

    Attributes
    ----------
    solid : Solid
        The object before turning.
    q : Quaternion or None
        The rotation shown (None: not turned).
    vertices : ndarray, shape (N, 3)
        The corners as drawn, i.e. turned by ``q``.
    collection : Poly3DCollection
        The matplotlib artist.
    labels : list of Text3D
        The solid's face labels (when made with ``show_labels=True``), each shown only
        while its face looks towards the viewer.
    """

    def __init__(
        self,
        ax: Axes3D,
        solid: Solid,
        q: Quaternion | None = None,
        alpha: float = 1.0,
        show_labels: bool = False,
    ) -> None:
        self.solid = solid
        self.ax = ax
        self.collection = Poly3DCollection(
            [],
            facecolors=list(solid.face_colours),
            edgecolors=list(solid.edge_colours or [EDGE_COLOUR] * len(solid.faces)),
            linewidths=0.6,
            alpha=alpha,
        )
        ax.add_collection3d(self.collection)
        face_labels = solid.face_labels if show_labels else ()
        self.labels = [
            ax.text(0, 0, 0, name, fontsize=8, ha="center", va="center", color=EDGE_COLOUR)
            for name, _, _ in face_labels
        ]
        self.set_rotation(q)

    def set_rotation(self, q: Quaternion | None) -> None:
        """Show the solid turned by the unit quaternion ``q`` (None: not turned)."""
        shown = self.solid if q is None else self.solid.rotated(q)
        self.q = q
        self.vertices = shown.vertices
        self.collection.set_verts(shown.polygons())
        viewer = towards_viewer(self.ax)
        for text, (_, point, normal) in zip(self.labels, shown.face_labels):
            text.set_position_3d(np.asarray(point) + 0.02 * np.asarray(normal))
            text.set_visible(bool(np.dot(normal, viewer) > 0))


def draw_solid(
    ax: Axes3D,
    solid: Solid,
    q: Quaternion | None = None,
    alpha: float = 1.0,
    show_labels: bool = False,
) -> SolidArtist:
    """Draw ``solid``, turned by ``q`` if given, with its faces coloured (and labelled).

    Examples
    --------
    >>> from quatlesson import Quaternion
    >>> ax = space_axes()
    >>> f = draw_solid(ax, letter_f_solid())
    >>> f.vertices[0].round(3).tolist()
    [-0.36, -0.15, -0.675]
    >>> f.set_rotation(Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True))
    >>> f.vertices[0].round(3).tolist()
    [0.15, -0.36, -0.675]
    >>> plt.close(ax.figure)
    """
    return SolidArtist(ax, solid, q, alpha=alpha, show_labels=show_labels)


class RotationScene:
    """A 3D figure of the solid F turned by ``q``, with ``q``'s axis and the x, y, z axes.

    Made by :func:`plot_rotation`. :meth:`update` turns it to a new ``q`` by moving the
    artists in place (no new figure), which is fast enough for a slider.

    Attributes
    ----------
    figure, ax
        The matplotlib figure and its 3D axes.
    solid : Solid
        The object before turning.
    q : Quaternion
        The rotation shown.
    solid_artist : SolidArtist
        The turned object (its ``vertices`` are the corners as drawn).
    axis_arrow : RotationAxisArrow or None
        The rotation axis (None when made with ``show_axis=False``).
    original_artist : SolidArtist or None
        A faint copy of the unturned object (when made with ``show_original=True``).
    shown_axis_angle : tuple
        The axis and the angle in degrees that the arrow and the title show (None, None
        for no turn).
    """

    def __init__(
        self,
        q: Quaternion,
        solid: Solid | None = None,
        show_axis: bool = True,
        show_original: bool = False,
        title: str | None = None,
        ax: Axes3D | None = None,
        limit: float = 1.3,
    ) -> None:
        self.solid = letter_f_solid() if solid is None else solid
        self.fixed_title = title
        self.ax = space_axes(limit=limit, title="", ax=ax)
        self.figure = self.ax.figure
        draw_coordinate_axes(self.ax, length=limit)
        self.original_artist = (
            draw_solid(self.ax, self.solid, alpha=0.15) if show_original else None
        )
        self.solid_artist = draw_solid(self.ax, self.solid, q, show_labels=True)
        self.axis_arrow = draw_rotation_axis(self.ax, q, length=limit) if show_axis else None
        self.q = q
        self.shown_axis_angle = _axis_angle_or_none(q)
        self._set_title()

    def update(self, q: Quaternion, axis_angle: tuple[object, float] | None = None) -> None:
        """Turn the picture to the rotation ``q``, moving the artists in place.

        The axis arrow and the title show the axis and angle read off ``q`` (an angle in
        [0°, 180°]), or ``axis_angle = (axis, angle in degrees)`` when given: a view
        whose sliders set an axis and an angle passes them, so that the picture says what
        the readout says (-90° about a, not 90° about -a).
        """
        self.solid_artist.set_rotation(q)
        self.q = q
        if axis_angle is None:
            self.shown_axis_angle = _axis_angle_or_none(q)
        else:
            axis, angle = axis_angle
            self.shown_axis_angle = (np.asarray(axis, dtype=float), float(angle))
        if self.axis_arrow is not None:
            self.axis_arrow.set_axis_angle(*self.shown_axis_angle)
        self._set_title()

    def description(self) -> str:
        """What the picture shows, in words: the turn, and where the F's top, arms and
        front now point (the F stands with its top along +z, arms along +x, front to -y).

        Examples
        --------
        >>> from quatlesson import Quaternion
        >>> scene = plot_rotation(Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True))
        >>> print(scene.description())  # doctest: +NORMALIZE_WHITESPACE
        The F turned 90° about (0.00, 0.00, 1.00): its top points along +z, its arms along +y,
        its front faces +x.
        >>> plt.close(scene.figure)
        """
        axis, angle = self.shown_axis_angle
        q = self.q
        top, arms, front = (
            direction_words(q.rotate(direction)) for direction in ((0, 0, 1), (1, 0, 0), (0, -1, 0))
        )
        turn = (
            "The F, not turned"
            if axis is None
            else f"The F turned {angle:.0f}° about {format_direction(axis)}"
        )
        text = (
            f"{turn}: its top points along {top}, its arms along {arms}, its front faces {front}."
        )
        return text if self.fixed_title is None else f"{self.fixed_title}. {text}"

    @property
    def rotated_vertices(self) -> np.ndarray:
        """The corners of the turned object, shape (N, 3), as drawn."""
        return self.solid_artist.vertices

    def _set_title(self) -> None:
        set_description(self.ax, self.description())
        if self.fixed_title is not None:
            self.ax.set_title(self.fixed_title)
            return
        axis, angle = self.shown_axis_angle
        if axis is None:
            self.ax.set_title("No rotation (q = 1)")
        else:
            self.ax.set_title(f"{angle:.0f}° about ({axis[0]:.2f}, {axis[1]:.2f}, {axis[2]:.2f})")


def plot_rotation(
    q: Quaternion,
    solid: Solid | None = None,
    show_axis: bool = True,
    show_original: bool = False,
    title: str | None = None,
    ax: Axes3D | None = None,
    limit: float = 1.3,
) -> RotationScene:
    """One call: the solid F turned by the unit quaternion ``q``, with ``q``'s axis drawn.

    Parameters
    ----------
    q : Quaternion
        A unit quaternion (the rotation).
    solid : Solid, optional
        The object to turn; by default :func:`letter_f_solid`.
    show_axis : bool
        Draw the rotation axis (purple) with the angle at its tip.
    show_original : bool
        Also draw the unturned object, faint, to compare.
    title : str, optional
        A fixed title; by default the title states the angle and axis.
    ax : 3D Axes, optional
        Draw into these axes (e.g. one of two side by side); by default a new figure.
    limit : float
        The axes run from ``-limit`` to ``limit``; the x, y, z and rotation-axis arrows
        are this long.

    Returns
    -------
    RotationScene
        Call ``scene.update(new_q)`` to turn it in place; ``scene.figure`` to show it.

    Examples
    --------
    >>> from quatlesson import Quaternion
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> scene = plot_rotation(q)
    >>> scene.ax.get_title()
    '90° about (0.00, 0.00, 1.00)'
    >>> scene.update(Quaternion(1, 0, 0, 0))
    >>> scene.ax.get_title()
    'No rotation (q = 1)'
    >>> plt.close(scene.figure)
    """
    return RotationScene(
        q,
        solid=solid,
        show_axis=show_axis,
        show_original=show_original,
        title=title,
        ax=ax,
        limit=limit,
    )


__all__ = [
    "AXIS_COLOURS",
    "BACK_COLOUR",
    "EDGE_COLOUR",
    "FRONT_COLOUR",
    "ORIGINAL_COLOUR",
    "ROTATED_COLOUR",
    "ROTATION_AXIS_COLOUR",
    "SIDE_COLOUR",
    "Arrow3D",
    "RotationAxisArrow",
    "RotationScene",
    "Solid",
    "SolidArtist",
    "arrow_end_2d",
    "as_points_2d",
    "as_points_3d",
    "draw_arrow_2d",
    "draw_coordinate_axes",
    "draw_points_2d",
    "draw_points_3d",
    "draw_polygon_2d",
    "draw_rotation_axis",
    "draw_solid",
    "draw_vector_3d",
    "direction_words",
    "figure_description",
    "format_direction",
    "figure_png",
    "letter_f_outline",
    "letter_f_solid",
    "new_figure",
    "plane_axes",
    "plane_description",
    "plot_plane",
    "plot_rotation",
    "set_arrow_2d",
    "set_description",
    "set_points_3d",
    "space_axes",
    "towards_viewer",
]

# In a notebook, figures are from now on shown with their descriptions as alt text.
show_with_alt_text()
