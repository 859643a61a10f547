"""Quaternions in a program (notebook 08): storage orders, the rotation from one vector to
another, exp and log, integrating an angular velocity, and reading a matrix near 180°.

* :data:`STORAGE_ORDERS`: where each library puts the scalar ``w``;
  ``Quaternion.to_xyzw`` and ``Quaternion.from_xyzw`` convert.
* :func:`rotation_between`: the smallest rotation taking one direction to another,
  180° about a perpendicular axis when they are opposite.
* :func:`exp` and :func:`log`: ``exp(θ/2 a) = cos(θ/2) + sin(θ/2) a``, the unit
  quaternion of ``θ`` about ``a``, and back.
* :func:`derivative`, :func:`euler_step`, :func:`exact_step`, :func:`simulate_gyroscope`:
  ``q̇ = ½ q ω`` for ``ω`` in body axes (what a gyroscope measures), or ``q̇ = ½ ω q`` for
  ``ω`` in world axes. ``exact_step`` is exact only while ``ω`` is constant.
* :func:`integrate_rate` and :func:`fine_integration`: the same equation for an ``ω`` that
  changes with time, by Euler, exponential, midpoint or Runge–Kutta steps, and the truth to
  compare them with (Runge–Kutta steps ten times finer).
* :func:`from_matrix_naive`: reading ``q`` off a matrix by its trace alone, the method that
  fails near 180° (``Quaternion.from_matrix`` uses Shepperd's method, which does not).

Examples
--------
>>> from quatlesson import Quaternion
>>> q = rotation_between((1, 0, 0), (0, 1, 0))
>>> print(q)
0.707107 + 0.707107k
>>> q.to_xyzw().round(6)
array([0.      , 0.      , 0.707107, 0.707107])
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from quatlesson.quaternion import (
    Quaternion,
    _number,
    _number_array,
    _unit_vector,
    _vector3,
    _whole_number,
    as_matrix3,
)

#: Where each library stores the four numbers of ``w + xi + yj + zk``.
STORAGE_ORDERS = {
    "this course (quatlesson)": "w, x, y, z",
    "scipy Rotation.from_quat / as_quat": "x, y, z, w",
    "ROS geometry_msgs/Quaternion": "x, y, z, w",
    "Unity new Quaternion(x, y, z, w)": "x, y, z, w",
    "Eigen q.coeffs()": "x, y, z, w",
    "Eigen constructor Quaternion(w, x, y, z)": "w, x, y, z",
}

#: Below this length of ``u × v`` (for unit u and v), opposite directions count as exactly
#: opposite: the direction of a cross product that small is mostly round-off.
PARALLEL_TOLERANCE = 1e-9

#: The frames an angular velocity can be given in.
AXES = ("body", "world")

#: What a time step is, in the messages that refuse a ``dt`` such as ``'0.01'``.
DT_WANTED = "a number: the time step in seconds"


def _unit_direction(vector: Sequence[float], name: str) -> np.ndarray:
    values = _vector3(vector, name)
    if not any(values):
        raise ValueError(
            f"{name} = (0, 0, 0) has no direction, so no rotation takes it anywhere: "
            "give a non-zero vector"
        )
    return np.array(_unit_vector(values))  # exact scaling first: no underflow at 1e-200


def perpendicular(vector: Sequence[float]) -> np.ndarray:
    """A unit vector perpendicular to ``vector`` (non-zero).

    It crosses ``vector`` with the coordinate axis it is least aligned with, so the cross
    product is never small.

    Examples
    --------
    >>> perpendicular((1, 0, 0))
    array([0., 0., 1.])
    """
    u = _unit_direction(vector, "vector")
    least_aligned = np.eye(3)[int(np.argmin(np.abs(u)))]
    normal = np.cross(u, least_aligned)
    return normal / np.linalg.norm(normal)


def rotation_between(u: Sequence[float], v: Sequence[float]) -> Quaternion:
    """The smallest rotation that turns the direction of ``u`` into the direction of ``v``.

    Its axis is ``u × v`` (normalised) and its angle the angle between them,
    ``θ = atan2(|u × v|, u·v)`` (atan2 rather than acos: accurate for every angle).
    When ``u`` and ``v`` are opposite, ``u × v = 0`` and every axis perpendicular to ``u``
    gives a smallest turn (180°): this returns 180° about :func:`perpendicular` ``(u)``.
    The lengths of ``u`` and ``v`` do not matter.

    Raises
    ------
    ValueError
        When ``u`` or ``v`` is the zero vector, which has no direction.

    Examples
    --------
    >>> q = rotation_between((1, 1, 0), (0, 1, 1))
    >>> axis, angle = q.to_axis_angle(degrees=True)
    >>> axis.round(4), round(angle, 6)
    (array([ 0.5774, -0.5774,  0.5774]), 60.0)
    >>> print(rotation_between((1, 0, 0), (-2, 0, 0)))  # opposite: 180° about z
    k
    """
    a = _unit_direction(u, "u")
    b = _unit_direction(v, "v")
    cross = np.cross(a, b)
    sine = float(np.linalg.norm(cross))
    cosine = float(a @ b)
    if sine <= PARALLEL_TOLERANCE:
        if cosine > 0:
            return Quaternion(1.0, 0.0, 0.0, 0.0)
        # cos 90° is exactly 0 here, not the 6e-17 of math.cos(math.pi / 2).
        return Quaternion(0.0, *perpendicular(a))
    return Quaternion.from_axis_angle(cross, math.atan2(sine, cosine))


def exp(q: Quaternion) -> Quaternion:
    """The exponential ``e^q = e^w (cos|v| + sin|v| v/|v|)`` of ``q = w + v``.

    For a pure ``q = (θ/2) a`` with a unit axis ``a`` it is ``cos(θ/2) + sin(θ/2) a``: the
    rotation by ``θ`` about ``a``. So a *rotation vector* ``r = θ a`` (what scipy's
    ``from_rotvec`` takes) is the rotation ``exp(r / 2)``.

    Examples
    --------
    >>> import math
    >>> print(exp(Quaternion(0, 0, 0, math.pi / 4)))  # 90° about z
    0.707107 + 0.707107k
    >>> print(exp(Quaternion(1, 0, 0, 0)))  # a real number: e¹
    2.71828
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"exp takes a Quaternion, got {type(q).__name__}")
    length = math.hypot(q.x, q.y, q.z)
    try:
        scale = math.exp(q.w)
    except OverflowError:
        raise ValueError(
            f"exp(q) overflows: e^w is beyond the largest float for w = {q.w:g}. "
            "A rotation needs only a pure q (w = 0): exp(θ/2 a) is the turn by θ about a."
        ) from None
    if length == 0:
        return Quaternion(scale, 0.0, 0.0, 0.0)
    factor = scale * math.sin(length) / length
    return Quaternion(scale * math.cos(length), factor * q.x, factor * q.y, factor * q.z)


