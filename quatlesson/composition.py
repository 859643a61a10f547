"""Composing rotations: q p q* for many points at once, counting the work, and the
matrix route to the axis of a rotation (an eigenvector), to set beside the quaternion's.

Used by notebook 04. Three ideas:

* :func:`rotate_with_products` computes ``q p q*`` for N points exactly as the lecture page
  writes it, two Hamilton products per point, with numpy doing all N points at once;
* :func:`multiplication_count` says how many multiplications of two numbers rotating N
  points takes, one rotation after another or composed first, and
  :func:`count_multiplications` checks that count by running the real quaternion code
  with numbers that count every multiplication they take part in;
* :func:`axis_from_matrix` finds the axis and angle of a rotation matrix the way linear
  algebra does (the eigenvector of eigenvalue 1, the angle from the trace), to compare
  with ``q.to_axis_angle()``, which reads them straight off ``q``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from quatlesson.quaternion import (
    Quaternion,
    _number_array,
    _points_array,
    _rotation_matrix,
    _vector3,
    _whole_number,
)

#: Multiplications of two numbers in one Hamilton product: 4 components times 4.
PRODUCT_MULTIPLICATIONS = 16

#: Multiplications to rotate one point by ``q p q*``: two Hamilton products.
ROTATION_MULTIPLICATIONS = 2 * PRODUCT_MULTIPLICATIONS

#: Below this size of ``M - Mᵀ`` (that is, of ``2 sin θ``) :func:`axis_from_matrix` takes
#: the turn to be 180° exactly: the skew part is then round-off, too small to give the
#: axis its sign.
HALF_TURN_TOLERANCE = 1e-12


def hamilton_products(left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """The Hamilton products of quaternions stored as rows ``[w, x, y, z]``.

    Each array has shape (4,) or (N, 4); a single quaternion is used with every row of
    the other. The formula is the one ``Quaternion.__mul__`` writes out.

    Examples
    --------
    >>> i, j = np.array([0, 1, 0, 0]), np.array([0, 0, 1, 0])
    >>> hamilton_products(i, j)  # i j = k
    array([0, 0, 0, 1])
    """
    _number_array(left, "left", "quaternions [w, x, y, z]")  # refuses text, NaN, infinity
    _number_array(right, "right", "quaternions [w, x, y, z]")
    a, b, c, d = np.moveaxis(np.asarray(left), -1, 0)
    e, f, g, h = np.moveaxis(np.asarray(right), -1, 0)
    return np.stack(
        [
            a * e - b * f - c * g - d * h,
            a * f + b * e + c * h - d * g,
            a * g - b * h + c * e + d * f,
            a * h + b * g - c * f + d * e,
        ],
        axis=-1,
    )


def rotate_with_products(q: Quaternion, points: object) -> np.ndarray:
    """Rotate points by computing ``q p q*`` literally: two Hamilton products per point.

    ``Quaternion.rotate`` gives the same result through the rotation matrix; this
    function keeps to the lecture page's formula, so that its cost can be counted (see
    :func:`multiplication_count`). Nothing is normalised: a non-unit ``q`` also scales
    every point by ``|q|²``, exactly as the formula says.

    Parameters
    ----------
    q : Quaternion
        The rotation.
    points : array-like, shape (3,) or (N, 3)
        One point or N points.

    Returns
    -------
    numpy.ndarray
        The rotated points, the same shape as ``points``.

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    >>> rotate_with_products(q, (1, 0, 2)).round(6) + 0.0
    array([ 2.,  0., -1.])
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"q must be a Quaternion, got {type(q).__name__}")
    p = _points_array(points)
    pure = np.concatenate([np.zeros(p.shape[:-1] + (1,)), p], axis=-1)
    rotated = hamilton_products(hamilton_products(q.to_array(), pure), q.conjugate().to_array())
    return rotated[..., 1:]


#: The ways of rotating one point that :func:`multiplication_count` knows, and what each
#: costs in multiplications of two numbers:
#:
#: * ``"products"``: ``q p q*`` as the lecture page writes it, two full Hamilton products
#:   (16 each), 32;
#: * ``"fast"``: the same rotation written out for a unit ``q = (w, u)`` and a pure ``p = v``,
#:   ``t = 2 (u × v)``, ``v' = v + w t + u × t``: two cross products (6 each), 2 t (3) and
#:   w t (3), 18. Real code that rotates one point with a quaternion uses this form;
#: * ``"matrix"``: the rotation matrix of ``q``, made once (9 multiplications, see
#:   :func:`matrix_of`), then 3 rows times 3 numbers, 9 a point. This is why programs that
#:   rotate many vertices convert the quaternion to a matrix first.
POINT_MULTIPLICATIONS = {"products": ROTATION_MULTIPLICATIONS, "fast": 18, "matrix": 9}

