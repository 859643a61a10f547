"""Laws of quaternion algebra and of rotations, checked by hypothesis on generated inputs.

Integer and Fraction quaternions check the algebra exactly (``==``); float quaternions
check the rotation laws within round-off. The runs are reproducible (``derandomize``) and
small (``max_examples``), so the suite stays fast.
"""

import math
from fractions import Fraction

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from quatlesson import Quaternion, isclose, same_rotation, slerp

SETTINGS = settings(deadline=None, max_examples=40, derandomize=True, database=None)

small_ints = st.integers(min_value=-20, max_value=20)
fractions = st.fractions(min_value=-10, max_value=10, max_denominator=12)
exact_numbers = st.one_of(small_ints, fractions)
floats = st.floats(min_value=-10, max_value=10, allow_nan=False, allow_infinity=False)

exact_quaternions = st.builds(
    Quaternion, exact_numbers, exact_numbers, exact_numbers, exact_numbers
)
int_quaternions = st.builds(Quaternion, small_ints, small_ints, small_ints, small_ints)
float_quaternions = st.builds(Quaternion, floats, floats, floats, floats)
unit_quaternions = float_quaternions.filter(lambda q: q.norm() > 0.1).map(lambda q: q.normalized())
points = st.tuples(floats, floats, floats).map(np.array)


def close(a: float, b: float, tol: float = 1e-9) -> bool:
    return math.isclose(a, b, rel_tol=tol, abs_tol=tol)


# ----- the algebra, exactly ------------------------------------------------------------


@SETTINGS
@given(exact_quaternions, exact_quaternions, exact_quaternions)
def test_multiplication_is_associative(p, q, r):
    assert (p * q) * r == p * (q * r)


@SETTINGS
@given(exact_quaternions, exact_quaternions, exact_quaternions)
def test_multiplication_distributes_over_addition(p, q, r):
    assert p * (q + r) == p * q + p * r
    assert (q + r) * p == q * p + r * p


@SETTINGS
@given(exact_quaternions, exact_quaternions)
def test_conjugate_of_a_product_is_the_product_of_conjugates_reversed(p, q):
    assert (p * q).conjugate() == q.conjugate() * p.conjugate()


@SETTINGS
@given(exact_quaternions, exact_quaternions)
def test_norm_of_a_product_is_the_product_of_norms_exactly(p, q):
    assert (p * q).norm_squared() == p.norm_squared() * q.norm_squared()


@SETTINGS
@given(exact_quaternions)
def test_q_times_its_inverse_is_one_exactly(q):
    assume(q != 0)
    assert q * q.inverse() == 1
    assert q.inverse() * q == 1
    assert all(isinstance(c, (int, Fraction)) for c in q.inverse())


@SETTINGS
@given(exact_quaternions)
def test_q_times_its_conjugate_is_its_norm_squared(q):
    assert q * q.conjugate() == q.norm_squared()
    assert q.conjugate() * q == q.norm_squared()
    assert q + q.conjugate() == 2 * q.w
    assert q.conjugate().conjugate() == q


@SETTINGS
@given(exact_quaternions, exact_numbers)
def test_real_numbers_commute_with_quaternions(q, s):
    assert s * q == q * s == Quaternion(s) * q == q * Quaternion(s)
    assert s + q == q + s == Quaternion(s) + q


@SETTINGS
@given(exact_quaternions, exact_quaternions)
def test_subtraction_undoes_addition(p, q):
    assert (p + q) - q == p
    assert p - p == 0
    assert -(-p) == p  # noqa: B002 (negating twice, on purpose)


@SETTINGS
@given(exact_quaternions, exact_numbers)
def test_division_by_a_real_undoes_multiplication(q, s):
    assume(s != 0)
    assert (q * s) / s == q
    assert all(isinstance(c, (int, Fraction)) for c in q / s)


@SETTINGS
@given(int_quaternions, st.integers(min_value=-4, max_value=6))
def test_integer_powers_are_repeated_products(q, n):
    assume(q != 0 or n >= 0)
    expected = Quaternion(1)
    for _ in range(abs(n)):
        expected = expected * (q if n > 0 else q.inverse())
    assert q**n == expected


@SETTINGS
@given(exact_quaternions, exact_quaternions)
def test_equal_quaternions_have_equal_hashes(p, q):
    as_floats = Quaternion(*(float(c) for c in p))
    if as_floats == p:
        assert hash(as_floats) == hash(p)
    if p == q:
        assert hash(p) == hash(q)
    assert hash(Quaternion(p.w)) == hash(p.w)


