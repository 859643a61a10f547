"""Drift on one measure: how far a rotated point lands from where it should.

A drifted matrix and a drifted quaternion go wrong in different ways (``‖MᵀM − I‖`` and
``| |q| − 1 |`` are not the same kind of number), so notebook 07 compares them on what a
program actually does with them: rotate points. Here the same small rotation is repeated
in 32-bit floats (:func:`quatlesson.alternatives.repeat_rotation`), the points are
rotated by the result, before and after each repair, and compared with the exact turn:
the step's angle times the number of steps, about the same axis.

Examples
--------
>>> from quatlesson import Quaternion
>>> errors = point_errors(Quaternion.from_axis_angle((1, 2, 3), 0.01), 1000)
>>> list(errors)
['matrix', 'quaternion', 'matrix, SVD', 'matrix, Gram-Schmidt', 'quaternion, q / |q|']
"""

from __future__ import annotations

import numpy as np

from quatlesson.alternatives import gram_schmidt, repeat_rotation, snap_to_rotation
from quatlesson.composition import rotate_with_products
from quatlesson.quaternion import Quaternion, _number_array, _points_array

#: The points measured by default: the ends of the x, y and z axes.
AXIS_POINTS = np.eye(3)


def largest_distance(points: object, targets: object) -> float:
    """The largest distance between a point and its target (rows paired in order).

    Examples
    --------
    >>> largest_distance([[0, 0, 0], [1, 1, 1]], [[0, 0, 1], [1, 1, 1]])
    1.0
    """
    moved = _number_array(points, "points", "numbers, one row (x, y, z) a point")
    wanted = _number_array(targets, "targets", "numbers, one row (x, y, z) a point")
    if moved.shape != wanted.shape:
        raise ValueError(
            f"points and targets must have the same shape, got {moved.shape} and {wanted.shape}"
        )
    return float(np.linalg.norm(moved - wanted, axis=-1).max())


def point_errors(step: Quaternion, n_steps: int, points: object = AXIS_POINTS) -> dict[str, float]:
    """Repeat ``step`` ``n_steps`` times in 32-bit floats; how far the points land off.

    Each value is the largest distance between a point rotated by the result and the same
    point rotated exactly, by ``n_steps`` times the step's angle about its axis.

    Parameters
    ----------
    step : Quaternion
        The small rotation (a unit quaternion).
    n_steps : int
        How many times it is applied.
    points : array, shape (N, 3)
        The points rotated (default: the ends of the x, y and z axes).

    Returns
    -------
    dict of str -> float
        ``"matrix"`` and ``"quaternion"`` as they drifted (the quaternion by
        :func:`sandwich`, since ``rotate`` would refuse it), then after each repair:
        ``"matrix, SVD"`` (:func:`~quatlesson.alternatives.snap_to_rotation`),
        ``"matrix, Gram-Schmidt"`` and ``"quaternion, q / |q|"``.

    Examples
    --------
    >>> errors = point_errors(Quaternion.from_axis_angle((0, 0, 1), 0.01), 100)
    >>> all(error < 1e-4 for error in errors.values())
    True
    """
    rows = np.atleast_2d(_points_array(points))
    drift = repeat_rotation(step, n_steps)
    axis, angle = step.to_axis_angle()
    exact = Quaternion.from_axis_angle(axis, n_steps * angle)
    targets = exact.rotate(rows)
    rotated = {
        "matrix": rows @ drift.matrix.T,
        "quaternion": rotate_with_products(drift.quaternion, rows),  # q p q*, |q| as drifted
        "matrix, SVD": rows @ snap_to_rotation(drift.matrix).T,
        "matrix, Gram-Schmidt": rows @ gram_schmidt(drift.matrix).T,
        "quaternion, q / |q|": drift.quaternion.normalized().rotate(rows),
    }
    return {name: largest_distance(moved, targets) for name, moved in rotated.items()}
