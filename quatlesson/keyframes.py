"""Animating through a chain of keyframes: choose each key's sign against the one before.

``q`` and ``-q`` are the same orientation, but not the same point of the path: a segment
from key ``a`` to key ``b`` by ``a (a* b)^t`` goes the short way round only when
``a · b >= 0``. :func:`quatlesson.slerp` checks that for each segment by itself; a curve
through all the keys at once (a spline, "squad", or a shader that blends with the plain
formula) uses the signs as stored, so they are fixed once, before the animation, each
against the *previous* key (:func:`match_signs`). Comparing every key with the first, or
storing every key with ``w >= 0`` (as ``from_matrix`` does), is not enough.

Examples
--------
>>> from quatlesson import Quaternion
>>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 170, 340)]
>>> [round(float(q.w), 3) for q in match_signs(keys)]
[1.0, 0.087, -0.985]
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from quatlesson.animation import slerp_frames
from quatlesson.quaternion import Quaternion


def _keys(keys: Sequence[Quaternion]) -> list[Quaternion]:
    keys = list(keys)
    if len(keys) < 2:
        raise ValueError(f"a chain of keyframes needs at least 2 keys, got {len(keys)}")
    for index, q in enumerate(keys):
        if not isinstance(q, Quaternion):
            raise TypeError(f"key {index} must be a Quaternion, got {type(q).__name__}")
    return keys


def match_signs(keys: Sequence[Quaternion]) -> list[Quaternion]:
    """The same orientations, each key's sign chosen so that ``previous · key >= 0``.

    The first key is kept; each later key is negated when its dot product (as 4-vectors)
    with the key before it, *as already chosen*, is negative.

    Examples
    --------
    >>> from quatlesson import Quaternion
    >>> q = Quaternion.from_axis_angle((1, 0, 0), 30, degrees=True)
    >>> print(match_signs([q, -q])[1])
    0.965926 + 0.258819i
    """
    chosen = _keys(keys)[:1]
    for key in keys[1:]:
        dot = float(chosen[-1].to_array() @ key.to_array())
        chosen.append(-key if dot < 0 else key)
    return chosen


def keyframe_path(keys: Sequence[Quaternion], frames_per_segment: int) -> list[Quaternion]:
    """The frames through the keys, each segment ``a (a* b)^t`` with the signs as given.

    This is the plain formula, with no sign check (``slerp_frames(..., shortest=False)``),
    so the path shows what the stored signs do. Each key appears once.

    Examples
    --------
    >>> from quatlesson import Quaternion
    >>> from quatlesson.animation import total_angle
    >>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 90, 180)]
    >>> round(total_angle(keyframe_path(keys, 10), degrees=True), 6)
    180.0
    """
    keys = _keys(keys)
    if isinstance(frames_per_segment, bool) or not isinstance(frames_per_segment, int):
        raise TypeError(f"frames_per_segment must be a whole number, got {frames_per_segment!r}")
    if frames_per_segment < 1:
        raise ValueError(f"frames_per_segment must be at least 1, got {frames_per_segment}")
    ts = np.linspace(0.0, 1.0, frames_per_segment + 1)
    path = [keys[0]]
    for a, b in zip(keys[:-1], keys[1:]):
        path += slerp_frames(a, b, ts, shortest=False)[1:]
    return path
