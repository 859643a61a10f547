"""The core checked against an independent implementation: scipy's ``Rotation``.

scipy stores quaternions scalar LAST, ``[x, y, z, w]``; quatlesson scalar first,
``Quaternion(w, x, y, z)``. The two helpers below are the only places that convert.
Every test draws thousands of seeded random inputs (``np.random.default_rng(seed)``) and
compares all of them in one vectorised assertion.
"""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from quatlesson import Quaternion, slerp

N = 2000  # random cases per test


def to_scipy(q: Quaternion) -> np.ndarray:
    """quatlesson (w, x, y, z) -> scipy's order [x, y, z, w]."""
    return np.array([q.x, q.y, q.z, q.w], dtype=float)


def from_scipy(xyzw: np.ndarray) -> Quaternion:
    """scipy's order [x, y, z, w] -> Quaternion(w, x, y, z)."""
    x, y, z, w = (float(c) for c in xyzw)
    return Quaternion(w, x, y, z)


def as_wxyz(quaternions: list[Quaternion]) -> np.ndarray:
    """An (N, 4) array of components, scalar first."""
    return np.array([tuple(q) for q in quaternions], dtype=float)


def scipy_as_wxyz(rotations: Rotation) -> np.ndarray:
    """An (N, 4) array, scalar first, of scipy's quaternions."""
    return np.roll(rotations.as_quat(), 1, axis=-1)


def assert_same_rotations(ours: np.ndarray, theirs: np.ndarray, atol: float) -> None:
    """Rows of (N, 4) quaternions equal up to the sign of each row (q and -q agree)."""
    signs = np.where(np.sum(ours * theirs, axis=1) < 0, -1.0, 1.0)
    np.testing.assert_allclose(ours, signs[:, None] * theirs, atol=atol)


def random_unit_quaternions(rng: np.random.Generator, n: int = N) -> list[Quaternion]:
    wxyz = rng.normal(size=(n, 4))
    wxyz /= np.linalg.norm(wxyz, axis=1, keepdims=True)
    return [Quaternion(*row) for row in wxyz]


def test_the_conversion_helpers_put_the_scalar_in_the_right_place():
    q = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)
    r = Rotation.from_quat(to_scipy(q))
    np.testing.assert_allclose(r.as_rotvec(), [0, 0, math.pi / 2])
    assert from_scipy(to_scipy(q)) == q
    np.testing.assert_allclose(scipy_as_wxyz(r), tuple(q))


def test_from_axis_angle_matches_from_rotvec():
    rng = np.random.default_rng(1)
    axes = rng.normal(size=(N, 3)) * rng.uniform(0.1, 10, size=(N, 1))  # any length
    angles = rng.uniform(-2 * np.pi, 2 * np.pi, size=N)
    ours = as_wxyz([Quaternion.from_axis_angle(a, t) for a, t in zip(axes, angles)])
    unit_axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    theirs = Rotation.from_rotvec(unit_axes * angles[:, None])
    # Not only the same rotation: the same quaternion, sign included.
    np.testing.assert_allclose(ours, scipy_as_wxyz(theirs), atol=1e-14)


def test_from_axis_angle_in_degrees_matches_from_rotvec_in_degrees():
    rng = np.random.default_rng(2)
    axes = rng.normal(size=(N, 3))
    degrees = rng.uniform(-360, 360, size=N)
    ours = as_wxyz([Quaternion.from_axis_angle(a, d, degrees=True) for a, d in zip(axes, degrees)])
    unit_axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    theirs = Rotation.from_rotvec(unit_axes * degrees[:, None], degrees=True)
    np.testing.assert_allclose(ours, scipy_as_wxyz(theirs), atol=1e-14)


def test_rotate_one_point_matches_apply():
    rng = np.random.default_rng(3)
    quaternions = random_unit_quaternions(rng)
    points = rng.normal(size=(N, 3)) * 10
    ours = np.array([q.rotate(p) for q, p in zip(quaternions, points)])
    theirs = Rotation.from_quat([to_scipy(q) for q in quaternions]).apply(points)
    np.testing.assert_allclose(ours, theirs, atol=1e-12)


def test_rotate_one_point_matches_q_p_q_conjugate_and_apply():
    rng = np.random.default_rng(4)
    quaternions = random_unit_quaternions(rng, 500)
    points = rng.normal(size=(500, 3))
    ours = np.array(
        [(q * Quaternion.from_point(p) * q.conjugate()).vector for q, p in zip(quaternions, points)]
    )
    theirs = Rotation.from_quat([to_scipy(q) for q in quaternions]).apply(points)
    np.testing.assert_allclose(ours, theirs, atol=1e-12)


@pytest.mark.parametrize("seed", range(5))
def test_rotate_a_batch_of_points_matches_apply(seed):
    rng = np.random.default_rng(10 + seed)
    (q,) = random_unit_quaternions(rng, 1)
    points = rng.normal(size=(N, 3)) * 100
    ours = q.rotate(points)
    theirs = Rotation.from_quat(to_scipy(q)).apply(points)
    assert ours.shape == (N, 3)
    np.testing.assert_allclose(ours, theirs, atol=1e-11)


