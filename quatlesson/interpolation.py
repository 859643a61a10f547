"""Moving between orientations: slerp in closed form, its cheaper cousin nlerp, and squad.

:func:`quatlesson.slerp` computes slerp as ``q0 (q0* q1)^t``, a power. Programs usually
write it another way, as a weighted sum of the two 4-vectors:

    slerp(q0, q1, t) = (sin((1 − t) Ω) q0 + sin(t Ω) q1) / sin Ω,    cos Ω = q0 · q1,

where Ω is the angle between ``q0`` and ``q1`` as points of the 3-sphere (half the angle
of the turn between the two orientations). :func:`slerp_closed_form` is that formula.
Many programs read Ω with ``acos(q0 · q1)``, which loses its digits when the two are
nearly the same, and so switch to nlerp above a dot product such as
:data:`NEARLY_PARALLEL`; that switch is up to 5e-7 off slerp. Reading Ω with atan2
instead keeps every digit, and ``sin(tΩ) / sin Ω`` is then accurate for every Ω above 0
in double precision: no fallback is needed, except at Ω = 0 itself.

:func:`nlerp` is the straight line between the two 4-vectors, divided by its length: no
sine, no cosine, and the same path; but the line's equal steps are not equal angles, so
the speed is not constant (fastest in the middle).

:func:`nlerp_operations` counts what nlerp costs: 12 multiplications, a square root and
the division of the four numbers by the length.

:func:`squad_frames` goes smoothly through a chain of keys: piecewise slerp turns at a
constant speed between two keys but jumps to another speed (and axis) at each key; squad
bends each piece with two control quaternions so that the turning rate does not jump
(the curve is C¹). Squad is not at constant speed: :func:`even_speed_frames` gives the
same curve with its time reparametrised so that every frame turns by the same angle.

Examples
--------
>>> from quatlesson import Quaternion
>>> q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
>>> q1 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
>>> print(slerp_closed_form(q0, q1, 0.5))
0.92388 + 0.382683k
>>> print(nlerp(q0, q1, 0.5))
0.92388 + 0.382683k
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from quatlesson.animation import align_signs
from quatlesson.practice import exp, log
from quatlesson.quaternion import T_WANTED, Quaternion, _number, _number_array, _whole_number

#: The dot product above which many programs switch from the closed form to nlerp (Ω below
#: about 1.8°), because they read Ω with acos. nlerp is up to 5e-7 off slerp there.
#: :func:`slerp_closed_form` reads Ω with atan2 and needs no such switch.
NEARLY_PARALLEL = 0.9995


def _unit_pair(q0: object, q1: object, name: str) -> tuple[Quaternion, Quaternion, float]:
    """The two unit quaternions, ``q1`` with the sign that goes the short way, and their dot."""
    for label, q in (("q0", q0), ("q1", q1)):
        if not isinstance(q, Quaternion):
            raise TypeError(f"{name} needs Quaternions, but {label} is {type(q).__name__}")
        q._require_unit(f"{name} ({label})")
    dot = float(np.dot(q0.to_array(), q1.to_array()))
    if dot < 0:  # -q1 is the same orientation, the shorter way round
        return q0, -q1, -dot
    return q0, q1, dot


def nlerp(q0: Quaternion, q1: Quaternion, t: float) -> Quaternion:
    """Normalised linear interpolation: ``((1 − t) q0 + t q1) / |(1 − t) q0 + t q1|``.

    The sign of ``q1`` is chosen first, as slerp chooses it (the shorter way). The path is
    slerp's, but not at constant speed: equal steps of ``t`` are equal steps along the
    straight chord, and the chord's middle is nearer the sphere's centre.

    Examples
    --------
    >>> q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
    >>> q1 = Quaternion.from_axis_angle((0, 0, 1), 120, degrees=True)
    >>> axis, angle = nlerp(q0, q1, 0.25).to_axis_angle(degrees=True)
    >>> round(angle, 2)  # slerp turns 30° here
    27.8
    """
    q0, q1, _ = _unit_pair(q0, q1, "nlerp")
    t = _number(t, "t", T_WANTED)
    mixed = (1.0 - t) * q0.to_array() + t * q1.to_array()
    return Quaternion(*(mixed / np.linalg.norm(mixed)))


def nlerp_operations() -> dict[str, int]:
    """What one nlerp costs, counted by running the textbook formula on counting numbers.

    ``(1 − t) q0 + t q1`` is 8 multiplications (and 4 additions), its squared length 4
    more, then one square root, and the four numbers divided by the length.

    Examples
    --------
    >>> nlerp_operations()
    {'multiplications': 12, 'square roots': 1, 'divisions': 4}
    """
    tally = {"multiplications": 0, "square roots": 0, "divisions": 0}

    class Counted(float):
        def __mul__(self, other: object) -> Counted:
            tally["multiplications"] += 1
            return Counted(float(self) * float(other))

        __rmul__ = __mul__

        def __truediv__(self, other: object) -> Counted:
            tally["divisions"] += 1
            return Counted(float(self) / float(other))

        def __add__(self, other: object) -> Counted:
            return Counted(float(self) + float(other))

        __radd__ = __add__

    q0 = [Counted(v) for v in (1.0, 0.0, 0.0, 0.0)]
    q1 = [Counted(v) for v in (0.5, 0.5, 0.5, 0.5)]
    t = Counted(0.25)
    s = Counted(1.0 - float(t))  # 1 − t: a subtraction, not counted
    mixed = [s * a + t * b for a, b in zip(q0, q1)]
    squared = Counted(0.0)
    for m in mixed:
        squared = squared + m * m
    tally["square roots"] += 1
    length = Counted(math.sqrt(squared))
    [m / length for m in mixed]
    return tally


def slerp_closed_form(q0: Quaternion, q1: Quaternion, t: float) -> Quaternion:
    """Slerp as programs write it: ``(sin((1 − t)Ω) q0 + sin(tΩ) q1) / sin Ω``.

    ``q1`` gets the sign that goes the short way first (so Ω ≤ 90°, a turn of at most
    180°). Ω is read as ``2 atan2(|q1 − q0|, |q1 + q0|)``, accurate to the last digit
    however close the two are (``acos(q0 · q1)`` is not: near 1 the dot product has lost
    the digits of Ω). With that Ω the formula needs no fallback to nlerp: its sines stay
    accurate down to the smallest Ω, and only Ω = 0 (``q0 == q1``) is left, where it
    returns ``q0``.

    Examples
    --------
    >>> from quatlesson import slerp
    >>> q0 = Quaternion.from_axis_angle((1, 0, 0), 30, degrees=True)
    >>> q1 = Quaternion.from_axis_angle((0, 1, 0), 100, degrees=True)
    >>> bool(np.allclose(slerp_closed_form(q0, q1, 0.3).to_array(), slerp(q0, q1, 0.3).to_array()))
    True
    """
    q0, q1, _ = _unit_pair(q0, q1, "slerp_closed_form")
    t = _number(t, "t", T_WANTED)
    a, b = q0.to_array(), q1.to_array()
    omega = 2.0 * math.atan2(float(np.linalg.norm(b - a)), float(np.linalg.norm(b + a)))
    if omega == 0.0:
        return q0
    weights = math.sin((1.0 - t) * omega), math.sin(t * omega)
    return Quaternion(*((weights[0] * a + weights[1] * b) / math.sin(omega)))


def interpolation_frames(method: str, q0: Quaternion, q1: Quaternion, ts: object) -> list:
    """The frames of ``"slerp"`` or ``"nlerp"`` from ``q0`` to ``q1`` at the times ``ts``.

    Examples
    --------
    >>> q1 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> len(interpolation_frames("nlerp", Quaternion(1.0), q1, [0, 0.5, 1]))
    3
    """
    methods = {"slerp": slerp_closed_form, "nlerp": nlerp}
    if method not in methods:
        raise ValueError(f"method must be one of {sorted(methods)}, got {method!r}")
    return [methods[method](q0, q1, t) for t in _number_array(ts, "ts", "numbers (times)")]


def squad_controls(keys: Sequence[Quaternion]) -> list[Quaternion]:
    """The control quaternion of each key for squad (Shoemake's inner points).

    ``s_i = q_i exp(−(log(q_i* q_{i+1}) + log(q_i* q_{i−1})) / 4)``, with the end keys
    their own controls. Signs are chosen first by :func:`align_signs`.

    Examples
    --------
    >>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 60, 120)]
    >>> [round(float(s.w), 6) for s in squad_controls(keys)]  # evenly spaced: s_i = q_i
    [1.0, 0.866025, 0.5]
    """
    keys = align_signs(keys)
    controls = [keys[0]]
    for before, key, after in zip(keys[:-2], keys[1:-1], keys[2:]):
        inverse = key.conjugate()
        bend = -(log(inverse * after) + log(inverse * before)) / 4
        controls.append((key * exp(bend)).normalized())
    return controls + [keys[-1]] if len(keys) > 1 else controls


def _plain_slerp(p: Quaternion, q: Quaternion, t: float) -> Quaternion:
    """``p (p* q)^t`` with the signs as given (squad's inner slerps must not flip them)."""
    return (p * exp(t * log((p.conjugate() * q).normalized()))).normalized()


def _squad_at(keys: list, controls: list, u: float) -> Quaternion:
    """Squad at ``u`` in [0, len(keys) − 1]: piece ``floor(u)``, at ``t = u − floor(u)``."""
    index = min(int(u), len(keys) - 2)
    t = u - index
    a, b, sa, sb = keys[index], keys[index + 1], controls[index], controls[index + 1]
    return _plain_slerp(_plain_slerp(a, b, t), _plain_slerp(sa, sb, t), 2 * t * (1 - t))


def _squad_keys(keys: Sequence[Quaternion]) -> tuple[list, list]:
    if len(keys) < 2:
        raise ValueError("squad needs at least two keys")
    keys = align_signs(keys)
    return keys, squad_controls(keys)


def squad_frames(keys: Sequence[Quaternion], steps: int) -> list[Quaternion]:
    """A smooth path through ``keys``: ``steps`` squad frames from each key to the next,
    then the last key.

    ``squad(q_i, q_{i+1}, s_i, s_{i+1}, t) = slerp(slerp(q_i, q_{i+1}, t),
    slerp(s_i, s_{i+1}, t), 2t(1 − t))``. It passes through every key, like piecewise
    slerp, but its turning rate changes smoothly at a key instead of jumping (it is C¹).
    It is **not** at constant speed: within a piece the angle turned per frame varies,
    by a factor of several on uneven keys (:func:`even_speed_frames` evens it out).

    Examples
    --------
    >>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 60, 90)]
    >>> frames = squad_frames(keys, 4)
    >>> len(frames), round(frames[4].to_axis_angle(degrees=True)[1], 6)
    (9, 60.0)
    """
    steps = _whole_number(steps, "steps", minimum=1)
    keys, controls = _squad_keys(keys)
    frames = [_squad_at(keys, controls, u) for u in np.arange((len(keys) - 1) * steps) / steps]
    return frames + [keys[-1]]


def even_speed_frames(keys: Sequence[Quaternion], steps: int, samples: int = 200) -> list:
    """Squad's curve through ``keys`` with its time reparametrised to a constant speed.

    The same number of frames as :func:`squad_frames` (``steps`` a piece, then the last
    key), on the same curve, but each frame turns by the same angle: the curve is sampled
    ``samples`` times a piece, the angle travelled is added up along it, and each frame is
    placed where an equal share of that angle has been travelled. The price: the keys are
    no longer reached at frames ``steps``, ``2 steps``, … (a long piece gets more frames).

    Examples
    --------
    >>> from quatlesson.animation import successive_angles
    >>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 60, 90)]
    >>> speeds = successive_angles(even_speed_frames(keys, 10), degrees=True)
    >>> round(float(speeds.min()), 2), round(float(speeds.max()), 2)
    (4.5, 4.5)
    """
    from quatlesson.animation import successive_angles

    steps = _whole_number(steps, "steps", minimum=1)
    samples = _whole_number(samples, "samples", minimum=2)
    keys, controls = _squad_keys(keys)
    pieces = len(keys) - 1
    u = np.linspace(0, pieces, pieces * samples + 1)
    fine = [_squad_at(keys, controls, value) for value in u]
    travelled = np.concatenate([[0.0], np.cumsum(successive_angles(fine))])
    shares = np.full(pieces * steps, 1.0)  # how much of the path each frame covers
    for _ in range(8):
        wanted = travelled[-1] * np.concatenate([[0.0], np.cumsum(shares)]) / shares.sum()
        frames = [_squad_at(keys, controls, value) for value in np.interp(wanted, travelled, u)]
        # Where the curve bends, a frame's turn is shorter than the path it covers: give
        # those frames more of the path, until every frame turns by the same angle.
        turns = successive_angles(frames)
        shares = shares * turns.mean() / turns
    return frames
