"""The view of notebook 03: a point and a solid F turned by ``q = cos(θ/2) + sin(θ/2) a``.

The axis ``a`` is set by two angles, as on a globe: its *azimuth* (the angle from the x
axis, turning towards y, in the x-y plane) and its *elevation* (the angle up from the x-y
plane towards z). ``rotation_frame(azimuth, elevation, angle)`` draws one frame (testable,
printable); ``rotation_widget()`` puts it behind three sliders.

For notebook 05, ``reading_frame(w, x, y, z)`` and ``reading_widget()`` go the other way:
from a quaternion to the rotation it stands for, read off by ``θ = 2·atan2(|v|, w)`` and
``axis = v/|v|``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import ipywidgets as widgets
import numpy as np

from quatlesson.plotting import (
    ORIGINAL_COLOUR,
    ROTATED_COLOUR,
    RotationScene,
    Solid,
    draw_vector_3d,
    letter_f_solid,
    set_description,
)
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view, number_slider

#: The point the view follows: the lecture page's (1, 0, 2).
SEED_POINT = (1.0, 0.0, 2.0)

#: How far the axes of the 3D views reach: far enough for the point (1, 0, 2), |p| = 2.24.
VIEW_LIMIT = 2.4

#: How many corners the drawn path of the point has (it is a circular arc about the axis).
PATH_STEPS = 24


def sparse_ticks(ax: object, limit: float = VIEW_LIMIT) -> None:
    """Label only -2, 0 and 2 on each axis of a 3D view: tick labels are most of the time
    a 3D frame takes to draw, and three per axis are enough to read positions.

    Examples
    --------
    >>> from quatlesson.plotting import space_axes
    >>> ax = space_axes(limit=2.4)
    >>> sparse_ticks(ax)
    >>> [float(t) for t in ax.get_zticks()]
    [-2.0, 0.0, 2.0]
    """
    ticks = [-2.0, 0.0, 2.0] if limit >= 2 else [-1.0, 0.0, 1.0]
    for name in "xyz":
        getattr(ax, f"set_{name}ticks")(ticks)


def axis_from_angles(azimuth: float, elevation: float) -> np.ndarray:
    """The unit axis with the given azimuth and elevation, both in degrees.

    ``a = (cos e cos z, cos e sin z, sin e)`` for azimuth ``z`` and elevation ``e``: azimuth
    0 is the x axis, azimuth 90 the y axis, elevation 90 the z axis.

    Examples
    --------
    >>> axis_from_angles(90, 0).round(6) + 0.0
    array([0., 1., 0.])
    >>> axis_from_angles(45, 0).round(4) + 0.0
    array([0.7071, 0.7071, 0.    ])
    """
    for name, value in (("azimuth", azimuth), ("elevation", elevation)):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise TypeError(f"the {name} must be a number of degrees, got {value!r}")
        if not math.isfinite(value):
            raise ValueError(f"the {name} must be a finite number, got {value!r}")
    z, e = math.radians(azimuth), math.radians(elevation)
    return np.array([math.cos(e) * math.cos(z), math.cos(e) * math.sin(z), math.sin(e)])


def format_point(point: Sequence[float], digits: int = 3) -> str:
    """A point written ``(x, y, z)`` with ``digits`` decimals (never ``-0.000``).

    Examples
    --------
    >>> format_point((2, 1e-17, -1))
    '(2.000, 0.000, -1.000)'
    """
    return "(" + ", ".join(f"{round(float(c), digits) + 0.0:.{digits}f}" for c in point) + ")"


def large_f_solid(scale: float = 1.5) -> Solid:
    """The course's solid F, made ``scale`` times larger, to fill the wider 3D views.

    Examples
    --------
    >>> bool(np.allclose(large_f_solid(2).vertices, 2 * letter_f_solid().vertices))
    True
    """
    return letter_f_solid().scaled(scale)


def path_of_point(axis: np.ndarray, angle_degrees: float, point: Sequence[float]) -> np.ndarray:
    """The arc the point travels as the angle grows from 0 to ``angle_degrees``.

    Returns ``PATH_STEPS + 1`` points, from ``point`` to its image.

    Examples
    --------
    >>> path = path_of_point(np.array([0, 0, 1.0]), 90, (1, 0, 0))
    >>> path.shape, path[-1].round(6) + 0.0
    ((25, 3), array([0., 1., 0.]))
    """
    steps = np.linspace(0.0, angle_degrees, PATH_STEPS + 1)
    return np.array(
        [Quaternion.from_axis_angle(axis, step, degrees=True).rotate(point) for step in steps]
    )


class AxisAngleView(FrameView):
    """The solid F and the point p turned about an axis set by azimuth and elevation.

    The unturned F is drawn faint, the turned one in colour, with the axis in purple;
    the point is a grey dashed arrow ``p`` before and an orange arrow ``p'`` after, with
    the arc it travels (a circle about the axis) dotted.

    Parameters
    ----------
    azimuth, elevation : float
        The axis direction, in degrees (see :func:`axis_from_angles`).
    angle : float
        The angle θ in degrees (positive: counterclockwise seen from the axis tip).
    point : three numbers
        The point to follow (the lecture page's (1, 0, 2) by default).

    Attributes
    ----------
    axis : ndarray
        The unit axis a.
    q : Quaternion
        ``cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k)``.
    point, rotated_point : ndarray
        p and p' = q p q*.
    path : ndarray, shape (PATH_STEPS + 1, 3)
        The drawn arc from p to p'.
    scene : RotationScene
        The F, its axis and the coordinate axes.
    point_arrow, rotated_arrow : Arrow3D
        The arrows to p and p'.

    Examples
    --------
    >>> view = AxisAngleView(90, 0, 90)
    >>> view.rotated_point.round(6) + 0.0
    array([ 2.,  0., -1.])
    >>> view.close()
    """

    def __init__(
        self,
        azimuth: float = 90.0,
        elevation: float = 0.0,
        angle: float = 90.0,
        point: Sequence[float] = SEED_POINT,
    ) -> None:
        self.point = np.asarray(point, dtype=float)
        self.scene = RotationScene(
            Quaternion(1.0, 0.0, 0.0, 0.0),
            solid=large_f_solid(),
            show_original=True,
            limit=VIEW_LIMIT,
        )
        self.ax = self.scene.ax
        self.figure = self.scene.figure
        sparse_ticks(self.ax)
        self.point_arrow = draw_vector_3d(
            self.ax, self.point, color=ORIGINAL_COLOUR, label="p", linestyle="--"
        )
        self.rotated_arrow = draw_vector_3d(self.ax, self.point, label="p'")
        (self.path_line,) = self.ax.plot([], [], [], ":", color=ROTATED_COLOUR, linewidth=1.5)
        self.update(azimuth, elevation, angle)

    def update(self, azimuth: float, elevation: float, angle: float) -> None:
        """Turn to the rotation by ``angle`` about the axis (``azimuth``, ``elevation``)."""
        if isinstance(angle, bool) or not isinstance(angle, (int, float)):
            raise TypeError(f"the angle must be a number of degrees, got {angle!r}")
        self.azimuth, self.elevation, self.angle_degrees = (
            float(azimuth),
            float(elevation),
            float(angle),
        )
        self.axis = axis_from_angles(azimuth, elevation)
        self.q = Quaternion.from_axis_angle(self.axis, angle, degrees=True)
        self.rotated_point = self.q.rotate(self.point)
        self.path = path_of_point(self.axis, angle, self.point)
        # Draw the axis and angle as set, as the readout gives them: for a negative angle
        # q's own reading would be the same rotation about -a, the arrow flipped.
        self.scene.update(self.q, axis_angle=(self.axis, self.angle_degrees))
        self.rotated_arrow.set_vector(self.rotated_point)
        self.path_line.set_data_3d(self.path[:, 0], self.path[:, 1], self.path[:, 2])
        self.ax.set_title(f"θ = {self.angle_degrees:.0f}° about a = {format_point(self.axis, 2)}")
        set_description(
            self.ax,
            f"{self.scene.description()} The point p = {format_point(self.point, 2)} "
            f"moved to p' = {format_point(self.rotated_point, 2)}, along the dotted arc.",
        )

    def readout(self) -> str:
        """The axis, the angle, q, and p → p' with their lengths, to 3 decimals."""
        return (
            f"axis a = {format_point(self.axis)}  (azimuth {self.azimuth:.0f}°, "
            f"elevation {self.elevation:.0f}°)\n"
            f"θ = {self.angle_degrees:.0f}°   q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k)"
            f" = {self.q}\n"
            f"p = {format_point(self.point)}  →  p' = q p q* = "
            f"{format_point(self.rotated_point)}\n"
            f"|p| = {np.linalg.norm(self.point):.3f}   |p'| = "
            f"{np.linalg.norm(self.rotated_point):.3f}"
        )


