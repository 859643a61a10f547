"""Tests of quatlesson.alternatives (Euler angles, matrices) and quatlesson.animation.

scipy's Rotation is the independent reference. It stores quaternions scalar LAST
(x, y, z, w); the course stores them scalar first (w, x, y, z).
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import ipywidgets as widgets  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

from quatlesson import Quaternion, same_rotation, slerp  # noqa: E402
from quatlesson.alternatives import (  # noqa: E402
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
from quatlesson.animation import (  # noqa: E402
    PATH_METHODS,
    angle_between,
    angle_frames,
    orientation_path,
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
    assert not same_rotation(
        from_euler(30, 45, 0, degrees=True), from_euler(0, 45, -30, degrees=True), tol=1e-3
    )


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


@pytest.mark.parametrize("bad", [0, -3, 2.5])
def test_repeat_rotation_bad_step_count(bad):
    with pytest.raises(ValueError, match=r"whole number >= 1"):
        repeat_rotation(IDENTITY, bad)
    with pytest.raises(TypeError, match=r"whole number >= 1"):
        repeat_rotation(IDENTITY, True)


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


def test_orientation_path_methods():
    ts = np.linspace(0, 1, 51)
    start, end = (0, 0, 0), (160, 80, 160)
    totals = {
        m: total_angle(orientation_path(m, start, end, ts), degrees=True) for m in PATH_METHODS
    }
    direct = angle_between(
        from_euler(*start, degrees=True), from_euler(*end, degrees=True), degrees=True
    )
    assert totals["slerp"] == pytest.approx(direct)
    assert totals["slerp the long way"] == pytest.approx(360 - direct)
    assert totals["Euler angles"] > direct + 50
    for method in PATH_METHODS:
        path = orientation_path(method, start, end, ts)
        assert same_rotation(path[-1], from_euler(*end, degrees=True), tol=1e-9)
    with pytest.raises(ValueError, match="method"):
        orientation_path("lerp", start, end, ts)


# ----- the views of notebooks 06 and 07 --------------------------------------------------

from quatlesson.widgets.animation import (  # noqa: E402
    TRACKED_CORNER,
    path_frame,
    path_widget,
    step_angle_frame,
    step_angle_widget,
)
from quatlesson.widgets.gimbal import circle_about, gimbal_frame, gimbal_widget  # noqa: E402


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_step_angle_frame_turns_the_f_by_frame_times_step():
    view = step_angle_frame(9, axis=(1, 1, 1), step_degrees=10)
    expected = Quaternion.from_axis_angle((1, 1, 1), 90, degrees=True)
    assert same_rotation(view.q, expected, tol=1e-12)
    assert np.allclose(view.scene.rotated_vertices, expected.rotate(view.scene.solid.vertices))
    view.figure.canvas.draw()  # a 3D collection makes its 2D paths when drawn
    assert len(view.scene.solid_artist.collection.get_paths()) == len(view.scene.solid.faces)
    assert np.allclose(view.axis_arrow.end, 1.3 * np.ones(3) / math.sqrt(3))
    assert view.ax.get_title() == "frame 9: 90° about (0.58, 0.58, 0.58)"
    assert view.readout().startswith("frame 9 of 36: angle = 9 × 10° = 90°")


def test_step_angle_frame_bad_frames():
    view = step_angle_frame(0)
    with pytest.raises(ValueError, match="between 0 and 36"):
        view.update(37)
    with pytest.raises(TypeError, match="whole number"):
        view.update(1.5)


def test_step_angle_widget_play_drives_the_picture():
    box = step_angle_widget(frames=10)
    assert isinstance(box.play, widgets.Play) and box.play.interval == 100
    picture = next(child for child in box.children if isinstance(child, widgets.Image))
    before = picture.value
    box.play.value = 5
    assert box.view.frame == 5 and box.view.angle_degrees == 50
    assert picture.value != before
    assert "frame 5 of 10" in box.children[-1].value


def test_path_frame_draws_the_corner_path_of_every_method():
    for method in PATH_METHODS:
        view = path_frame(method, 20)
        path = orientation_path(method, (0, 0, 0), (160, 80, 160), np.linspace(0, 1, 51))
        corner = view.scene.solid.vertices[TRACKED_CORNER]
        expected = np.array([q.rotate(corner) for q in path])
        assert np.allclose(view.corner_path, expected)
        assert np.allclose(np.array(view.path_line.get_data_3d()).T, expected)
        assert np.allclose(np.array(view.corner_dot.get_data_3d()).T, [expected[20]])
        assert same_rotation(view.q, path[20], tol=1e-12)
        assert np.allclose(view.scene.rotated_vertices, path[20].rotate(view.scene.solid.vertices))
        assert view.travelled_degrees == pytest.approx(total_angle(path[:21], degrees=True))
        view.close()


def test_path_frame_readouts_show_constant_slerp_and_uneven_euler_steps():
    slerp_view = path_frame("slerp", 50)
    euler_view = path_frame("Euler angles", 50)
    assert np.allclose(slerp_view.steps_degrees, slerp_view.steps_degrees[0])
    assert euler_view.steps_degrees.max() > 2 * euler_view.steps_degrees.min()
    assert euler_view.total_degrees > slerp_view.total_degrees + 50
    assert "whole path: 99.4° travelled for a direct turn of 99.4°" in slerp_view.readout()
    assert "whole path: 158.3° travelled" in euler_view.readout()


def test_path_frame_switches_method_in_place():
    view = path_frame("slerp", 10)
    line = view.path_line
    view.update("slerp the long way", 10)
    assert view.path_line is line
    assert view.total_degrees == pytest.approx(360 - 99.44, abs=0.01)
    with pytest.raises(ValueError, match="method"):
        view.update("nonsense", 10)


def test_path_widget_method_menu_and_play():
    box = path_widget()
    box.play.value = 25
    assert box.view.frame == 25
    box.method.value = "Euler angles"
    assert box.view.method == "Euler angles" and box.view.frame == 25


def test_gimbal_frame_axes_and_circles_at_gimbal_lock():
    view = gimbal_frame(30, 90, 0)
    assert np.allclose(view.axes["yaw"], [0, 0, 1])
    assert np.allclose(view.axes["roll"], [0, 0, -1])
    assert np.allclose(view.axes["pitch"], [-0.5, math.sqrt(3) / 2, 0])
    assert view.is_locked and view.yaw_roll_degrees == pytest.approx(0, abs=1e-6)
    yaw_ring = np.array(view.rings["yaw"].get_data_3d()).T
    roll_ring = np.array(view.rings["roll"].get_data_3d()).T
    for ring in (yaw_ring, roll_ring):  # both the circle of radius 1.1 in the x-y plane
        assert np.allclose(ring[:, 2], 0) and np.allclose(np.linalg.norm(ring, axis=1), 1.1)
    assert np.allclose(view.arrows["roll"].end, [0, 0, -1.1])
    assert same_rotation(view.q, from_euler(30, 90, 0, degrees=True), tol=1e-12)
    assert np.allclose(view.scene.rotated_vertices, view.q.rotate(view.scene.solid.vertices))
    assert "(gimbal lock)" in view.ax.get_title()
    assert "gimbal lock" in view.readout()


def test_gimbal_frame_yaw_and_roll_do_the_same_at_pitch_90_only():
    assert same_rotation(gimbal_frame(40, 90, 0).q, gimbal_frame(0, 90, -40).q, tol=1e-12)
    assert not same_rotation(gimbal_frame(40, 45, 0).q, gimbal_frame(0, 45, -40).q, tol=1e-3)


def test_gimbal_frame_away_from_lock():
    view = gimbal_frame(0, 45, 10)
    assert not view.is_locked
    assert view.yaw_roll_degrees == pytest.approx(45)
    assert "gimbal lock" not in view.readout()
    assert "(gimbal lock)" not in view.ax.get_title()
    with pytest.raises(TypeError, match="pitch"):
        view.update(0, "90", 0)


def test_circle_about_is_perpendicular_to_its_axis():
    axis = np.array([1.0, 2.0, 2.0]) / 3
    ring = circle_about(axis, 1.5)
    assert np.allclose(ring @ axis, 0) and np.allclose(np.linalg.norm(ring, axis=1), 1.5)


def test_gimbal_widget_sliders_move_the_view():
    box = gimbal_widget()
    sliders = [c for c in box.children[0].children if isinstance(c, widgets.FloatSlider)]
    yaw, pitch, roll = sliders
    assert (pitch.min, pitch.max) == (-90, 90)
    pitch.value = 45
    assert not box.view.is_locked
    roll.value = 20
    assert box.view.roll == 20
