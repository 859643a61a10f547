"""Tests of notebooks 03-05's package parts: composing and counting, the eigenvector
route to an axis, the rotation and composition views, and the extra exercises."""

from __future__ import annotations

import math

import ipywidgets as widgets
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402
from stable_ids import answer_id  # noqa: E402

from quatlesson import Quaternion, i, j, k  # noqa: E402
from quatlesson.composition import (  # noqa: E402
    axis_from_matrix,
    count_multiplications,
    hamilton_products,
    multiplication_count,
    rotate_with_products,
)
from quatlesson.exercises import all_exercises, check  # noqa: E402
from quatlesson.exercises.composing import QUARTER_X, QUARTER_Y, QUARTER_Z  # noqa: E402
from quatlesson.exercises.reading import QUIZ, quiz_ids  # noqa: E402
from quatlesson.exercises.rotating import CYCLIC  # noqa: E402
from quatlesson.plotting import letter_f_solid  # noqa: E402
from quatlesson.widgets.composition import (  # noqa: E402
    axis_and_angle_text,
    composition_frame,
    composition_widget,
    plot_both_orders,
)
from quatlesson.widgets.rotation import (  # noqa: E402
    axis_from_angles,
    format_point,
    large_f_solid,
    read_rotation,
    reading_frame,
    reading_widget,
    rotation_frame,
    rotation_widget,
)

RNG_SEED = 0


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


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
    for row, p, q in zip(got, qs[:10], qs[10:], strict=True):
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


@pytest.mark.parametrize(
    "bad, error", [(-1, ValueError), (1.5, ValueError), ("3", TypeError), (None, TypeError)]
)
def test_multiplication_count_refuses_non_counts(bad, error):
    with pytest.raises(error, match="whole number"):
        multiplication_count(bad)
    with pytest.raises(error, match="whole number"):
        multiplication_count(3, bad)
    with pytest.raises(TypeError, match="whole number"):
        multiplication_count(True)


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


# ----- the extra exercises of notebooks 03-05 ---------------------------------------------

S = 1 / math.sqrt(3)
OWN_EXERCISES = [
    "half-turn-x",
    "other-quaternion",
    "rotate-diagonal",
    "composed-axis-angle",
    "undo-composition",
    *quiz_ids(),
]
ODD_ANSWERS = [
    None,
    "",
    "not an answer",
    float("nan"),
    math.inf,
    1j,
    True,
    [],
    [[1, 2], [3, 4]],
    (1, 2),
    np.zeros((2, 2)),
    {"a": 1},
    object(),
]


def test_own_exercises_are_registered_with_their_descriptions():
    registered = {e.id: e for e in all_exercises()}
    for exercise_id in OWN_EXERCISES:
        found = registered[exercise_id]
        assert found.task and found.accepts and found.mistakes


@pytest.mark.parametrize("exercise_id", OWN_EXERCISES)
@pytest.mark.parametrize("answer", ODD_ANSWERS, ids=answer_id)
def test_odd_answers_get_a_not_yet_that_says_what_is_expected(exercise_id, answer):
    feedback = check(exercise_id, answer)
    assert not feedback.correct
    assert "could not read" not in feedback.message  # the judge handled it itself
    assert "Expected" in feedback.message or "This looks like" in feedback.message


def verdict(exercise_id, answer):
    feedback = check(exercise_id, answer)
    return feedback.correct, feedback.message


@pytest.mark.parametrize("answer", [i, -i, (0, 1, 0, 0), "i", "-i", Quaternion(0.0, 1.0, 0, 0)])
def test_half_turn_x_accepts_i_and_minus_i(answer):
    assert check("half-turn-x", answer).correct


@pytest.mark.parametrize(
    "answer, named",
    [
        (-1, "full angle"),
        (Quaternion(math.cos(90), math.sin(90), 0, 0), "degrees given to cos and sin"),
        (j, "about y"),
        (-k, "about z"),
    ],
)
def test_half_turn_x_names_the_mistakes(answer, named):
    correct, message = verdict("half-turn-x", answer)
    assert not correct and named in message


def test_half_turn_x_says_the_norm_of_a_non_unit_answer():
    correct, message = verdict("half-turn-x", 2 * i)
    assert not correct and "|q| = 2:" in message and "not of norm 1" in message


