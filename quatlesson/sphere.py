"""Unit quaternions as the points of the 3-sphere, drawn in 3D by stereographic projection.

A unit quaternion ``w + xi + yj + zk`` has ``w² + x² + y² + z² = 1``: it is a point of the
3-sphere S³, the sphere of radius 1 in four dimensions. Four dimensions cannot be drawn,
but the sphere can be flattened into ordinary space, as a map flattens the Earth:
stereographic projection from the point ``−1`` sends ``q`` to

    p = (x, y, z) / (1 + w).

Then ``1`` (no turn) lands at the origin, ``i``, ``j``, ``k`` (half turns about x, y, z) on
the unit sphere at the ends of the axes, every half turn (``w = 0``) on that unit sphere,
the quaternions with ``w > 0`` inside it and those with ``w < 0`` outside; ``−1`` itself
goes off to infinity. ``q`` and ``−q`` land in opposite directions from the origin, at
distances ``d`` and ``1/d``. Great circles of S³ (the paths of slerp) become circles, or
straight lines when they pass through ``−1``.

This is the picture of the best-known interactive explanation of quaternions (Ben Eater
and Grant Sanderson's, at eater.net/quaternions).

Examples
--------
>>> from quatlesson import Quaternion
>>> stereographic(Quaternion(1.0, 0.0, 0.0, 0.0)).tolist()
[0.0, 0.0, 0.0]
>>> stereographic(Quaternion(0.0, 0.0, 1.0, 0.0)).tolist()
[0.0, 1.0, 0.0]
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from quatlesson.quaternion import Quaternion, _number, _vector3

#: Below this ``1 + w`` the point is too near ``−1``: its projection is out of any picture.
NEAR_MINUS_ONE = 1e-9


def stereographic(q: Quaternion) -> np.ndarray:
    """The point ``(x, y, z) / (1 + w)`` of space that the unit quaternion ``q`` lands on.

    Raises ValueError for ``q = −1`` (the pole: it lands at infinity) and for a ``q`` not
    of norm 1.

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> stereographic(q).round(6) + 0.0
    array([0.      , 0.      , 0.414214])
    >>> stereographic(-q).round(6) + 0.0
    array([ 0.      ,  0.      , -2.414214])
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"stereographic needs a Quaternion, got {type(q).__name__}")
    q._require_unit("stereographic")
    if 1.0 + q.w < NEAR_MINUS_ONE:
        raise ValueError(
            f"{q} is -1 (or within round-off of it), the point the projection starts from: it "
            "lands at infinity. Project -q instead (the same orientation)."
        )
    return np.asarray(q.vector, dtype=float) / (1.0 + q.w)


def stereographic_path(frames: Sequence[Quaternion], limit: float = 50.0) -> np.ndarray:
    """The projected points of ``frames``, shape (N, 3), with NaN rows where a frame lands
    further than ``limit`` from the origin (near ``−1``), so a drawn line breaks there.

    Examples
    --------
    >>> from quatlesson.animation import angle_frames
    >>> path = stereographic_path(angle_frames((0, 0, 1), [0, 180, 360], degrees=True))
    >>> path[:2].round(6) + 0.0
    array([[0., 0., 0.],
           [0., 0., 1.]])
    >>> bool(np.isnan(path[2]).all())
    True
    """
    if limit != np.inf:  # no limit at all is allowed
        limit = _number(limit, "limit", "a distance > 0 (or numpy.inf for no limit)")
    points = []
    for q in frames:
        try:
            point = stereographic(q)
        except ValueError:
            point = np.full(3, np.nan)
        points.append(point if np.linalg.norm(point) <= limit else np.full(3, np.nan))
    return np.array(points).reshape(-1, 3)


def from_stereographic(point: Sequence[float]) -> Quaternion:
    """The unit quaternion that lands on ``point``: the inverse of :func:`stereographic`.

    ``w = (1 − |p|²) / (1 + |p|²)`` and ``(x, y, z) = 2p / (1 + |p|²)``.

    Examples
    --------
    >>> print(from_stereographic((0, 1, 0)))
    j
    """
    p = np.array(_vector3(point, "point"))
    squared = float(p @ p)
    return Quaternion((1.0 - squared) / (1.0 + squared), *(2.0 * p / (1.0 + squared)))