#: Multiplications to make the rotation matrix of a quaternion (see :func:`matrix_of`).
MATRIX_MULTIPLICATIONS = 9


def multiplication_count(
    n_points: int, n_rotations: int = 2, compose_first: bool = False, method: str = "products"
) -> int:
    """Multiplications of two numbers needed to rotate ``n_points`` points by several
    rotations, one after another, each point rotated by ``method`` (see
    ``POINT_MULTIPLICATIONS``: ``"products"``, ``"fast"`` or ``"matrix"``).

    * One after another: every point goes through every rotation,
      ``n_rotations × n_points × (cost a point)``.
    * Composed first: ``n_rotations - 1`` products make the single quaternion
      ``q = q_n … q_2 q_1`` (16 each), then each point is rotated once:
      ``(n_rotations - 1) × 16 + n_points × (cost a point)``.

    With ``"matrix"``, each quaternion used is first turned into its matrix (9 more).

    Examples
    --------
    >>> multiplication_count(10, 2), multiplication_count(10, 2, compose_first=True)
    (640, 336)
    >>> multiplication_count(10, 2, method="fast"), multiplication_count(10, 2, method="matrix")
    (360, 198)
    """
    _whole_number(n_points, "n_points")
    _whole_number(n_rotations, "n_rotations")
    if method not in POINT_MULTIPLICATIONS:
        known = ", ".join(repr(name) for name in POINT_MULTIPLICATIONS)
        raise ValueError(f"method must be one of {known}, got {method!r}")
    if n_rotations == 0:
        return 0
    per_point = POINT_MULTIPLICATIONS[method]
    setup = MATRIX_MULTIPLICATIONS if method == "matrix" else 0
    if compose_first:
        composing = (n_rotations - 1) * PRODUCT_MULTIPLICATIONS
        return composing + setup + n_points * per_point
    return n_rotations * (setup + n_points * per_point)


def rotate_fast(q: Quaternion, point: Sequence[float]) -> tuple:
    """Rotate one point by the unit quaternion ``q`` = (w, u) with 18 multiplications:
    ``t = 2 (u × v)``, then ``v' = v + w t + u × t``.

    It is ``q p q*`` multiplied out for a pure ``p``; plain arithmetic, so that
    :func:`count_multiplications` can count it.

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    >>> [round(c, 6) + 0.0 for c in rotate_fast(q, (1, 0, 2))]
    [2.0, 0.0, -1.0]
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"q must be a Quaternion, got {type(q).__name__}")
    _vector3(point, "point")  # only checks: the arithmetic below keeps the numbers given
    w, u = q.w, (q.x, q.y, q.z)
    t = tuple(2 * c for c in _cross(u, point))
    u_cross_t = _cross(u, t)
    return tuple(v + w * t_c + c for v, t_c, c in zip(point, t, u_cross_t))


def _cross(a: Sequence, b: Sequence) -> tuple:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def matrix_of(q: Quaternion) -> tuple:
    """The rotation matrix of the unit quaternion ``q``, as rows, with 9 multiplications.

    Plain arithmetic (``Quaternion.to_matrix`` returns the same matrix as a numpy array),
    so that :func:`count_multiplications` can count it.

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> [[round(c, 6) + 0.0 for c in row] for row in matrix_of(q)]
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    w, x, y, z = q
    x2, y2, z2 = x + x, y + y, z + z
    xx, yy, zz, xy, xz, yz = x * x2, y * y2, z * z2, x * y2, x * z2, y * z2
    wx, wy, wz = w * x2, w * y2, w * z2
    return (
        (1 - (yy + zz), xy - wz, xz + wy),
        (xy + wz, 1 - (xx + zz), yz - wx),
        (xz - wy, yz + wx, 1 - (xx + yy)),
    )


