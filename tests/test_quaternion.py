"""Unit tests of quatlesson.quaternion: every method, printing, exactness, errors."""

import copy
import math
import pickle
from fractions import Fraction

import numpy as np
import pytest
from IPython.lib.pretty import pretty

import quatlesson
from quatlesson import (
    MATRIX_TOLERANCE,
    UNIT_TOLERANCE,
    Quaternion,
    i,
    isclose,
    j,
    k,
    same_rotation,
    slerp,
)

Z90 = Quaternion.from_axis_angle((0, 0, 1), math.pi / 2)

# ----- construction and parts ---------------------------------------------------------


def test_components_are_kept_as_given():
    q = Quaternion(1, Fraction(1, 2), 2.5, -3)
    assert (q.w, q.x, q.y, q.z) == (1, Fraction(1, 2), 2.5, -3)
    assert [type(c) for c in q] == [int, Fraction, float, int]


def test_missing_components_default_to_zero():
    assert tuple(Quaternion()) == (0, 0, 0, 0)
    assert tuple(Quaternion(5)) == (5, 0, 0, 0)


def test_numpy_scalars_become_python_numbers():
    q = Quaternion(np.int64(1), np.float64(2.5), np.float32(0.5), np.int32(-1))
    assert [type(c) for c in q] == [int, float, float, int]
    assert tuple(q) == (1, 2.5, 0.5, -1)


@pytest.mark.parametrize("bad", ["1", None, 1j, [1], Quaternion(1)])
def test_a_component_that_is_not_a_real_number_is_a_type_error(bad):
    with pytest.raises(TypeError, match="y must be a real number"):
        Quaternion(0, 0, bad, 0)


@pytest.mark.parametrize("bad", [True, np.bool_(False)])
def test_a_boolean_component_is_a_type_error(bad):
    with pytest.raises(TypeError, match="boolean"):
        Quaternion(bad, 0, 0, 0)


def test_units_i_j_k():
    assert tuple(i) == (0, 1, 0, 0)
    assert tuple(j) == (0, 0, 1, 0)
    assert tuple(k) == (0, 0, 0, 1)
    assert quatlesson.i is i


def test_scalar_vector_and_array():
    q = Quaternion(1, 2, 3, 4)
    assert q.scalar == 1
    np.testing.assert_array_equal(q.vector, [2.0, 3.0, 4.0])
    assert q.vector.dtype == float
    np.testing.assert_array_equal(q.to_array(), [1.0, 2.0, 3.0, 4.0])
    assert list(q) == [1, 2, 3, 4]


def test_is_pure():
    assert Quaternion(0, 1, 2, 3).is_pure()
    assert not Quaternion(0.5, 1, 2, 3).is_pure()


def test_from_point():
    assert Quaternion.from_point((1, 0, 2)) == Quaternion(0, 1.0, 0.0, 2.0)
    assert Quaternion.from_point(np.array([3, 4, 5])).vector.tolist() == [3, 4, 5]


@pytest.mark.parametrize("bad", [(1, 2), (1, 2, 3, 4), [[1, 2, 3]]])
def test_from_point_of_the_wrong_length_is_a_value_error(bad):
    with pytest.raises(ValueError, match=r"point must be 3 numbers \(x, y, z\).*shape"):
        Quaternion.from_point(bad)


def test_from_point_of_non_numbers_is_a_type_error():
    with pytest.raises(TypeError, match="point must be 3 numbers"):
        Quaternion.from_point(("a", "b", "c"))
    with pytest.raises(TypeError, match="not a Quaternion; use q.vector"):
        Quaternion.from_point(Quaternion(0, 1, 2, 3))


# ----- immutability, hashing, pickling ------------------------------------------------------


def test_components_cannot_be_changed():
    q = Quaternion(1, 2, 3, 4)
    with pytest.raises(AttributeError, match="cannot be changed"):
        q.w = 5
    with pytest.raises(AttributeError, match="cannot be changed"):
        del q.x
    with pytest.raises(AttributeError):
        q.extra = 1  # no new attributes either (__slots__)
    assert tuple(q) == (1, 2, 3, 4)


