"""Every worked example of the seed lecture page, as a named test.

The page is /work/shared/seed/000_50eb987ca38a1777.txt (sections "The math", "Sample
question" and "Examples"). Where the page has a slip, the test says so and checks the
right value.
"""

import math

import numpy as np

from quatlesson import Quaternion, i, isclose, j, k

# ----- The math, 4.3: expressions like 1 + 2i + 3j + 4k ----------------------------------


def test_expression_1_plus_2i_plus_3j_plus_4k_is_the_quaternion_1_2_3_4():
    q = 1 + 2 * i + 3 * j + 4 * k
    assert q == Quaternion(1, 2, 3, 4)
    assert str(q) == "1 + 2i + 3j + 4k"
    assert all(type(c) is int for c in q)


# ----- The math, 4.4.1: i² = j² = k² = −1, exactly, with ints ----------------------------


def test_i_squared_is_minus_one():
    assert i * i == Quaternion(-1, 0, 0, 0)
    assert i * i == -1
    assert all(type(c) is int for c in i * i)


def test_j_squared_is_minus_one():
    assert j * j == Quaternion(-1, 0, 0, 0)


def test_k_squared_is_minus_one():
    assert k * k == Quaternion(-1, 0, 0, 0)


def test_squares_written_as_powers_are_exact_too():
    assert i**2 == -1 and j**2 == -1 and k**2 == -1
    assert all(type(c) is int for c in i**2)


# ----- The math, 4.4.2: ij = −ji = k, jk = −kj = i, ki = −ik = j ---------------------------


def test_ij_is_k_and_ji_is_minus_k():
    assert i * j == k
    assert j * i == -k


def test_jk_is_i_and_kj_is_minus_i():
    assert j * k == i
    assert k * j == -i


def test_ki_is_j_and_ik_is_minus_j():
    assert k * i == j
    assert i * k == -j


def test_units_do_not_commute():
    assert i * j != j * i


def test_ijk_is_minus_one():
    # Hamilton's carving on Brougham Bridge: i² = j² = k² = ijk = −1.
    assert i * j * k == -1


# ----- The math, 4.5-4.9: the rotation recipe ---------------------------------------------


def test_rotation_quaternion_is_cos_half_plus_sin_half_axis():
    theta = 1.2
    axis = np.array([1.0, 2.0, 2.0]) / 3.0  # already normalised: 1 + 4 + 4 = 9
    q = Quaternion.from_axis_angle(axis, theta)
    expected = Quaternion(math.cos(theta / 2), *(math.sin(theta / 2) * axis))
    assert isclose(q, expected, 1e-15)
    assert isclose(q.conjugate(), Quaternion(math.cos(theta / 2), *(-math.sin(theta / 2) * axis)))


def test_rotated_point_is_q_p_q_conjugate():
    q = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    p = Quaternion.from_point((1, 0, 2))
    rotated = q * p * q.conjugate()
    assert abs(rotated.w) < 1e-15  # still a pure quaternion: a point
    np.testing.assert_allclose(rotated.vector, [0, 1, 2], atol=1e-15)
    np.testing.assert_allclose(q.rotate((1, 0, 2)), [0, 1, 2], atol=1e-15)


# ----- The math, 4.10-4.12: composing rotations -------------------------------------------


def test_rotating_by_q1_then_q2_is_rotating_by_q2_q1():
    q1 = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    q2 = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    p = Quaternion.from_point((1, 2, 3))
    step_by_step = q2 * q1 * p * q1.conjugate() * q2.conjugate()
    q = q2 * q1
    combined = q * p * q.conjugate()
    assert isclose(step_by_step, combined, 1e-14)
    # and it is the two rotations one after the other (not the other order)
    np.testing.assert_allclose(q.rotate((1, 2, 3)), q2.rotate(q1.rotate((1, 2, 3))), atol=1e-14)
    assert not np.allclose(q.rotate((1, 2, 3)), (q1 * q2).rotate((1, 2, 3)))


def test_composition_rule_is_exact_with_integers():
    q1, q2 = Quaternion(1, 2, 3, 4), Quaternion(2, -1, 0, 5)
    p = Quaternion.from_point((1, 0, 2))
    assert q2 * q1 * p * q1.conjugate() * q2.conjugate() == (q2 * q1) * p * (q2 * q1).conjugate()
    assert (q2 * q1).conjugate() == q1.conjugate() * q2.conjugate()