def test_other_quaternion_accepts_only_minus_q():
    assert check("other-quaternion", -CYCLIC).correct
    assert check("other-quaternion", (-0.5, -0.5, -0.5, -0.5)).correct
    assert "q itself" in verdict("other-quaternion", CYCLIC)[1]
    assert "conjugate" in verdict("other-quaternion", CYCLIC.conjugate())[1]
    assert "multiple of q" in verdict("other-quaternion", 2 * CYCLIC)[1]
    assert not check("other-quaternion", i).correct


def test_rotate_diagonal_answer_is_the_cyclic_permutation():
    assert check("rotate-diagonal", (3, 1, 2)).correct
    feedback = check("rotate-diagonal", 3 * i + j + 2 * k)
    assert feedback.correct and "pure quaternion" in feedback.message


def test_rotate_diagonal_names_the_mistakes():
    q_unit = Quaternion.from_axis_angle((1, 1, 1), 120, degrees=True)
    p = Quaternion.from_point((1, 2, 3))
    inverse = (q_unit.conjugate() * p * q_unit).vector
    assert "other way" in verdict("rotate-diagonal", inverse)[1]
    full = Quaternion.from_axis_angle((1, 1, 1), 240, degrees=True).rotate((1, 2, 3))
    assert "other way" in verdict("rotate-diagonal", full)[1]
    half = math.radians(60)
    q_raw = Quaternion(math.cos(half), math.sin(half), math.sin(half), math.sin(half))
    assert "not normalised" in verdict("rotate-diagonal", (q_raw * p * q_raw.conjugate()).vector)[1]
    q_deg = Quaternion(math.cos(60), *(math.sin(60) * S for _ in range(3)))
    assert "degrees" in verdict("rotate-diagonal", (q_deg * p * q_deg.conjugate()).vector)[1]
    assert "not rotated" in verdict("rotate-diagonal", (1, 2, 3))[1]
    assert "keeps lengths" in verdict("rotate-diagonal", (6, 2, 4))[1]
    assert "wrong direction" in verdict("rotate-diagonal", (3, 2, 1))[1]
    assert "scalar part" in verdict("rotate-diagonal", Quaternion(1, 3, 1, 2))[1]


@pytest.mark.parametrize(
    "answer",
    [
        ((S, -S, S), 120),
        ((-S, S, -S), 240),
        ((S, -S, S), "2*pi/3"),
        ((S, -S, S), 2.0944),
        ((-S, S, -S), -120),
        {"axis": (S, -S, S), "angle": 120},
    ],
)
def test_composed_axis_angle_accepts_every_way_of_saying_it(answer):
    assert check("composed-axis-angle", answer).correct


def test_composed_axis_angle_agrees_with_the_quaternion():
    axis, angle = (QUARTER_X * QUARTER_Z).to_axis_angle(degrees=True)
    assert check("composed-axis-angle", (tuple(axis), angle)).correct
    assert np.allclose(axis, (S, -S, S)) and math.isclose(angle, 120)


@pytest.mark.parametrize(
    "answer, named",
    [
        (((S, S, S), 120), "order reversed"),
        (((S, -S, S), 60), "factor 2 forgotten"),
        (((1, -1, 1), 120), "not normalised"),
        (((1, 0, 0, 1), 120), "4 numbers"),
    ],
)
def test_composed_axis_angle_names_the_mistakes(answer, named):
    correct, message = verdict("composed-axis-angle", answer)
    assert not correct and named in message


def test_undo_composition():
    undo = QUARTER_X.conjugate() * QUARTER_Y.conjugate()
    assert check("undo-composition", undo).correct
    assert check("undo-composition", -undo).correct
    # it really undoes: first q1, then q2, then the answer gives every point back
    p = np.array([0.3, -1.2, 2.0])
    assert np.allclose(undo.rotate(QUARTER_Y.rotate(QUARTER_X.rotate(p))), p)
    wrong = QUARTER_Y.conjugate() * QUARTER_X.conjugate()
    assert "q2* q1*" in verdict("undo-composition", wrong)[1]
    assert "itself" in verdict("undo-composition", QUARTER_Y * QUARTER_X)[1]
    assert "q1 q2" in verdict("undo-composition", QUARTER_X * QUARTER_Y)[1]