def test_equal_quaternions_hash_alike_and_work_as_dict_keys():
    table = {Quaternion(1, 2, 3, 4): "a"}
    assert table[Quaternion(1, 2, 3, 4)] == "a"
    assert table[Quaternion(1.0, 2.0, 3.0, 4.0)] == "a"
    assert hash(Quaternion(Fraction(1, 2), 0, 1, 0)) == hash(Quaternion(0.5, 0, 1, 0))
    assert len({i, j, k, i * j, Quaternion(0, 0, 0, 1)}) == 3


def test_a_real_quaternion_hashes_like_the_real_number_it_equals():
    # Quaternion(2) == 2, so they must hash alike (as complex(2, 0) and 2 do).
    assert Quaternion(2) == 2
    assert hash(Quaternion(2)) == hash(2)
    assert {2: "two"}[Quaternion(2, 0, 0, 0)] == "two"
    assert hash(i * i) == hash(-1)


def test_pickle_and_copy_give_an_equal_quaternion():
    q = Quaternion(1, Fraction(2, 3), 0.5, -4)
    assert pickle.loads(pickle.dumps(q)) == q
    assert copy.deepcopy(q) == q
    assert copy.copy(q) == q


# ----- arithmetic --------------------------------------------------------------------------


def test_addition_and_subtraction():
    p, q = Quaternion(1, 2, 3, 4), Quaternion(5, -6, 7, 0)
    assert p + q == Quaternion(6, -4, 10, 4)
    assert p - q == Quaternion(-4, 8, -4, 4)
    assert -p == Quaternion(-1, -2, -3, -4)
    assert +p is p


def test_real_numbers_on_either_side():
    q = Quaternion(1, 2, 3, 4)
    assert q + 1 == Quaternion(2, 2, 3, 4)
    assert 1 + q == Quaternion(2, 2, 3, 4)
    assert q - 1 == Quaternion(0, 2, 3, 4)
    assert 1 - q == Quaternion(0, -2, -3, -4)
    assert 2 * q == q * 2 == Quaternion(2, 4, 6, 8)
    assert q * 0.5 == Quaternion(0.5, 1.0, 1.5, 2.0)
    assert np.float64(2.0) * q == Quaternion(2, 4, 6, 8)
    assert np.float64(1.0) + q == Quaternion(2, 2, 3, 4)
    assert np.int64(1) - q == Quaternion(0, -2, -3, -4)
    assert q + Fraction(1, 2) == Quaternion(Fraction(3, 2), 2, 3, 4)


def test_hamilton_product_written_out():
    p, q = Quaternion(1, 2, 3, 4), Quaternion(5, 6, 7, 8)
    assert p * q == Quaternion(-60, 12, 30, 24)
    assert q * p == Quaternion(-60, 20, 14, 32)


def test_product_in_scalar_vector_form():
    # (a, u)(b, v) = (ab − u·v, a v + b u + u × v)
    p, q = Quaternion(1, 2, 3, 4), Quaternion(5, 6, 7, 8)
    u, v = p.vector, q.vector
    scalar = p.w * q.w - u @ v
    vector = p.w * v + q.w * u + np.cross(u, v)
    assert p * q == Quaternion(scalar, *vector)


def test_division_by_a_real_keeps_exact_numbers_exact():
    q = Quaternion(1, 2, 3, 4) / 2
    assert tuple(q) == (Fraction(1, 2), 1, Fraction(3, 2), 2)
    assert type(q.x) is int  # 2 / 2 is the int 1, not Fraction(1, 1)
    assert Quaternion(1.0, 2, 3, 4) / 4 == Quaternion(0.25, 0.5, 0.75, 1.0)
    assert Quaternion(1, 2, 3, 4) / 0.5 == Quaternion(2.0, 4.0, 6.0, 8.0)


def test_division_by_zero_is_refused():
    with pytest.raises(ZeroDivisionError, match="cannot divide a quaternion by zero"):
        Quaternion(1, 2, 3, 4) / 0


def test_division_by_a_quaternion_is_refused_with_what_to_write_instead():
    with pytest.raises(TypeError, match=r"ambiguous.*q.inverse\(\)"):
        Quaternion(1, 2, 3, 4) / Quaternion(0, 1, 0, 0)