def count_multiplications(
    rotations: Sequence[Quaternion],
    points: object,
    compose_first: bool = False,
    method: str = "products",
) -> int:
    """Rotate ``points`` by ``rotations`` (first ``rotations[0]``, then the next, …) and
    count every multiplication of two numbers.

    ``method`` is how each point is rotated: ``"products"`` (the ``Quaternion`` class
    itself, ``q * p * q.conjugate()``), ``"fast"`` (:func:`rotate_fast`) or ``"matrix"``
    (:func:`matrix_of` once per quaternion, then a matrix times each point). The numbers
    are wrapped in a counting number, so this measures what the code really does; it
    agrees with :func:`multiplication_count`. It is slow (plain Python): use it for a few
    thousand points at most.

    Examples
    --------
    >>> qx = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    >>> qy = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    >>> count_multiplications([qx, qy], [(1, 0, 2)] * 10)
    640
    >>> count_multiplications([qx, qy], [(1, 0, 2)] * 10, compose_first=True, method="fast")
    196
    """
    multiplication_count(0, len(rotations), method=method)  # refuses an unknown method
    tally = [0]
    counted = [_counting_quaternion(q, tally) for q in rotations]
    p = _points_array(points).reshape(-1, 3)
    if compose_first and counted:
        single = counted[0]
        for q in counted[1:]:
            single = q * single  # first single, then q
        counted = [single]
    matrices = [matrix_of(q) for q in counted] if method == "matrix" else []
    for point in p:
        rotated = _counting_quaternion(Quaternion(0, *point), tally)
        vector = tuple(rotated)[1:]
        for n, q in enumerate(counted):
            if method == "products":
                rotated = q * rotated * q.conjugate()
            elif method == "fast":
                vector = rotate_fast(q, vector)
            else:
                vector = tuple(sum(m * v for m, v in zip(row, vector)) for row in matrices[n])
    return tally[0]


def _counting_quaternion(q: Quaternion, tally: list[int]) -> Quaternion:
    """``q`` with components that add 1 to ``tally[0]`` at every multiplication."""

    class Counted(float):
        def __mul__(self, other: object) -> Counted:
            tally[0] += 1
            return Counted(float(self) * float(other))

        __rmul__ = __mul__

        def __add__(self, other: object) -> Counted:
            return Counted(float(self) + float(other))

        __radd__ = __add__

        def __sub__(self, other: object) -> Counted:
            return Counted(float(self) - float(other))

        def __rsub__(self, other: object) -> Counted:
            return Counted(float(other) - float(self))

        def __neg__(self) -> Counted:
            return Counted(-float(self))

    return Quaternion(*(Counted(c) for c in q))


def axis_from_matrix(matrix: object, degrees: bool = False) -> tuple[np.ndarray, float]:
    """The axis and angle of a rotation matrix, found the linear-algebra way.

    The axis is the direction the rotation leaves fixed, ``M a = a``: an eigenvector of
    eigenvalue 1 (``numpy.linalg.eig``). The angle comes from two parts of ``M``: its
    trace, ``tr M = 1 + 2 cos θ``, and its skew part, ``M - Mᵀ = 2 sin θ [a]×``, whose
    three distinct entries form the vector ``2 sin θ a``. So
    ``θ = atan2(|2 sin θ a|, tr M - 1)``. (``acos((tr M - 1) / 2)`` says the same in
    exact arithmetic but loses the angle near 0° and 180°, where the cosine is flat:
    for θ = 1e-8 it gives 0.) The eigenvector's sign is free, so it is chosen to make the
    turn about it positive (right-hand rule), again from ``2 sin θ a``. The answer follows
    ``Quaternion.to_axis_angle``: angle in [0, π], the x axis for the identity, and at
    180° the axis whose first non-zero component is positive.

    The eigenvector itself is ill-conditioned for tiny angles, where all three
    eigenvalues crowd near 1: at θ = 1e-8 it is good to about 1e-8 only. Reading the
    axis off a quaternion has no such trouble.

    Examples
    --------
    >>> M = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]  # 90 degrees about z
    >>> axis, angle = axis_from_matrix(M, degrees=True)
    >>> axis.round(6) + 0.0, round(angle, 6)
    (array([0., 0., 1.]), 90.0)
    """
    M = _rotation_matrix(matrix)
    twice_sine_axis = np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])
    twice_sine = math.hypot(*twice_sine_axis)
    angle = math.atan2(twice_sine, np.trace(M) - 1)
    if angle == 0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    values, vectors = np.linalg.eig(M)
    fixed = int(np.argmin(np.abs(values - 1)))
    axis = np.real(vectors[:, fixed])
    axis = axis / np.linalg.norm(axis)
    if twice_sine < HALF_TURN_TOLERANCE:
        # 180 degrees, up to round-off: a and -a give the same turn, so pick by a fixed rule.
        first = axis[np.argmax(np.abs(axis) > 1e-9)]
        if first < 0:
            axis = -axis
    elif float(twice_sine_axis @ axis) < 0:
        axis = -axis
    axis = axis + 0.0  # turn -0.0 into 0.0 so it prints cleanly
    return axis, math.degrees(angle) if degrees else angle
