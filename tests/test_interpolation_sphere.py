"""Tests of slerp's closed form, nlerp, squad (quatlesson.interpolation), the 3-sphere's
stereographic projection (quatlesson.sphere) and the views of notebooks 06 and 07 built on
them (widgets.sphere, widgets.gimbal_rings). Slerp is checked against scipy's Slerp."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from quatlesson import Quaternion, same_rotation, slerp
from quatlesson.animation import angle_frames, keyframe_frames, successive_angles
from quatlesson.interpolation import (
    NEARLY_PARALLEL,
    interpolation_frames,
    nlerp,
    slerp_closed_form,
    squad_frames,
)
from quatlesson.practice import exp, log
from quatlesson.sphere import from_stereographic, stereographic, stereographic_path

RNG = np.random.default_rng(15)


def random_unit(count):
    values = RNG.normal(size=(count, 4))
    return [Quaternion(*(v / np.linalg.norm(v))) for v in values]


PAIRS = list(zip(random_unit(40), random_unit(40)))
Z = (0, 0, 1)


@pytest.mark.parametrize("t", [0.0, 0.2, 0.5, 0.9, 1.0])
def test_the_closed_form_is_the_power_form(t):
    for q0, q1 in PAIRS:
        assert same_rotation(slerp_closed_form(q0, q1, t), slerp(q0, q1, t), tol=1e-9)


def test_the_closed_form_agrees_with_scipys_slerp():
    for q0, q1 in PAIRS:
        ends = Rotation.from_quat([[*q.vector, q.w] for q in (q0, q1)])  # scalar last
        ts = np.linspace(0, 1, 7)
        theirs = Slerp([0, 1], ends)(ts).as_quat()
        for t, x, y, z, w in zip(ts, *theirs.T):
            assert same_rotation(slerp_closed_form(q0, q1, t), Quaternion(w, x, y, z), tol=1e-9)


def test_nearly_parallel_keys_fall_back_and_stay_accurate():
    q0 = Quaternion.from_axis_angle((1, 2, 3), 0.7)
    for tiny in (1e-12, 1e-8, 1e-4):
        q1 = Quaternion.from_axis_angle((3, -1, 2), tiny) * q0
        assert q0.to_array() @ q1.to_array() > NEARLY_PARALLEL
        halfway = slerp_closed_form(q0, q1, 0.5)
        assert np.all(np.isfinite(halfway.to_array()))
        assert same_rotation(halfway, slerp(q0, q1, 0.5), tol=1e-12)
    same = slerp_closed_form(q0, q0, 0.3)  # sin Ω = 0: no division by zero
    assert np.allclose(same.to_array(), q0.to_array(), atol=1e-15)


def test_the_closed_form_takes_the_shorter_way():
    q1 = Quaternion.from_axis_angle(Z, 100, degrees=True)
    frames = interpolation_frames("slerp", Quaternion(1.0), -q1, np.linspace(0, 1, 11))
    assert sum(successive_angles(frames, degrees=True)) == pytest.approx(100)


def test_nlerp_has_slerps_path_but_not_its_speed():
    q1 = Quaternion.from_axis_angle(Z, 120, degrees=True)
    ts = np.linspace(0, 1, 41)
    steps = successive_angles(interpolation_frames("nlerp", Quaternion(1.0), q1, ts), True)
    assert sum(steps) == pytest.approx(120)
    assert steps[20] > 1.15 * steps[0]  # fastest in the middle: about 1.3 times the ends
    assert (
        np.ptp(successive_angles(interpolation_frames("slerp", Quaternion(1.0), q1, ts), True))
        < 1e-9
    )
    for t in ts:
        assert np.allclose(nlerp(Quaternion(1.0), q1, t).vector[:2], 0)  # about z all the way


def test_nlerp_at_a_quarter_of_120_degrees():
    axis, angle = nlerp(
        Quaternion(1.0), Quaternion.from_axis_angle(Z, 120, True), 0.25
    ).to_axis_angle(degrees=True)
    assert angle == pytest.approx(2 * np.degrees(np.arctan2(0.25 * np.sin(np.pi / 3), 0.875)))


def test_interpolation_refuses_what_it_cannot_use():
    with pytest.raises(ValueError, match="method"):
        interpolation_frames("lerp", Quaternion(1.0), Quaternion(1.0), [0])
    with pytest.raises(TypeError, match="q1"):
        nlerp(Quaternion(1.0), (1, 0, 0, 0), 0.5)
    with pytest.raises(ValueError, match="norm"):
        slerp_closed_form(Quaternion(2.0), Quaternion(1.0), 0.5)


def test_log_and_exp_undo_each_other_on_the_pairs_squad_uses():
    for q, _ in PAIRS:
        q = q if q.w >= 0 else -q
        assert np.allclose(exp(log(q)).to_array(), q.to_array())


KEYS = [
    Quaternion.from_axis_angle(axis, angle, degrees=True)
    for axis, angle in (((0, 0, 1), 0), ((0, 0, 1), 90), ((1, 0, 0), 60), ((0, 1, 1), 150))
]


def speed_jumps(frames, steps):
    """How much the angle turned per frame changes across each inner key."""
    speeds = successive_angles(frames, degrees=True)
    return [abs(speeds[k * steps] - speeds[k * steps - 1]) for k in range(1, len(KEYS) - 1)]


def test_squad_passes_through_the_keys_and_smooths_the_jumps():
    steps = 30
    piecewise, smooth = keyframe_frames(KEYS, steps), squad_frames(KEYS, steps)
    for index, key in enumerate(KEYS):
        assert same_rotation(smooth[index * steps], key, tol=1e-9)
    assert max(speed_jumps(piecewise, steps)) > 0.5  # degrees a frame: a visible jerk
    assert max(speed_jumps(smooth, steps)) < 0.25 * max(speed_jumps(piecewise, steps))


def test_stereographic_projection_places_the_landmarks():
    assert np.allclose(stereographic(Quaternion(1.0)), 0)
    for unit, end in ((Quaternion(0, 1, 0, 0), (1, 0, 0)), (Quaternion(0, 0, 0, 1), (0, 0, 1))):
        assert np.allclose(stereographic(unit), end)
    with pytest.raises(ValueError, match="infinity"):
        stereographic(Quaternion(-1.0))


def test_q_and_minus_q_land_opposite_at_reciprocal_distances():
    for q, _ in PAIRS:
        p, minus = stereographic(q), stereographic(-q)
        assert np.allclose(minus, -p / (p @ p))
        assert np.allclose(from_stereographic(p).to_array(), q.to_array())


def test_slerp_lands_on_a_circle():
    q0 = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    q1 = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    points = stereographic_path(interpolation_frames("slerp", q0, q1, np.linspace(0, 1, 9)))
    normal = np.cross(points[1] - points[0], points[2] - points[0])
    assert np.allclose((points - points[0]) @ normal, 0)  # one plane
    a, b, c = points[0], points[4], points[8]  # and one circle in it
    centre = np.linalg.lstsq(
        np.array([b - a, c - a, normal]),
        [(b @ b - a @ a) / 2, (c @ c - a @ a) / 2, normal @ a],
        rcond=None,
    )[0]
    assert np.allclose(np.linalg.norm(points - centre, axis=1), np.linalg.norm(a - centre))


def test_two_whole_turns_close_the_loop_one_turn_does_not():
    q0 = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    one = [r * q0 for r in angle_frames(Z, np.linspace(0, 360, 73), degrees=True)]
    two = [r * q0 for r in angle_frames(Z, np.linspace(0, 720, 145), degrees=True)]
    assert np.allclose(stereographic(one[-1]), stereographic(-q0))
    assert np.allclose(stereographic(two[-1]), stereographic(q0))


# ----- the views --------------------------------------------------------------------------

from quatlesson.widgets.gimbal_rings import gimbal_rings_frame  # noqa: E402
from quatlesson.widgets.sphere import sphere_frame, sphere_picture  # noqa: E402


def test_the_sphere_view_draws_q_and_minus_q():
    view = sphere_frame(360, 0, 90)
    assert view.point is None and np.allclose(view.opposite, 0)  # q = -1, and -q = 1
    assert "infinity" in view.readout()
    view.update(120, 0, 90)
    assert np.allclose(view.q_dot.get_data_3d(), [[0], [0], [np.tan(np.radians(30))]])
    assert np.allclose(view.minus_dot.get_data_3d(), [[0], [0], [-1 / np.tan(np.radians(30))]])
    view.close()


def test_the_sphere_picture_names_its_paths():
    figure = sphere_picture({"a": angle_frames(Z, [0, 90]), "b": angle_frames(Z, [0, 45])})
    assert [t.get_text() for t in figure.axes[0].get_legend().get_texts()] == ["a", "b"]


@pytest.mark.parametrize("pitch, degrees", [(0, 90), (30, 60), (60, 30), (90, 0), (-90, 0)])
def test_the_gimbal_rings_lock_at_pitch_90(pitch, degrees):
    view = gimbal_rings_frame(40, pitch, 25)
    assert view.outer_inner_degrees == pytest.approx(degrees, abs=1e-6)
    assert ("gimbal lock" in view.readout()) == (degrees == 0)
    view.close()


def test_each_ring_contains_its_pivot_axis_and_turns_with_the_outer_ones():
    view = gimbal_rings_frame(40, 30, 25)
    for name, ring in view.rings.items():
        radius = np.linalg.norm(ring[0])
        pivot_end = radius * view.axes[name]
        assert np.min(np.linalg.norm(ring - pivot_end, axis=1)) < 0.1 * radius
    assert same_rotation(
        view.q,
        Quaternion.from_axis_angle(Z, 40, True)
        * Quaternion.from_axis_angle((0, 1, 0), 30, True)
        * Quaternion.from_axis_angle((1, 0, 0), 25, True),
    )
    view.close()
