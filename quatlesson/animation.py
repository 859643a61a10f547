"""Animating rotations: frames, and how far each step turns.

An animation is a list of orientations (unit quaternions), one per frame. This module
makes such lists (by stepping an angle, or by slerp between two orientations) and
measures them: the angle between successive frames, and the total angle travelled.

Examples
--------
>>> import numpy as np
>>> from quatlesson import Quaternion
>>> q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
>>> q1 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
>>> frames = slerp_frames(q0, q1, np.linspace(0, 1, 10))
>>> round(total_angle(frames, degrees=True), 6)
90.0
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from quatlesson.alternatives import euler_path, from_euler
from quatlesson.quaternion import Quaternion, slerp


def _times(ts: object) -> np.ndarray:
    values = np.asarray(ts, dtype=float)
    if values.ndim != 1:
        raise ValueError(f"ts must be a 1D list of times, got shape {values.shape}")
    return values


def _require_quaternion(q: object, name: str) -> None:
    if not isinstance(q, Quaternion):
        raise TypeError(f"{name} must be a Quaternion, got {type(q).__name__}")


def angle_frames(
    axis: Sequence[float], angles: Sequence[float], degrees: bool = False
) -> list[Quaternion]:
    """One frame per angle: the rotation by that angle about ``axis``.

    This is the seed's "animating a large rotation in small steps, by varying the angle".

    Examples
    --------
    >>> frames = angle_frames((0, 0, 1), [0, 45, 90], degrees=True)
    >>> print(frames[2])
    0.707107 + 0.707107k
    """
    return [Quaternion.from_axis_angle(axis, angle, degrees=degrees) for angle in _times(angles)]


def power_frames(q: Quaternion, ts: Sequence[float]) -> list[Quaternion]:
    """One frame per time t: ``q ** t``, the rotation ``q`` done a fraction t of the way.

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> print(power_frames(q, [0, 0.5, 1])[1])
    0.92388 + 0.382683k
    """
    _require_quaternion(q, "q")
    return [q**t for t in _times(ts)]


def slerp_frames(
    q0: Quaternion, q1: Quaternion, ts: Sequence[float], shortest: bool = True
) -> list[Quaternion]:
    """One frame per time t, from orientation ``q0`` (t = 0) to ``q1`` (t = 1).

    With ``shortest=True`` (the default) each frame is ``slerp(q0, q1, t)``, which goes
    the shorter way round. With ``shortest=False`` the frames are
    ``q0 (q0* q1) ** t`` with ``q1`` taken exactly as given: when ``q0 · q1 < 0`` they
    arrive at the same orientation the long way round (q1 and −q1 are the same
    orientation, but not the same path).

    Examples
    --------
    >>> q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
    >>> q1 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> ts = np.linspace(0, 1, 5)
    >>> round(total_angle(slerp_frames(q0, -q1, ts), degrees=True), 6)
    90.0
    >>> round(total_angle(slerp_frames(q0, -q1, ts, shortest=False), degrees=True), 6)
    270.0
    """
    _require_quaternion(q0, "q0")
    _require_quaternion(q1, "q1")
    times = _times(ts)
    if shortest:
        return [slerp(q0, q1, t) for t in times]
    relative = q0.conjugate() * q1
    return [q0 * relative**t for t in times]


def angle_between(q0: Quaternion, q1: Quaternion, degrees: bool = False) -> float:
    """The angle of the smallest turn from orientation ``q0`` to orientation ``q1``.

    That turn is ``r = q1 q0*`` (first q0, then r, gives q1), and its angle is
    ``2 atan2(|v|, |w|)`` of ``r``: the absolute value of ``w`` makes ``q1`` and ``-q1``
    the same orientation. The answer is in [0, π].

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((1, 0, 0), 30, degrees=True)
    >>> round(angle_between(Quaternion(1.0, 0.0, 0.0, 0.0), -q, degrees=True), 6)
    30.0
    """
    _require_quaternion(q0, "q0")
    _require_quaternion(q1, "q1")
    r = q1 * q0.conjugate()
    angle = 2 * math.atan2(float(np.linalg.norm(r.vector)), abs(float(r.w)))
    return math.degrees(angle) if degrees else angle


def successive_angles(frames: Sequence[Quaternion], degrees: bool = False) -> np.ndarray:
    """The angle turned between each frame and the next (one fewer than the frames).

    Constant values mean constant angular speed.

    Examples
    --------
    >>> frames = angle_frames((0, 1, 0), [0, 10, 30], degrees=True)
    >>> successive_angles(frames, degrees=True).round(6)
    array([10., 20.])
    """
    frames = list(frames)
    for index, q in enumerate(frames):
        _require_quaternion(q, f"frame {index}")
    return np.array([angle_between(a, b, degrees=degrees) for a, b in zip(frames[:-1], frames[1:])])


def total_angle(frames: Sequence[Quaternion], degrees: bool = False) -> float:
    """The total angle travelled: the sum of the angles between successive frames.

    For a path that turns steadily about one axis this is the angle of the whole turn;
    a wobbling path travels further than the direct turn between its ends.

    Examples
    --------
    >>> frames = angle_frames((0, 0, 1), np.linspace(0, 120, 7), degrees=True)
    >>> round(total_angle(frames, degrees=True), 6)
    120.0
    """
    return float(np.sum(successive_angles(frames, degrees=degrees)))


#: The three ways notebook 06 moves between two orientations given by Euler angles.
PATH_METHODS = ("slerp", "slerp the long way", "Euler angles")


def orientation_path(
    method: str, start: Sequence[float], end: Sequence[float], ts: Sequence[float]
) -> list[Quaternion]:
    """The frames from one orientation to another, both given as (yaw, pitch, roll) in
    degrees, by one of the :data:`PATH_METHODS`.

    * ``"slerp"``: :func:`slerp_frames`, the shortest turn at constant speed;
    * ``"slerp the long way"``: the same great circle the other way round, towards
      whichever of ``q1`` and ``-q1`` slerp did *not* pick;
    * ``"Euler angles"``: the three angles stepped in a straight line
      (:func:`quatlesson.alternatives.euler_path`).

    Examples
    --------
    >>> ts = np.linspace(0, 1, 11)
    >>> for method in PATH_METHODS:
    ...     path = orientation_path(method, (0, 0, 0), (90, 0, 0), ts)
    ...     print(f"{method}: {total_angle(path, degrees=True):.1f}")
    slerp: 90.0
    slerp the long way: 270.0
    Euler angles: 90.0
    """
    if method not in PATH_METHODS:
        raise ValueError(f"method must be one of {PATH_METHODS}, got {method!r}")
    if method == "Euler angles":
        return euler_path(start, end, ts, degrees=True)
    q0 = from_euler(*start, degrees=True)
    q1 = from_euler(*end, degrees=True)
    if method == "slerp":
        return slerp_frames(q0, q1, ts)
    dot = float(np.dot(q0.to_array(), q1.to_array()))
    return slerp_frames(q0, q1 if dot < 0 else -q1, ts, shortest=False)
