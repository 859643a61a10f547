"""The numerical edges of the package (issue 11): each test fails on the code before it.

* norms and normalisation of very large and very small quaternions;
* integer powers by repeated squaring, exact for exact components;
* angles read with atan2, not acos (axis_from_matrix, axes_angle_degrees);
* to_euler near gimbal lock;
* animation helpers that take the short way, and never spin for -1;
* a float32 animation loop that renormalises;
* the rotation widgets draw the axis and angle their readout gives.
"""

import math
import time
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from quatlesson import Quaternion, animation, i, same_rotation, slerp  # noqa: E402
from quatlesson.alternatives import (  # noqa: E402
    GIMBAL_LOCK_TOLERANCE,
    axes_angle_degrees,
    from_euler,
    to_euler,
)
from quatlesson.composition import axis_from_matrix  # noqa: E402

IDENTITY = Quaternion(1.0, 0.0, 0.0, 0.0)
HALF = math.sqrt(0.5)


# ----- norms of very large and very small quaternions -----------------------------------


@pytest.mark.parametrize("scale", [1e200, 1e-200, 1e300, 1e-300])
def test_norm_neither_overflows_nor_underflows(scale):
    q = Quaternion(scale, scale, 0.0, 0.0)
    assert q.norm() == pytest.approx(math.sqrt(2) * scale, rel=1e-15, abs=0)
    assert abs(q) == q.norm()


@pytest.mark.parametrize("scale", [1e200, 1e-200, 1e300, 1e-300, 1e-320])
def test_normalized_of_very_large_and_very_small_quaternions(scale):
    unit = Quaternion(scale, scale, 0.0, 0.0).normalized()
    assert list(unit) == pytest.approx([HALF, HALF, 0.0, 0.0], abs=1e-15)
    assert unit.norm() == pytest.approx(1.0, abs=1e-15)


def test_only_the_true_zero_is_refused():
    tiny = Quaternion(1e-200, 0.0, 1e-200, 0.0)
    assert not tiny.is_zero()
    assert Quaternion(0, 0, 0, 0).is_zero()
    axis, angle = tiny.to_axis_angle(degrees=True)
    assert axis.tolist() == [0.0, 1.0, 0.0] and angle == pytest.approx(90.0)
    assert same_rotation(tiny.inverse() * tiny, IDENTITY, tol=1e-15)
    with pytest.raises(ValueError, match="zero quaternion"):
        Quaternion(0.0, 0.0, 0.0, 0.0).normalized()
    with pytest.raises(ValueError, match="zero quaternion"):
        Quaternion(0.0, 0.0, 0.0, 0.0).inverse()


def test_rotate_refuses_huge_and_tiny_quaternions_with_their_true_norm():
    with pytest.raises(ValueError, match=r"\|q\| = 1.41421e\+200"):
        Quaternion(1e200, 1e200, 0.0, 0.0).rotate((1, 0, 0))
    with pytest.raises(ValueError, match=r"\|q\| = 1.41421e-200.*\|q\|² = 1.41421e-200²"):
        Quaternion(1e-200, 1e-200, 0.0, 0.0).rotate((1, 0, 0))
    rotated = Quaternion(1e-200, 0.0, 0.0, 1e-200).normalized().rotate((1, 0, 0))
    assert rotated == pytest.approx([0.0, 1.0, 0.0], abs=1e-15)


@pytest.mark.parametrize("scale", [1e-320, 1e-200, 1e300])
def test_from_axis_angle_normalises_any_axis(scale):
    q = Quaternion.from_axis_angle((scale, scale, 0.0), 180, degrees=True)
    assert q.norm() == pytest.approx(1.0, abs=1e-15)
    assert q.vector == pytest.approx([HALF, HALF, 0.0], abs=1e-15)


