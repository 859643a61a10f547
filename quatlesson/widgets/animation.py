"""The animation views of notebooks 06 and 07: a Play button steps a rotation, frame by frame.

Two views, each a plain frame function (testable, printable) and a thin widget:

* :func:`step_angle_frame` / :func:`step_angle_widget`: the lecture page's "animating a large
  rotation in small steps, by varying the angle": frame n shows the F turned by n times a
  small angle about a fixed axis.
* :func:`path_frame` / :func:`path_widget`: from one orientation to another by slerp,
  by slerp the long way round, or by stepping the three Euler angles; the path traced by
  one corner of the F is drawn, so a wobbling path shows.

The Play button is linked to the frame slider with ``ipywidgets.link``, which runs in the
kernel (``jslink`` would only run in the browser), so the slider, and the picture, follow it.
"""

from __future__ import annotations

from collections.abc import Sequence

import ipywidgets as widgets
import numpy as np

from quatlesson.alternatives import from_euler
from quatlesson.animation import (
    PATH_METHODS,
    angle_between,
    orientation_path,
    successive_angles,
)
from quatlesson.plotting import (
    ROTATION_AXIS_COLOUR,
    RotationScene,
    draw_points_3d,
    draw_solid,
    draw_vector_3d,
    set_points_3d,
)
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, interactive_view
from quatlesson.widgets.rotation import format_point

IDENTITY = Quaternion(1.0, 0.0, 0.0, 0.0)

#: The frame interval of the Play buttons, in milliseconds: 10 frames a second.
PLAY_INTERVAL_MS = 100

#: Which corner of the F the path view follows: the top corner of its upper arm.
TRACKED_CORNER = 8


def frame_controls(frames: int, value: int = 0) -> tuple[widgets.Play, widgets.IntSlider]:
    """A Play button and a frame slider from 0 to ``frames``, linked in the kernel.

    Examples
    --------
    >>> play, slider = frame_controls(10)
    >>> play.value = 3
    >>> slider.value
    3
    """
    play = widgets.Play(
        value=value, min=0, max=frames, step=1, interval=PLAY_INTERVAL_MS, description="play"
    )
    slider = widgets.IntSlider(
        value=value,
        min=0,
        max=frames,
        step=1,
        description="frame",
        continuous_update=True,
        tooltip=f"frame: the animation's step, from 0 to {frames}",
        layout=widgets.Layout(width="420px"),
    )
    widgets.link((play, "value"), (slider, "value"))
    return play, slider


def _frame_number(frame: object, frames: int) -> int:
    if isinstance(frame, bool) or not isinstance(frame, (int, np.integer)):
        raise TypeError(f"the frame must be a whole number, got {frame!r}")
    if not 0 <= frame <= frames:
        raise ValueError(f"the frame must be between 0 and {frames}, got {frame}")
    return int(frame)


# ----- stepping the angle -----------------------------------------------------------------


class StepAngleView(FrameView):
    """Frame n: the F turned by ``n * step`` degrees about a fixed axis.

    Parameters
    ----------
    frame : int
        The frame number, from 0 to ``frames``.
    axis : three numbers
        The axis (any length; drawn in purple).
    step_degrees : float
        The angle added at each frame.
    frames : int
        The last frame number.

    Attributes
    ----------
    q : Quaternion
        The rotation of this frame, ``from_axis_angle(axis, n * step)``.
    angle_degrees : float
        ``n * step``.
    scene : RotationScene
        The F (its ``rotated_vertices`` are the corners as drawn) and the axes.

    Examples
    --------
    >>> view = StepAngleView(9)
    >>> print(view.q)
    0.707107 + 0.408248i + 0.408248j + 0.408248k
    >>> view.close()
    """

    def __init__(
        self,
        frame: int = 0,
        axis: Sequence[float] = (1.0, 1.0, 1.0),
        step_degrees: float = 10.0,
        frames: int = 36,
    ) -> None:
        self.axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
        self.step_degrees = float(step_degrees)
        self.frames = int(frames)
        self.scene = RotationScene(IDENTITY, show_axis=False, show_original=True)
        self.ax = self.scene.ax
        self.figure = self.scene.figure
        self.axis_arrow = draw_vector_3d(
            self.ax, 1.3 * self.axis, color=ROTATION_AXIS_COLOUR, label="axis"
        )
        self.update(frame)

    def update(self, frame: int) -> None:
        """Show frame number ``frame``."""
        self.frame = _frame_number(frame, self.frames)
        self.angle_degrees = self.frame * self.step_degrees
        self.q = Quaternion.from_axis_angle(self.axis, self.angle_degrees, degrees=True)
        self.scene.update(self.q)
        self.ax.set_title(
            f"frame {self.frame}: {self.angle_degrees:.0f}° about {format_point(self.axis, 2)}"
        )

    def readout(self) -> str:
        """The frame, its angle, and q."""
        return (
            f"frame {self.frame} of {self.frames}: angle = {self.frame} × "
            f"{self.step_degrees:g}° = {self.angle_degrees:g}°\nq = {self.q}"
        )