@pytest.mark.parametrize("other", ["1", None, [1, 2, 3, 4], 1j, True])
def test_arithmetic_with_other_types_is_a_type_error(other):
    q = Quaternion(1, 2, 3, 4)
    for operation in (
        lambda: q + other,
        lambda: other + q,
        lambda: q - other,
        lambda: other - q,
        lambda: q * other,
        lambda: q / other,
    ):
        # Python writes these messages (the operators return NotImplemented).
        with pytest.raises(TypeError, match="unsupported operand|can only concatenate|can't"):
            operation()
    # An exponent is a parameter t, and text there is refused as in every function taking t.
    message = "without quotes" if isinstance(other, str) else "unsupported operand"
    with pytest.raises(TypeError, match=message):
        q**other


def test_integer_powers_are_exact_repeated_products():
    q = Quaternion(1, 2, 3, 4)
    assert q**0 == 1
    assert q**1 == q
    assert q**3 == q * q * q
    assert q**-2 == q.inverse() * q.inverse()
    assert all(isinstance(c, (int, Fraction)) for c in q**-2)
    assert i ** np.int64(2) == -1
    assert k**4 == 1


def test_a_negative_integer_power_of_zero_is_refused():
    with pytest.raises(ValueError, match="no inverse"):
        Quaternion(0) ** -1


def test_a_fractional_power_is_t_times_the_angle():
    q = Quaternion.from_axis_angle((1, 2, 2), 1.2)
    axis, angle = (q**0.25).to_axis_angle()
    np.testing.assert_allclose(axis, [1 / 3, 2 / 3, 2 / 3])
    assert math.isclose(angle, 0.3)
    assert isclose((q**0.5) * (q**0.5), q, 1e-15)
    assert isclose(q**2.0, q * q, 1e-15)
    assert isclose(q**-1.0, q.conjugate(), 1e-15)


def test_a_fractional_power_of_the_identity_and_of_minus_one():
    assert Quaternion(1.0, 0.0, 0.0, 0.0) ** 0.3 == Quaternion(1.0, 0.0, 0.0, 0.0)
    # −1 is a turn by 360° about every axis: a fraction of it has no single answer (a
    # square root of it is any 180° turn), so it is refused rather than given an axis.
    with pytest.raises(ValueError, match=r"\(-1\) \*\* 0.5 has no single answer.*no turn"):
        Quaternion(-1.0, 0.0, 0.0, 0.0) ** 0.5
    # Whole powers of -1 are unique, also with a float t.
    assert Quaternion(-1.0, 0.0, 0.0, 0.0) ** 2.0 == Quaternion(1.0, 0.0, 0.0, 0.0)
    assert Quaternion(-1.0, 0.0, 0.0, 0.0) ** 3.0 == Quaternion(-1.0, 0.0, 0.0, 0.0)


def test_a_fractional_power_of_a_non_unit_quaternion_is_refused():
    with pytest.raises(ValueError, match=r"q \*\* t needs a unit quaternion, but \|q\| = 2"):
        Quaternion(2.0, 0, 0, 0) ** 0.5


def test_equality_is_exact():
    assert Quaternion(1, 2, 3, 4) == Quaternion(1.0, 2.0, 3.0, 4.0)
    assert Quaternion(0.1 + 0.2, 0, 0, 0) != Quaternion(0.3, 0, 0, 0)
    assert Quaternion(3) == 3 and 3 == Quaternion(3)
    assert Quaternion(3, 1, 0, 0) != 3
    assert Quaternion(1, 2, 3, 4) != "1 + 2i + 3j + 4k"
    assert Quaternion(1, 2, 3, 4) != (1, 2, 3, 4)


def test_isclose_compares_components_with_a_tolerance():
    assert isclose(Quaternion(0.1 + 0.2, 0, 0, 0), Quaternion(0.3, 0, 0, 0))
    assert isclose(Quaternion(1, 0, 0, 0), Quaternion(1.05, 0, 0, 0), tol=0.1)
    assert not isclose(Quaternion(1, 0, 0, 0), Quaternion(1.05, 0, 0, 0), tol=0.01)
    assert not isclose(Z90, -Z90)


def test_isclose_needs_two_quaternions():
    with pytest.raises(TypeError, match="isclose compares two Quaternions, got tuple"):
        isclose((1, 0, 0, 0), Quaternion(1, 0, 0, 0))


def test_same_rotation_accepts_minus_q():
    assert same_rotation(Z90, -Z90)
    assert same_rotation(Z90, Z90)
    assert not same_rotation(Z90, Z90.conjugate())