def test_exact_components_stay_exact():
    q = Quaternion(1, 2, 3, 4)
    assert q.norm_squared() == 30 and isinstance(q.norm_squared(), int)
    assert Quaternion(Fraction(1, 3), 0, 0, 0).norm_squared() == Fraction(1, 9)
    assert Quaternion(0, 3, 4, 0).norm() == 5.0
    assert list(Quaternion(0, 3, 4, 0).normalized()) == [0.0, 0.6, 0.8, 0.0]
    assert q.inverse() == Quaternion(
        Fraction(1, 30), Fraction(-1, 15), Fraction(-1, 10), Fraction(-2, 15)
    )


# ----- integer powers by repeated squaring ----------------------------------------------


def count_products(monkeypatch):
    """Make Quaternion * Quaternion count itself; return the list holding the count."""
    tally = [0]
    multiply = Quaternion.__mul__

    def counted(self, other):
        if isinstance(other, Quaternion):
            tally[0] += 1
        return multiply(self, other)

    monkeypatch.setattr(Quaternion, "__mul__", counted)
    return tally


@pytest.mark.parametrize("n", [2, 10, 1000, 10**6])
def test_integer_powers_take_about_two_log2_n_products(monkeypatch, n):
    tally = count_products(monkeypatch)
    Quaternion.from_axis_angle((1, 2, 3), 0.1) ** n
    assert tally[0] <= 2 * math.log2(n) + 1


def test_integer_powers_are_exact_for_exact_components():
    assert i**2 == -1 and isinstance((i**2).w, int)
    assert i**4 == 1 and i**-1 == -i
    assert Quaternion(1, 1, 0, 0) ** 10 == Quaternion(0, 32, 0, 0)  # (1 + i)² = 2i
    q = Quaternion(Fraction(1, 2), 1, Fraction(-2, 3), 3)
    product = Quaternion(1, 0, 0, 0)
    for _ in range(7):
        product = product * q
    assert q**7 == product
    assert q**-7 == product.inverse()
    assert all(isinstance(c, (int, Fraction)) for c in q**-7)


def test_a_millionth_power_is_quick_and_is_a_million_times_the_angle():
    axis, angle = (1.0, -2.0, 0.5), 1e-3
    start = time.perf_counter()
    power = Quaternion.from_axis_angle(axis, angle) ** 10**6
    assert time.perf_counter() - start < 0.05  # ~40 products; a million take seconds
    assert same_rotation(power, Quaternion.from_axis_angle(axis, angle * 10**6), tol=1e-9)


# ----- angles read with atan2 -----------------------------------------------------------


@pytest.mark.parametrize("angle", [1e-8, 1e-7, 1e-4, math.pi - 1e-4, math.pi - 1e-8])
def test_axis_from_matrix_reads_tiny_angles_and_near_half_turns(angle):
    axis = np.array([1.0, 2.0, 3.0]) / math.sqrt(14)
    M = Quaternion.from_axis_angle(axis, angle).to_matrix()
    found_axis, found_angle = axis_from_matrix(M)
    assert found_angle == pytest.approx(angle, rel=1e-12, abs=1e-15)
    # The eigenvector is only as good as the gap between the eigenvalues, about θ.
    assert found_axis == pytest.approx(axis, abs=1e-7)


def test_axis_from_matrix_at_exactly_half_a_turn_keeps_its_sign_rule():
    M = np.diag([-1.0, 1.0, -1.0])  # 180 degrees about y
    axis, angle = axis_from_matrix(M, degrees=True)
    assert axis.tolist() == [0.0, 1.0, 0.0] and angle == 180.0


@pytest.mark.parametrize("angle", [1e-9, 1e-5, math.pi - 1e-9])
def test_axes_angle_degrees_is_accurate_near_0_and_180(angle):
    M = np.array([[1.0, math.cos(angle), 0.0], [0.0, math.sin(angle), 0.0], [0.0, 0.0, 1.0]])
    assert axes_angle_degrees(M) == pytest.approx(math.degrees(angle), rel=1e-13)


# ----- to_euler near gimbal lock --------------------------------------------------------


def rotation_difference(p: Quaternion, q: Quaternion) -> float:
    return float(np.abs(p.to_matrix() - q.to_matrix()).max())


