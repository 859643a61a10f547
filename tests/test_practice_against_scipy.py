"""Notebook 08's functions checked against scipy's ``Rotation`` on many seeded random inputs.

scipy stores quaternions scalar last, ``[x, y, z, w]``: so this file also checks that
``Quaternion.to_xyzw`` / ``from_xyzw`` are the conversions scipy needs.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion
from quatlesson.practice import exact_step, exp, log, rotation_between, simulate_gyroscope

N = 2000


def random_unit_quaternions(rng: np.random.Generator, n: int = N) -> list[Quaternion]:
    wxyz = rng.normal(size=(n, 4))
    wxyz /= np.linalg.norm(wxyz, axis=1, keepdims=True)
    return [Quaternion(*row) for row in wxyz]


def random_axes(rng: np.random.Generator, n: int = N) -> np.ndarray:
    axes = rng.normal(size=(n, 3))
    return axes / np.linalg.norm(axes, axis=1, keepdims=True)


def assert_same_rotations(ours: np.ndarray, theirs: np.ndarray, atol: float) -> None:
    """Rows of (N, 4) quaternions equal up to the sign of each row (q and -q agree)."""
    signs = np.where(np.sum(ours * theirs, axis=1) < 0, -1.0, 1.0)
    np.testing.assert_allclose(ours, signs[:, None] * theirs, atol=atol)


def test_to_xyzw_is_the_order_scipy_reads():
    quaternions = random_unit_quaternions(np.random.default_rng(80))
    theirs = Rotation.from_quat([q.to_xyzw() for q in quaternions]).as_matrix()
    ours = np.array([q.to_matrix() for q in quaternions])
    np.testing.assert_allclose(ours, theirs, atol=1e-14)


def test_from_xyzw_reads_the_order_scipy_writes():
    rotations = Rotation.random(N, rng=np.random.default_rng(81))
    ours = np.array([Quaternion.from_xyzw(xyzw).to_matrix() for xyzw in rotations.as_quat()])
    np.testing.assert_allclose(ours, rotations.as_matrix(), atol=1e-14)


def test_to_xyzw_and_from_xyzw_undo_each_other():
    for q in random_unit_quaternions(np.random.default_rng(82), 200):
        assert Quaternion.from_xyzw(q.to_xyzw()) == q


def test_rotation_between_matches_align_vectors():
    rng = np.random.default_rng(83)
    us = rng.normal(size=(N, 3)) * rng.uniform(0.1, 10, size=(N, 1))
    vs = rng.normal(size=(N, 3)) * rng.uniform(0.1, 10, size=(N, 1))
    ours = np.array([rotation_between(u, v).to_xyzw() for u, v in zip(us, vs)])
    # align_vectors(a, b) finds R with a ≈ R b; for one pair it is the smallest such turn.
    theirs = np.array([Rotation.align_vectors([v], [u])[0].as_quat() for u, v in zip(us, vs)])
    assert_same_rotations(ours, theirs, atol=1e-10)


def test_rotation_between_turns_by_the_angle_between_the_vectors():
    rng = np.random.default_rng(84)
    us, vs = random_axes(rng), random_axes(rng)
    angles = np.array([rotation_between(u, v).to_axis_angle()[1] for u, v in zip(us, vs)])
    between = np.arccos(np.clip(np.sum(us * vs, axis=1), -1, 1))
    np.testing.assert_allclose(angles, between, atol=1e-7)  # arccos: ~1e-8 near 0 and π


def test_rotation_between_opposite_vectors_takes_u_to_minus_u_as_scipy_does():
    rng = np.random.default_rng(85)
    for u in random_axes(rng, 300):
        q = rotation_between(u, -u)
        rotated = Rotation.from_quat(q.to_xyzw()).apply(u)
        np.testing.assert_allclose(rotated, -u, atol=1e-14)
        assert q.to_axis_angle()[1] == pytest.approx(math.pi)


def test_exp_of_half_a_rotation_vector_matches_from_rotvec():
    rng = np.random.default_rng(86)
    vectors = random_axes(rng) * rng.uniform(0, math.pi, size=(N, 1))
    ours = np.array([exp(Quaternion(0, *(r / 2))).to_xyzw() for r in vectors])
    np.testing.assert_allclose(ours, Rotation.from_rotvec(vectors).as_quat(), atol=1e-14)


def test_twice_the_log_matches_as_rotvec():
    quaternions = random_unit_quaternions(np.random.default_rng(87))
    short_way = [q if q.w >= 0 else -q for q in quaternions]  # scipy's angles are <= 180°
    ours = np.array([2 * log(q).vector for q in short_way])
    theirs = Rotation.from_quat([q.to_xyzw() for q in short_way]).as_rotvec()
    np.testing.assert_allclose(ours, theirs, atol=1e-12)


@pytest.mark.parametrize("axes", ["body", "world"])
def test_exact_steps_compose_as_scipy_composes(axes):
    rng = np.random.default_rng(88)
    starts = random_unit_quaternions(rng, 300)
    rates = rng.normal(size=(300, 3))
    dt = 0.05
    for q, omega in zip(starts, rates):
        ours = exact_step(q, omega, dt, axes).to_xyzw()
        start, turn = Rotation.from_quat(q.to_xyzw()), Rotation.from_rotvec(omega * dt)
        # scipy's a * b is "first b, then a": a body turn comes first, a world turn last.
        theirs = (start * turn if axes == "body" else turn * start).as_quat()
        assert_same_rotations(ours[None], theirs[None], atol=1e-14)


def test_a_gyroscope_loop_follows_scipys_turns_with_varying_rates():
    dt, steps = 0.001, 2000
    times = np.arange(steps) * dt
    rates = np.column_stack([np.sin(3 * times), 0.5 * np.cos(2 * times), 0.2 + 0 * times])
    ours = simulate_gyroscope(Quaternion(1.0), rates, dt, method="exact")[-1]
    theirs = Rotation.identity()
    for omega in rates:
        theirs = theirs * Rotation.from_rotvec(omega * dt)  # body rates: on the right
    assert_same_rotations(ours.to_xyzw()[None], theirs.as_quat()[None], atol=1e-12)
    euler = simulate_gyroscope(Quaternion(1.0), rates, dt, method="euler")[-1]
    assert_same_rotations(euler.to_xyzw()[None], theirs.as_quat()[None], atol=1e-5)


@pytest.mark.parametrize("below_half_turn", [0.0, 1e-9])
def test_from_matrix_near_and_at_half_a_turn_matches_scipy(below_half_turn):
    rng = np.random.default_rng(90)
    axes = random_axes(rng)
    angle = math.pi - below_half_turn
    matrices = Rotation.from_rotvec(axes * angle).as_matrix()
    if below_half_turn == 0.0:
        # Exactly 180°: M = 2 a aᵀ - I, built without any sine or cosine.
        matrices = 2 * np.einsum("ni,nj->nij", axes, axes) - np.eye(3)
    ours = np.array([Quaternion.from_matrix(M).to_xyzw() for M in matrices])
    theirs = Rotation.from_matrix(matrices).as_quat()
    assert_same_rotations(ours, theirs, atol=1e-14)
    expected = np.column_stack([axes * math.sin(angle / 2), np.full(N, math.cos(angle / 2))])
    assert_same_rotations(ours, expected, atol=1e-14)
