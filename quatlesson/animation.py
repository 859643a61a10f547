"""Animating rotations: frames, and how far each step turns.

An animation is a list of orientations (unit quaternions), one per frame. This module
makes such lists (by stepping an angle, by powers ``q ** t``, by slerp between two
orientations or through a chain of keyframes) and measures them: the angle between
successive frames, and the total angle travelled. Every helper goes the short way round
(``q`` and ``-q`` are one orientation: the sign is chosen so that neighbours have a
positive dot product), except ``slerp_frames(..., shortest=False)``, which shows the long
way on purpose. :func:`repeat_step` is the loop an engine runs, frame after frame, with
the renormalisation it needs.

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

from quatlesson.alternatives import euler_path, from_euler, to_float32
from quatlesson.quaternion import Quaternion, _number_array, _whole_number, slerp


def _times(ts: object, name: str = "ts") -> np.ndarray:
    values = _number_array(ts, name, "numbers (one a frame)")
    if values.ndim != 1:
        raise ValueError(f"{name} must be a 1D list of times, got shape {values.shape}")
    return values


def _require_quaternion(q: object, name: str) -> None:
    if not isinstance(q, Quaternion):
        raise TypeError(f"{name} must be a Quaternion, got {type(q).__name__}")


def angle_frames(
    axis: Sequence[float], angles: Sequence[float], degrees: bool = False
) -> list[Quaternion]:
    """One frame per angle: the rotation by that angle about ``axis``.

    This is the lecture page's "animating a large rotation in small steps, by varying the angle".

    Examples
    --------
    >>> frames = angle_frames((0, 0, 1), [0, 45, 90], degrees=True)
    >>> print(frames[2])
    0.707107 + 0.707107k
    """
    times = _times(angles, "angles")
    return [Quaternion.from_axis_angle(axis, angle, degrees=degrees) for angle in times]


def power_frames(q: Quaternion, ts: Sequence[float]) -> list[Quaternion]:
    """One frame per time t: the turn to orientation ``q`` done a fraction t of the way,
    the short way round.

    Each frame is ``q ** t`` with the sign of ``q`` chosen first so that ``w >= 0``:
    ``q`` and ``-q`` are the same orientation, but for ``w < 0`` the power ``q ** t``
    itself turns the long way round (its angle is over 180°). So -1, which is no turn at
    all, gives the identity in every frame, not a spin.

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> print(power_frames(q, [0, 0.5, 1])[1])
    0.92388 + 0.382683k
    >>> print(power_frames(-q, [0, 0.5, 1])[1])  # the same frames: -q is q's orientation
    0.92388 + 0.382683k
    >>> print(power_frames(Quaternion(-1.0, 0.0, 0.0, 0.0), [0, 0.5, 1])[1])
    1
    """
    _require_quaternion(q, "q")
    short = -q if q.w < 0 else q
    return [short**t for t in _times(ts)]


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
    angle = 2 * math.atan2(math.hypot(r.x, r.y, r.z), abs(float(r.w)))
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


def align_signs(keys: Sequence[Quaternion]) -> list[Quaternion]:
    """The keyframes with each sign chosen against the previous key, as chosen.

    ``q`` and ``-q`` are the same orientation, so each key may be given either way. An
    animation through the keys wants neighbours close as quaternions (``dot >= 0``):
    then a step from each key to the next is the short way, and the frames do not jump
    from ``q`` to ``-q`` at a key. Choosing every sign against the *first* key is not
    the same: keys 0°, 120°, 240° about z have ``w`` = 1, 0.5, -0.5; the last one is
    close to the 120° key (dot 0.5) although its dot with the first key is negative.

    Examples
    --------
    >>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 120, 240)]
    >>> keys[1] = -keys[1]  # the same orientation, given with the other sign
    >>> [round(float(q.w), 3) for q in keys]
    [1.0, -0.5, -0.5]
    >>> [round(float(q.w), 3) for q in align_signs(keys)]
    [1.0, 0.5, -0.5]
    """
    aligned: list[Quaternion] = []
    for index, q in enumerate(keys):
        _require_quaternion(q, f"key {index}")
        if aligned and _dot(aligned[-1], q) < 0:
            q = -q
        aligned.append(q)
    return aligned


def keyframe_frames(keys: Sequence[Quaternion], steps: int) -> list[Quaternion]:
    """The frames of an animation through ``keys``: ``steps`` slerp frames from each key
    to the next, then the last key.

    The signs are chosen first by :func:`align_signs`, so each step is the short way and
    the frames are continuous as quaternions too. Each step between keys is at most
    180°: for a longer spin, put more keys in (see :func:`quatlesson.slerp`).

    Examples
    --------
    >>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 120, 240)]
    >>> frames = keyframe_frames(keys, 4)
    >>> len(frames), round(total_angle(frames, degrees=True), 6)
    (9, 240.0)
    """
    steps = _whole_number(steps, "steps", minimum=1)
    aligned = align_signs(keys)
    if not aligned:
        raise ValueError("keyframe_frames needs at least one key")
    ts = np.arange(steps) / steps
    frames = [slerp(a, b, t) for a, b in zip(aligned[:-1], aligned[1:]) for t in ts]
    return frames + [aligned[-1]]


def _dot(p: Quaternion, q: Quaternion) -> float:
    return float(p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z)


def repeat_step(
    step: Quaternion, n_steps: int, renormalise: bool = True, float32: bool = True
) -> Quaternion:
    """The orientation after ``n_steps`` frames of the animation loop ``q ← step q``.

    This is the loop a game engine runs, in 32-bit floats by default::

        q = Quaternion(1.0, 0.0, 0.0, 0.0)
        for _ in range(n_steps):
            q = step * q
            q = q.normalized()                          # the cheap repair: q / |q|
            q = Quaternion(*to_float32(q.to_array()))   # stored as 32-bit floats

    Without the ``normalized()`` line (``renormalise=False``) round-off makes ``|q|``
    drift away from 1, and after a thousand steps or so ``q.rotate`` refuses ``q``.
    With it, ``|q|`` stays within about 1e-7 of 1 however many steps are taken.

    Parameters
    ----------
    step : Quaternion
        The rotation of one frame (a unit quaternion).
    n_steps : int
        How many frames.
    renormalise : bool
        Divide by ``|q|`` after every product.
    float32 : bool
        Round ``step`` and every ``q`` to 32-bit floats, as a graphics card keeps them.

    Examples
    --------
    >>> step = Quaternion.from_axis_angle((1, 2, 3), 0.01)
    >>> q = repeat_step(step, 5000)
    >>> abs(q.norm() - 1) < 1e-6
    True
    >>> abs(repeat_step(step, 5000, renormalise=False).norm() - 1) > 1e-6
    True
    """
    _require_quaternion(step, "step")
    step._require_unit("repeat_step")
    n_steps = _whole_number(n_steps, "n_steps", minimum=0)
    keep = _float32 if float32 else _same
    step = keep(step)
    q = Quaternion(1.0, 0.0, 0.0, 0.0)
    for _ in range(n_steps):
        q = step * q
        if renormalise:
            q = q.normalized()
        q = keep(q)
    return q


def _float32(q: Quaternion) -> Quaternion:
    return Quaternion(*to_float32(q.to_array()))


def _same(q: Quaternion) -> Quaternion:
    return q


#: The three ways notebook 07 moves between two orientations given by Euler angles.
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
