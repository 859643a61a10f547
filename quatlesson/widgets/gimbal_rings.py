"""A real gimbal, for notebook 07: three nested rings, each turned by one Euler angle.

A gimbal holds an object in three rings, each on two pivots set in the ring outside it.
The outer ring turns about the vertical z axis (yaw), on pivots in the fixed grey frame;
the middle ring turns on pivots in the outer ring (pitch, about the object's y after the
yaw); the inner ring turns on pivots in the middle ring (roll, about the object's own x),
and the object sits in the inner ring. So each ring's plane holds its own pivot axis and
the pivot axis of the ring inside it, and each ring carries the rings inside it.

At rest the three rings are at right angles. Pitch the middle ring by 90° and it folds
into the outer ring's plane: the inner ring's axis then lies on the outer ring's, two
rings turn the object about the same line, and one direction of turning is lost. That is
gimbal lock, seen on a real gimbal as two rings in one plane; the view prints the angle
between the two axes and between the two rings' planes.

``gimbal_rings_frame(yaw, pitch, roll)`` draws one frame (testable, printable);
``gimbal_rings_widget()`` puts it behind three sliders.
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from quatlesson.alternatives import from_euler
from quatlesson.plotting import AXIS_COLOURS, ORIGINAL_COLOUR, RotationScene, set_description
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view
from quatlesson.widgets.gimbal import circle_about
from quatlesson.widgets.rotation import format_point

#: Each ring, outside in: its name, the axis it turns about (its pivots, at rest), the
#: normal of its plane at rest, its radius and its colour (the colour of the axis it turns
#: about). A ring's plane holds its own pivot axis and the pivot axis of the ring inside
#: it: the outer ring (normal x) holds z and y, the middle ring (normal z) holds y and x,
#: the inner ring (normal y) holds x, and the F inside it.
RINGS = (
    ("yaw", (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), 1.4, AXIS_COLOURS["z"]),
    ("pitch", (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), 1.2, AXIS_COLOURS["y"]),
    ("roll", (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, AXIS_COLOURS["x"]),
)

#: The fixed frame the outer ring's pivots sit in: a grey ring that never turns, in the
#: y-z plane (normal x), holding the outer ring's pivots at ±z.
FRAME_NORMAL, FRAME_RADIUS = (1.0, 0.0, 0.0), 1.6

#: The camera (elevation, azimuth in degrees): from the front right and a little above,
#: so that no ring is seen edge on at the angles the notebook draws.
CAMERA = (20.0, -35.0)

#: How far the picture reaches along each axis: the fixed frame and its labels fit inside.
LIMIT = 1.75


def ring_turns(yaw: float, pitch: float, roll: float) -> dict[str, Quaternion]:
    """How each ring is turned, for Euler angles in degrees: yaw's ring by the yaw alone,
    pitch's by yaw then pitch, roll's by all three (the object's own orientation).

    Examples
    --------
    >>> print(ring_turns(0, 0, 90)["roll"])
    0.707107 + 0.707107i
    """
    return {
        "yaw": from_euler(yaw, 0, 0, degrees=True),
        "pitch": from_euler(yaw, pitch, 0, degrees=True),
        "roll": from_euler(yaw, pitch, roll, degrees=True),
    }


def ring_axes(yaw: float, pitch: float, roll: float) -> dict[str, np.ndarray]:
    """The axis each ring turns about, where the rings outside it have put it.

    Examples
    --------
    >>> ring_axes(0, 90, 0)["roll"].round(6) + 0.0
    array([ 0.,  0., -1.])
    """
    turns = ring_turns(yaw, pitch, roll)
    return {name: turns[name].rotate(axis) for name, axis, *_ in RINGS}


def ring_normals(yaw: float, pitch: float, roll: float) -> dict[str, np.ndarray]:
    """The normal of each ring's plane, turned with the ring.

    At pitch ±90° the middle ring folds into the outer ring's plane: same normal.

    Examples
    --------
    >>> normals = ring_normals(0, 90, 0)
    >>> normals["yaw"].round(6) + 0.0, normals["pitch"].round(6) + 0.0
    (array([1., 0., 0.]), array([1., 0., 0.]))
    """
    turns = ring_turns(yaw, pitch, roll)
    return {name: turns[name].rotate(normal) for name, _, normal, *_ in RINGS}


def axes_angle(a: np.ndarray, b: np.ndarray) -> float:
    """The angle in degrees between two axes as lines (0 to 90°: a line has no arrow).

    Examples
    --------
    >>> round(axes_angle(np.array([0, 0, 1.0]), np.array([0, 0, -1.0])), 6)
    0.0
    """
    cosine = abs(float(a @ b)) / (np.linalg.norm(a) * np.linalg.norm(b))
    return float(np.degrees(np.arccos(min(1.0, cosine))))


def outside_radii() -> dict[str, float]:
    """The radius of what holds each ring's pivots: the ring outside it, or the frame.

    Examples
    --------
    >>> outside_radii()
    {'yaw': 1.6, 'pitch': 1.4, 'roll': 1.2}
    """
    radii = [FRAME_RADIUS] + [radius for *_, radius, _ in RINGS]
    return {name: radii[index] for index, (name, *_) in enumerate(RINGS)}


class GimbalRingsView(FrameView):
    """Three nested rings on their pivots, the fixed frame, and the F inside them.

    Attributes
    ----------
    q : Quaternion
        The object's orientation, ``from_euler(yaw, pitch, roll, degrees=True)``.
    axes, normals : dict of name -> ndarray
        The axis each ring turns about and the normal of its plane
        (see :func:`ring_axes`, :func:`ring_normals`).
    rings : dict of name -> ndarray
        The points of each ring's circle as drawn.
    frame : ndarray
        The points of the fixed frame's circle.
    pivots : dict of name -> ndarray, shape (2, 3)
        Where each ring's pivot axis meets what holds it (the ring outside it, or the
        frame): the two pivot points, as drawn.
    outer_inner_degrees : float
        The angle between the outer (yaw) and inner (roll) rings' axes: 90° at rest,
        0° at gimbal lock.
    outer_middle_degrees : float
        The angle between the outer and middle rings' planes: 90° at rest, 0° at gimbal
        lock (the two rings lie in one plane).

    Examples
    --------
    >>> view = GimbalRingsView(0, 90, 0)
    >>> round(view.outer_inner_degrees, 6), round(view.outer_middle_degrees, 6)
    (0.0, 0.0)
    >>> view.close()
    """

    def __init__(self, yaw: float = 30.0, pitch: float = 30.0, roll: float = 0.0) -> None:
        self.scene = RotationScene(Quaternion(1.0), show_axis=False, limit=LIMIT)
        self.ax, self.figure = self.scene.ax, self.scene.figure
        self.ax.view_init(*CAMERA)
        self.frame = circle_about(np.array(FRAME_NORMAL), FRAME_RADIUS)
        self.ax.plot(*self.frame.T, "-", color=ORIGINAL_COLOUR, linewidth=6, label="fixed frame")
        self.ring_lines, self.axis_lines, self.pivot_lines = {}, {}, {}
        for name, _, _, _, colour in RINGS:
            (self.ring_lines[name],) = self.ax.plot([], [], [], "-", color=colour, linewidth=4)
            (self.axis_lines[name],) = self.ax.plot(
                [], [], [], "--", color=colour, linewidth=1, label=f"{name} axis"
            )
            (self.pivot_lines[name],) = self.ax.plot(
                [], [], [], "o", color=colour, markersize=7, markeredgecolor="black"
            )
        self.ax.legend(loc="upper left", fontsize=8)
        self.update(yaw, pitch, roll)

    def update(self, yaw: float, pitch: float, roll: float) -> None:
        """Turn the rings and the F to the Euler angles (degrees)."""
        self.angles = (float(yaw), float(pitch), float(roll))
        self.q = ring_turns(*self.angles)["roll"]
        self.axes, self.normals = ring_axes(*self.angles), ring_normals(*self.angles)
        self.rings, self.pivots = {}, {}
        holders = outside_radii()
        for name, _, _, radius, _ in RINGS:
            self.rings[name] = circle_about(self.normals[name], radius)
            self.pivots[name] = np.outer([-1, 1], holders[name] * self.axes[name])
            self.ring_lines[name].set_data_3d(*self.rings[name].T)
            self.axis_lines[name].set_data_3d(*self.pivots[name].T)
            self.pivot_lines[name].set_data_3d(*self.pivots[name].T)
        self.outer_inner_degrees = axes_angle(self.axes["yaw"], self.axes["roll"])
        self.outer_middle_degrees = axes_angle(self.normals["yaw"], self.normals["pitch"])
        self.scene.update(self.q)
        self.ax.set_title(f"yaw {yaw:.0f}°, pitch {pitch:.0f}°, roll {roll:.0f}°")
        set_description(self.ax, self._words())

    def _words(self) -> str:
        """The picture in words, for a reader who cannot see it."""
        words = (
            f"A gimbal at yaw {self.angles[0]:.0f}°, pitch {self.angles[1]:.0f}°, roll "
            f"{self.angles[2]:.0f}°: the outer and middle rings' planes are "
            f"{self.outer_middle_degrees:.0f}° apart. {self.scene.description()}"
        )
        return words

    def readout(self) -> str:
        """The angles, q, each ring's axis, and the angles that show gimbal lock."""
        yaw, pitch, roll = self.angles
        lines = [f"yaw {yaw:.0f}°, pitch {pitch:.0f}°, roll {roll:.0f}°:  q = {self.q}"]
        lines += [f"{name:>5} ring turns about {format_point(a)}" for name, a in self.axes.items()]
        lines.append(f"angle between the yaw and roll rings' axes: {self.outer_inner_degrees:.1f}°")
        lines.append(
            f"angle between the outer and middle rings' planes: {self.outer_middle_degrees:.1f}°"
        )
        if self.outer_inner_degrees < 0.5:
            lines.append(
                "gimbal lock: the outer and middle rings lie in one plane, and the outer and "
                "inner rings turn about the same line"
            )
        return "\n".join(lines)