def rotation_frame(
    azimuth: float, elevation: float, angle: float, point: Sequence[float] = SEED_POINT
) -> AxisAngleView:
    """One frame of the axis-angle view (all angles in degrees).

    Examples
    --------
    >>> view = rotation_frame(90, 0, 90)
    >>> print(view.readout())
    axis a = (0.000, 1.000, 0.000)  (azimuth 90°, elevation 0°)
    θ = 90°   q = cos(θ/2) + sin(θ/2)(a_x i + a_y j + a_z k) = 0.707107 + 0.707107j
    p = (1.000, 0.000, 2.000)  →  p' = q p q* = (2.000, 0.000, -1.000)
    |p| = 2.236   |p'| = 2.236
    >>> view.close()
    """
    return AxisAngleView(azimuth, elevation, angle, point=point)


def rotation_widget(
    azimuth: float = 90.0,
    elevation: float = 0.0,
    angle: float = 90.0,
    point: Sequence[float] = SEED_POINT,
) -> widgets.VBox:
    """Sliders for the axis (azimuth, elevation) and the angle, turning the F and ``point``.

    Examples
    --------
    >>> box = rotation_widget()
    >>> box.view.axis.round(6) + 0.0
    array([0., 1., 0.])
    >>> box.view.close()
    """
    view = AxisAngleView(azimuth, elevation, angle, point=point)
    controls = {
        "azimuth": angle_slider("axis azimuth (°)", azimuth),
        "elevation": angle_slider("axis elevation (°)", elevation, -90.0, 90.0),
        "angle": angle_slider("angle θ (°)", angle, -360.0, 360.0),
    }
    return interactive_view(view, controls)