def test_conjugate():
    assert Quaternion(1, 2, 3, 4).conjugate() == Quaternion(1, -2, -3, -4)
    assert Quaternion(1, 2, 3, 4).conjugate().conjugate() == Quaternion(1, 2, 3, 4)


def test_norm_and_norm_squared():
    q = Quaternion(1, 2, 3, 4)
    assert q.norm_squared() == 30 and type(q.norm_squared()) is int
    assert q * q.conjugate() == q.norm_squared()
    assert q.norm() == math.sqrt(30)
    assert abs(q) == q.norm()
    assert Quaternion(Fraction(1, 2), 0, 0, 0).norm_squared() == Fraction(1, 4)


def test_normalized_gives_norm_one_and_keeps_the_direction():
    q = Quaternion(1, 2, 3, 4)
    unit = q.normalized()
    assert math.isclose(unit.norm(), 1.0)
    assert isclose(unit * q.norm(), q, 1e-14)


def test_normalizing_zero_is_refused():
    with pytest.raises(ValueError, match="zero quaternion has no direction"):
        Quaternion(0, 0, 0, 0).normalized()


def test_inverse_is_exact_for_integers():
    q = Quaternion(1, 2, 3, 4)
    assert q.inverse() == Quaternion(
        Fraction(1, 30), Fraction(-1, 15), Fraction(-1, 10), Fraction(-2, 15)
    )
    assert q * q.inverse() == 1
    assert q.inverse() * q == 1
    assert q.inverse().inverse() == q


def test_inverse_of_a_unit_quaternion_is_its_conjugate():
    assert isclose(Z90.inverse(), Z90.conjugate(), 1e-15)


def test_inverse_of_zero_is_refused():
    with pytest.raises(ValueError, match=r"zero quaternion 0 \+ 0i \+ 0j \+ 0k has no inverse"):
        Quaternion(0, 0, 0, 0).inverse()


# ----- the caller's quaternion never changes ---------------------------------------------


def test_no_method_changes_the_quaternion_it_is_called_on():
    q = Quaternion(0.707, 0, 0.707, 0)
    before = (q.w, q.x, q.y, q.z)
    q.normalized()
    q.conjugate()
    q.inverse()
    q.norm()
    q.to_axis_angle()
    assert all(isinstance(result, Quaternion) for result in [-q, q * q, q + 1, q / 2, q**2])
    with pytest.raises(ValueError):
        q.rotate((1, 0, 0))
    with pytest.raises(ValueError):
        q.to_matrix()
    with pytest.raises(ValueError):
        q**0.5
    unit = q.normalized()
    unit_before = tuple(unit)
    unit.rotate(np.ones((4, 3)))
    unit.to_matrix()
    slerp(unit, Z90, 0.5)
    assert (q.w, q.x, q.y, q.z) == before
    assert tuple(unit) == unit_before


def test_rotate_does_not_change_the_points_passed_in():
    points = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    kept = points.copy()
    Z90.rotate(points)
    np.testing.assert_array_equal(points, kept)


# ----- printing --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "q, text",
    [
        (Quaternion(1, 2, 3, 4), "1 + 2i + 3j + 4k"),
        (Quaternion(1, -2, 3, -4), "1 - 2i + 3j - 4k"),
        (Quaternion(-1, -2, -3, -4), "-1 - 2i - 3j - 4k"),
        (Quaternion(0, 0, 0, 0), "0"),
        (Quaternion(0, 1, 0, 0), "i"),
        (Quaternion(0, 0, -1, 0), "-j"),
        (Quaternion(0, 1, 0, 2), "i + 2k"),
        (Quaternion(5, 0, 0, 0), "5"),
        (Quaternion(0.5, 0.25, 0, 0), "0.5 + 0.25i"),
        (Quaternion(1 / 3, 0, 0, 0), "0.333333"),
        (Quaternion(0.1 + 0.2, 0, 0, 0), "0.3"),
        (Quaternion(1.0, 1e-17, 0.0, 0.0), "1"),
        (Quaternion(-0.0, 1.0, 0.0, 0.0), "i"),
        (Quaternion(1e-20, 0, 0, 0), "1e-20"),
        (Quaternion(Fraction(1, 2), Fraction(-1, 3), 0, 0), "1/2 - (1/3)i"),
        (Quaternion(0, Fraction(3), 0, 0), "3i"),
        (Quaternion(1, 2, 3, 4).inverse(), "1/30 - (1/15)i - (1/10)j - (2/15)k"),
    ],
)
def test_str(q, text):
    assert str(q) == text


