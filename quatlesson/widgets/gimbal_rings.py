"""A real gimbal, for notebook 07: three nested rings, each turned by one Euler angle.

A gimbal holds an object in three rings. The outer ring turns about the vertical z axis
(yaw); on it, the middle ring turns about an axis across the outer ring (pitch, about the
object's y after the yaw); on that, the inner ring turns about an axis across the middle
ring (roll, about the object's own x), and the object sits in the inner ring. Each ring
carries the ones inside it, so its turn moves their axes too. At rest the three axes are
at right angles. Pitch the middle ring by 90° and the inner ring's axis swings onto the
outer ring's: two rings now turn the object about the same line, and one direction of
turning is lost. That is gimbal lock, and the view prints the angle between the two axes.

``gimbal_rings_frame(yaw, pitch, roll)`` draws one frame (testable, printable);
``gimbal_rings_widget()`` puts it behind three sliders.
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from quatlesson.alternatives import from_euler
from quatlesson.plotting import AXIS_COLOURS, RotationScene
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view
from quatlesson.widgets.gimbal import circle_about
from quatlesson.widgets.rotation import format_point

#: Each ring: its name, the axis it turns about (at rest), the normal of its plane (at
#: rest: the three rings are then at right angles), its radius and its colour (the colour
#: of the axis it turns about: blue z for yaw, green y for pitch, red x for roll).
RINGS = (
    ("yaw", (0.0, 0.0, 1.0), (0.0, 1.0, 0.0), 1.55, AXIS_COLOURS["z"]),
    ("pitch", (0.0, 1.0, 0.0), (1.0, 0.0, 0.0), 1.3, AXIS_COLOURS["y"]),
    ("roll", (1.0, 0.0, 0.0), (0.0, 0.0, 1.0), 1.05, AXIS_COLOURS["x"]),
)

#: How far each pivot axis is drawn beyond its ring.
PIVOT_REACH = 1.2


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


def axes_angle(a: np.ndarray, b: np.ndarray) -> float:
    """The angle in degrees between two axes as lines (0 to 90°: a line has no arrow).

    Examples
    --------
    >>> round(axes_angle(np.array([0, 0, 1.0]), np.array([0, 0, -1.0])), 6)
    0.0
    """
    cosine = abs(float(a @ b)) / (np.linalg.norm(a) * np.linalg.norm(b))
    return float(np.degrees(np.arccos(min(1.0, cosine))))


class GimbalRingsView(FrameView):
    """Three nested rings and the F inside them, turned by yaw, pitch and roll.

    Attributes
    ----------
    q : Quaternion
        The object's orientation, ``from_euler(yaw, pitch, roll, degrees=True)``.
    axes : dict of name -> ndarray
        The axis each ring turns about (see :func:`ring_axes`).
    rings : dict of name -> ndarray
        The points of each ring's circle as drawn.
    outer_inner_degrees : float
        The angle between the outer (yaw) and inner (roll) rings' axes: 90° at rest,
        0° at gimbal lock.

    Examples
    --------
    >>> view = GimbalRingsView(0, 90, 0)
    >>> round(view.outer_inner_degrees, 6)
    0.0
    >>> view.close()
    """

    def __init__(self, yaw: float = 30.0, pitch: float = 30.0, roll: float = 0.0) -> None:
        self.scene = RotationScene(Quaternion(1.0), show_axis=False, limit=1.6)
        self.ax, self.figure = self.scene.ax, self.scene.figure
        self.ring_lines, self.pivot_lines = {}, {}
        for name, _, _, _, colour in RINGS:
            (self.ring_lines[name],) = self.ax.plot([], [], [], "-", color=colour, linewidth=4)
            (self.pivot_lines[name],) = self.ax.plot(
                [], [], [], "--", color=colour, linewidth=1.5, label=f"{name} axis"
            )
        self.ax.legend(loc="upper left", fontsize=8)
        self.update(yaw, pitch, roll)

    def update(self, yaw: float, pitch: float, roll: float) -> None:
        """Turn the rings and the F to the Euler angles (degrees)."""
        self.angles = (float(yaw), float(pitch), float(roll))
        turns = ring_turns(*self.angles)
        self.q = turns["roll"]
        self.axes, self.rings = {}, {}
        for name, axis, normal, radius, _ in RINGS:
            self.axes[name] = turns[name].rotate(axis)
            self.rings[name] = circle_about(turns[name].rotate(normal), radius)
            self.ring_lines[name].set_data_3d(*self.rings[name].T)
            pivot = np.outer([-1, 1], PIVOT_REACH * radius * self.axes[name])
            self.pivot_lines[name].set_data_3d(*pivot.T)
        self.outer_inner_degrees = axes_angle(self.axes["yaw"], self.axes["roll"])
        self.scene.update(self.q)
        self.ax.set_title(f"yaw {yaw:.0f}°, pitch {pitch:.0f}°, roll {roll:.0f}°")

    def readout(self) -> str:
        """The angles, q, each ring's axis, and the angle between the outer and inner axes."""
        yaw, pitch, roll = self.angles
        lines = [f"yaw {yaw:.0f}°, pitch {pitch:.0f}°, roll {roll:.0f}°:  q = {self.q}"]
        lines += [f"{name:>5} ring turns about {format_point(a)}" for name, a in self.axes.items()]
        lines.append(f"angle between the yaw and roll rings' axes: {self.outer_inner_degrees:.1f}°")
        if self.outer_inner_degrees < 0.5:
            lines.append("gimbal lock: the outer and inner rings turn about the same line")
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
    >>> view.close()
    """
    return GimbalRingsView(yaw, pitch, roll)


def gimbal_rings_widget(yaw: float = 30.0, pitch: float = 30.0, roll: float = 0.0) -> widgets.VBox:
    """Three sliders, one per ring: set pitch to 90° and watch two rings' axes meet."""
    controls = {
        "yaw": angle_slider("yaw (outer ring)", yaw),
        "pitch": angle_slider("pitch (middle ring)", pitch, -90, 90),
        "roll": angle_slider("roll (inner ring)", roll),
    }
    return interactive_view(GimbalRingsView(yaw, pitch, roll), controls)