# ----- notebook 05: reading the rotation off a quaternion --------------------------------


def read_rotation(q: Quaternion) -> tuple[np.ndarray | None, float]:
    """The axis and angle read straight off ``q`` by the method of notebook 05:
    ``θ = 2·atan2(|v|, w)`` in degrees (from 0 to 360) and ``axis = v/|v|``.

    The norm of ``q`` does not matter. The axis is None when ``v = 0`` (the identity, or
    ``-1``): there is nothing to divide by, and no axis is needed.

    Examples
    --------
    >>> axis, angle = read_rotation(Quaternion(-0.707, 0, -0.707, 0))
    >>> axis.round(6) + 0.0, round(angle, 6)
    (array([ 0., -1.,  0.]), 270.0)
    >>> read_rotation(Quaternion(1, 0, 0, 0))
    (None, 0.0)
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"expected a Quaternion, got {type(q).__name__}")
    if q.is_zero():
        raise ValueError("the zero quaternion 0 is not a rotation: it has no axis or angle")
    v = q.vector
    length = float(np.linalg.norm(v))
    angle = math.degrees(2 * math.atan2(length, float(q.w)))
    return (None if length == 0 else v / length), angle


class ReadingView(FrameView):
    """The rotation a quaternion ``w + xi + yj + zk`` stands for, read off it.

    The F is turned by ``q/|q|`` (the faint F is where it started), with the axis and angle
    drawn; the readout shows the reading step by step.

    Attributes
    ----------
    q : Quaternion
        The quaternion as given (any non-zero norm).
    unit : Quaternion
        ``q / |q|``, the rotation drawn.
    axis : ndarray or None
        ``v/|v|`` (None when ``v = 0``).
    angle_degrees : float
        ``2·atan2(|v|, w)``, from 0 to 360.
    scene : RotationScene
        The F, the axis and the coordinate axes.

    Examples
    --------
    >>> view = ReadingView(0.707, 0, 0.707, 0)
    >>> view.axis.round(6) + 0.0, round(view.angle_degrees, 6)
    (array([0., 1., 0.]), 90.0)
    >>> view.close()
    """

    def __init__(self, w: float = 0.707, x: float = 0.0, y: float = 0.707, z: float = 0.0):
        self.scene = RotationScene(Quaternion(1.0, 0.0, 0.0, 0.0), show_original=True)
        self.ax = self.scene.ax
        self.figure = self.scene.figure
        sparse_ticks(self.ax, 1.3)
        self.update(w, x, y, z)

    def update(self, w: float, x: float, y: float, z: float) -> None:
        """Show the rotation of ``w + xi + yj + zk`` (refused if all four are 0)."""
        q = Quaternion(w, x, y, z)
        self.axis, self.angle_degrees = read_rotation(q)
        self.q = q
        self.unit = q.normalized()
        # Draw the reading the readout gives (v/|v| and up to 360°), not q's own in [0, 180°].
        shown = None if self.axis is None else (self.axis, self.angle_degrees)
        self.scene.update(self.unit, axis_angle=shown)

    def readout(self) -> str:
        """q, its norm, θ = 2·atan2(|v|, w), the axis v/|v|, and the same rotation with an
        angle of at most 180°."""
        length = float(np.linalg.norm(self.q.vector))
        lines = [
            f"q = {self.q}   |q| = {self.q.norm():.6f}   q/|q| = {self.unit}",
            (
                f"θ = 2·atan2(|v|, w) = 2·atan2({length:.3f}, {float(self.q.w):.3f}) = "
                f"{self.angle_degrees:.3f}°"
            ),
        ]
        if self.axis is None:
            lines.append("v = 0: no axis (none is needed), the identity: nothing turns")
            return "\n".join(lines)
        lines.append(f"axis = v/|v| = {format_point(self.axis)}")
        if self.angle_degrees > 180 + 1e-9:
            lines.append(
                f"the same rotation as {360 - self.angle_degrees:.3f}° about "
                f"{format_point(-self.axis)} (the reading of -q)"
            )
        return "\n".join(lines)


def reading_frame(w: float, x: float, y: float, z: float) -> ReadingView:
    """One frame of the reading view: the rotation of ``w + xi + yj + zk``.

    Examples
    --------
    >>> print(reading_frame(0.707, 0, 0.707, 0).readout())
    q = 0.707 + 0.707j   |q| = 0.999849   q/|q| = 0.707107 + 0.707107j
    θ = 2·atan2(|v|, w) = 2·atan2(0.707, 0.707) = 90.000°
    axis = v/|v| = (0.000, 1.000, 0.000)
    """
    return ReadingView(w, x, y, z)


def reading_widget(
    w: float = 0.707, x: float = 0.0, y: float = 0.707, z: float = 0.0
) -> widgets.VBox:
    """Four sliders for ``w, x, y, z``; the F turns to the rotation read off ``q``.

    Examples
    --------
    >>> box = reading_widget()
    >>> round(box.view.angle_degrees, 6)
    90.0
    >>> box.view.close()
    """
    view = ReadingView(w, x, y, z)
    controls = {
        name: number_slider(name, value, step=0.01)
        for name, value in (("w", w), ("x", x), ("y", y), ("z", z))
    }
    return interactive_view(view, controls)