def test_repr_is_the_constructor_call():
    assert repr(Quaternion(1, 2, 3, 4)) == "Quaternion(1, 2, 3, 4)"
    assert repr(Quaternion(0.5, 0, 0, -1.5)) == "Quaternion(0.5, 0, 0, -1.5)"
    assert repr(Quaternion(Fraction(1, 2), 0, 0, 0)) == "Quaternion(Fraction(1, 2), 0, 0, 0)"
    q = Quaternion(0.1, -2.5, 1 / 3, 7)
    assert eval(repr(q), {"Quaternion": Quaternion}) == q


def test_pretty_printing_in_ipython_shows_the_readable_form():
    assert pretty(Quaternion(1, -2, 3, -4)) == "1 - 2i + 3j - 4k"
    assert pretty([i, j]) == "[i, j]"


def test_latex():
    assert Quaternion(1, 2, 3, 4)._repr_latex_() == "$1 + 2i + 3j + 4k$"
    assert Quaternion(1, -2, 0, 0)._repr_latex_() == "$1 - 2i$"
    assert (
        Quaternion(Fraction(1, 2), Fraction(-1, 3), 0, Fraction(1, 2))._repr_latex_()
        == r"$\tfrac{1}{2} - \tfrac{1}{3}i + \tfrac{1}{2}k$"
    )
    assert (
        Quaternion(1, 2, 3, 4).inverse()._repr_latex_()
        == r"$\tfrac{1}{30} - \tfrac{1}{15}i - \tfrac{1}{10}j - \tfrac{2}{15}k$"
    )


# ----- rotations: from_axis_angle / to_axis_angle --------------------------------------------


def test_from_axis_angle_normalises_the_axis():
    q = Quaternion.from_axis_angle((0, 0, 5), math.pi / 2)
    assert isclose(q, Quaternion(math.sqrt(0.5), 0, 0, math.sqrt(0.5)), 1e-15)
    assert math.isclose(q.norm(), 1.0)


def test_from_axis_angle_in_degrees():
    assert isclose(
        Quaternion.from_axis_angle((1, 1, 0), 120, degrees=True),
        Quaternion.from_axis_angle((1, 1, 0), 2 * math.pi / 3),
        1e-15,
    )


def test_from_axis_angle_takes_exact_and_numpy_numbers():
    q = Quaternion.from_axis_angle(np.array([0, 1, 0]), Fraction(1, 2))
    assert isclose(q, Quaternion(math.cos(0.25), 0, math.sin(0.25), 0), 1e-15)


@pytest.mark.parametrize(
    "axis, message",
    [
        ((0, 0, 0), r"axis \(0, 0, 0\) has no direction"),
        ((1, 2), r"axis must be 3 numbers \(x, y, z\), got an array of shape \(2,\)"),
        ((1, 2, 3, 4), r"axis must be 3 numbers .*shape \(4,\)"),
        ((np.nan, 0, 1), "axis must be finite numbers"),
        ((np.inf, 0, 1), "axis must be finite numbers"),
    ],
)
def test_from_axis_angle_refuses_a_bad_axis(axis, message):
    with pytest.raises(ValueError, match=message):
        Quaternion.from_axis_angle(axis, 1.0)


@pytest.mark.parametrize("axis", ["xyz", ("a", 0, 1), {1, 2, 3}])
def test_from_axis_angle_refuses_an_axis_of_non_numbers(axis):
    with pytest.raises(TypeError, match="axis must be 3 numbers"):
        Quaternion.from_axis_angle(axis, 1.0)


def test_from_axis_angle_refuses_a_bad_angle():
    with pytest.raises(ValueError, match="angle must be a finite number"):
        Quaternion.from_axis_angle((0, 0, 1), math.inf)
    with pytest.raises(TypeError, match="angle must be a real number"):
        Quaternion.from_axis_angle((0, 0, 1), "90")


def test_from_axis_angle_without_an_axis_says_three_numbers_are_expected():
    with pytest.raises(ValueError, match=r"axis must be 3 numbers \(x, y, z\)"):
        Quaternion.from_axis_angle(None, 1.0)


