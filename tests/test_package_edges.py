"""The package's edges (issue 23): each class of bad input is met the same way everywhere.

One test per class of fault, each run over every public function it concerns:

* NaN and infinity are refused with a ValueError that names the argument;
* a number given as text (``'0.5'``) is refused with a TypeError that says to drop the quotes;
* ``q ** t`` for an infinite or NaN ``t`` says so, instead of "math domain error";
* integer powers of a unit quaternion stay on the unit sphere (``q ** 2**40`` still rotates);
* ``from_matrix`` reads a rotation matrix printed to 4 decimals, and a matrix it refuses
  gets a message that shows the call to ``snap_to_rotation``.
"""

import math

import numpy as np
import pytest

from quatlesson import Quaternion, isclose, same_rotation, slerp
from quatlesson.alternatives import (
    euler_path,
    from_euler,
    matrix_power,
    repeat_rotation,
    rotation_error,
    snap_to_rotation,
)
from quatlesson.angular_speed import axis_swing
from quatlesson.animation import (
    angle_frames,
    keyframe_frames,
    orientation_path,
    power_frames,
    repeat_step,
    slerp_frames,
)
from quatlesson.composition import (
    axis_from_matrix,
    hamilton_products,
    multiplication_count,
    rotate_fast,
    rotate_with_products,
)
from quatlesson.facing import facing_angle, line_of_sight
from quatlesson.interpolation import interpolation_frames, nlerp, slerp_closed_form, squad_frames
from quatlesson.point_error import largest_distance, point_errors
from quatlesson.practice import euler_step, exact_step, rotation_between, simulate_gyroscope
from quatlesson.sphere import from_stereographic, stereographic_path

Z90 = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
ONE = Quaternion(1.0, 0.0, 0.0, 0.0)
KEYS = [ONE, Z90]


def calls_with(bad):
    """Every public call that takes numbers, with ``bad`` put in for one of them, and the
    name of the argument the message must name."""
    return {
        "Quaternion": (lambda: Quaternion(bad, 0, 0, 0), "w"),
        "Quaternion z": (lambda: Quaternion(1, 0, 0, bad), "z"),
        "q + number": (lambda: Z90 + bad, "number added"),
        "q * number": (lambda: Z90 * bad, "number multiplying"),
        "q / number": (lambda: Z90 / bad, "divisor"),
        "from_point": (lambda: Quaternion.from_point((1, bad, 2)), "point"),
        "from_xyzw": (lambda: Quaternion.from_xyzw((0, 0, bad, 1)), "from_xyzw"),
        "from_axis_angle axis": (lambda: Quaternion.from_axis_angle((bad, 0, 1), 1.0), "axis"),
        "from_axis_angle angle": (lambda: Quaternion.from_axis_angle((0, 0, 1), bad), "angle"),
        "rotate": (lambda: Z90.rotate((1, bad, 0)), "points"),
        "from_matrix": (lambda: Quaternion.from_matrix(np.diag([1, 1, bad])), "matrix"),
        "isclose": (lambda: isclose(Z90, Z90, bad), "tol"),
        "slerp": (lambda: slerp(ONE, Z90, bad), "t"),
        "nlerp": (lambda: nlerp(ONE, Z90, bad), "t"),
        "slerp_closed_form": (lambda: slerp_closed_form(ONE, Z90, bad), "t"),
        "interpolation_frames": (lambda: interpolation_frames("slerp", ONE, Z90, [0, bad]), "ts"),
        "from_stereographic": (lambda: from_stereographic((0, bad, 0)), "point"),
        "stereographic_path": (lambda: stereographic_path(KEYS, limit=bad), "limit"),
        "angle_frames": (lambda: angle_frames((0, 0, 1), [0, bad]), "angles"),
        "power_frames": (lambda: power_frames(Z90, [0, bad]), "ts"),
        "slerp_frames": (lambda: slerp_frames(ONE, Z90, [0, bad]), "ts"),
        "orientation_path": (
            lambda: orientation_path("slerp", (0, bad, 0), (1, 2, 3), [0]),
            "pitch",
        ),
        "axis_swing": (lambda: axis_swing(KEYS, (0, bad, 1)), "axis"),
        "hamilton_products": (lambda: hamilton_products([1, bad, 0, 0], [1, 0, 0, 0]), "left"),
        "rotate_with_products": (lambda: rotate_with_products(Z90, (bad, 0, 0)), "points"),
        "rotate_fast": (lambda: rotate_fast(Z90, (bad, 0, 0)), "point"),
        "axis_from_matrix": (lambda: axis_from_matrix(np.diag([1, bad, 1])), "matrix"),
        "line_of_sight": (lambda: line_of_sight(bad, 0), "elevation"),
        "facing_angle": (lambda: facing_angle(Z90, azimuth=bad), "azimuth"),
        "from_euler": (lambda: from_euler(0, bad, 0), "pitch"),
        "euler_path start": (lambda: euler_path((0, 0, bad), (1, 2, 3), [0, 1]), "start"),
        "euler_path ts": (lambda: euler_path((0, 0, 0), (1, 2, 3), [0, bad]), "ts"),
        "rotation_error": (lambda: rotation_error(np.diag([1, 1, bad])), "matrix"),
        "matrix_power": (lambda: matrix_power(Z90.to_matrix(), bad), "t"),
        "largest_distance": (lambda: largest_distance([[0, 0, bad]], [[0, 0, 0]]), "points"),
        "point_errors": (lambda: point_errors(Z90, 3, [[0, 0, bad]]), "points"),
        "rotation_between": (lambda: rotation_between((1, bad, 0), (0, 1, 0)), "u"),
        "euler_step": (lambda: euler_step(ONE, (0, 0, 1), bad), "dt"),
        "exact_step": (lambda: exact_step(ONE, (0, 0, 1), bad), "dt"),
        "simulate_gyroscope rates": (lambda: simulate_gyroscope(ONE, [(0, 0, bad)], 0.1), "rates"),
        "simulate_gyroscope dt": (lambda: simulate_gyroscope(ONE, [(0, 0, 1)], bad), "dt"),
    }


