"""The gimbal-lock view of notebook 07: three Euler-angle sliders and the F they turn.

Yaw, pitch and roll (intrinsic z-y'-x'', see :mod:`quatlesson.alternatives`) each turn
the object about an axis of its own: yaw about the fixed z axis, pitch about the y axis
after the yaw, roll about the object's own x axis. The view draws these three axes and,
round each, the circle that its slider moves a point along (blue for yaw, green for
pitch, red for roll, as the z, y, x axes they start from). At pitch ±90° the roll axis
lies on the yaw axis, the two circles coincide, and two sliders do the same thing.

``gimbal_frame(yaw, pitch, roll)`` draws one frame (testable, printable);
``gimbal_widget()`` puts it behind three sliders.
"""

from __future__ import annotations

import math

import ipywidgets as widgets
import numpy as np

from quatlesson.alternatives import from_euler
from quatlesson.plotting import AXIS_COLOURS, RotationScene, draw_vector_3d, set_description
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view
from quatlesson.widgets.rotation import format_point

#: The radius of the three circles, and the length of the three axis arrows.
RING_RADIUS = 1.1

#: How many corners each drawn circle has.
RING_POINTS = 48

#: Which slider turns about which axis, the colour of the axis it starts as, and the
#: width of its circle (yaw's is widest, so at gimbal lock it shows round roll's).
GIMBAL_AXES = (("yaw", "z", 4.0), ("pitch", "y", 2.0), ("roll", "x", 1.5))


def gimbal_axes(yaw: float, pitch: float, roll: float) -> dict[str, np.ndarray]:
    """The axes the three sliders turn about, for the given angles in degrees.

    Yaw always turns about z; pitch about y turned by the yaw; roll about x turned by
    the yaw and the pitch (the object's own x axis). Roll itself does not move any of them.

    Examples
    --------
    >>> axes = gimbal_axes(0, 90, 0)
    >>> {name: a.round(6) + 0.0 for name, a in axes.items()}["roll"]
    array([ 0.,  0., -1.])
    """
    q_yaw = Quaternion.from_axis_angle((0, 0, 1), yaw, degrees=True)
    q_yaw_pitch = from_euler(yaw, pitch, 0, degrees=True)
    return {
        "yaw": np.array([0.0, 0.0, 1.0]),
        "pitch": q_yaw.rotate((0.0, 1.0, 0.0)),
        "roll": q_yaw_pitch.rotate((1.0, 0.0, 0.0)),
    }


def circle_about(axis: np.ndarray, radius: float = RING_RADIUS) -> np.ndarray:
    """``RING_POINTS + 1`` points of the circle of ``radius`` about the unit ``axis``.

    Examples
    --------
    >>> ring = circle_about(np.array([0.0, 0.0, 1.0]), 2.0)
    >>> bool(np.allclose(ring[:, 2], 0)), bool(np.allclose(np.linalg.norm(ring, axis=1), 2))
    (True, True)
    """
    helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(axis, helper)
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    s = np.linspace(0.0, 2 * math.pi, RING_POINTS + 1)[:, None]
    return radius * (np.cos(s) * u + np.sin(s) * v)


