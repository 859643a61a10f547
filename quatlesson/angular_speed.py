"""How fast, and about which axis, an animation turns from each frame to the next.

One frame of an animation cannot show that a path speeds up or wobbles: it takes every
frame. :func:`step_axes` gives the axis of each frame-to-frame turn, :func:`axis_swing`
how far that axis is from a given one, and :func:`plot_angular_speed` draws, frame by
frame, the angle turned (the angular speed, in degrees a frame) and the swing of the axis,
for several paths in one figure. The angles themselves come from
:func:`quatlesson.animation.successive_angles`.

Examples
--------
>>> from quatlesson import Quaternion
>>> from quatlesson.animation import angle_frames
>>> frames = angle_frames((0, 0, 1), [0, 10, 30], degrees=True)
>>> axis_swing(frames, (0, 0, 1)).round(6) + 0.0
array([0., 0.])
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from quatlesson.animation import successive_angles
from quatlesson.quaternion import Quaternion, _vector3

#: Line colours and styles for the paths of one figure, in order (not the x, y, z colours).
PATH_STYLES = (("#9467bd", "-"), ("#333333", "--"), ("#8c564b", ":"))


def step_axes(frames: Sequence[Quaternion]) -> np.ndarray:
    """The unit axis of the turn from each frame to the next, shape (frames - 1, 3).

    The turn from frame ``a`` to frame ``b`` is ``r = b a*``; its axis is taken with the
    sign of the shorter turn (``r`` or ``-r``, whichever has ``w >= 0``). A step that does
    not turn at all has no axis: its row is NaN.

    Examples
    --------
    >>> from quatlesson.animation import angle_frames
    >>> step_axes(angle_frames((0, 0, 2), [0, -5, -10], degrees=True)).round(6) + 0.0
    array([[ 0.,  0., -1.],
           [ 0.,  0., -1.]])
    """
    frames = list(frames)
    for index, q in enumerate(frames):
        if not isinstance(q, Quaternion):
            raise TypeError(f"frame {index} must be a Quaternion, got {type(q).__name__}")
    axes = []
    for a, b in zip(frames[:-1], frames[1:]):
        r = b * a.conjugate()
        vector = np.asarray(r.vector, dtype=float) * (1.0 if r.w >= 0 else -1.0)
        length = float(np.linalg.norm(vector))
        axes.append(vector / length if length > 0 else np.full(3, np.nan))
    return np.array(axes).reshape(-1, 3)


def axis_swing(frames: Sequence[Quaternion], axis: Sequence[float]) -> np.ndarray:
    """The angle, in degrees, between each frame-to-frame turn's axis and ``axis``.

    All zeros means the path turns about ``axis`` all the way (as slerp does about the
    axis of the direct turn); values that change mean the path wobbles.

    Examples
    --------
    >>> from quatlesson.animation import angle_frames
    >>> axis_swing(angle_frames((0, 0, 1), [0, 10, 20], degrees=True), (1, 0, 0)).round(6)
    array([90., 90.])
    """
    direction = np.array(_vector3(axis, "axis"))
    if not np.linalg.norm(direction) > 0:
        raise ValueError(f"axis must be 3 numbers, not all zero, got {axis!r}")
    direction = direction / np.linalg.norm(direction)
    cosines = np.clip(step_axes(frames) @ direction, -1.0, 1.0)
    return np.degrees(np.arccos(cosines))


def plot_angular_speed(paths: Mapping[str, Sequence[Quaternion]], axis: Sequence[float]):
    """Two panels, frame by frame: the angle turned, and the angle of the turn's axis.

    Parameters
    ----------
    paths : mapping of name -> list of Quaternion
        The animations to compare, e.g. ``{"slerp": ..., "Euler angles": ...}``.
    axis : three numbers
        The axis the second panel measures from (usually the direct turn's).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from quatlesson.animation import angle_frames
    >>> figure = plot_angular_speed({"steady": angle_frames((0, 0, 1), [0, 10, 20])}, (0, 0, 1))
    >>> [ax.get_xlabel() for ax in figure.axes]
    ['frame', 'frame']
    >>> import matplotlib.pyplot as plt; plt.close(figure)
    """
    from quatlesson.plotting import new_figure  # matplotlib only when a figure is drawn

    if len(paths) > len(PATH_STYLES):
        raise ValueError(f"at most {len(PATH_STYLES)} paths fit one figure, got {len(paths)}")
    figure = new_figure((9.0, 3.6))
    speed_ax, swing_ax = figure.subplots(1, 2)
    for (name, frames), (colour, style) in zip(paths.items(), PATH_STYLES):
        steps = successive_angles(frames, degrees=True)
        numbers = np.arange(1, len(steps) + 1)
        speed_ax.plot(numbers, steps, style, color=colour, linewidth=2, label=name)
        swing_ax.plot(numbers, axis_swing(frames, axis), style, color=colour, linewidth=2)
    speed_ax.set_title("how far each frame turns")
    speed_ax.set_ylabel("angle since the last frame (°)")
    swing_ax.set_title("which way: the turn's axis")
    swing_ax.set_ylabel("angle from the direct turn's axis (°)")
    speed_ax.set_ylim(bottom=0)  # speeds on an honest scale, from standing still
    # Below 0 on purpose: a path that keeps its axis draws its line at 0, above the frame.
    swing_ax.set_ylim(bottom=-0.05 * max(swing_ax.get_ylim()[1], 1.0))
    for ax in (speed_ax, swing_ax):
        ax.set_xlabel("frame")
        ax.grid(alpha=0.3)
    speed_ax.legend(loc="best")
    figure.tight_layout()
    return figure