@pytest.mark.parametrize("degrees_angle", [0.001, 30, 90, 135, 179.999, 180])
def test_to_axis_angle_round_trip(degrees_angle):
    axis = np.array([2.0, -1.0, 2.0]) / 3.0
    q = Quaternion.from_axis_angle(axis, degrees_angle, degrees=True)
    got_axis, got_angle = q.to_axis_angle(degrees=True)
    assert math.isclose(got_angle, degrees_angle, rel_tol=1e-9)
    if degrees_angle == 180:
        # At 180° the axis and its opposite are the same rotation; the first non-zero
        # component is made positive.
        np.testing.assert_allclose(got_axis, axis, atol=1e-15)
    else:
        np.testing.assert_allclose(got_axis, axis, atol=1e-9)


def test_to_axis_angle_is_the_same_for_q_and_minus_q():
    for q in (Z90, Quaternion.from_axis_angle((1, -2, 3), 3.0), Quaternion(0, 0, -1, 1)):
        axis_q, angle_q = q.to_axis_angle()
        axis_minus, angle_minus = (-q).to_axis_angle()
        np.testing.assert_array_equal(axis_q, axis_minus)
        assert angle_q == angle_minus
        assert 0 <= angle_q <= math.pi


def test_to_axis_angle_of_a_turn_past_180_degrees_reports_the_short_way():
    q = Quaternion.from_axis_angle((0, 0, 1), 270, degrees=True)
    axis, angle = q.to_axis_angle(degrees=True)
    np.testing.assert_allclose(axis, [0, 0, -1], atol=1e-15)
    assert math.isclose(angle, 90)


def test_to_axis_angle_at_exactly_180_degrees_picks_a_positive_first_component():
    axis, angle = Quaternion(0, 0, -3, 4).to_axis_angle()
    np.testing.assert_allclose(axis, [0, 0.6, -0.8])
    assert angle == math.pi
    assert "-0." not in str(Quaternion(0, -0.0, -1, 0).to_axis_angle()[0])


def test_to_axis_angle_of_the_identity_is_angle_zero_about_x():
    axis, angle = Quaternion(1, 0, 0, 0).to_axis_angle()
    np.testing.assert_array_equal(axis, [1, 0, 0])
    assert angle == 0
    assert Quaternion(-2.0, 0, 0, 0).to_axis_angle()[1] == 0


def test_to_axis_angle_ignores_the_norm():
    axis, angle = (3 * Z90).to_axis_angle()
    np.testing.assert_allclose(axis, [0, 0, 1])
    assert math.isclose(angle, math.pi / 2)


def test_to_axis_angle_of_a_tiny_vector_part_gives_a_unit_axis():
    # 1e-162 squared underflows: the length must be found without squaring.
    axis, angle = Quaternion(1.0, 1e-162, 0.0, 0.0).to_axis_angle()
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle == 2e-162


def test_from_axis_angle_with_a_tiny_axis_still_has_its_direction():
    q = Quaternion.from_axis_angle((0, 0, 1e-200), math.pi / 2)
    assert isclose(q, Z90, 1e-15)


def test_to_axis_angle_of_zero_is_refused():
    with pytest.raises(ValueError, match="zero quaternion is not a rotation"):
        Quaternion(0, 0, 0, 0).to_axis_angle()


# ----- rotations: rotate ---------------------------------------------------------------------


def test_rotate_one_point():
    result = Z90.rotate((1, 0, 2))
    assert result.shape == (3,)
    np.testing.assert_allclose(result, [0, 1, 2], atol=1e-15)


def test_rotate_many_points_at_once():
    points = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 2, 3]])
    result = Z90.rotate(points)
    assert result.shape == (4, 3)
    np.testing.assert_allclose(result, [[0, 1, 0], [-1, 0, 0], [0, 0, 1], [-2, 1, 3]], atol=1e-15)
    for point, rotated in zip(points, result):
        np.testing.assert_allclose(Z90.rotate(point), rotated, atol=1e-15)


def test_rotate_agrees_with_q_p_q_conjugate():
    q = Quaternion.from_axis_angle((1, 2, 3), 0.8)
    p = Quaternion.from_point((0.5, -1.0, 2.0))
    np.testing.assert_allclose(
        q.rotate((0.5, -1.0, 2.0)), (q * p * q.conjugate()).vector, atol=1e-15
    )