NOT_FINITE_CALLS = sorted(calls_with(math.nan))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, np.float64("nan")])
@pytest.mark.parametrize("call", NOT_FINITE_CALLS)
def test_nan_and_infinity_are_refused_naming_the_argument(call, bad):
    if call == "stereographic_path" and bad == math.inf:
        pytest.skip("limit=inf means no limit, on purpose")
    action, argument = calls_with(bad)[call]
    with pytest.raises(ValueError, match="finite") as raised:
        action()
    assert argument in str(raised.value)


def test_a_nan_quaternion_is_no_longer_read_as_the_identity():
    # Today's failure: Quaternion(nan, 0, 0, 0).to_axis_angle() gave the x axis, angle 0.
    with pytest.raises(ValueError, match="w must be a finite number, got nan"):
        Quaternion(math.nan, 0, 0, 0).to_axis_angle()


def text_calls(text):
    """Every call taking a parameter t, an angle, a count or a time step, given as text."""
    return {
        "slerp": lambda: slerp(ONE, Z90, text),
        "nlerp": lambda: nlerp(ONE, Z90, text),
        "slerp_closed_form": lambda: slerp_closed_form(ONE, Z90, text),
        "q ** t": lambda: Z90**text,
        "from_axis_angle": lambda: Quaternion.from_axis_angle((0, 0, 1), text),
        "from_euler": lambda: from_euler(text, 0, 0),
        "matrix_power": lambda: matrix_power(Z90.to_matrix(), text),
        "interpolation_frames": lambda: interpolation_frames("nlerp", ONE, Z90, [text]),
        "power_frames": lambda: power_frames(Z90, [text]),
        "slerp_frames": lambda: slerp_frames(ONE, Z90, [text]),
        "angle_frames": lambda: angle_frames((0, 0, 1), [text]),
        "euler_path": lambda: euler_path((0, 0, 0), (1, 2, 3), [text]),
        "squad_frames": lambda: squad_frames(KEYS, text),
        "keyframe_frames": lambda: keyframe_frames(KEYS, text),
        "repeat_step": lambda: repeat_step(Z90, text),
        "repeat_rotation": lambda: repeat_rotation(Z90, text),
        "multiplication_count": lambda: multiplication_count(text),
        "line_of_sight": lambda: line_of_sight(text),
        "euler_step": lambda: euler_step(ONE, (0, 0, 1), text),
        "exact_step": lambda: exact_step(ONE, (0, 0, 1), text),
        "simulate_gyroscope": lambda: simulate_gyroscope(ONE, [(0, 0, 1)], text),
        "from_point": lambda: Quaternion.from_point((text, 0, 0)),
        "rotate": lambda: Z90.rotate((text, 0, 0)),
        "from_matrix": lambda: Quaternion.from_matrix([[text, 0, 0], [0, 1, 0], [0, 0, 1]]),
    }