def test_composition_first_q1_then_q2_is_q2_q1_as_scipy_r2_r1():
    rng = np.random.default_rng(5)
    q1s, q2s = random_unit_quaternions(rng), random_unit_quaternions(rng)
    r1 = Rotation.from_quat([to_scipy(q) for q in q1s])
    r2 = Rotation.from_quat([to_scipy(q) for q in q2s])
    ours = as_wxyz([q2 * q1 for q1, q2 in zip(q1s, q2s)])
    assert_same_rotations(ours, scipy_as_wxyz(r2 * r1), atol=1e-14)
    # and it really is "first r1, then r2" on points
    points = rng.normal(size=(N, 3))
    composed = np.array([(q2 * q1).rotate(p) for q1, q2, p in zip(q1s, q2s, points)])
    np.testing.assert_allclose(composed, r2.apply(r1.apply(points)), atol=1e-12)
    # the other order is a different rotation
    other_order = np.array([(q1 * q2).rotate(p) for q1, q2, p in zip(q1s, q2s, points)])
    assert not np.allclose(other_order, composed, atol=1e-3)


def test_inverse_and_conjugate_match_inv():
    rng = np.random.default_rng(6)
    quaternions = random_unit_quaternions(rng)
    theirs = scipy_as_wxyz(Rotation.from_quat([to_scipy(q) for q in quaternions]).inv())
    assert_same_rotations(as_wxyz([q.inverse() for q in quaternions]), theirs, atol=1e-14)
    assert_same_rotations(as_wxyz([q.conjugate() for q in quaternions]), theirs, atol=1e-14)


def test_to_axis_angle_matches_as_rotvec():
    rng = np.random.default_rng(7)
    quaternions = random_unit_quaternions(rng)  # half of them have w < 0
    assert sum(q.w < 0 for q in quaternions) > N // 3
    axis_angles = [q.to_axis_angle() for q in quaternions]
    ours = np.array([axis * angle for axis, angle in axis_angles])
    theirs = Rotation.from_quat([to_scipy(q) for q in quaternions]).as_rotvec()
    np.testing.assert_allclose(ours, theirs, atol=1e-12)
    angles = np.array([angle for _, angle in axis_angles])
    assert np.all((angles >= 0) & (angles <= np.pi))
    axes = np.array([axis for axis, _ in axis_angles])
    np.testing.assert_allclose(np.linalg.norm(axes, axis=1), 1.0, rtol=1e-15)


def test_to_axis_angle_in_degrees_matches_as_rotvec_in_degrees():
    rng = np.random.default_rng(8)
    quaternions = random_unit_quaternions(rng)
    ours = np.array([axis * angle for axis, angle in (q.to_axis_angle(True) for q in quaternions)])
    theirs = Rotation.from_quat([to_scipy(q) for q in quaternions]).as_rotvec(degrees=True)
    np.testing.assert_allclose(ours, theirs, atol=1e-10)


def test_to_axis_angle_at_180_degrees_is_the_same_rotation_as_scipy():
    rng = np.random.default_rng(9)
    axes = rng.normal(size=(N, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    quaternions = [Quaternion(0.0, *a) for a in axes]
    axis_angles = [q.to_axis_angle() for q in quaternions]
    assert all(angle == np.pi for _, angle in axis_angles)
    ours = Rotation.from_rotvec([axis * angle for axis, angle in axis_angles])
    theirs = Rotation.from_quat([to_scipy(q) for q in quaternions])
    np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), atol=1e-14)


def test_to_matrix_matches_as_matrix():
    rng = np.random.default_rng(11)
    quaternions = random_unit_quaternions(rng)
    ours = np.array([q.to_matrix() for q in quaternions])
    theirs = Rotation.from_quat([to_scipy(q) for q in quaternions]).as_matrix()
    np.testing.assert_allclose(ours, theirs, atol=1e-14)


def test_from_matrix_matches_from_matrix():
    rng = np.random.default_rng(12)
    matrices = Rotation.random(N, rng=rng).as_matrix()
    ours = as_wxyz([Quaternion.from_matrix(M) for M in matrices])
    assert np.all(ours[:, 0] >= 0)
    assert_same_rotations(ours, scipy_as_wxyz(Rotation.from_matrix(matrices)), atol=1e-14)


