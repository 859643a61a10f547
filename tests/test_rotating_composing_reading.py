"""Tests of notebooks 03-05's package parts: composing and counting, the eigenvector
route to an axis, the rotation and composition views, and the extra exercises."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from quatlesson import Quaternion, i, j, k
from quatlesson.composition import (
    axis_from_matrix,
    count_multiplications,
    hamilton_products,
    multiplication_count,
    rotate_with_products,
)

RNG_SEED = 0


def random_unit_quaternions(count: int) -> list[Quaternion]:
    rng = np.random.default_rng(RNG_SEED)
    rows = rng.normal(size=(count, 4))
    return [Quaternion(*row).normalized() for row in rows]


# ----- hamilton_products and rotate_with_products -------------------------------------


def test_hamilton_products_follow_the_rules_ij_k():
    units = {"1": (1, 0, 0, 0), "i": (0, 1, 0, 0), "j": (0, 0, 1, 0), "k": (0, 0, 0, 1)}
    for left in (i, j, k):
        for right in (i, j, k):
            expected = (left * right).to_array()
            got = hamilton_products(left.to_array(), right.to_array())
            assert np.array_equal(got, expected)
    assert np.array_equal(hamilton_products(units["i"], units["j"]), units["k"])


def test_hamilton_products_row_by_row_match_the_class():
    qs = random_unit_quaternions(20)
    left = np.array([q.to_array() for q in qs[:10]])
    right = np.array([q.to_array() for q in qs[10:]])
    got = hamilton_products(left, right)
    for row, p, q in zip(got, qs[:10], qs[10:]):
        assert np.allclose(row, (p * q).to_array())


def test_rotate_with_products_agrees_with_rotate_and_scipy():
    rng = np.random.default_rng(1)
    points = rng.normal(size=(50, 3))
    for q in random_unit_quaternions(10):
        expected = Rotation.from_quat([q.x, q.y, q.z, q.w]).apply(points)
        assert np.allclose(rotate_with_products(q, points), expected)
        assert np.allclose(rotate_with_products(q, points), q.rotate(points))


def test_rotate_with_products_one_point_keeps_its_shape():
    q = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    assert np.allclose(rotate_with_products(q, (1, 0, 2)), (2, 0, -1))
    assert rotate_with_products(q, (1, 0, 2)).shape == (3,)


def test_rotate_with_products_scales_by_norm_squared_for_a_non_unit_q():
    q = 2 * Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    assert np.allclose(rotate_with_products(q, (1, 0, 2)), (8, 0, -4))


def test_rotate_with_products_refuses_bad_input():
    with pytest.raises(TypeError, match="Quaternion"):
        rotate_with_products((1, 0, 0, 0), (1, 0, 0))
    with pytest.raises(ValueError, match="shape"):
        rotate_with_products(Quaternion(1, 0, 0, 0), (1, 2))


# ----- multiplication counts ------------------------------------------------------------


def test_multiplication_count_formulas():
    assert multiplication_count(1, 1) == 32
    assert multiplication_count(100_000, 2) == 6_400_000
    assert multiplication_count(100_000, 2, compose_first=True) == 3_200_016
    assert multiplication_count(5, 3, compose_first=True) == 2 * 16 + 5 * 32
    assert multiplication_count(5, 0) == 0
    assert multiplication_count(5, 0, compose_first=True) == 0


@pytest.mark.parametrize("bad", [-1, 1.5, "3", None, True])
def test_multiplication_count_refuses_non_counts(bad):
    with pytest.raises(ValueError, match="whole number"):
        multiplication_count(bad)
    with pytest.raises(ValueError, match="whole number"):
        multiplication_count(3, bad)


@pytest.mark.parametrize("n_rotations", [1, 2, 3])
@pytest.mark.parametrize("compose_first", [False, True])
def test_counted_multiplications_match_the_formula(n_rotations, compose_first):
    rotations = random_unit_quaternions(n_rotations)
    points = np.arange(21.0).reshape(7, 3)
    counted = count_multiplications(rotations, points, compose_first=compose_first)
    assert counted == multiplication_count(7, n_rotations, compose_first=compose_first)


def test_composing_first_roughly_halves_the_work_for_two_rotations():
    separate = multiplication_count(100_000, 2)
    composed = multiplication_count(100_000, 2, compose_first=True)
    assert 1.99 < separate / composed < 2.0


# ----- axis_from_matrix -----------------------------------------------------------------


def test_axis_from_matrix_matches_to_axis_angle_on_random_rotations():
    for q in random_unit_quaternions(50):
        axis, angle = axis_from_matrix(q.to_matrix())
        expected_axis, expected_angle = q.to_axis_angle()
        assert math.isclose(angle, expected_angle, abs_tol=1e-9)
        assert np.allclose(axis, expected_axis, atol=1e-9)
        assert math.isclose(np.linalg.norm(axis), 1.0)


def test_axis_from_matrix_on_the_composition_of_x_then_y():
    qx = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    qy = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    axis, angle = axis_from_matrix((qy * qx).to_matrix(), degrees=True)
    assert math.isclose(angle, 120.0, abs_tol=1e-9)
    assert np.allclose(axis, np.array([1, 1, -1]) / math.sqrt(3))


def test_axis_from_matrix_edge_cases():
    axis, angle = axis_from_matrix(np.eye(3))
    assert angle == 0.0 and np.array_equal(axis, (1.0, 0.0, 0.0))
    half_turn = np.diag([-1.0, 1.0, -1.0])  # 180 degrees about y
    axis, angle = axis_from_matrix(half_turn, degrees=True)
    assert math.isclose(angle, 180.0) and np.allclose(axis, (0, 1, 0))
    q = Quaternion.from_axis_angle((-1, 2, -2), 180, degrees=True)
    axis, angle = axis_from_matrix(q.to_matrix())
    assert math.isclose(angle, math.pi, abs_tol=1e-7)
    assert np.allclose(axis, np.array([1, -2, 2]) / 3, atol=1e-7)


def test_axis_from_matrix_refuses_a_non_rotation():
    with pytest.raises(ValueError, match="not a rotation matrix"):
        axis_from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="shape"):
        axis_from_matrix(np.eye(2))