@pytest.mark.parametrize("call", sorted(text_calls("1")))
def test_a_number_given_as_text_is_a_type_error_saying_to_drop_the_quotes(call):
    with pytest.raises(TypeError, match="without quotes"):
        text_calls("1")[call]()


def test_the_message_for_t_as_text_shows_the_number_to_write():
    with pytest.raises(TypeError) as raised:
        nlerp(ONE, Z90, "0.5")  # today: accepted, as 0.5
    expected = "t must be a number, usually between 0 and 1, got the text '0.5'"
    assert str(raised.value) == expected + ": write 0.5 without quotes"


@pytest.mark.parametrize("exponent", [math.inf, -math.inf, math.nan])
def test_an_infinite_or_nan_exponent_says_what_is_wrong(exponent):
    with pytest.raises(ValueError, match="q \\*\\* t needs a finite exponent t") as raised:
        Z90**exponent
    assert "domain" not in str(raised.value)


@pytest.mark.parametrize("n", [2**40, -(2**40), 2**60 + 1, 10**15])
def test_integer_powers_of_a_unit_quaternion_stay_on_the_unit_sphere(n):
    q = Quaternion.from_axis_angle((1, 2, 3), 0.3)
    power = q**n
    assert power.norm() == pytest.approx(1, abs=1e-15)
    assert power.rotate((1, 0, 0)).shape == (3,)  # today: refused, |q| drifted off 1
    axis, _ = power.to_axis_angle()
    assert np.allclose(abs(axis @ q.to_axis_angle()[0]), 1)  # the same axis


def test_small_integer_powers_agree_with_products_and_exact_ones_stay_exact():
    q = Quaternion.from_axis_angle((1, 2, 3), 0.3)
    assert isclose(q**5, q * q * q * q * q, 1e-15)
    assert isclose(q**-3, (q * q * q).inverse(), 1e-15)
    assert Quaternion(1, 2, 3, 4) ** 3 == Quaternion(1, 2, 3, 4) * Quaternion(1, 2, 3, 4) ** 2


def test_from_matrix_reads_a_rotation_matrix_printed_to_4_decimals():
    q = from_euler(100, 10, 20, degrees=True)
    printed = np.round(q.to_matrix(), 4)  # as notebook 07 prints a matrix
    found = Quaternion.from_matrix(printed)
    assert found.norm() == pytest.approx(1, abs=1e-15)
    assert same_rotation(found, q, 1e-4)
    assert np.allclose(axis_from_matrix(printed)[0], q.to_axis_angle()[0], atol=1e-3)


def test_a_matrix_too_far_from_a_rotation_is_refused_with_the_call_to_snap_to_rotation():
    drifted = Z90.to_matrix() @ np.diag([1.0, 1.0, 1.01])
    with pytest.raises(ValueError) as raised:
        Quaternion.from_matrix(drifted)
    message = str(raised.value)
    assert "from quatlesson.alternatives import snap_to_rotation" in message
    assert "Quaternion.from_matrix(snap_to_rotation(M))" in message
    assert same_rotation(Quaternion.from_matrix(snap_to_rotation(drifted)), Z90, 1e-12)