# ----- Sample question: q = 0.707 + 0.707j --------------------------------------------------


def test_sample_question_is_90_degrees_about_y_via_to_axis_angle():
    axis, angle = Quaternion(0.707, 0, 0.707, 0).to_axis_angle(degrees=True)
    np.testing.assert_allclose(axis, [0, 1, 0])
    assert math.isclose(angle, 90.0, abs_tol=1e-12)


def test_sample_question_is_90_degrees_about_y_via_rotating_a_point():
    q = Quaternion(0.707, 0, 0.707, 0)
    # 0.707 is √2/2 rounded, so |q| is not 1: q itself is refused, normalized() is not.
    assert abs(q.norm() - 1) > 1e-4
    rotated = q.normalized().rotate((1, 0, 0))
    # 90° about +y (right-hand rule) takes x to −z
    np.testing.assert_allclose(rotated, [0, 0, -1], atol=1e-15)
    np.testing.assert_allclose(
        q.normalized().rotate((1, 0, 0)),
        Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True).rotate((1, 0, 0)),
        atol=1e-15,
    )


def test_sample_question_is_not_45_degrees():
    # The classic slip: forgetting that q holds half the angle.
    _, angle = Quaternion(0.707, 0, 0.707, 0).to_axis_angle(degrees=True)
    assert not math.isclose(angle, 45.0, abs_tol=1)


# ----- Examples: 2D rotation with complex numbers -------------------------------------------


def test_complex_example_1_plus_2i_times_i_is_minus_2_plus_i():
    assert (1 + 2j) * 1j == -2 + 1j
    c = (1 + 2j) * 1j
    assert (c.real, c.imag) == (-2, 1)  # the 2D point (−2, 1)


def test_complex_example_multiplying_by_e_to_i_theta_rotates_by_theta():
    rotated = (1 + 2j) * complex(math.cos(math.pi / 2), math.sin(math.pi / 2))
    assert abs(rotated - (-2 + 1j)) < 1e-15


def test_complex_example_is_the_quaternion_rotation_about_z():
    # The same rotation in 3D: (1, 2, 0) turned 90° about z goes to (−2, 1, 0).
    q = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)
    np.testing.assert_allclose(q.rotate((1, 2, 0)), [-2, 1, 0], atol=1e-15)


# ----- Examples: q1 + q2 ---------------------------------------------------------------------


def test_sum_of_q1_1_2_0_0_and_q2_3_0_4_0_is_4_2_4_0():
    q1, q2 = Quaternion(1, 2, 0, 0), Quaternion(3, 0, 4, 0)
    assert q1 + q2 == Quaternion(4, 2, 4, 0)
    assert tuple(q1 + q2) == (4, 2, 4, 0)


def test_the_page_prints_4_0_4_0_for_q1_plus_q2_which_is_a_slip():
    # The seed page writes q1 + q2 = (4, 0, 4, 0). The i coefficients are 2 + 0 = 2,
    # so the page dropped the 2: the right sum is (4, 2, 4, 0).
    q1, q2 = Quaternion(1, 2, 0, 0), Quaternion(3, 0, 4, 0)
    assert q1 + q2 != Quaternion(4, 0, 4, 0)
    assert (q1 + q2).x == q1.x + q2.x == 2


def test_q1_q2_and_q2_q1_differ():
    q1, q2 = Quaternion(1, 2, 0, 0), Quaternion(3, 0, 4, 0)
    assert q1 * q2 == Quaternion(3, 6, 4, 8)
    assert q2 * q1 == Quaternion(3, 6, 4, -8)


# ----- Examples: the 3D point (1, 0, 2) -------------------------------------------------------


def test_point_1_0_2_is_the_pure_quaternion_1i_0j_2k():
    p = Quaternion.from_point((1, 0, 2))
    assert p == 1 * i + 0 * j + 2 * k
    assert p == Quaternion(0, 1, 0, 2)
    assert p.is_pure()
    assert str(p) == "i + 2k"
    np.testing.assert_array_equal(p.vector, [1, 0, 2])