@pytest.mark.parametrize(
    "exercise_id, answers",
    [
        ("read-half-turn", [((0, 0, 1), 180), ((0, 0, -1), 180), ((0, 0, 1), "pi")]),
        ("read-minus-q", [((1, 0, 0), 90), ((-1, 0, 0), 270), ((1, 0, 0), "90°")]),
        ("read-third-turn", [((S, S, S), 120), ((-S, -S, -S), 240)]),
        ("read-not-unit", [((0, 0, 1), 90), ((0, 0, 1), math.pi / 2)]),
        ("read-identity", [(None, 0), ((0, 0, 0), 0), ((1, 0, 0), 0), ((0, 1, 0), 360)]),
    ],
)
def test_reading_quiz_accepts_equivalent_answers(exercise_id, answers):
    for answer in answers:
        assert check(exercise_id, answer).correct, answer


def test_reading_quiz_answers_match_to_axis_angle():
    for exercise_id, (q, _) in QUIZ.items():
        axis, angle = q.to_axis_angle(degrees=True)
        assert check(exercise_id, (tuple(axis), angle)).correct, exercise_id


@pytest.mark.parametrize(
    "exercise_id, answer, named",
    [
        ("read-half-turn", ((0, 0, 1), 90), "factor 2 forgotten"),
        ("read-third-turn", ((S, S, S), 60), "factor 2 forgotten"),
        ("read-third-turn", ((1, 1, 1), 120), "not normalised"),
        ("read-third-turn", ((-S, -S, -S), 120), "other way"),
        ("read-minus-q", ((-1, 0, 0), 90), "other way"),
        ("read-not-unit", ((0, 0, 1), 0), "not normalised"),
        ("read-identity", ((0, 0, 1), 90), "a turn by something"),
    ],
)
def test_reading_quiz_names_the_mistakes(exercise_id, answer, named):
    correct, message = verdict(exercise_id, answer)
    assert not correct and named in message


# ----- the axis-angle view (notebook 03) --------------------------------------------------


def test_axis_from_angles_points_along_x_y_z():
    assert np.allclose(axis_from_angles(0, 0), (1, 0, 0))
    assert np.allclose(axis_from_angles(90, 0), (0, 1, 0))
    assert np.allclose(axis_from_angles(123, 90), (0, 0, 1))
    assert np.allclose(axis_from_angles(45, 0), (math.sqrt(0.5), math.sqrt(0.5), 0))
    assert math.isclose(np.linalg.norm(axis_from_angles(37, -61)), 1.0)


@pytest.mark.parametrize("bad", ["90", None, True, math.nan])
def test_axis_from_angles_refuses_non_numbers(bad):
    with pytest.raises((TypeError, ValueError), match="azimuth"):
        axis_from_angles(bad, 0)


def test_rotation_frame_draws_the_seed_point_turned_about_y():
    view = rotation_frame(90, 0, 90)
    assert np.allclose(view.point_arrow.end, (1, 0, 2))
    assert np.allclose(view.rotated_arrow.end, (2, 0, -1))
    assert np.allclose(view.scene.axis_arrow.axis, (0, 1, 0))
    assert math.isclose(view.scene.axis_arrow.angle_degrees, 90)
    drawn = view.scene.rotated_vertices
    assert np.allclose(drawn, view.q.rotate(large_f_solid().vertices))
    assert view.ax.get_title() == "θ = 90° about a = (0.00, 1.00, 0.00)"
    xs, ys, zs = view.path_line.get_data_3d()
    assert np.allclose((xs[0], ys[0], zs[0]), (1, 0, 2))
    assert np.allclose((xs[-1], ys[-1], zs[-1]), (2, 0, -1))


def test_the_drawn_path_is_an_arc_about_the_axis():
    view = rotation_frame(30, 40, 250)
    path = view.path
    along = path @ view.axis  # every point of the arc is as far along the axis
    assert np.allclose(along, along[0])
    across = np.linalg.norm(path - np.outer(along, view.axis), axis=1)
    assert np.allclose(across, across[0])  # and as far from it: a circle


def test_rotation_frame_updates_in_place():
    view = rotation_frame(0, 0, 0)
    figure, collections = view.figure, len(view.ax.collections)
    view.update(azimuth=0, elevation=90, angle=90)
    assert view.figure is figure and len(view.ax.collections) == collections
    assert np.allclose(view.rotated_arrow.end, (0, 1, 2))  # 90° about z
    assert np.allclose(view.axis, (0, 0, 1))


