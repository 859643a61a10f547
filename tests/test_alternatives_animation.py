"""Tests of quatlesson.alternatives (Euler angles, matrices) and quatlesson.animation.

scipy's Rotation is the independent reference. It stores quaternions scalar LAST
(x, y, z, w); the course stores them scalar first (w, x, y, z).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion, same_rotation, slerp
from quatlesson.alternatives import (
    Drift,
    axes_angle_degrees,
    euler_path,
    from_euler,
    gram_schmidt,
    matrix_power,
    repeat_rotation,
    rotation_error,
    snap_to_rotation,
    to_euler,
    to_float32,
)
from quatlesson.animation import (
    angle_between,
    angle_frames,
    power_frames,
    slerp_frames,
    successive_angles,
    total_angle,
)

RNG_SEED = 20260

IDENTITY = Quaternion(1.0, 0.0, 0.0, 0.0)


def from_scipy(rotation: Rotation) -> Quaternion:
    x, y, z, w = rotation.as_quat()
    return Quaternion(w, x, y, z)


def to_scipy(q: Quaternion) -> Rotation:
    return Rotation.from_quat([q.x, q.y, q.z, q.w])


def random_unit_quaternions(n: int, seed: int = RNG_SEED) -> list[Quaternion]:
    rng = np.random.default_rng(seed)
    return [Quaternion(*(v / np.linalg.norm(v))) for v in rng.normal(size=(n, 4))]


# ----- Euler angles ---------------------------------------------------------------------


def test_from_euler_matches_scipy_intrinsic_zyx():
    rng = np.random.default_rng(RNG_SEED)
    for yaw, pitch, roll in rng.uniform(-math.pi, math.pi, size=(200, 3)):
        expected = from_scipy(Rotation.from_euler("ZYX", [yaw, pitch, roll]))
        assert same_rotation(from_euler(yaw, pitch, roll), expected, tol=1e-12)


def test_from_euler_is_yaw_times_pitch_times_roll():
    q = from_euler(0.3, -0.2, 1.1)
    expected = (
        Quaternion.from_axis_angle((0, 0, 1), 0.3)
        * Quaternion.from_axis_angle((0, 1, 0), -0.2)
        * Quaternion.from_axis_angle((1, 0, 0), 1.1)
    )
    assert same_rotation(q, expected, tol=1e-15)


def test_from_euler_degrees():
    assert same_rotation(
        from_euler(30, 40, 50, degrees=True),
        from_euler(math.radians(30), math.radians(40), math.radians(50)),
        tol=1e-15,
    )


def test_to_euler_matches_scipy_away_from_gimbal_lock():
    for q in random_unit_quaternions(200):
        expected = to_scipy(q).as_euler("ZYX")
        assert np.allclose(to_euler(q), expected, atol=1e-9)


def test_to_euler_round_trip_in_degrees():
    angles = (-120.0, 35.0, 170.0)
    assert np.allclose(to_euler(from_euler(*angles, degrees=True), degrees=True), angles)


@pytest.mark.parametrize("pitch", [90.0, -90.0])
def test_to_euler_at_gimbal_lock_puts_everything_in_yaw(pitch):
    q = from_euler(40, pitch, 25, degrees=True)
    yaw, pitch_back, roll = to_euler(q, degrees=True)
    assert roll == 0.0
    assert pitch_back == pytest.approx(pitch)
    assert yaw == pytest.approx(40 - 25 if pitch > 0 else 40 + 25)
    assert same_rotation(from_euler(yaw, pitch_back, roll, degrees=True), q, tol=1e-12)


@pytest.mark.parametrize("pitch, sign", [(90.0, -1), (-90.0, 1)])
def test_gimbal_lock_yaw_and_roll_do_the_same_thing(pitch, sign):
    for a in (10.0, 45.0, 130.0):
        by_yaw = from_euler(a, pitch, 0, degrees=True)
        by_roll = from_euler(0, pitch, sign * a, degrees=True)
        assert same_rotation(by_yaw, by_roll, tol=1e-12)


def test_away_from_gimbal_lock_yaw_and_roll_differ():
    assert not same_rotation(from_euler(30, 45, 0, degrees=True),
                             from_euler(0, 45, -30, degrees=True), tol=1e-3)


def test_to_euler_refuses_a_tuple():
    with pytest.raises(TypeError, match="Quaternion"):
        to_euler((1, 0, 0, 0))


def test_euler_path_reaches_both_ends_and_is_longer_than_slerp():
    ts = np.linspace(0, 1, 51)
    start, end = (0, 0, 0), (160, 80, 160)
    frames = euler_path(start, end, ts, degrees=True)
    assert same_rotation(frames[0], from_euler(*start, degrees=True), tol=1e-12)
    assert same_rotation(frames[-1], from_euler(*end, degrees=True), tol=1e-12)
    direct = angle_between(frames[0], frames[-1], degrees=True)
    assert total_angle(frames, degrees=True) > direct + 50
    assert total_angle(slerp_frames(frames[0], frames[-1], ts), degrees=True) == (
        pytest.approx(direct)
    )
    steps = successive_angles(frames, degrees=True)
    assert steps.max() > 2 * steps.min()  # the speed changes along the Euler path


def test_euler_path_wrong_shape():
    with pytest.raises(ValueError, match="three angles"):
        euler_path((0, 0), (1, 2, 3), [0, 1])


# ----- matrices -------------------------------------------------------------------------


def test_rotation_error_zero_for_rotations_and_positive_for_a_stretch():
    for q in random_unit_quaternions(20):
        assert rotation_error(q.to_matrix()) < 1e-14
    assert rotation_error(np.diag([1.0, 1.0, 1.1])) == pytest.approx(0.21)


def test_rotation_error_bad_shape_and_type():
    with pytest.raises(ValueError, match="3x3"):
        rotation_error(np.eye(2))
    with pytest.raises(TypeError, match="3x3"):
        rotation_error("abc")


def test_snap_to_rotation_matches_scipy_nearest_rotation():
    rng = np.random.default_rng(RNG_SEED)
    for q in random_unit_quaternions(50):
        noisy = q.to_matrix() + 1e-3 * rng.normal(size=(3, 3))
        R = snap_to_rotation(noisy)
        assert rotation_error(R) < 1e-12
        assert np.linalg.det(R) == pytest.approx(1.0)
        assert np.allclose(R, Rotation.from_matrix(noisy).as_matrix(), atol=1e-9)


def test_snap_to_rotation_never_returns_a_reflection():
    R = snap_to_rotation(np.diag([1.0, 1.0, -1.0]) + 1e-3)
    assert np.linalg.det(R) == pytest.approx(1.0)


def test_gram_schmidt_keeps_first_column_direction_and_differs_from_snap():
    sheared = np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    R = gram_schmidt(sheared)
    assert rotation_error(R) < 1e-12
    assert np.linalg.det(R) == pytest.approx(1.0)
    assert np.allclose(R[:, 0], [1.0, 0.0, 0.0])
    assert np.abs(R - snap_to_rotation(sheared)).max() > 0.05


def test_matrix_power_agrees_with_quaternion_power_and_scipy():
    for q in random_unit_quaternions(50):
        if q.to_axis_angle()[1] > math.radians(179):
            continue
        # With w < 0, q ** t turns the long way (more than 180 degrees), while the
        # eigenvalue route takes the principal power: compare with the w >= 0 sign.
        q = q if q.w >= 0 else -q
        for t in (0.01, 0.5, 1.7):
            expected = (q**t).to_matrix()
            assert np.allclose(matrix_power(q.to_matrix(), t), expected, atol=1e-10)
            assert np.allclose((to_scipy(q) ** t).as_matrix(), expected, atol=1e-10)


def test_matrix_power_hundredth_applied_hundred_times_gives_back_m():
    M = Quaternion.from_axis_angle((1, 2, 3), 2.0).to_matrix()
    step = matrix_power(M, 1 / 100)
    assert np.allclose(np.linalg.matrix_power(step, 100), M, atol=1e-12)


def test_matrix_power_refuses_half_turn():
    M = Quaternion.from_axis_angle((0, 0, 1), math.pi).to_matrix()
    with pytest.raises(ValueError, match="180 degrees"):
        matrix_power(M, 0.5)


def test_to_float32_rounds():
    assert to_float32(0.1)[()] == np.float32(0.1)
    assert to_float32(0.1)[()] != 0.1


def test_repeat_rotation_drifts_and_ends_near_the_exact_rotation():
    step = Quaternion.from_axis_angle((1, 2, 3), 0.01)
    drift = repeat_rotation(step, 2000, record_every=500)
    assert isinstance(drift, Drift)
    assert list(drift.steps) == [500, 1000, 1500, 2000]
    assert np.all(np.diff(drift.matrix_error) > 0)
    assert drift.matrix_error[-1] > 1e-5
    assert abs(drift.matrix_det[-1] - 1) > 1e-6
    assert drift.quaternion_error[-1] > 1e-6
    exact = step**2000
    assert np.allclose(drift.matrix, exact.to_matrix(), atol=1e-3)
    assert same_rotation(drift.quaternion.normalized(), exact, tol=1e-3)
    assert rotation_error(snap_to_rotation(drift.matrix)) < 1e-12


def test_repeat_rotation_the_same_as_float64_without_rounding_for_exact_steps():
    quarter = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    drift = repeat_rotation(quarter, 4)
    assert np.allclose(drift.matrix, np.eye(3), atol=1e-6)


@pytest.mark.parametrize("bad", [0, -3, 2.5, True])
def test_repeat_rotation_bad_step_count(bad):
    with pytest.raises(ValueError, match="positive whole number"):
        repeat_rotation(IDENTITY, bad)


def test_axes_angle_degrees():
    assert axes_angle_degrees(np.eye(3)) == pytest.approx(90.0)
    sheared = np.array([[1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    assert axes_angle_degrees(sheared) == pytest.approx(45.0)


# ----- animation ------------------------------------------------------------------------


def test_angle_between_matches_scipy_magnitude():
    qs = random_unit_quaternions(100)
    for a, b in zip(qs[:-1], qs[1:]):
        expected = (to_scipy(b) * to_scipy(a).inv()).magnitude()
        assert angle_between(a, b) == pytest.approx(expected, abs=1e-9)
        assert angle_between(a, -b) == pytest.approx(expected, abs=1e-9)


def test_angle_between_degrees():
    q = Quaternion.from_axis_angle((0, 1, 0), 70, degrees=True)
    assert angle_between(IDENTITY, q, degrees=True) == pytest.approx(70.0)


def test_slerp_frames_constant_speed_and_ends():
    q0, q1 = random_unit_quaternions(2, seed=3)
    ts = np.linspace(0, 1, 21)
    frames = slerp_frames(q0, q1, ts)
    assert frames[0] == slerp(q0, q1, 0.0)
    assert same_rotation(frames[-1], q1, tol=1e-12)
    steps = successive_angles(frames)
    assert np.allclose(steps, steps[0], atol=1e-12)
    assert total_angle(frames) == pytest.approx(angle_between(q0, q1))


def test_slerp_frames_matches_scipy_slerp():
    from scipy.spatial.transform import Slerp

    q0, q1 = random_unit_quaternions(2, seed=5)
    ts = np.linspace(0, 1, 7)
    reference = Slerp([0, 1], Rotation.concatenate([to_scipy(q0), to_scipy(q1)]))(ts)
    for q, r in zip(slerp_frames(q0, q1, ts), reference):
        assert same_rotation(q, from_scipy(r), tol=1e-9)


def test_slerp_frames_long_way_round_for_minus_q1():
    q1 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    ts = np.linspace(0, 1, 9)
    short = slerp_frames(IDENTITY, -q1, ts)
    long = slerp_frames(IDENTITY, -q1, ts, shortest=False)
    assert total_angle(short, degrees=True) == pytest.approx(90.0)
    assert total_angle(long, degrees=True) == pytest.approx(270.0)
    assert same_rotation(long[-1], q1, tol=1e-12)
    assert total_angle(slerp_frames(IDENTITY, q1, ts, shortest=False), degrees=True) == (
        pytest.approx(90.0)
    )


def test_angle_frames_and_power_frames_agree():
    q = Quaternion.from_axis_angle((1, 1, 0), 150, degrees=True)
    ts = np.linspace(0, 1, 11)
    by_angle = angle_frames((1, 1, 0), 150 * ts, degrees=True)
    by_power = power_frames(q, ts)
    for a, b in zip(by_angle, by_power):
        assert same_rotation(a, b, tol=1e-12)
    assert np.allclose(successive_angles(by_angle, degrees=True), 15.0)
    assert total_angle(by_angle, degrees=True) == pytest.approx(150.0)


def test_total_angle_of_one_frame_is_zero():
    assert total_angle([IDENTITY]) == 0.0


def test_animation_input_errors():
    with pytest.raises(TypeError, match="Quaternion"):
        slerp_frames((1, 0, 0, 0), IDENTITY, [0, 1])
    with pytest.raises(TypeError, match="frame 1"):
        successive_angles([IDENTITY, "q"])
    with pytest.raises(ValueError, match="1D"):
        power_frames(IDENTITY, [[0, 1]])