@SETTINGS
@given(st.one_of(exact_quaternions, float_quaternions))
def test_repr_rebuilds_the_same_quaternion(q):
    assert eval(repr(q), {"Quaternion": Quaternion, "Fraction": Fraction}) == q


# ----- the algebra, in floats --------------------------------------------------------------


@SETTINGS
@given(float_quaternions, float_quaternions)
def test_norm_of_a_product_is_the_product_of_norms(p, q):
    assert close((p * q).norm(), p.norm() * q.norm(), 1e-12)


@SETTINGS
@given(float_quaternions)
def test_q_times_its_inverse_is_one_in_floats(q):
    assume(q.norm() > 1e-3)
    assert isclose(q * q.inverse(), Quaternion(1), 1e-12)


# ----- rotations ---------------------------------------------------------------------------


@SETTINGS
@given(unit_quaternions, points)
def test_rotation_keeps_lengths(q, p):
    assert close(np.linalg.norm(q.rotate(p)), np.linalg.norm(p), 1e-12)


@SETTINGS
@given(unit_quaternions, points, points)
def test_rotation_keeps_dot_products_and_handedness(q, a, b):
    assert close(q.rotate(a) @ q.rotate(b), a @ b, 1e-9)
    np.testing.assert_allclose(
        q.rotate(np.cross(a, b)), np.cross(q.rotate(a), q.rotate(b)), atol=1e-9
    )


@SETTINGS
@given(unit_quaternions, points)
def test_q_and_minus_q_rotate_the_same(q, p):
    np.testing.assert_allclose(q.rotate(p), (-q).rotate(p), atol=1e-12)
    np.testing.assert_allclose(q.to_matrix(), (-q).to_matrix(), atol=1e-15)


@SETTINGS
@given(unit_quaternions, points)
def test_rotate_is_q_p_q_conjugate_and_the_result_is_pure(q, p):
    product = q * Quaternion.from_point(p) * q.conjugate()
    assert abs(product.w) < 1e-12
    np.testing.assert_allclose(q.rotate(p), product.vector, atol=1e-12)


@SETTINGS
@given(unit_quaternions, unit_quaternions, points)
def test_first_q1_then_q2_is_q2_q1(q1, q2, p):
    np.testing.assert_allclose((q2 * q1).rotate(p), q2.rotate(q1.rotate(p)), atol=1e-11)


@SETTINGS
@given(unit_quaternions, points)
def test_the_inverse_rotation_undoes_the_rotation(q, p):
    np.testing.assert_allclose(q.inverse().rotate(q.rotate(p)), p, atol=1e-11)


@SETTINGS
@given(unit_quaternions)
def test_axis_angle_round_trip(q):
    axis, angle = q.to_axis_angle()
    assert 0 <= angle <= math.pi
    assert close(np.linalg.norm(axis), 1.0, 1e-12)
    assert same_rotation(Quaternion.from_axis_angle(axis, angle), q, 1e-9)
    minus_axis, minus_angle = (-q).to_axis_angle()
    np.testing.assert_array_equal(minus_axis, axis)
    assert minus_angle == angle


@SETTINGS
@given(unit_quaternions)
def test_matrix_round_trip(q):
    back = Quaternion.from_matrix(q.to_matrix())
    assert back.w >= 0
    assert same_rotation(back, q, 1e-12)


@SETTINGS
@given(unit_quaternions, st.floats(min_value=-3, max_value=3))
def test_power_keeps_the_axis_and_scales_the_angle(q, t):
    assume(q.w >= 0)
    axis, angle = q.to_axis_angle()
    if q.w == 0:
        # A half turn: to_axis_angle reports +v or -v by its sign rule (both are the same
        # rotation), but the power turns about q's own vector part, e.g. -k ** 0.5 about -z.
        axis = np.asarray(q.vector) / np.linalg.norm(q.vector)
    assert same_rotation(q**t, Quaternion.from_axis_angle(axis, t * angle), 1e-9)


@SETTINGS
@given(unit_quaternions, unit_quaternions, st.floats(min_value=0, max_value=1))
def test_slerp_stays_unit_and_ends_at_the_ends(q0, q1, t):
    assert close(slerp(q0, q1, t).norm(), 1.0, 1e-12)
    assert isclose(slerp(q0, q1, 0), q0, 1e-12)
    assert same_rotation(slerp(q0, q1, 1), q1, 1e-9)
    # the shortest path: never more than 90° in quaternion space, so w of q0* s >= 0
    assert (q0.conjugate() * slerp(q0, q1, t)).w >= -1e-12