def test_rotation_frame_readout_states_what_is_drawn():
    text = rotation_frame(90, 0, 90).readout()
    assert "axis a = (0.000, 1.000, 0.000)" in text
    assert "p' = q p q* = (2.000, 0.000, -1.000)" in text
    assert "|p| = 2.236   |p'| = 2.236" in text
    assert "= 0.707107 + 0.707107j" in text


def test_rotation_frame_refuses_a_non_number_angle():
    view = rotation_frame(0, 0, 0)
    with pytest.raises(TypeError, match="angle"):
        view.update(0, 0, "90")


def test_rotation_widget_follows_its_sliders():
    box = rotation_widget()
    controls = box.children[0].children
    assert [c.description for c in controls] == [
        "axis azimuth (°)",
        "axis elevation (°)",
        "angle θ (°)",
    ]
    picture, readout = box.children[1], box.children[2]
    first = picture.value
    controls[1].value = 90  # elevation 90: the z axis
    assert np.allclose(box.view.axis, (0, 0, 1))
    assert np.allclose(box.view.rotated_point, (0, 1, 2))
    assert picture.value != first and "(0.000, 1.000, 2.000)" in readout.value


def test_format_point_never_writes_minus_zero():
    assert format_point((-1e-17, 2, -3.14159), 2) == "(0.00, 2.00, -3.14)"


# ----- the composition views (notebook 04) ------------------------------------------------


def test_composition_frame_draws_q1_then_both():
    view = composition_frame("x", 90, "y", 90)
    f = letter_f_solid().vertices
    assert np.allclose(view.first.rotated_vertices, QUARTER_X.rotate(f))
    assert np.allclose(view.both.rotated_vertices, QUARTER_Y.rotate(QUARTER_X.rotate(f)))
    assert same_q(view.q, QUARTER_Y * QUARTER_X)
    assert np.allclose(view.both.axis_arrow.axis, np.array([1, 1, -1]) / math.sqrt(3))
    assert math.isclose(view.both.axis_arrow.angle_degrees, 120)
    assert view.first.ax.get_title() == "first q1: 90° about x"
    assert "120.0° about (0.577, 0.577, -0.577)" in view.both.ax.get_title()


def same_q(p, q):
    return np.allclose(p.to_array(), q.to_array())


def test_composition_readout_has_both_orders_and_the_test_point():
    text = composition_frame("x", 90, "y", 90).readout()
    assert "q2 q1 = 0.5 + 0.5i + 0.5j - 0.5k, 120.0° about (0.577, 0.577, -0.577)" in text
    assert "q1 q2 = 0.5 + 0.5i + 0.5j + 0.5k, 120.0° about (0.577, 0.577, 0.577)" in text
    assert "→ (0.000, -2.000, -1.000)" in text and "→ (2.000, 1.000, 0.000)" in text


def test_composition_frame_updates_in_place_and_accepts_directions():
    view = composition_frame("z", 0, "z", 0)
    figure = view.figure
    view.update((0, 0, 1), 90, "z", 90)
    assert view.figure is figure
    assert same_q(view.q, Quaternion.from_axis_angle((0, 0, 1), 180, degrees=True))
    assert axis_and_angle_text(view.q) == "180.0° about (0.000, 0.000, 1.000)"
    with pytest.raises(ValueError, match="unknown axis"):
        view.update("w", 90, "z", 90)


def test_composition_widget_follows_its_menus_and_sliders():
    box = composition_widget()
    rows = box.children[0].children
    (menu1, _), (menu2, slider2) = (row.children for row in rows)
    assert isinstance(menu1, widgets.Dropdown) and menu1.value == "x"
    menu2.value = "x"
    assert same_q(box.view.q, Quaternion.from_axis_angle((1, 0, 0), 180, degrees=True))
    slider2.value = -90
    assert axis_and_angle_text(box.view.q) == "no turn (0°)"
    assert "no turn (0°)" in box.children[2].value


def test_plot_both_orders_draws_both_products():
    orders = plot_both_orders(QUARTER_X, QUARTER_Y, "x", "y")
    f = letter_f_solid().vertices
    assert np.allclose(orders.left.rotated_vertices, QUARTER_Y.rotate(QUARTER_X.rotate(f)))
    assert np.allclose(orders.right.rotated_vertices, QUARTER_X.rotate(QUARTER_Y.rotate(f)))
    assert not np.allclose(orders.left.rotated_vertices, orders.right.rotated_vertices)
    assert orders.right.ax.get_title() == ("first y, then x:\n120.0° about (0.577, 0.577, 0.577)")
    assert len(orders.figure.axes) == 2


