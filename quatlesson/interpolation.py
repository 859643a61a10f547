"""Moving between orientations: slerp in closed form, its cheaper cousin nlerp, and squad.

:func:`quatlesson.slerp` computes slerp as ``q0 (q0* q1)^t``, a power. Programs usually
write it another way, as a weighted sum of the two 4-vectors:

    slerp(q0, q1, t) = (sin((1 − t) Ω) q0 + sin(t Ω) q1) / sin Ω,    cos Ω = q0 · q1,

where Ω is the angle between ``q0`` and ``q1`` as points of the 3-sphere (half the angle
of the turn between the two orientations). :func:`slerp_closed_form` is that formula, with
the fallback every real implementation has: when ``q0`` and ``q1`` are nearly the same,
``sin Ω`` is nearly 0 and the division loses its digits, so it switches to nlerp there.

:func:`nlerp` is the straight line between the two 4-vectors, divided by its length: no
sine, no cosine, and the same path; but the line's equal steps are not equal angles, so
the speed is not constant (fastest in the middle).

:func:`squad_frames` goes smoothly through a chain of keys: piecewise slerp turns at a
constant speed between two keys but jumps to another speed (and axis) at each key; squad
bends each piece with two control quaternions so that the turning rate does not jump.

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

#: Above this dot product (Ω below about 1.8°) the closed form divides by a tiny sin Ω;
#: :func:`slerp_closed_form` uses nlerp there, which differs from slerp by under 1e-7.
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


def slerp_closed_form(q0: Quaternion, q1: Quaternion, t: float) -> Quaternion:
    """Slerp as programs write it: ``(sin((1 − t)Ω) q0 + sin(tΩ) q1) / sin Ω``.

    ``cos Ω = q0 · q1`` after choosing the sign of ``q1`` the short way (so Ω ≤ 90°, a
    turn of at most 180°). When the two are nearly parallel (``cos Ω > NEARLY_PARALLEL``)
    it returns :func:`nlerp` instead, whose error there is below 1e-7.

    Examples
    --------
    >>> from quatlesson import slerp
    >>> q0 = Quaternion.from_axis_angle((1, 0, 0), 30, degrees=True)
    >>> q1 = Quaternion.from_axis_angle((0, 1, 0), 100, degrees=True)
    >>> bool(np.allclose(slerp_closed_form(q0, q1, 0.3).to_array(), slerp(q0, q1, 0.3).to_array()))
    True
    """
    q0, q1, dot = _unit_pair(q0, q1, "slerp_closed_form")
    t = _number(t, "t", T_WANTED)
    if dot > NEARLY_PARALLEL:
        return nlerp(q0, q1, t)
    omega = math.acos(dot)
    weights = math.sin((1.0 - t) * omega), math.sin(t * omega)
    mixed = (weights[0] * q0.to_array() + weights[1] * q1.to_array()) / math.sin(omega)
    return Quaternion(*mixed)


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


def squad_frames(keys: Sequence[Quaternion], steps: int) -> list[Quaternion]:
    """A smooth path through ``keys``: ``steps`` squad frames from each key to the next,
    then the last key.

    ``squad(q_i, q_{i+1}, s_i, s_{i+1}, t) = slerp(slerp(q_i, q_{i+1}, t),
    slerp(s_i, s_{i+1}, t), 2t(1 − t))``. It passes through every key, like piecewise
    slerp, but its turning rate changes smoothly at a key instead of jumping.

    Examples
    --------
    >>> keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 60, 90)]
    >>> frames = squad_frames(keys, 4)
    >>> len(frames), round(frames[4].to_axis_angle(degrees=True)[1], 6)
    (9, 60.0)
    """
    steps = _whole_number(steps, "steps", minimum=1)
    if len(keys) < 2:
        raise ValueError("squad_frames needs at least two keys")
    keys = align_signs(keys)
    controls = squad_controls(keys)
    frames = []
    for index in range(len(keys) - 1):
        a, b, sa, sb = keys[index], keys[index + 1], controls[index], controls[index + 1]
        for t in np.arange(steps) / steps:
            frames.append(
                _plain_slerp(_plain_slerp(a, b, t), _plain_slerp(sa, sb, t), 2 * t * (1 - t))
            )
    return frames + [keys[-1]]
