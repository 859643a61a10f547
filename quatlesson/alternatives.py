"""The other ways to store a rotation: Euler angles and 3x3 matrices, measured.

Notebook 07 sets these beside quaternions. Everything here is plain numpy, so a student
can read how each alternative works and where it goes wrong.

Euler angles, one convention only
---------------------------------
The course uses **yaw, pitch, roll, intrinsic z-y'-x''**: turn by ``yaw`` about the
object's z axis, then by ``pitch`` about its (new) y axis, then by ``roll`` about its
(newest) x axis. The same rotation read in fixed axes is "first roll about x, then pitch
about y, then yaw about z", so as a quaternion (first q1, then q2 is q2 q1)::

    q = q_z(yaw) * q_y(pitch) * q_x(roll)        and as a matrix  R = Rz Ry Rx

This is scipy's ``Rotation.from_euler("ZYX", [yaw, pitch, roll])`` (upper case means
intrinsic) and the order of the aerospace convention; aircraft also use other axes
(x forward, y right, z *down*), so there a positive pitch raises the nose and the signs
of yaw and pitch are the opposite of these z-up ones (see notebook 07). Pitch lies in
[-90°, 90°]; at pitch ±90° yaw and roll turn the object about the same line (gimbal lock).

Matrices
--------
A rotation matrix has 9 numbers for 3 degrees of freedom: it must satisfy ``MᵀM = I``
(6 equations) and ``det M = +1``. Round-off breaks those equations; the functions below
measure how far (:func:`rotation_error`), repair it (:func:`snap_to_rotation`,
:func:`gram_schmidt`), and take the fractional power ``M**t`` the long way
(:func:`matrix_power`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from quatlesson.quaternion import (
    ANGLE_WANTED,
    Quaternion,
    _number,
    _number_array,
    _whole_number,
    as_matrix3,
)

X_AXIS = (1.0, 0.0, 0.0)
Y_AXIS = (0.0, 1.0, 0.0)
Z_AXIS = (0.0, 0.0, 1.0)

#: How close, in radians, pitch may come to ±90° before :func:`to_euler` treats it as
#: gimbal lock and sets roll to 0. Only round-off is that close: from_euler(30, 90, 10)
#: computes a pitch about 1e-16 from 90°. Setting roll to 0 there changes the rotation
#: by less than this angle, so the round trip stays at round-off.
GIMBAL_LOCK_TOLERANCE = 1e-12


# ----- Euler angles ---------------------------------------------------------------------


def from_euler(yaw: float, pitch: float, roll: float, degrees: bool = False) -> Quaternion:
    """The quaternion of yaw, pitch, roll (intrinsic z-y'-x''): ``q_z q_y q_x``.

    Parameters
    ----------
    yaw, pitch, roll : float
        The three angles, in radians unless ``degrees=True``.
    degrees : bool
        Read the angles in degrees.

    Examples
    --------
    >>> q = from_euler(90, 0, 0, degrees=True)
    >>> print(q)
    0.707107 + 0.707107k
    >>> axis, angle = from_euler(0, 90, 0, degrees=True).to_axis_angle(degrees=True)
    >>> axis, round(angle, 6)
    (array([0., 1., 0.]), 90.0)
    """
    # Checked here, so that a message names the angle (yaw, pitch or roll) that was wrong.
    yaw, pitch, roll = (
        _number(value, name, ANGLE_WANTED)
        for name, value in (("yaw", yaw), ("pitch", pitch), ("roll", roll))
    )
    q_yaw = Quaternion.from_axis_angle(Z_AXIS, yaw, degrees=degrees)
    q_pitch = Quaternion.from_axis_angle(Y_AXIS, pitch, degrees=degrees)
    q_roll = Quaternion.from_axis_angle(X_AXIS, roll, degrees=degrees)
    return q_yaw * q_pitch * q_roll


def to_euler(q: Quaternion, degrees: bool = False) -> tuple[float, float, float]:
    """The yaw, pitch, roll (intrinsic z-y'-x'') of a unit quaternion.

    Yaw and roll come back in (-180°, 180°], pitch in [-90°, 90°]. Multiplying out
    ``q = q_z(yaw) q_y(pitch) q_x(roll)`` and taking sums and differences of its
    components gives, with ``c = cos(pitch/2) + sin(pitch/2)`` and
    ``d = cos(pitch/2) - sin(pitch/2)``::

        w + y = c cos((yaw - roll)/2)        z - x = c sin((yaw - roll)/2)
        w - y = d cos((yaw + roll)/2)        z + x = d sin((yaw + roll)/2)

    So ``yaw - roll`` and ``yaw + roll`` are each twice an ``atan2``, and pitch comes
    from ``d / c = tan(45° - pitch/2)``. Every step is an ``atan2``, accurate for every
    pitch; ``asin`` of the matrix entry ``-sin(pitch)`` would lose half the digits of
    pitch near ±90°, where the sine is flat.

    At gimbal lock (pitch = ±90°) ``d`` or ``c`` is 0, and only ``yaw - roll``
    (pitch +90°) or ``yaw + roll`` (pitch -90°) is fixed by the rotation: then roll is
    set to 0 and yaw carries it all. That happens only within
    :data:`GIMBAL_LOCK_TOLERANCE` of ±90°; near it the angles are sensitive to
    round-off, but the rotation they give is right to round-off.

    Examples
    --------
    >>> q = from_euler(30, 20, 10, degrees=True)
    >>> [round(angle, 6) for angle in to_euler(q, degrees=True)]
    [30.0, 20.0, 10.0]
    >>> [round(angle, 6) + 0.0 for angle in to_euler(from_euler(30, 90, 10, degrees=True),
    ...                                                degrees=True)]
    [20.0, 90.0, 0.0]
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"to_euler needs a Quaternion, got {type(q).__name__}")
    q._require_unit("to_euler")
    w, x, y, z = (float(component) for component in q)
    c = math.hypot(w + y, z - x)  # cos(pitch/2) + sin(pitch/2), never negative
    d = math.hypot(w - y, z + x)  # cos(pitch/2) - sin(pitch/2)
    to_plus_90 = 2 * math.atan2(d, c)  # 90° - pitch
    to_minus_90 = 2 * math.atan2(c, d)  # pitch + 90°
    difference = 2 * math.atan2(z - x, w + y)  # yaw - roll
    total = 2 * math.atan2(z + x, w - y)  # yaw + roll
    if to_plus_90 < GIMBAL_LOCK_TOLERANCE:
        yaw, pitch, roll = difference, math.pi / 2, 0.0
    elif to_minus_90 < GIMBAL_LOCK_TOLERANCE:
        yaw, pitch, roll = total, -math.pi / 2, 0.0
    else:
        yaw, pitch, roll = (
            (total + difference) / 2,
            math.pi / 2 - to_plus_90,
            (total - difference) / 2,
        )
    angles = (_wrap_angle(yaw), pitch, _wrap_angle(roll))
    if degrees:
        angles = tuple(math.degrees(angle) for angle in angles)
    return angles


def _wrap_angle(angle: float) -> float:
    """The same angle in (-π, π]: adding 2π to yaw or roll does not change the rotation."""
    wrapped = math.remainder(angle, 2 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


def euler_path(
    start: Sequence[float],
    end: Sequence[float],
    ts: Sequence[float],
    degrees: bool = False,
) -> list[Quaternion]:
    """Step the three Euler angles in a straight line from ``start`` to ``end``.

    Each frame is ``from_euler(*(start + t (end - start)))``: the naive way to animate
    with Euler angles. It reaches ``end``, but by a path that is not the shortest turn.

    Parameters
    ----------
    start, end : three floats
        ``(yaw, pitch, roll)`` at t = 0 and t = 1.
    ts : floats
        The times of the frames, usually ``np.linspace(0, 1, n)``.
    degrees : bool
        Read the angles in degrees.

    Examples
    --------
    >>> frames = euler_path((0, 0, 0), (90, 0, 0), [0, 0.5, 1], degrees=True)
    >>> print(frames[1])
    0.92388 + 0.382683k
    """
    a = _three_angles(start, "start")
    b = _three_angles(end, "end")
    frames = []
    for t in _number_array(ts, "ts", "numbers (one a frame)"):
        yaw, pitch, roll = a + t * (b - a)
        frames.append(from_euler(yaw, pitch, roll, degrees=degrees))
    return frames


def _three_angles(values: object, name: str) -> np.ndarray:
    angles = _number_array(values, name, "three angles (yaw, pitch, roll)")
    if angles.shape != (3,):
        raise ValueError(
            f"{name} must be three angles (yaw, pitch, roll), got shape {angles.shape}"
        )
    return angles


# ----- matrices: measuring and repairing drift ------------------------------------------


def rotation_error(M: object) -> float:
    """How far ``M`` is from being orthogonal: the Frobenius norm ``‖MᵀM − I‖``.

    It is 0 for a rotation (up to round-off) and grows as round-off stretches or shears it.

    Examples
    --------
    >>> rotation_error(np.eye(3))
    0.0
    >>> round(rotation_error(np.diag([1.0, 1.0, 1.1])), 6)
    0.21
    """
    A = as_matrix3(M)
    return float(np.linalg.norm(A.T @ A - np.eye(3)))


def snap_to_rotation(M: object) -> np.ndarray:
    """The rotation matrix nearest to ``M``, by the singular value decomposition.

    Write ``M = U Σ Vᵀ`` and drop the stretches ``Σ``: ``R = U Vᵀ`` (with the last column
    of ``U`` flipped if that would be a reflection, det = −1). ``R`` is also the rotation
    part of the polar decomposition ``M = R S``, and of all rotations it is the closest to
    ``M`` (smallest ``‖R − M‖``). Compare the quaternion's repair: ``q / |q|``.

    Examples
    --------
    >>> R = snap_to_rotation([[1.01, 0.02, 0], [0, 0.99, 0], [0, 0, 1]])
    >>> round(rotation_error(R), 12), round(float(np.linalg.det(R)), 12)
    (0.0, 1.0)
    """
    A = as_matrix3(M)
    U, _, Vt = np.linalg.svd(A)
    if np.linalg.det(U @ Vt) < 0:
        U[:, -1] = -U[:, -1]
    return U @ Vt


def gram_schmidt(M: object) -> np.ndarray:
    """Another repair: make the columns of ``M`` orthonormal, first x, then y, then z.

    Normalise column x; remove from column y its part along x and normalise it; take
    z = x × y. The answer depends on which column goes first, so it is usually *not*
    the nearest rotation (:func:`snap_to_rotation`): one sign of why snapping is messy.

    Examples
    --------
    >>> R = gram_schmidt([[2.0, 1.0, 0], [0, 1.0, 0], [0, 0, 5.0]])
    >>> R.round(6) + 0.0
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    A = as_matrix3(M)
    x = A[:, 0] / np.linalg.norm(A[:, 0])
    y = A[:, 1] - (A[:, 1] @ x) * x
    y = y / np.linalg.norm(y)
    z = np.cross(x, y)
    return np.column_stack([x, y, z])


def matrix_power(M: object, t: float) -> np.ndarray:
    """``M**t`` for a rotation matrix, by its eigen-decomposition (the messy way).

    A rotation by θ has eigenvalues ``1, e^{iθ}, e^{-iθ}`` with complex eigenvectors.
    Write ``M = V diag(λ) V⁻¹``, raise each eigenvalue to the power ``t``, multiply back,
    and keep the real part (the imaginary part is round-off). Compare ``q ** t``.

    Raises
    ------
    ValueError
        For a rotation by 180°: then ``e^{iθ} = e^{-iθ} = -1`` and ``M**t`` is not unique
        (turn either way round the axis), so no formula can pick one.

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> half = matrix_power(q.to_matrix(), 0.5)
    >>> bool(np.allclose(half, (q ** 0.5).to_matrix()))
    True
    """
    A = as_matrix3(M)
    eigenvalues, V = np.linalg.eig(A)
    if np.min(np.abs(eigenvalues + 1)) < 1e-6:
        raise ValueError(
            "M turns by 180 degrees (it has the eigenvalue -1): M**t is not unique, "
            "since the turn can go either way round the axis"
        )
    t = _number(t, "t", "a number, such as 0.5 for half the turn")
    powered = V @ np.diag(eigenvalues**t) @ np.linalg.inv(V)
    return powered.real


# ----- repeating a small rotation: drift in 32-bit floats -------------------------------


def to_float32(values: object) -> np.ndarray:
    """Round numbers to 32-bit floats (as a graphics card stores them), kept as float64.

    Examples
    --------
    >>> float(to_float32(0.1)[()]) == 0.1
    False
    """
    return np.asarray(values, dtype=np.float32).astype(np.float64)


@dataclass(frozen=True)
class Drift:
    """The same small rotation repeated, as a matrix and as a quaternion.

    Every intermediate result is stored in 32-bit floats (see :func:`repeat_rotation`).

    Attributes
    ----------
    steps : ndarray of int
        The step counts at which the measurements were taken.
    matrix_error : ndarray
        ``‖MᵀM − I‖`` of the matrix after that many steps.
    matrix_det : ndarray
        ``det M`` after that many steps (a rotation has 1).
    quaternion_error : ndarray
        ``| |q| − 1 |`` of the quaternion after that many steps.
    matrix : ndarray
        The final matrix.
    quaternion : Quaternion
        The final quaternion.
    """

    steps: np.ndarray
    matrix_error: np.ndarray
    matrix_det: np.ndarray
    quaternion_error: np.ndarray
    matrix: np.ndarray
    quaternion: Quaternion


def repeat_rotation(step: Quaternion, n_steps: int, record_every: int | None = None) -> Drift:
    """Apply the rotation ``step`` ``n_steps`` times, as a matrix and as a quaternion.

    The matrix route computes ``M ← S M`` and the quaternion route ``q ← s q``, where
    ``S`` and ``s`` are ``step`` as a matrix and as a quaternion. After each product the
    result is rounded to 32-bit floats, as a game engine or a graphics card would keep
    it. Neither result is repaired on the way: that is the drift being measured.

    Parameters
    ----------
    step : Quaternion
        The small rotation (a unit quaternion).
    n_steps : int
        How many times to apply it.
    record_every : int, optional
        Measure every this many steps (default: only at the end).

    Examples
    --------
    >>> step = Quaternion.from_axis_angle((1, 2, 3), 0.01)
    >>> drift = repeat_rotation(step, 1000)
    >>> bool(drift.matrix_error[-1] > 1e-6), bool(drift.quaternion_error[-1] > 1e-6)
    (True, True)
    """
    if not isinstance(step, Quaternion):
        raise TypeError(f"step must be a Quaternion, got {type(step).__name__}")
    n_steps = _whole_number(n_steps, "n_steps", minimum=1)
    every = n_steps if record_every is None else _whole_number(record_every, "record_every", 1)
    S = to_float32(step.to_matrix())
    s = Quaternion(*to_float32(step.to_array()))
    M = np.eye(3)
    q = Quaternion(1.0, 0.0, 0.0, 0.0)
    steps, errors, dets, q_errors = [], [], [], []
    for n in range(1, n_steps + 1):
        M = to_float32(S @ M)
        q = Quaternion(*to_float32((s * q).to_array()))
        if n % every == 0 or n == n_steps:
            steps.append(n)
            errors.append(rotation_error(M))
            dets.append(float(np.linalg.det(M)))
            q_errors.append(abs(q.norm() - 1))
    return Drift(
        steps=np.array(steps),
        matrix_error=np.array(errors),
        matrix_det=np.array(dets),
        quaternion_error=np.array(q_errors),
        matrix=M,
        quaternion=q,
    )


def axes_angle_degrees(M: object) -> float:
    """The angle, in degrees, between the images of the x and y axes under ``M``.

    A rotation keeps them at exactly 90°; a drifted matrix shears them.

    Examples
    --------
    >>> round(axes_angle_degrees(np.eye(3)), 6)
    90.0
    """
    A = as_matrix3(M)
    x, y = A[:, 0], A[:, 1]
    # atan2(|x × y|, x · y) rather than acos of the cosine: accurate near 0° and 180° too.
    return math.degrees(math.atan2(float(np.linalg.norm(np.cross(x, y))), float(x @ y)))


# ----- printing a comparison ------------------------------------------------------------


def text_table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A plain-text table with aligned columns, for printing in a notebook.

    Examples
    --------
    >>> print(text_table(["", "matrix", "quaternion"], [["numbers", 9, 4]]))
              | matrix | quaternion
    ----------+--------+-----------
    numbers   | 9      | 4
    """
    cells = [[str(cell) for cell in header]] + [[str(cell) for cell in row] for row in rows]
    widths = [max(len(row[column]) for row in cells) for column in range(len(header))]
    widths[0] = max(widths[0], 9)
    lines = [
        " | ".join(cell.ljust(width) for cell, width in zip(row, widths)).rstrip() for row in cells
    ]
    lines.insert(1, "-+-".join("-" * width for width in widths))
    return "\n".join(lines)