def log(q: Quaternion) -> Quaternion:
    """The logarithm ``log q = ln|q| + (v/|v|) atan2(|v|, w)`` of a non-zero ``q = w + v``.

    For a unit ``q = cos(θ/2) + sin(θ/2) a`` it is the pure quaternion ``(θ/2) a``, with
    ``θ`` in [0°, 360°]: ``exp(log q) = q``. Read the rotation off it: the angle is twice its
    length, the axis its direction. Twice it is the *rotation vector* ``θ a`` (scipy's
    ``as_rotvec``, ``θ`` at most 180°) only when ``w >= 0``: for ``w < 0`` it is the long
    way round, over 180°, and ``2 log(-q)`` is the rotation vector.

    Raises
    ------
    ValueError
        For 0, and for a negative real number such as -1, whose logarithm could point
        along any axis (-1 is a full turn about every axis).

    Examples
    --------
    >>> q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> print(log(q))  # (π/4) k
    0.785398k
    >>> print(log(Quaternion(math.e, 0, 0, 0)))
    1
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"log takes a Quaternion, got {type(q).__name__}")
    if q.is_zero():
        raise ValueError("log(0) does not exist: e^q is never 0")
    length = math.hypot(q.x, q.y, q.z)
    real_part = math.log(q.norm())
    if length == 0:
        if q.w > 0:
            return Quaternion(real_part, 0.0, 0.0, 0.0)
        raise ValueError(
            f"log({float(q.w):g}) has no single answer: e^(π a) = -1 for every unit axis a. "
            "As a rotation -1 is the same as 1, whose log is 0: use -q."
        )
    factor = math.atan2(length, float(q.w)) / length
    return Quaternion(real_part, factor * q.x, factor * q.y, factor * q.z)


def _check_axes(axes: str) -> None:
    if axes not in AXES:
        raise ValueError(
            f"axes must be 'body' (ω as a gyroscope measures it, in the object's own axes) "
            f"or 'world' (ω in the fixed axes), got {axes!r}"
        )


def derivative(q: Quaternion, omega: Sequence[float], axes: str = "body") -> Quaternion:
    """How fast ``q`` changes when the object turns at angular velocity ``ω`` (rad/s).

    ``q̇ = ½ q ω`` for ``ω`` in **body** axes (the object's own, as a gyroscope fixed to it
    measures), ``q̇ = ½ ω q`` for ``ω`` in **world** axes; ``ω`` is the pure quaternion
    ``ω_x i + ω_y j + ω_z k``. The two agree when ``ω_world = q ω_body q*``.

    Examples
    --------
    >>> print(derivative(Quaternion(1, 0, 0, 0), (0, 0, 2)))
    k
    """
    _check_axes(axes)
    if not isinstance(q, Quaternion):
        raise TypeError(f"q must be a Quaternion (the orientation), got {type(q).__name__}")
    w = Quaternion.from_point(omega)
    return 0.5 * (q * w if axes == "body" else w * q)


def euler_step(q: Quaternion, omega: Sequence[float], dt: float, axes: str = "body") -> Quaternion:
    """One step of Euler's method, ``q + dt q̇``: cheap, but not of norm 1 any more.

    ``q ω`` is perpendicular to ``q`` (for a pure ``ω``), so each step multiplies ``|q|`` by
    ``√(1 + (|ω| dt / 2)²)``: without renormalising, the norm only grows.

    Examples
    --------
    >>> q = euler_step(Quaternion(1, 0, 0, 0), (0, 0, 2), 0.1)
    >>> print(q, round(q.norm(), 6))
    1 + 0.1k 1.004988
    """
    return q + _number(dt, "dt", DT_WANTED) * derivative(q, omega, axes)


def exact_step(q: Quaternion, omega: Sequence[float], dt: float, axes: str = "body") -> Quaternion:
    """The exponential step: the turn ``Δ = exp(½ ω dt)`` (by ``|ω| dt`` about ``ω``),
    applied as ``q Δ`` in body axes or ``Δ q`` in world axes.

    It is exact **only while ω is constant** during ``dt``. For an ``ω`` that changes, it
    uses one reading for the whole step: taken at the step's start, it lags half a step
    behind and its error grows like ``dt`` (as Euler's does); taken at the step's middle
    (:func:`integrate_rate` with ``method="midpoint"``) the error falls like ``dt²``.

    Examples
    --------
    >>> q = exact_step(Quaternion(1, 0, 0, 0), (0, 0, math.pi), 0.5)  # 90° about z
    >>> print(q)
    0.707107 + 0.707107k
    """
    _check_axes(axes)
    if not isinstance(q, Quaternion):
        raise TypeError(f"q must be a Quaternion (the orientation), got {type(q).__name__}")
    turn = exp(0.5 * _number(dt, "dt", DT_WANTED) * Quaternion.from_point(omega))
    return q * turn if axes == "body" else turn * q


def simulate_gyroscope(
    q0: Quaternion,
    rates: object,
    dt: float,
    axes: str = "body",
    method: str = "euler",
    renormalise: bool = True,
) -> list[Quaternion]:
    """Integrate a sequence of angular velocities, one per time step, from ``q0``.

    Parameters
    ----------
    q0 : Quaternion
        The orientation at the start.
    rates : array of shape (N, 3)
        ``ω`` at each step, in rad/s (a gyroscope's readings for ``axes="body"``).
    dt : float
        The time step, in seconds.
    axes : "body" or "world"
        The frame ``ω`` is given in: ``q̇ = ½ q ω`` or ``q̇ = ½ ω q``.
    method : "euler" or "exact"
        :func:`euler_step` or :func:`exact_step` (exact only for an ``ω`` constant during
        each step; for a changing ``ω`` see :func:`integrate_rate`).
    renormalise : bool
        Divide by ``|q|`` after every step (the usual repair in a real loop).

    Returns
    -------
    list of Quaternion
        N + 1 orientations, ``q0`` first.

    Examples
    --------
    >>> rates = [(0, 0, 1.0)] * 1000  # 1 rad/s about z for 10 s
    >>> drifted = simulate_gyroscope(Quaternion(1, 0, 0, 0), rates, 0.01, renormalise=False)
    >>> round(drifted[-1].norm(), 6)  # (1 + (1 × 0.01 / 2)²) ** (1000 / 2)
    1.012578
    >>> kept = simulate_gyroscope(Quaternion(1, 0, 0, 0), rates, 0.01)
    >>> round(kept[-1].norm(), 12)
    1.0
    """
    if method not in ("euler", "exact"):
        raise ValueError(f"method must be 'euler' or 'exact', got {method!r}")
    readings = _number_array(rates, "rates", "numbers, one (ω_x, ω_y, ω_z) a step")
    dt = _number(dt, "dt", DT_WANTED)
    if readings.ndim != 2 or readings.shape[1] != 3:
        raise ValueError(
            f"rates must have shape (N, 3): one (ω_x, ω_y, ω_z) per step, got {readings.shape}"
        )
    step = euler_step if method == "euler" else exact_step
    path = [q0]
    q = q0
    for omega in readings:
        q = step(q, omega, dt, axes)
        if renormalise:
            q = q.normalized()
        path.append(q)
    return path


#: The methods of :func:`integrate_rate`, each with what one step does.
INTEGRATION_METHODS = {
    "euler": "q + dt q̇(t), then q / |q|",
    "exponential": "q exp(½ ω(t) dt): exact only for a constant ω",
    "midpoint": "q exp(½ ω(t + dt/2) dt): the rate in the middle of the step",
    "rk4": "Runge–Kutta, four slopes a step, then q / |q|",
}


def _product_arrays(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Hamilton product of two quaternions stored as arrays (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ]
    )


def _slope(q: np.ndarray, omega: np.ndarray, axes: str) -> np.ndarray:
    """``q̇ = ½ q ω`` (body axes) or ``½ ω q`` (world axes), on arrays."""
    w = np.array([0.0, *omega])
    return 0.5 * (_product_arrays(q, w) if axes == "body" else _product_arrays(w, q))


def _turn(q: np.ndarray, omega: np.ndarray, dt: float, axes: str) -> np.ndarray:
    """``q exp(½ ω dt)`` (body axes) or ``exp(½ ω dt) q`` (world axes), on arrays."""
    half_angle = 0.5 * dt * float(np.linalg.norm(omega))
    delta = np.array([1.0, 0.0, 0.0, 0.0])
    if half_angle > 0:
        axis = omega / np.linalg.norm(omega)
        delta = np.array([math.cos(half_angle), *(math.sin(half_angle) * axis)])
    return _product_arrays(q, delta) if axes == "body" else _product_arrays(delta, q)


def integrate_rate(
    q0: Quaternion,
    rate: object,
    duration: float,
    steps: int,
    method: str = "midpoint",
    axes: str = "body",
) -> list[Quaternion]:
    """Integrate ``q̇ = ½ q ω(t)`` (or ``½ ω(t) q``) for an ``ω`` that changes with time.

    Parameters
    ----------
    q0 : Quaternion
        The orientation at ``t = 0``.
    rate : callable
        ``rate(t)`` gives ``ω`` at time ``t`` (seconds), in rad/s.
    duration : float
        How long, in seconds.
    steps : int
        How many equal steps, each ``dt = duration / steps``.
    method : one of :data:`INTEGRATION_METHODS`
        ``"euler"`` (renormalised), ``"exponential"`` (the reading at the step's start,
        turned exactly: exact only if ``ω`` is constant), ``"midpoint"`` (the reading in
        the middle of the step, turned exactly) or ``"rk4"``.
    axes : "body" or "world"
        The frame ``ω`` is given in.

    Why the midpoint: over one step the true turn is not ``exp(½ ω(t) dt)`` of any one
    reading when ``ω`` changes. The reading at the start is half a step early, an error of
    order ``dt²`` each step that adds up to order ``dt``. The reading in the middle cancels
    that; what is left is of order ``dt³`` a step: the change of ``ω``'s *size* along the
    step, and *coning*, the turn that appears when ``ω``'s *direction* changes, because
    the small turns of the step do not commute (``½ ∫ ω × ω̇``, Bortz's correction).

    Returns
    -------
    list of Quaternion
        ``steps + 1`` orientations, at ``t = 0, dt, …, duration``.

    Examples
    --------
    >>> spin = lambda t: (0.0, 0.0, 2.0)  # a constant ω: every method but Euler is exact
    >>> q = integrate_rate(Quaternion(1.0), spin, 0.5, 10, "exponential")[-1]
    >>> print(q)  # 1 rad about z
    0.877583 + 0.479426k
    """
    _check_axes(axes)
    if method not in INTEGRATION_METHODS:
        raise ValueError(f"method must be one of {sorted(INTEGRATION_METHODS)}, got {method!r}")
    if not callable(rate):
        raise TypeError(f"rate must be a function of t giving ω, got {type(rate).__name__}")
    if not isinstance(q0, Quaternion):
        raise TypeError(f"q0 must be a Quaternion (the orientation), got {type(q0).__name__}")
    duration = _number(duration, "duration", "a number: the time in seconds")
    steps = _whole_number(steps, "steps", minimum=1)
    dt = duration / steps
    return [Quaternion(*q) for q in _integrate(q0.to_array(), rate, dt, steps, method, axes)]


def _integrate(
    q: np.ndarray, rate: object, dt: float, steps: int, method: str, axes: str, keep: bool = True
) -> list[np.ndarray]:
    """The orientations of :func:`integrate_rate` as arrays (only the last if not keep)."""

    def omega(t: float) -> np.ndarray:
        return np.array(_vector3(rate(t), "rate(t)"))

    path = [q]
    for n in range(steps):
        t = n * dt
        if method == "euler":
            q = q + dt * _slope(q, omega(t), axes)
        elif method == "exponential":
            q = _turn(q, omega(t), dt, axes)
        elif method == "midpoint":
            q = _turn(q, omega(t + dt / 2), dt, axes)
        else:
            middle = omega(t + dt / 2)
            k1 = _slope(q, omega(t), axes)
            k2 = _slope(q + 0.5 * dt * k1, middle, axes)
            k3 = _slope(q + 0.5 * dt * k2, middle, axes)
            k4 = _slope(q + dt * k3, omega(t + dt), axes)
            q = q + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        q = q / np.linalg.norm(q)
        if keep:
            path.append(q)
    return path if keep else [q]


def fine_integration(
    q0: Quaternion, rate: object, duration: float, steps: int, axes: str = "body"
) -> Quaternion:
    """The truth to compare a loop with: Runge–Kutta steps 10 times finer than ``steps``.

    RK4's error falls like ``dt⁴``: steps 10 times finer make it 10,000 times smaller than
    RK4's own with ``steps`` steps, far below what any loop of ``steps`` steps reaches.

    Examples
    --------
    >>> spin = lambda t: (0.0, 0.0, 2.0)
    >>> print(fine_integration(Quaternion(1.0), spin, 0.5, 5))
    0.877583 + 0.479426k
    """
    _check_axes(axes)
    if not isinstance(q0, Quaternion):
        raise TypeError(f"q0 must be a Quaternion (the orientation), got {type(q0).__name__}")
    if not callable(rate):
        raise TypeError(f"rate must be a function of t giving ω, got {type(rate).__name__}")
    steps = 10 * _whole_number(steps, "steps", minimum=1)
    dt = _number(duration, "duration", "a number: the time in seconds") / steps
    (last,) = _integrate(q0.to_array(), rate, dt, steps, "rk4", axes, keep=False)
    return Quaternion(*last)


def from_matrix_naive(matrix: object) -> Quaternion:
    """Read ``q`` off a rotation matrix by the trace alone: ``w = ½√(1 + tr M)``, then
    ``x = (M₃₂ - M₂₃) / 4w`` and so on. Right in exact arithmetic, but near 180° ``w`` is
    tiny and dividing by it magnifies round-off; at exactly 180° it divides by zero.
    ``Quaternion.from_matrix`` divides by the largest component instead (Shepperd).

    Raises
    ------
    ZeroDivisionError
        When ``w`` comes out 0 (a turn of exactly 180°).

    Examples
    --------
    >>> print(from_matrix_naive([[0, -1, 0], [1, 0, 0], [0, 0, 1]]))
    0.707107 + 0.707107k
    """
    M = as_matrix3(matrix, "a rotation matrix")
    w = 0.5 * math.sqrt(max(0.0, 1 + M[0, 0] + M[1, 1] + M[2, 2]))
    if w == 0:
        raise ZeroDivisionError("w = 0 (a turn of 180°): the trace method divides by zero")
    return Quaternion(
        w,
        (M[2, 1] - M[1, 2]) / (4 * w),
        (M[0, 2] - M[2, 0]) / (4 * w),
        (M[1, 0] - M[0, 1]) / (4 * w),
    )