@pytest.mark.parametrize("distance_from_180", [0.0, 1e-12, 1e-9, 1e-6, 1e-3])
def test_from_matrix_is_stable_near_180_degrees(distance_from_180):
    rng = np.random.default_rng(13)
    axes = rng.normal(size=(N, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    matrices = Rotation.from_rotvec(axes * (np.pi - distance_from_180)).as_matrix()
    ours = as_wxyz([Quaternion.from_matrix(M) for M in matrices])
    assert_same_rotations(ours, scipy_as_wxyz(Rotation.from_matrix(matrices)), atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(ours, axis=1), 1.0, rtol=1e-14)
    back = np.array([Quaternion(*q).to_matrix() for q in ours])
    np.testing.assert_allclose(back, matrices, atol=1e-13)


def test_to_matrix_then_from_matrix_round_trip():
    rng = np.random.default_rng(14)
    quaternions = random_unit_quaternions(rng)
    back = as_wxyz([Quaternion.from_matrix(q.to_matrix()) for q in quaternions])
    assert_same_rotations(back, as_wxyz(quaternions), atol=1e-14)


def slerp_cases(starts, ends, rng, steps=50):
    """Ours and scipy's Slerp, for each pair (q0, q1) at ``steps`` random times."""
    ours, theirs = [], []
    for q0, q1 in zip(starts, ends):
        times = rng.uniform(0, 1, size=steps)
        ours.extend(slerp(q0, q1, t) for t in times)
        keyframes = Rotation.from_quat([to_scipy(q0), to_scipy(q1)])
        theirs.append(scipy_as_wxyz(Slerp([0, 1], keyframes)(times)))
    return as_wxyz(ours), np.concatenate(theirs)


def test_slerp_matches_scipy_slerp():
    rng = np.random.default_rng(15)
    starts, ends = random_unit_quaternions(rng, 40), random_unit_quaternions(rng, 40)
    ours, theirs = slerp_cases(starts, ends, rng)
    assert len(ours) == N
    assert_same_rotations(ours, theirs, atol=1e-12)


def test_slerp_between_close_orientations_matches_scipy_slerp():
    rng = np.random.default_rng(16)
    starts = random_unit_quaternions(rng, 40)
    nudges = [
        Quaternion.from_axis_angle(axis, angle)
        for axis, angle in zip(rng.normal(size=(40, 3)), rng.uniform(1e-9, 0.06, size=40))
    ]
    ends = [nudge * q for nudge, q in zip(nudges, starts)]  # within 0.06 rad of the start
    ours, theirs = slerp_cases(starts, ends, rng)
    assert_same_rotations(ours, theirs, atol=1e-12)


def test_power_matches_from_rotvec_of_t_times_the_rotation_vector():
    rng = np.random.default_rng(17)
    quaternions = [q if q.w >= 0 else -q for q in random_unit_quaternions(rng)]
    times = rng.uniform(-3, 3, size=N)
    ours = as_wxyz([q**t for q, t in zip(quaternions, times)])
    rotvecs = Rotation.from_quat([to_scipy(q) for q in quaternions]).as_rotvec()
    theirs = Rotation.from_rotvec(times[:, None] * rotvecs)
    assert_same_rotations(ours, scipy_as_wxyz(theirs), atol=1e-12)


def test_power_matches_scipy_power():
    rng = np.random.default_rng(18)
    quaternions = [q if q.w >= 0 else -q for q in random_unit_quaternions(rng, 500)]
    times = rng.uniform(-3, 3, size=500)
    ours = as_wxyz([q**t for q, t in zip(quaternions, times)])
    theirs = np.array(
        [scipy_as_wxyz(Rotation.from_quat(to_scipy(q)) ** t) for q, t in zip(quaternions, times)]
    )
    assert_same_rotations(ours, theirs, atol=1e-12)


def test_power_of_a_quaternion_with_negative_w_is_t_times_its_longer_angle():
    # q with w < 0 holds an angle over 180°: q ** t turns t times that angle, the long way.
    rng = np.random.default_rng(19)
    quaternions = [q if q.w < 0 else -q for q in random_unit_quaternions(rng)]
    times = rng.uniform(-3, 3, size=N)
    ours = as_wxyz([q**t for q, t in zip(quaternions, times)])
    wxyz = as_wxyz(quaternions)
    lengths = np.linalg.norm(wxyz[:, 1:], axis=1)
    full_angles = 2 * np.arctan2(lengths, wxyz[:, 0])
    assert np.all(full_angles > np.pi)
    rotvecs = wxyz[:, 1:] / lengths[:, None] * full_angles[:, None]
    theirs = Rotation.from_rotvec(times[:, None] * rotvecs)
    assert_same_rotations(ours, scipy_as_wxyz(theirs), atol=1e-12)


def test_integer_powers_match_repeated_scipy_composition():
    rng = np.random.default_rng(20)
    quaternions = random_unit_quaternions(rng, 300)
    for n in (-3, 2, 5):
        ours = as_wxyz([q**n for q in quaternions])
        r = Rotation.from_quat([to_scipy(q) for q in quaternions])
        theirs = r if n > 0 else r.inv()
        for _ in range(abs(n) - 1):
            theirs = theirs * (r if n > 0 else r.inv())
        assert_same_rotations(ours, scipy_as_wxyz(theirs), atol=1e-13)
