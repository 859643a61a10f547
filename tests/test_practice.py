"""Unit tests of quatlesson/practice.py and the scalar-last conversions (notebook 08).

The values are derived here by hand; tests/test_practice_against_scipy.py checks the same
functions against scipy on many random inputs.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from quatlesson import Quaternion, isclose, same_rotation
from quatlesson.practice import (
    derivative,
    euler_step,
    exact_step,
    exp,
    from_matrix_naive,
    log,
    perpendicular,
    rotation_between,
    simulate_gyroscope,
)

QUARTER_Z = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)


# ----- storage orders ----------------------------------------------------


def test_to_xyzw_puts_the_scalar_last():
    np.testing.assert_array_equal(Quaternion(1, 2, 3, 4).to_xyzw(), [2.0, 3.0, 4.0, 1.0])


def test_from_xyzw_reads_the_scalar_last():
    assert Quaternion.from_xyzw([2, 3, 4, 1]) == Quaternion(1, 2, 3, 4)
    assert Quaternion.from_xyzw(np.array([0.0, 0.0, 0.6, 0.8])) == Quaternion(0.8, 0, 0, 0.6)


def test_from_xyzw_keeps_a_non_unit_quaternion_as_it_is():
    assert Quaternion.from_xyzw((0, 0, 2, 2)).norm() == pytest.approx(math.sqrt(8))


@pytest.mark.parametrize("bad", [(1, 2, 3), (1, 2, 3, 4, 5), [[1, 2, 3, 4]]])
def test_from_xyzw_refuses_a_wrong_shape_and_says_so(bad):
    with pytest.raises(ValueError, match=r"4 numbers \[x, y, z, w\].*shape"):
        Quaternion.from_xyzw(bad)


def test_from_xyzw_refuses_text_nan_and_a_quaternion():
    with pytest.raises(TypeError, match="4 numbers"):
        Quaternion.from_xyzw("abcd")
    with pytest.raises(ValueError, match="finite"):
        Quaternion.from_xyzw((0, 0, math.nan, 1))
    with pytest.raises(TypeError, match="not a Quaternion"):
        Quaternion.from_xyzw(QUARTER_Z)


# ----- the rotation from one vector to another -----------------------------------------------


def test_rotation_between_the_x_and_y_axes_is_a_quarter_turn_about_z():
    assert isclose(rotation_between((1, 0, 0), (0, 1, 0)), QUARTER_Z, 1e-15)


def test_rotation_between_ignores_lengths():
    assert isclose(rotation_between((3, 0, 0), (0, 0.1, 0)), QUARTER_Z, 1e-15)


def test_rotation_between_is_the_sixty_degree_turn_of_the_problem_set():
    q = rotation_between((1, 1, 0), (0, 1, 1))
    axis, angle = q.to_axis_angle(degrees=True)
    np.testing.assert_allclose(axis, np.array([1, -1, 1]) / math.sqrt(3), atol=1e-15)
    assert angle == pytest.approx(60, abs=1e-12)


def test_rotation_between_parallel_directions_is_the_identity():
    assert rotation_between((0, 2, 0), (0, 5, 0)) == Quaternion(1.0, 0.0, 0.0, 0.0)


@pytest.mark.parametrize(
    "u", [(1, 0, 0), (0, 1, 0), (0, 0, -3), (1, 1, 1), (0.3, -0.2, 0.9), (1e-200, 0, 1e-200)]
)
def test_rotation_between_opposite_directions_is_a_half_turn_about_a_perpendicular(u):
    v = -2 * np.asarray(u, dtype=float)
    q = rotation_between(u, v)
    assert q.w == 0
    assert abs(q.norm() - 1) < 1e-15
    scaled = np.asarray(u, dtype=float) / max(abs(c) for c in u)  # no underflow at 1e-200
    unit_u = scaled / np.linalg.norm(scaled)
    assert abs(q.vector @ unit_u) < 1e-15
    np.testing.assert_allclose(q.rotate(unit_u), -unit_u, atol=1e-15)


@pytest.mark.parametrize("epsilon", [1e-3, 1e-6, 1e-8, 1e-10, 1e-12])
def test_rotation_between_nearly_opposite_directions_still_takes_u_to_v(epsilon):
    u = np.array([1.0, 0.0, 0.0])
    v = np.array([-math.cos(epsilon), math.sin(epsilon), 0.0])
    q = rotation_between(u, v)
    np.testing.assert_allclose(q.rotate(u), v, atol=1e-9)
    assert q.to_axis_angle()[1] == pytest.approx(math.pi - epsilon, abs=1e-9)


@pytest.mark.parametrize("zero", ["u", "v"])
def test_rotation_between_a_zero_vector_is_refused_with_a_clear_error(zero):
    u, v = ((0, 0, 0), (1, 0, 0)) if zero == "u" else ((1, 0, 0), (0, 0, 0))
    with pytest.raises(ValueError, match=rf"{zero} = \(0, 0, 0\) has no direction"):
        rotation_between(u, v)


def test_perpendicular_is_a_unit_vector_at_right_angles():
    rng = np.random.default_rng(8)
    for u in rng.normal(size=(200, 3)):
        n = perpendicular(u)
        assert abs(np.linalg.norm(n) - 1) < 1e-15
        assert abs(n @ u) < 1e-14 * np.linalg.norm(u)


# ----- exp and log ----------------------------------------------------


def test_exp_of_half_a_rotation_vector_is_the_rotation():
    assert isclose(exp(Quaternion(0, 0, 0, math.pi / 4)), QUARTER_Z, 1e-15)


def test_exp_of_a_real_number_is_its_ordinary_exponential_and_exp_of_zero_is_one():
    assert exp(Quaternion(1.0)) == Quaternion(math.e, 0.0, 0.0, 0.0)
    assert exp(Quaternion(0)) == Quaternion(1.0, 0.0, 0.0, 0.0)


def test_exp_of_pi_i_is_minus_one():
    assert isclose(exp(Quaternion(0, math.pi, 0, 0)), Quaternion(-1), 1e-15)


def test_exp_scales_by_e_to_the_w():
    q = exp(Quaternion(2, 0.3, -0.4, 0))
    assert q.norm() == pytest.approx(math.exp(2))


def test_log_of_a_rotation_is_half_its_rotation_vector():
    assert isclose(log(QUARTER_Z), Quaternion(0, 0, 0, math.pi / 4), 1e-15)


def test_log_gives_the_log_of_the_norm_as_its_real_part():
    assert log(2 * QUARTER_Z).w == pytest.approx(math.log(2))


def test_exp_undoes_log_and_log_undoes_exp():
    rng = np.random.default_rng(9)
    for wxyz in rng.normal(size=(300, 4)):
        q = Quaternion(*wxyz)
        assert isclose(exp(log(q)), q, 1e-12)
        pure = Quaternion(0.3 * wxyz[0], *(0.5 * wxyz[1:]))  # vector part under π
        assert isclose(log(exp(pure)), pure, 1e-12)


def test_log_refuses_zero_and_minus_one_with_a_reason():
    with pytest.raises(ValueError, match="log\\(0\\)"):
        log(Quaternion(0))
    with pytest.raises(ValueError, match="every unit axis"):
        log(Quaternion(-1.0))


def test_exp_and_log_refuse_a_tuple():
    with pytest.raises(TypeError, match="Quaternion"):
        exp((0, 0, 0, 1))
    with pytest.raises(TypeError, match="Quaternion"):
        log((1, 0, 0, 0))


# ----- integrating an angular velocity ----------------------------------------------------


def test_the_derivative_in_body_axes_is_half_q_omega_and_in_world_axes_half_omega_q():
    q = Quaternion.from_axis_angle((1, 0, 0), math.pi / 2)
    omega = (0, 0, 1.0)
    w = Quaternion(0, *omega)
    assert isclose(derivative(q, omega, "body"), 0.5 * q * w, 1e-15)
    assert isclose(derivative(q, omega, "world"), 0.5 * w * q, 1e-15)
    assert not isclose(derivative(q, omega, "body"), derivative(q, omega, "world"), 1e-3)


def test_an_unknown_frame_is_refused():
    with pytest.raises(ValueError, match="'body'.*'world'"):
        derivative(Quaternion(1), (0, 0, 1), "local")


def test_one_euler_step_grows_the_norm_by_the_predicted_factor():
    q = euler_step(QUARTER_Z, (0.3, -2.0, 1.0), 0.01)
    speed = math.hypot(0.3, -2.0, 1.0)
    assert q.norm() == pytest.approx(math.sqrt(1 + (speed * 0.01 / 2) ** 2), rel=1e-14)


def test_an_exact_step_in_body_axes_turns_about_the_body_axis():
    # Tipped 90° about x, the body's z axis points along world -y: a body spin about z
    # is a world spin about -y.
    tipped = Quaternion.from_axis_angle((1, 0, 0), math.pi / 2)
    after = exact_step(tipped, (0, 0, math.pi), 0.5, "body")
    expected = Quaternion.from_axis_angle((0, -1, 0), math.pi / 2) * tipped
    assert same_rotation(after, expected, 1e-15)


def test_an_exact_step_in_world_axes_turns_about_the_world_axis():
    tipped = Quaternion.from_axis_angle((1, 0, 0), math.pi / 2)
    after = exact_step(tipped, (0, 0, math.pi), 0.5, "world")
    assert same_rotation(after, QUARTER_Z * tipped, 1e-15)


def test_without_renormalising_the_norm_drifts_as_predicted_and_with_it_stays_one():
    rates = [(0.0, 0.0, 1.0)] * 1000
    drifted = simulate_gyroscope(Quaternion(1.0), rates, 0.01, renormalise=False)
    assert drifted[-1].norm() == pytest.approx((1 + 0.005**2) ** 500, rel=1e-12)
    kept = simulate_gyroscope(Quaternion(1.0), rates, 0.01)
    assert abs(kept[-1].norm() - 1) < 1e-14
    assert len(kept) == 1001 and kept[0] == Quaternion(1.0)


def test_renormalised_euler_steps_follow_the_exact_turn_closely():
    rates = [(0.0, 0.0, 1.0)] * 1000  # 10 rad about z
    euler = simulate_gyroscope(Quaternion(1.0), rates, 0.01)[-1]
    exact = Quaternion.from_axis_angle((0, 0, 1), 10.0)
    assert same_rotation(euler, exact, 1e-4)
    assert not same_rotation(euler, exact, 1e-9)  # Euler steps are not exact


def test_exact_steps_are_exact_for_a_constant_rate():
    rates = [(0.2, -0.1, 0.4)] * 500
    last = simulate_gyroscope(Quaternion(1.0), rates, 0.02, method="exact")[-1]
    expected = Quaternion.from_axis_angle((0.2, -0.1, 0.4), math.hypot(0.2, -0.1, 0.4) * 10)
    assert same_rotation(last, expected, 1e-12)


def test_simulate_gyroscope_refuses_rates_of_the_wrong_shape_and_an_unknown_method():
    with pytest.raises(ValueError, match=r"shape \(N, 3\)"):
        simulate_gyroscope(Quaternion(1.0), [1.0, 2.0, 3.0], 0.01)
    with pytest.raises(ValueError, match="'euler' or 'exact'"):
        simulate_gyroscope(Quaternion(1.0), [(0, 0, 1)], 0.01, method="rk4")


# ----- reading a matrix near 180° ----------------------------------------------------


def half_turn_matrix(axis: np.ndarray) -> np.ndarray:
    """180° about a unit axis: M = 2 a aᵀ - I (derived, not taken from the package)."""
    return 2 * np.outer(axis, axis) - np.eye(3)


def test_the_trace_method_divides_by_zero_at_a_half_turn():
    with pytest.raises(ZeroDivisionError, match="180"):
        from_matrix_naive(half_turn_matrix(np.array([0.0, 0.0, 1.0])))


def test_the_trace_method_loses_digits_near_a_half_turn_and_from_matrix_does_not():
    axis = np.array([2.0, -1.0, 2.0]) / 3
    q = Quaternion.from_axis_angle(axis, math.pi - 1e-7)
    M = q.to_matrix()
    naive_error = max(abs(a - b) for a, b in zip(from_matrix_naive(M), q))
    stable_error = max(abs(a - b) for a, b in zip(Quaternion.from_matrix(M), q))
    assert naive_error > 1e-10
    assert stable_error < 1e-15
