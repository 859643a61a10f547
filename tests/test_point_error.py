"""Tests of quatlesson.point_error: matrix and quaternion drift measured on rotated points."""

import numpy as np
import pytest

from quatlesson import Quaternion
from quatlesson.alternatives import repeat_rotation
from quatlesson.composition import rotate_with_products
from quatlesson.point_error import AXIS_POINTS, largest_distance, point_errors

STEP = Quaternion.from_axis_angle((1, 2, 3), 0.01)


def test_the_drifted_quaternion_is_applied_as_q_p_q_conjugate():
    q = Quaternion(0.9, 0.1, -0.2, 0.3)
    expected = q.norm() ** 2 * q.normalized().rotate(AXIS_POINTS)
    assert np.allclose(rotate_with_products(q, AXIS_POINTS), expected)
    with pytest.raises(ValueError, match="unit quaternion"):
        q.rotate(AXIS_POINTS)  # why the sandwich is needed


def test_the_sandwich_refuses_a_tuple():
    with pytest.raises(TypeError, match="Quaternion"):
        rotate_with_products((1, 0, 0, 0), AXIS_POINTS)


def test_largest_distance():
    assert largest_distance([[0, 0, 0], [3, 4, 0]], [[0, 0, 0], [0, 0, 0]]) == 5.0


def test_point_errors_compare_with_the_angle_times_the_steps():
    errors = point_errors(STEP, 1000)
    drift = repeat_rotation(STEP, 1000)
    exact = Quaternion.from_axis_angle((1, 2, 3), 1000 * 0.01)
    by_hand = np.linalg.norm(AXIS_POINTS @ drift.matrix.T - exact.rotate(AXIS_POINTS), axis=1)
    assert errors["matrix"] == pytest.approx(by_hand.max())
    # An unrepaired quaternion stretches every point by |q|², so its error is at least that.
    assert errors["quaternion"] >= abs(drift.quaternion.norm() ** 2 - 1) * 0.999


def test_both_drift_and_both_good_repairs_bring_the_error_down_a_lot():
    errors = point_errors(STEP, 10_000)
    assert 1e-5 < errors["matrix"] < 1e-3 and 1e-5 < errors["quaternion"] < 1e-3
    for repaired in ("matrix, SVD", "quaternion, q / |q|"):
        assert errors[repaired] < errors["matrix"] / 10 and errors[repaired] < 1e-5
    assert errors["matrix, Gram-Schmidt"] > errors["matrix, SVD"]