# ----- the reading view (notebook 05) -----------------------------------------------------


def test_read_rotation_uses_atan2_and_ignores_the_norm():
    axis, angle = read_rotation(Quaternion(0.707, 0, 0.707, 0))
    assert np.allclose(axis, (0, 1, 0)) and math.isclose(angle, 90)
    axis, angle = read_rotation(Quaternion(3, 0, 0, 3))
    assert np.allclose(axis, (0, 0, 1)) and math.isclose(angle, 90)
    axis, angle = read_rotation(Quaternion(0, 1, 0, 0))
    assert np.allclose(axis, (1, 0, 0)) and math.isclose(angle, 180)
    assert read_rotation(Quaternion(-2, 0, 0, 0)) == (None, 360.0)
    with pytest.raises(ValueError, match="zero quaternion"):
        read_rotation(Quaternion(0, 0, 0, 0))
    with pytest.raises(TypeError):
        read_rotation((1, 0, 0, 0))


def test_read_rotation_agrees_with_from_axis_angle():
    for q in random_unit_quaternions(30):
        axis, angle = read_rotation(q)
        assert same_q(Quaternion.from_axis_angle(axis, angle, degrees=True), q)


def test_reading_frame_draws_the_normalised_rotation():
    view = reading_frame(0.707, 0, 0.707, 0)
    unit = Quaternion(0.707, 0, 0.707, 0).normalized()
    assert np.allclose(view.scene.rotated_vertices, unit.rotate(letter_f_solid().vertices))
    assert np.allclose(view.scene.axis_arrow.axis, (0, 1, 0))
    assert view.ax.get_title() == "90° about (0.00, 1.00, 0.00)"
    assert "|q| = 0.999849" in view.readout()


def test_reading_frame_readout_for_minus_q_and_the_identity():
    text = reading_frame(-0.707, 0, -0.707, 0).readout()
    assert "= 270.000°" in text and "axis = v/|v| = (0.000, -1.000, 0.000)" in text
    assert "the same rotation as 90.000° about (0.000, 1.000, 0.000)" in text
    identity = reading_frame(1, 0, 0, 0)
    assert identity.axis is None and "no axis" in identity.readout()
    assert not identity.scene.axis_arrow.arrow.lines.get_visible()


def test_reading_widget_follows_its_sliders_and_refuses_zero():
    box = reading_widget()
    w, _, y, z = box.children[0].children
    y.value = 0.0
    assert box.view.axis is None and box.view.angle_degrees == 0
    w.value = 0.0  # all four zero: refused, the message shown in red
    assert "zero quaternion" in box.children[2].value
    z.value = 1.0
    assert np.allclose(box.view.axis, (0, 0, 1)) and math.isclose(box.view.angle_degrees, 180)


@pytest.mark.parametrize("method", ["products", "fast", "matrix"])
@pytest.mark.parametrize("compose_first", [False, True])
def test_each_way_of_rotating_is_counted_as_its_formula_says(method, compose_first):
    rotations = [Quaternion.from_axis_angle(axis, 0.7) for axis in ((1, 0, 0), (0, 1, 1))]
    points = np.random.default_rng(3).normal(size=(7, 3))
    counted = count_multiplications(rotations, points, compose_first, method=method)
    assert counted == multiplication_count(7, 2, compose_first, method=method)


def test_the_honest_costs_of_one_point():
    """The sandwich as written is 32; the form real code uses, 18; a matrix, 9."""
    assert [multiplication_count(1, 1, method=m) for m in ("products", "fast")] == [32, 18]
    assert multiplication_count(1000, 1, method="matrix") == 9 + 1000 * 9
    with pytest.raises(ValueError, match="method must be one of"):
        multiplication_count(1, 1, method="magic")


def test_the_fast_form_and_the_matrix_rotate_as_q_p_q_star():
    from quatlesson.composition import matrix_of, rotate_fast

    rng = np.random.default_rng(4)
    for _ in range(50):
        q = Quaternion(*rng.normal(size=4)).normalized()
        point = rng.normal(size=3)
        assert np.allclose(rotate_fast(q, point), q.rotate(point))
        assert np.allclose(np.array(matrix_of(q)) @ point, q.rotate(point))