def gimbal_rings_frame(yaw: float, pitch: float, roll: float) -> GimbalRingsView:
    """One frame of the three-ring gimbal (angles in degrees).

    Examples
    --------
    >>> view = gimbal_rings_frame(0, 0, 0)
    >>> print(view.readout())
    yaw 0°, pitch 0°, roll 0°:  q = 1
      yaw ring turns about (0.000, 0.000, 1.000)
    pitch ring turns about (0.000, 1.000, 0.000)
     roll ring turns about (1.000, 0.000, 0.000)
    angle between the yaw and roll rings' axes: 90.0°
    angle between the outer and middle rings' planes: 90.0°
    >>> view.close()
    """
    return GimbalRingsView(yaw, pitch, roll)


def gimbal_rings_widget(yaw: float = 30.0, pitch: float = 30.0, roll: float = 0.0) -> widgets.VBox:
    """Three sliders, one per ring: set pitch to 90° and watch two rings fold into one plane."""
    controls = {
        "yaw": angle_slider("yaw, outer ring (°)", yaw),
        "pitch": angle_slider("pitch, middle ring (°)", pitch, -90, 90),
        "roll": angle_slider("roll, inner ring (°)", roll),
    }
    return interactive_view(GimbalRingsView(yaw, pitch, roll), controls)