@pytest.mark.parametrize("side", [1, -1])
@pytest.mark.parametrize("distance", [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 0.0])
def test_to_euler_round_trip_near_gimbal_lock_is_at_round_off(side, distance):
    # pitch = ±(90° - distance): the angles may be sensitive, the rotation is not.
    rng = np.random.default_rng([int(distance * 1e12), side + 1])
    for yaw, roll in rng.uniform(-179, 179, size=(20, 2)):
        q = from_euler(yaw, side * (90 - distance), roll, degrees=True)
        back = from_euler(*to_euler(q))
        assert rotation_difference(q, back) < 1e-12


def test_to_euler_keeps_roll_just_off_gimbal_lock():
    # 1e-4° from lock is far outside the round-off band: all three angles come back.
    yaw, pitch, roll = to_euler(from_euler(30, 90 - 1e-4, 10, degrees=True), degrees=True)
    assert (yaw, pitch, roll) == pytest.approx((30, 90 - 1e-4, 10), abs=1e-6)
    yaw, pitch, roll = to_euler(from_euler(30, -90 + 1e-4, 10, degrees=True), degrees=True)
    assert (yaw, pitch, roll) == pytest.approx((30, -90 + 1e-4, 10), abs=1e-6)


def test_to_euler_exactly_at_gimbal_lock_puts_the_turn_in_yaw():
    assert GIMBAL_LOCK_TOLERANCE <= 1e-12
    up = to_euler(from_euler(30, 90, 10, degrees=True), degrees=True)
    down = to_euler(from_euler(30, -90, 10, degrees=True), degrees=True)
    assert up == pytest.approx((20, 90, 0), abs=1e-9)  # only yaw - roll is fixed
    assert down == pytest.approx((40, -90, 0), abs=1e-9)  # only yaw + roll is fixed


def test_to_euler_gives_yaw_and_roll_in_their_ranges():
    for yaw, pitch, roll in [(180, 10, -180), (-179.5, 45, 179.5), (170, -30, -170)]:
        angles = to_euler(from_euler(yaw, pitch, roll, degrees=True), degrees=True)
        assert -180 < angles[0] <= 180 and -180 < angles[2] <= 180
        assert same_rotation(
            from_euler(*angles, degrees=True), from_euler(yaw, pitch, roll, degrees=True), tol=1e-12
        )


# ----- animation: the short way, and no spin for -1 -------------------------------------


def test_power_of_minus_q_goes_the_long_way_but_power_frames_the_short_way():
    q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    ts = np.linspace(0, 1, 11)
    assert animation.total_angle([(-q) ** t for t in ts], degrees=True) == pytest.approx(270)
    frames = animation.power_frames(-q, ts)
    assert animation.total_angle(frames, degrees=True) == pytest.approx(90)
    assert all(same_rotation(a, b, 1e-15) for a, b in zip(frames, animation.power_frames(q, ts)))


def test_minus_one_is_no_turn_in_an_animation():
    minus_one = Quaternion(-1.0, 0.0, 0.0, 0.0)
    frames = animation.power_frames(minus_one, np.linspace(0, 1, 7))
    assert all(frame == IDENTITY for frame in frames)
    with pytest.raises(ValueError, match="no single answer"):
        minus_one**0.5


def test_slerp_between_opposite_signs_of_one_orientation_stays_put():
    q = Quaternion.from_axis_angle((1, 1, 0), 40, degrees=True)
    frames = animation.slerp_frames(q, -q, np.linspace(0, 1, 5))
    assert all(same_rotation(frame, q, 1e-15) for frame in frames)


def test_slerp_half_a_turn_apart_flips_way_with_noise():
    # The documented ambiguity: 180° apart, a nudge of 1e-9 decides the way round.
    target = Quaternion.from_axis_angle((0, 0, 1), 180, degrees=True)
    ways = []
    for nudge in (1e-9, -1e-9):
        end = Quaternion.from_axis_angle((0, 0, 1), 180 + nudge, degrees=True)
        ways.append(slerp(IDENTITY, end, 0.5).to_axis_angle()[0][2])
    assert ways[0] * ways[1] < 0
    assert same_rotation(slerp(IDENTITY, target, 1.0), target)