class GimbalView(FrameView):
    """The F turned by yaw, pitch, roll, with the three axes and their circles.

    Parameters
    ----------
    yaw, pitch, roll : float
        The Euler angles in degrees.

    Attributes
    ----------
    q : Quaternion
        ``from_euler(yaw, pitch, roll, degrees=True)``.
    axes : dict of name -> ndarray
        The unit axes of yaw, pitch and roll (see :func:`gimbal_axes`).
    arrows, rings : dict of name -> artist
        Their arrows and circles as drawn.
    yaw_roll_degrees : float
        The angle between the yaw and roll axes as lines (0 at gimbal lock).

    Examples
    --------
    >>> view = GimbalView(30, 90, 0)
    >>> round(view.yaw_roll_degrees, 6)
    0.0
    >>> view.close()
    """

    def __init__(self, yaw: float = 30.0, pitch: float = 45.0, roll: float = 0.0) -> None:
        self.scene = RotationScene(Quaternion(1.0, 0.0, 0.0, 0.0), show_axis=False)
        self.ax = self.scene.ax
        self.figure = self.scene.figure
        self.arrows, self.rings = {}, {}
        for name, start_axis, width in GIMBAL_AXES:
            colour = AXIS_COLOURS[start_axis]
            self.arrows[name] = draw_vector_3d(
                self.ax, (0, 0, RING_RADIUS), color=colour, label=name, linestyle="--"
            )
            (self.rings[name],) = self.ax.plot(
                [], [], [], "-", color=colour, linewidth=width, alpha=0.6
            )
        self.update(yaw, pitch, roll)

    def update(self, yaw: float, pitch: float, roll: float) -> None:
        """Turn to the Euler angles (degrees) and move the axes and circles with them."""
        for name, value in (("yaw", yaw), ("pitch", pitch), ("roll", roll)):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise TypeError(f"{name} must be a number of degrees, got {value!r}")
        self.yaw, self.pitch, self.roll = float(yaw), float(pitch), float(roll)
        self.q = from_euler(self.yaw, self.pitch, self.roll, degrees=True)
        self.axes = gimbal_axes(self.yaw, self.pitch, self.roll)
        for name, axis in self.axes.items():
            self.arrows[name].set_vector(RING_RADIUS * axis)
            self.rings[name].set_data_3d(*circle_about(axis).T)
        cosine = abs(float(self.axes["yaw"] @ self.axes["roll"]))
        self.yaw_roll_degrees = math.degrees(math.acos(min(1.0, cosine)))
        self.scene.update(self.q)
        locked = " (gimbal lock)" if self.is_locked else ""
        self.ax.set_title(
            f"yaw {self.yaw:.0f}°, pitch {self.pitch:.0f}°, roll {self.roll:.0f}°{locked}"
        )
        set_description(self.ax, self._words())

    def _words(self) -> str:
        """The picture in words: the angles, where the pitch axis points, and the F."""
        return (
            f"Yaw {self.yaw:.0f}°, pitch {self.pitch:.0f}°, roll {self.roll:.0f}°: the pitch "
            f"axis points along {format_point(self.axes['pitch'], 2)}, the yaw and roll axes "
            f"are {self.yaw_roll_degrees:.0f}° apart. {self.scene.description()}"
        )

    @property
    def is_locked(self) -> bool:
        """True when the yaw and roll axes lie on one line (pitch ±90°)."""
        return self.yaw_roll_degrees < 1e-6

    def readout(self) -> str:
        """The angles, q, the three axes and the angle between the yaw and roll axes."""
        lines = [
            f"yaw {self.yaw:.0f}°, pitch {self.pitch:.0f}°, roll {self.roll:.0f}°: q = {self.q}",
            *(f"{name} axis {format_point(axis)}" for name, axis in self.axes.items()),
            f"angle between the yaw and roll axes: {self.yaw_roll_degrees:.1f}°",
        ]
        if self.is_locked:
            lines.append("gimbal lock: yaw and roll turn the F about the same line")
        return "\n".join(lines)


def gimbal_frame(yaw: float, pitch: float, roll: float) -> GimbalView:
    """One frame of the gimbal view, angles in degrees.

    Examples
    --------
    >>> view = gimbal_frame(0, 90, 0)
    >>> print(view.readout())
    yaw 0°, pitch 90°, roll 0°: q = 0.707107 + 0.707107j
    yaw axis (0.000, 0.000, 1.000)
    pitch axis (0.000, 1.000, 0.000)
    roll axis (0.000, 0.000, -1.000)
    angle between the yaw and roll axes: 0.0°
    gimbal lock: yaw and roll turn the F about the same line
    >>> view.close()
    """
    return GimbalView(yaw, pitch, roll)


def gimbal_widget(yaw: float = 30.0, pitch: float = 90.0, roll: float = 0.0) -> widgets.VBox:
    """Three sliders, yaw, pitch (-90° to 90°) and roll, turning the F.

    Examples
    --------
    >>> box = gimbal_widget()
    >>> box.view.is_locked
    True
    >>> box.view.close()
    """
    controls = {
        "yaw": angle_slider("yaw (°)", yaw),
        "pitch": angle_slider("pitch (°)", pitch, minimum=-90.0, maximum=90.0),
        "roll": angle_slider("roll (°)", roll),
    }
    return interactive_view(GimbalView(yaw, pitch, roll), controls)