def test_rotate_takes_lists_and_an_empty_batch():
    assert Z90.rotate([[1, 0, 0]]).shape == (1, 3)
    assert Z90.rotate(np.zeros((0, 3))).shape == (0, 3)


@pytest.mark.parametrize(
    "points, shape",
    [
        ((1, 2), r"\(2,\)"),
        (np.zeros((4, 2)), r"\(4, 2\)"),
        (np.zeros((2, 4, 3)), r"\(2, 4, 3\)"),
        (5.0, r"\(\)"),
    ],
)
def test_rotate_refuses_points_of_the_wrong_shape(points, shape):
    with pytest.raises(
        ValueError, match=r"shape \(3,\) for one point or \(N, 3\).*got shape " + shape
    ):
        Z90.rotate(points)


def test_rotate_refuses_points_that_are_not_numbers():
    with pytest.raises(TypeError, match="points must be numbers"):
        Z90.rotate(["a", "b", "c"])
    with pytest.raises(TypeError, match=r"coordinates, not a Quaternion: pass p.vector"):
        Z90.rotate(Quaternion(0, 1, 0, 0))


def test_rotate_refuses_a_non_unit_quaternion_and_says_what_to_do():
    q = Quaternion(0.707, 0, 0.707, 0)
    with pytest.raises(ValueError) as error:
        q.rotate((1, 0, 0))
    message = str(error.value)
    assert "needs a unit quaternion" in message
    assert "|q| = 0.999849." in message  # the norm
    assert "scale every point by |q|² = 0.999698" in message
    assert "q.normalized()" in message
    assert f"{UNIT_TOLERANCE:g}" in message


def test_rotate_tolerance_is_unit_tolerance():
    inside = Quaternion(1 + UNIT_TOLERANCE / 2, 0, 0, 0)
    outside = Quaternion(1 + 2 * UNIT_TOLERANCE, 0, 0, 0)
    inside.rotate((1, 0, 0))
    # 6 digits would show |q| = 1 here: the message shows enough digits to see why.
    with pytest.raises(ValueError, match=r"\|q\| = 1\.000002\b"):
        outside.rotate((1, 0, 0))


def test_rotate_with_a_scaled_quaternion_is_refused_not_scaled():
    with pytest.raises(ValueError, match=r"\|q\| = 2\. .*\|q\|² = 4"):
        (2 * Z90).rotate((1, 0, 0))


# ----- rotations: matrices ---------------------------------------------------------------------


def test_to_matrix():
    np.testing.assert_allclose(Z90.to_matrix(), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    q = Quaternion.from_axis_angle((1, 2, 3), 2.0)
    M = q.to_matrix()
    np.testing.assert_allclose(M.T @ M, np.eye(3), atol=1e-15)
    assert math.isclose(np.linalg.det(M), 1.0)
    np.testing.assert_allclose(M @ [1, -1, 4], q.rotate([1, -1, 4]), atol=1e-15)
    np.testing.assert_allclose((-q).to_matrix(), M, atol=1e-15)


def test_to_matrix_refuses_a_non_unit_quaternion():
    with pytest.raises(ValueError, match=r"to_matrix needs a unit quaternion.*normalized\(\)"):
        Quaternion(1, 1, 0, 0).to_matrix()


def test_from_matrix_gives_w_at_least_zero():
    q = Quaternion.from_matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    assert isclose(q, Z90, 1e-15)
    assert all(type(c) is float for c in q)
    minus = -Quaternion.from_axis_angle((1, 1, 1), 2.5)
    assert isclose(Quaternion.from_matrix(minus.to_matrix()), -minus, 1e-15)


@pytest.mark.parametrize(
    "axis", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, -2, 3), (-3, 1, 0.5)]
)
@pytest.mark.parametrize("angle", [0.0, 1e-9, 1.0, math.pi - 1e-9, math.pi])
def test_from_matrix_round_trip_including_180_degrees(axis, angle):
    q = Quaternion.from_axis_angle(axis, angle)
    back = Quaternion.from_matrix(q.to_matrix())
    assert same_rotation(back, q, 1e-12)
    assert math.isclose(back.norm(), 1.0, rel_tol=1e-15)


def test_from_matrix_identity():
    assert Quaternion.from_matrix(np.eye(3)) == Quaternion(1.0, 0.0, 0.0, 0.0)