def test_align_signs_chooses_each_key_against_the_previous_one():
    keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 120, 240, 330)]
    given = [keys[0], -keys[1], keys[2], -keys[3]]
    aligned = animation.align_signs(given)
    assert aligned == keys
    dots = [np.dot(a.to_array(), b.to_array()) for a, b in zip(aligned, aligned[1:])]
    assert min(dots) > 0


def test_keyframe_frames_turn_steadily_through_every_key():
    keys = [Quaternion.from_axis_angle((0, 0, 1), a, degrees=True) for a in (0, 120, 240, 330)]
    keys = [keys[0], -keys[1], keys[2], -keys[3]]
    frames = animation.keyframe_frames(keys, 6)
    assert len(frames) == 3 * 6 + 1
    assert animation.total_angle(frames, degrees=True) == pytest.approx(330)
    steps = np.array([np.dot(a.to_array(), b.to_array()) for a, b in zip(frames, frames[1:])])
    assert np.all(steps > 0.9)  # no jump from q to -q at a key
    with pytest.raises(ValueError, match="steps"):
        animation.keyframe_frames(keys, 0)


# ----- a float32 animation loop must renormalise ----------------------------------------


def test_a_float32_loop_without_renormalising_is_refused_and_with_it_is_right():
    axis, angle, n = (1.0, 2.0, 3.0), 0.01, 5000
    step = Quaternion.from_axis_angle(axis, angle)
    drifted = animation.repeat_step(step, n, renormalise=False)
    with pytest.raises(ValueError, match="needs a unit quaternion"):
        drifted.rotate((1, 0, 0))
    repaired = animation.repeat_step(step, n)
    assert abs(repaired.norm() - 1) < 1e-6
    exact = Quaternion.from_axis_angle(axis, n * angle)
    point = (1.0, 0.0, 2.0)
    assert np.abs(repaired.rotate(point) - exact.rotate(point)).max() < 1e-3


def test_repeat_step_in_float64_follows_the_angle():
    step = Quaternion.from_axis_angle((0, 0, 1), 1, degrees=True)
    q = animation.repeat_step(step, 360 * 3, float32=False)
    assert same_rotation(q, IDENTITY, tol=1e-12)


# ----- the widgets draw what their readout says -----------------------------------------


@pytest.mark.parametrize("angle", [-90, -30, 270, 90])
def test_rotation_frame_draws_the_axis_and_angle_its_readout_gives(angle):
    from quatlesson.widgets.rotation import rotation_frame

    view = rotation_frame(90, 0, angle)
    arrow = view.scene.axis_arrow
    assert arrow.axis == pytest.approx([0, 1, 0], abs=1e-12)
    assert arrow.arrow.end == pytest.approx([0, view.scene.axis_arrow.length, 0], abs=1e-12)
    assert arrow.arrow.text.get_text() == f" axis, {angle}°"
    assert "axis a = (0.000, 1.000, 0.000)" in view.readout()
    assert f"θ = {angle}°" in view.readout()
    view.close()


def test_composition_frame_draws_the_first_turn_as_set():
    from quatlesson.widgets.composition import composition_frame

    view = composition_frame("x", -90, "y", 90)
    assert view.first.axis_arrow.axis == pytest.approx([1, 0, 0])
    assert view.first.axis_arrow.angle_degrees == -90
    assert "(-90° about x)" in view.readout()
    view.close()


def test_reading_frame_draws_the_reading_of_its_readout():
    from quatlesson.widgets.rotation import reading_frame

    view = reading_frame(-0.707, 0, -0.707, 0)
    assert view.scene.axis_arrow.axis == pytest.approx([0, -1, 0])
    assert view.scene.axis_arrow.angle_degrees == pytest.approx(270)
    assert view.ax.get_title() == "270° about (0.00, -1.00, 0.00)"
    assert "axis = v/|v| = (0.000, -1.000, 0.000)" in view.readout()
    view.close()