def step_angle_frame(
    frame: int,
    axis: Sequence[float] = (1.0, 1.0, 1.0),
    step_degrees: float = 10.0,
    frames: int = 36,
) -> StepAngleView:
    """One frame of the angle-stepping animation.

    Examples
    --------
    >>> view = step_angle_frame(18)
    >>> print(view.readout())
    frame 18 of 36: angle = 18 × 10° = 180°
    q = 0.57735i + 0.57735j + 0.57735k
    >>> view.close()
    """
    return StepAngleView(frame, axis=axis, step_degrees=step_degrees, frames=frames)


def step_angle_widget(
    axis: Sequence[float] = (1.0, 1.0, 1.0), step_degrees: float = 10.0, frames: int = 36
) -> widgets.VBox:
    """A Play button stepping the angle, ``step_degrees`` a frame, 10 frames a second.

    Examples
    --------
    >>> box = step_angle_widget()
    >>> box.play.value = 4
    >>> box.view.angle_degrees
    40.0
    >>> box.view.close()
    """
    play, slider = frame_controls(frames)
    view = StepAngleView(0, axis=axis, step_degrees=step_degrees, frames=frames)
    box = interactive_view(view, {"frame": slider}, layout=widgets.HBox([play, slider]))
    box.play = play
    return box


# ----- from one orientation to another ----------------------------------------------------