@pytest.mark.parametrize(
    "matrix, message",
    [
        (np.eye(3) * 2, r"not a rotation matrix: .*M.T @ M differs from I by up to 3"),
        (np.diag([1.0, 1.0, -1.0]), r"not a rotation matrix: .*det M = -1"),
        (np.eye(2), r"shape \(3, 3\), got shape \(2, 2\)"),
        (np.eye(4)[:3], r"shape \(3, 3\), got shape \(3, 4\)"),
        (np.full((3, 3), np.nan), "finite 3x3 numbers, got NaN"),
        (np.eye(3) + 10 * MATRIX_TOLERANCE, "not a rotation matrix"),
    ],
)
def test_from_matrix_refuses_a_matrix_that_is_not_a_rotation(matrix, message):
    with pytest.raises(ValueError, match=message):
        Quaternion.from_matrix(matrix)


def test_from_matrix_refuses_non_numbers():
    with pytest.raises(TypeError, match="rotation matrix must be 3x3 numbers"):
        Quaternion.from_matrix([["a"] * 3] * 3)


def test_from_matrix_accepts_round_off_within_the_tolerance():
    M = Z90.to_matrix() + MATRIX_TOLERANCE / 10
    q = Quaternion.from_matrix(M)
    assert same_rotation(q, Z90, MATRIX_TOLERANCE) and q.norm() == pytest.approx(1, abs=1e-15)


# ----- slerp ----------------------------------------------------------------------------------


def test_slerp_ends_and_middle():
    q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
    assert isclose(slerp(q0, Z90, 0), q0)
    assert isclose(slerp(q0, Z90, 1), Z90, 1e-15)
    middle = slerp(q0, Z90, 0.5)
    assert isclose(middle, Quaternion.from_axis_angle((0, 0, 1), math.pi / 4), 1e-15)


def test_slerp_turns_at_constant_speed():
    q0 = Quaternion.from_axis_angle((1, 0, 0), 0.3)
    q1 = Quaternion.from_axis_angle((0, 1, 1), 2.0)
    steps = [slerp(q0, q1, t) for t in np.linspace(0, 1, 11)]
    gaps = [(b * a.conjugate()).to_axis_angle()[1] for a, b in zip(steps, steps[1:])]
    np.testing.assert_allclose(gaps, gaps[0], rtol=1e-9)


def test_slerp_takes_the_shortest_path():
    q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
    far = -Quaternion.from_axis_angle((0, 0, 1), 0.5)  # the same rotation as +0.5 about z
    middle = slerp(q0, far, 0.5)
    axis, angle = middle.to_axis_angle()
    assert math.isclose(angle, 0.25)
    np.testing.assert_allclose(axis, [0, 0, 1], atol=1e-15)


def test_slerp_between_very_close_orientations_is_accurate():
    q0 = Quaternion.from_axis_angle((0, 0, 1), 0.0)
    q1 = Quaternion.from_axis_angle((0, 0, 1), 0.06)
    axis, angle = slerp(q0, q1, 0.25).to_axis_angle()
    assert math.isclose(angle, 0.015, rel_tol=1e-12)
    assert isclose(slerp(Z90, Z90, 0.3), Z90, 1e-15)


def test_slerp_accepts_quaternions_just_inside_the_unit_tolerance():
    # Each end passes the unit check; the product of the two may not, but slerp is fine.
    scale = 1 + 0.9 * UNIT_TOLERANCE
    q0 = Quaternion(scale, 0, 0, 0)
    q1 = Quaternion.from_axis_angle((1, 0, 0), 1.0) * scale
    axis, angle = slerp(q0, q1, 0.5).to_axis_angle()
    assert math.isclose(angle, 0.5, rel_tol=1e-9)


def test_slerp_refuses_non_unit_and_non_quaternion_ends():
    with pytest.raises(ValueError, match=r"slerp \(q1\) needs a unit quaternion"):
        slerp(Z90, Quaternion(1, 1, 0, 0), 0.5)
    with pytest.raises(TypeError, match="slerp needs Quaternions, but q0 is tuple"):
        slerp((1, 0, 0, 0), Z90, 0.5)
    with pytest.raises(TypeError, match="t must be a number"):
        slerp(Z90, Z90, "half")
