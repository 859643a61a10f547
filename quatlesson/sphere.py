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


def great_circle(q0: Quaternion, q1: Quaternion, steps: int = 181) -> list[Quaternion]:
    """``steps`` points of the whole great circle of S³ through the unit quaternions ``q0``
    and ``q1``: the circle slerp from ``q0`` to ``q1`` travels a part of.

    It is ``cos(s) q0 + sin(s) u`` for s from 0 to 360°, with ``u`` the unit quaternion at
    right angles to ``q0`` in the plane of ``q0`` and ``q1``.

    Examples
    --------
    >>> i, j = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0)
    >>> circle = great_circle(i, j, steps=5)
    >>> [str(q) for q in circle[:3]]
    ['i', 'j', '-i']
    """
    for name, q in (("q0", q0), ("q1", q1)):
        if not isinstance(q, Quaternion):
            raise TypeError(f"great_circle needs two Quaternions, got {type(q).__name__} as {name}")
        q._require_unit("great_circle")
    a, b = q0.to_array(), q1.to_array()
    across = b - (a @ b) * a
    if np.linalg.norm(across) < NEAR_MINUS_ONE:
        raise ValueError(f"{q0} and {q1} are equal or opposite: many great circles go through them")
    across /= np.linalg.norm(across)
    s = np.linspace(0.0, 2 * np.pi, steps)[:, None]
    return [Quaternion(*row) for row in np.cos(s) * a + np.sin(s) * across]


def inside_box(points: object, limit: float) -> np.ndarray:
    """A projected path cut at the box ``|x|, |y|, |z| ≤ limit`` that a picture shows: the
    points outside become NaN (a drawn line breaks there), and where the path crosses the
    box's wall the crossing point is added, so the line runs up to the edge and no further.

    Examples
    --------
    >>> inside_box([(0, 0, 0), (4, 0, 0), (0, 0, 0)], 2).tolist()
    [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [nan, nan, nan], [2.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
    """
    path = np.asarray(points, dtype=float).reshape(-1, 3)
    inside = np.abs(path).max(axis=1) <= limit
    kept = []
    for index, point in enumerate(path):
        if (
            index
            and inside[index] != inside[index - 1]
            and not np.isnan(path[index - 1 : index + 1]).any()
        ):
            kept.append(_crossing(path[index - 1], point, limit))
        kept.append(point if inside[index] else np.full(3, np.nan))
    return np.array(kept).reshape(-1, 3)


def _crossing(a: np.ndarray, b: np.ndarray, limit: float) -> np.ndarray:
    """The point of the segment from ``a`` to ``b`` (one inside the box, one outside) on
    the box's wall."""
    inner, outer = (a, b) if np.abs(a).max() <= limit else (b, a)
    step = outer - inner
    with np.errstate(divide="ignore", invalid="ignore"):
        reach = np.where(step != 0, (np.sign(step) * limit - inner) / step, np.inf)
    return inner + min(1.0, float(reach.min())) * step