class PathView(FrameView):
    """From orientation ``start`` to ``end`` (Euler angles in degrees) by one method.

    The F is drawn at the current frame, with faint copies at both ends; the purple line
    is the path that one corner of the F travels over the whole animation, and the dot is
    where that corner is now.

    Parameters
    ----------
    method : str
        One of :data:`~quatlesson.animation.PATH_METHODS`.
    frame : int
        The frame number, 0 to ``frames``.
    start, end : three floats
        (yaw, pitch, roll) in degrees at the first and the last frame.
    frames : int
        The last frame number (there are ``frames + 1`` frames).

    Attributes
    ----------
    path : list of Quaternion
        Every frame's orientation, for the current method.
    q : Quaternion
        This frame's orientation.
    corner_path : ndarray, shape (frames + 1, 3)
        Where the tracked corner is at each frame (the purple line).
    travelled_degrees : float
        The angle turned from the first frame up to this one.

    Examples
    --------
    >>> view = PathView("Euler angles", 25)
    >>> round(view.total_degrees, 1)
    158.3
    >>> view.close()
    """

    def __init__(
        self,
        method: str = "slerp",
        frame: int = 0,
        start: Sequence[float] = (0.0, 0.0, 0.0),
        end: Sequence[float] = (160.0, 80.0, 160.0),
        frames: int = 50,
    ) -> None:
        self.start = tuple(float(a) for a in start)
        self.end = tuple(float(a) for a in end)
        self.frames = int(frames)
        ts = np.linspace(0.0, 1.0, self.frames + 1)
        self.paths = {
            name: orientation_path(name, self.start, self.end, ts) for name in PATH_METHODS
        }
        self.scene = RotationScene(IDENTITY, show_axis=False)
        self.ax = self.scene.ax
        self.figure = self.scene.figure
        solid = self.scene.solid
        for ends in (self.start, self.end):
            ghost = draw_solid(self.ax, solid, from_euler(*ends, degrees=True), alpha=0.12)
            ghost.collection.set_zorder(0)  # under the F of the current frame
        self.corner = solid.vertices[TRACKED_CORNER]
        (self.path_line,) = self.ax.plot(
            [], [], [], "-", color=ROTATION_AXIS_COLOUR, linewidth=2.5, zorder=10
        )
        self.corner_dot = draw_points_3d(self.ax, [self.corner], color=ROTATION_AXIS_COLOUR)
        self.corner_dot.set_zorder(11)
        # Draw in zorder, not by depth, so the path stays visible in front of the F.
        self.ax.computed_zorder = False
        self.method = None
        self.update(method, frame)

    def update(self, method: str, frame: int) -> None:
        """Show frame ``frame`` of the path made by ``method``."""
        if method not in self.paths:
            raise ValueError(f"method must be one of {PATH_METHODS}, got {method!r}")
        self.frame = _frame_number(frame, self.frames)
        if method != self.method:
            self.method = method
            self.path = self.paths[method]
            self.steps_degrees = successive_angles(self.path, degrees=True)
            self.total_degrees = float(self.steps_degrees.sum())
            self.corner_path = np.array([q.rotate(self.corner) for q in self.path])
            self.path_line.set_data_3d(*self.corner_path.T)
        self.q = self.path[self.frame]
        self.travelled_degrees = float(self.steps_degrees[: self.frame].sum())
        self.scene.update(self.q)
        set_points_3d(self.corner_dot, self.corner_path[self.frame])
        self.ax.set_title(f"{method}: frame {self.frame} of {self.frames}")

    def readout(self) -> str:
        """The method, this frame's q, the angle turned so far and over the whole path."""
        direct = angle_between(self.path[0], self.path[-1], degrees=True)
        step = self.steps_degrees[self.frame - 1] if self.frame else 0.0
        return (
            f"{self.method}, frame {self.frame} of {self.frames}: q = {self.q}\n"
            f"turned {step:.2f}° since the last frame, {self.travelled_degrees:.1f}° so far\n"
            f"whole path: {self.total_degrees:.1f}° travelled for a direct turn of "
            f"{direct:.1f}°; steps from {self.steps_degrees.min():.2f}° to "
            f"{self.steps_degrees.max():.2f}°"
        )


def path_frame(
    method: str,
    frame: int,
    start: Sequence[float] = (0.0, 0.0, 0.0),
    end: Sequence[float] = (160.0, 80.0, 160.0),
    frames: int = 50,
) -> PathView:
    """One frame of the path view.

    Examples
    --------
    >>> view = path_frame("slerp", 50)
    >>> print(view.readout().splitlines()[-1])
    whole path: 99.4° travelled for a direct turn of 99.4°; steps from 1.99° to 1.99°
    >>> view.close()
    """
    return PathView(method, frame, start=start, end=end, frames=frames)


def path_widget(
    start: Sequence[float] = (0.0, 0.0, 0.0),
    end: Sequence[float] = (160.0, 80.0, 160.0),
    frames: int = 50,
) -> widgets.VBox:
    """A method menu and a Play button: watch each method go from ``start`` to ``end``.

    Examples
    --------
    >>> box = path_widget()
    >>> box.play.value = 50
    >>> box.method.value = "Euler angles"
    >>> round(box.view.travelled_degrees, 1)
    158.3
    >>> box.view.close()
    """
    play, slider = frame_controls(frames)
    method = widgets.Dropdown(options=PATH_METHODS, value="slerp", description="method")
    view = PathView("slerp", 0, start=start, end=end, frames=frames)
    box = interactive_view(
        view,
        {"method": method, "frame": slider},
        layout=widgets.VBox([method, widgets.HBox([play, slider])]),
    )
    box.play, box.method = play, method
    return box
