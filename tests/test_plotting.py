"""Tests of quatlesson.plotting: what each figure shows, checked on its artists' data."""

import subprocess
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402

from quatlesson import Quaternion  # noqa: E402
from quatlesson.plotting import (  # noqa: E402
    AXIS_COLOURS,
    BACK_COLOUR,
    FRONT_COLOUR,
    arrow_end_2d,
    as_points_2d,
    as_points_3d,
    draw_arrow_2d,
    draw_coordinate_axes,
    draw_points_2d,
    draw_points_3d,
    draw_polygon_2d,
    draw_rotation_axis,
    draw_solid,
    draw_vector_3d,
    figure_png,
    letter_f_outline,
    letter_f_solid,
    plane_axes,
    plot_plane,
    plot_rotation,
    set_arrow_2d,
    set_points_3d,
    space_axes,
)


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def quarter_turn_about(axis):
    return Quaternion.from_axis_angle(axis, 90, degrees=True)


# ----- importing ------------------------------------------------------------------------


def test_importing_quatlesson_does_not_import_matplotlib():
    code = "import sys, quatlesson; print('matplotlib' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.strip() == "False", result.stderr


# ----- reading points -------------------------------------------------------------------


def test_complex_numbers_are_read_as_points_of_the_plane():
    assert as_points_2d([1 + 2j, -2 + 1j]).tolist() == [[1, 2], [-2, 1]]
    assert as_points_2d(1j).tolist() == [[0, 1]]


def test_pairs_are_read_as_points_of_the_plane():
    assert as_points_2d((1, 2)).tolist() == [[1, 2]]
    assert as_points_2d([[1, 2], [3, 4]]).shape == (2, 2)


@pytest.mark.parametrize("bad", [[1, 2, 3], [[1, 2, 3]], "ab"])
def test_points_of_the_wrong_shape_are_refused_clearly(bad):
    with pytest.raises((ValueError, TypeError), match="points must be"):
        as_points_2d(bad)


def test_3d_points_of_the_wrong_shape_are_refused_clearly():
    assert as_points_3d((1, 0, 2)).tolist() == [[1, 0, 2]]
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        as_points_3d((1, 2))


# ----- the plane ------------------------------------------------------------------------


def test_plane_axes_are_labelled_in_the_course_colours_with_equal_aspect():
    ax = plane_axes(limit=2, title="Points")
    assert ax.get_title() == "Points"
    assert ax.get_xlabel() == "x (real part)"
    assert ax.get_ylabel() == "y (imaginary part)"
    assert to_hex(ax.xaxis.label.get_color()) == AXIS_COLOURS["x"]
    assert to_hex(ax.yaxis.label.get_color()) == AXIS_COLOURS["y"]
    assert ax.get_aspect() == 1.0
    assert tuple(ax.get_xlim()) == (-2, 2) and tuple(ax.get_ylim()) == (-2, 2)


def test_points_arrows_and_polygons_are_where_they_were_asked_to_be():
    ax = plane_axes()
    dots = draw_points_2d(ax, [1 + 2j, -2 + 1j], labels=["a", "b"])
    arrow = draw_arrow_2d(ax, -2 + 1j)
    polygon = draw_polygon_2d(ax, [0, 1, 1j])
    assert dots.get_offsets().tolist() == [[1, 2], [-2, 1]]
    assert [t.get_text() for t in ax.texts] == ["a", "b"]
    assert arrow_end_2d(arrow).tolist() == [-2, 1]
    # The arrow's outline reaches its end point (its head includes it).
    corners = arrow.get_path().vertices
    assert np.min(np.linalg.norm(corners - [-2, 1], axis=1)) < 1e-9
    assert polygon.get_xy()[:3].tolist() == [[0, 0], [1, 0], [0, 1]]


def test_labels_must_match_the_points():
    with pytest.raises(ValueError, match="2 labels for 1 points"):
        draw_points_2d(plane_axes(), [1j], labels=["a", "b"])


def test_a_2d_arrow_moves_in_place():
    ax = plane_axes()
    arrow = draw_arrow_2d(ax, 1 + 2j)
    set_arrow_2d(arrow, -2 + 1j)
    assert arrow_end_2d(arrow).tolist() == [-2, 1]
    corners = arrow.get_path().vertices
    assert np.min(np.linalg.norm(corners - [-2, 1], axis=1)) < 1e-9
    assert len(ax.patches) == 1


def test_plot_plane_draws_everything_in_one_call():
    f = letter_f_outline()
    fig = plot_plane(
        points=[1 + 2j], labels=["1 + 2i"], arrows=[1 + 2j], polygons=[f, 1j * f], title="Turned"
    )
    ax = fig.axes[0]
    assert ax.get_title() == "Turned"
    assert len(ax.patches) == 3  # two polygons, one arrow
    assert ax.collections[0].get_offsets().tolist() == [[1, 2]]


def test_the_letter_f_has_no_symmetry():
    f = letter_f_outline()
    assert len(f) == 10 and np.all(abs(f) < 1)
    corners = {complex(round(z.real, 9), round(z.imag, 9)) for z in f}
    # Not the same after any turn of a quarter or half turn, or any mirror image.
    for change in (
        lambda z: 1j * z,
        lambda z: -z,
        lambda z: z.conjugate(),
        lambda z: -z.conjugate(),
    ):
        moved = {complex(round(w.real, 9), round(w.imag, 9)) for w in change(f)}
        assert moved != corners


def test_the_letter_f_is_drawn_anticlockwise():
    f = letter_f_outline()
    area = 0.5 * np.sum(f.real * np.roll(f.imag, -1) - np.roll(f.real, -1) * f.imag)
    assert area > 0


# ----- 3D -------------------------------------------------------------------------------


def test_space_axes_are_labelled_in_the_course_colours_with_equal_aspect():
    ax = space_axes(limit=2, title="Space")
    assert ax.get_title() == "Space"
    for name in "xyz":
        label = getattr(ax, f"{name}axis").label
        assert label.get_text() == name
        assert to_hex(label.get_color()) == AXIS_COLOURS[name]
        assert [float(v) for v in getattr(ax, f"get_{name}lim")()] == [-2, 2]
    assert np.allclose(ax.get_box_aspect(), ax.get_box_aspect()[0])


def test_coordinate_axes_are_red_green_blue_arrows_labelled_x_y_z():
    ax = space_axes()
    arrows = draw_coordinate_axes(ax, length=1.5)
    for arrow, name, direction in zip(arrows, "xyz", np.eye(3)):
        assert np.allclose(arrow.end, 1.5 * direction)
        assert arrow.text.get_text().strip() == name
        assert to_hex(arrow.lines.get_color()[0]) == AXIS_COLOURS[name]


def test_a_3d_arrow_has_its_shaft_from_origin_to_tip_and_moves_in_place():
    ax = space_axes()
    arrow = draw_vector_3d(ax, (1, 0, 2), origin=(1, 1, 1), label="p")
    shaft = arrow.segments[0]
    assert np.allclose(shaft, [[1, 1, 1], [2, 1, 3]])
    arrow.set_vector((0, 1, 0))
    assert np.allclose(arrow.segments[0], [[0, 0, 0], [0, 1, 0]])
    assert np.allclose(arrow.text.get_position_3d(), (0, 1, 0))


def test_3d_points_move_in_place():
    ax = space_axes()
    dots = draw_points_3d(ax, [(1, 0, 2)], labels=["p"])
    set_points_3d(dots, [(0, 1, 2), (1, 1, 1)])
    assert np.array(dots.get_data_3d()).T.tolist() == [[0, 1, 2], [1, 1, 1]]


def test_the_rotation_axis_follows_q_and_states_its_angle():
    ax = space_axes()
    axis_arrow = draw_rotation_axis(ax, quarter_turn_about((0, 1, 0)), length=1.2)
    assert np.allclose(axis_arrow.arrow.end, (0, 1.2, 0))
    assert axis_arrow.arrow.text.get_text() == " axis, 90°"
    q = Quaternion.from_axis_angle((1, 1, 1), 120, degrees=True)
    axis_arrow.set_rotation(q)
    assert np.allclose(axis_arrow.arrow.end, 1.2 * np.ones(3) / np.sqrt(3))
    assert axis_arrow.arrow.text.get_text() == " axis, 120°"
    # The dashed part continues the axis through the origin, to the other side.
    assert np.allclose(np.array(axis_arrow.line.get_data_3d())[:, 0], -axis_arrow.arrow.end)


def test_the_identity_has_no_axis_so_none_is_drawn():
    axis_arrow = draw_rotation_axis(space_axes(), Quaternion(1, 0, 0, 0))
    assert axis_arrow.axis is None
    assert not axis_arrow.arrow.lines.get_visible()
    assert not axis_arrow.line.get_visible()


def test_the_rotation_axis_wants_a_quaternion():
    with pytest.raises(TypeError, match="expected a Quaternion"):
        draw_rotation_axis(space_axes(), (0, 0, 1))


# ----- the solid F ----------------------------------------------------------------------


def polygon_area(points_2d):
    """The area inside a polygon (shoelace formula), positive when anticlockwise."""
    x, y = points_2d[:, 0], points_2d[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


def test_the_solid_f_front_and_back_pieces_cover_exactly_the_letter():
    f = letter_f_solid(thickness=0.3)
    outline = letter_f_outline()
    letter_area = polygon_area(np.column_stack([outline.real, outline.imag]))
    for side, y in ((slice(0, 3), -0.15), (slice(3, 6), 0.15)):
        pieces = [f.vertices[list(face)] for face in f.faces[side]]
        assert all(np.allclose(piece[:, 1], y) for piece in pieces)
        area = sum(abs(polygon_area(piece[:, [0, 2]])) for piece in pieces)
        assert area == pytest.approx(letter_area)


def test_the_solid_f_has_a_side_face_along_each_edge_of_the_letter():
    f = letter_f_solid(thickness=0.3)
    sides = [f.vertices[list(face)] for face in f.faces[6:]]
    assert len(sides) == len(letter_f_outline()) == 10
    for side in sides:
        assert sorted(np.round(side[:, 1], 9).tolist()) == [-0.15, -0.15, 0.15, 0.15]
    assert len(f.face_colours) == len(f.faces) == len(f.edge_colours) == 16


def test_the_solid_f_faces_you_from_minus_y_and_its_back_is_another_colour():
    f = letter_f_solid(thickness=0.3)
    assert f.face_colours[:6] == (FRONT_COLOUR,) * 3 + (BACK_COLOUR,) * 3
    assert FRONT_COLOUR != BACK_COLOUR
    # The F stands upright: its stem runs along z and its arms point to +x.
    assert np.ptp(f.vertices[:, 2]) > np.ptp(f.vertices[:, 0])


def test_rotating_the_solid_rotates_every_corner_and_leaves_the_original_alone():
    f = letter_f_solid()
    before = f.vertices.copy()
    q = Quaternion.from_axis_angle((1, 2, 3), 40, degrees=True)
    turned = f.rotated(q)
    for corner, new in zip(f.vertices, turned.vertices):
        p = q * Quaternion.from_point(corner) * q.conjugate()
        assert np.allclose(new, p.vector)
    assert np.array_equal(f.vertices, before)
    assert turned.faces == f.faces and turned.edge_colours == f.edge_colours


def test_a_non_unit_quaternion_is_refused_by_the_solid():
    with pytest.raises(ValueError, match="unit quaternion"):
        letter_f_solid().rotated(Quaternion(1, 1, 0, 0))


def test_a_drawn_solid_turns_in_place_and_is_projected_when_drawn():
    ax = space_axes()
    f = letter_f_solid()
    artist = draw_solid(ax, f)
    q = quarter_turn_about((0, 0, 1))
    artist.set_rotation(q)
    assert np.allclose(artist.vertices, q.rotate(f.vertices))
    ax.figure.canvas.draw()
    assert len(artist.collection.get_paths()) == 16
    assert len(ax.collections) == 1


# ----- the one-call scene ---------------------------------------------------------------


def test_plot_rotation_shows_the_turned_f_its_axis_and_a_title():
    q = quarter_turn_about((0, 0, 1))
    scene = plot_rotation(q)
    assert np.allclose(scene.rotated_vertices, q.rotate(letter_f_solid().vertices))
    assert np.allclose(scene.axis_arrow.axis, (0, 0, 1))
    assert scene.ax.get_title() == "90° about (0.00, 0.00, 1.00)"
    assert scene.original_artist is None


def test_updating_a_scene_moves_its_artists_without_adding_any():
    scene = plot_rotation(quarter_turn_about((0, 0, 1)), show_original=True)
    count = len(scene.ax.collections) + len(scene.ax.lines) + len(scene.ax.texts)
    q = Quaternion.from_axis_angle((1, 0, 0), 180, degrees=True)
    scene.update(q)
    assert len(scene.ax.collections) + len(scene.ax.lines) + len(scene.ax.texts) == count
    assert np.allclose(scene.rotated_vertices, q.rotate(scene.solid.vertices))
    assert np.allclose(scene.original_artist.vertices, scene.solid.vertices)
    assert scene.ax.get_title() == "180° about (1.00, 0.00, 0.00)"
    scene.update(Quaternion(1, 0, 0, 0))
    assert scene.ax.get_title() == "No rotation (q = 1)"
    assert np.allclose(scene.rotated_vertices, scene.solid.vertices)


def test_a_scene_can_have_a_fixed_title_and_no_axis():
    scene = plot_rotation(quarter_turn_about((0, 1, 0)), show_axis=False, title="First q1")
    scene.update(quarter_turn_about((1, 0, 0)))
    assert scene.ax.get_title() == "First q1"
    assert scene.axis_arrow is None


def test_a_scene_can_be_made_larger():
    scene = plot_rotation(quarter_turn_about((0, 0, 1)), limit=2)
    assert [float(v) for v in scene.ax.get_xlim()] == [-2, 2]
    assert np.allclose(scene.axis_arrow.arrow.end, (0, 0, 2))


def test_two_scenes_can_share_one_figure_side_by_side():
    fig = plt.figure(figsize=(8, 4))
    left = plot_rotation(
        quarter_turn_about((1, 0, 0)), ax=fig.add_subplot(1, 2, 1, projection="3d")
    )
    right = plot_rotation(
        quarter_turn_about((0, 1, 0)), ax=fig.add_subplot(1, 2, 2, projection="3d")
    )
    assert left.figure is right.figure is fig
    assert not np.allclose(left.rotated_vertices, right.rotated_vertices)


def test_figure_png_renders_a_whole_3d_figure():
    scene = plot_rotation(quarter_turn_about((0, 0, 1)))
    png = figure_png(scene.figure, dpi=50)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width = int.from_bytes(png[16:20], "big")
    assert width == 250  # a 5-inch figure at 50 dots per inch


def _box_on_screen(ax, text):
    """Where a 3D text label is drawn, in pixels (its own extent ignores the projection)."""
    from matplotlib.transforms import Bbox
    from mpl_toolkits.mplot3d import proj3d

    x, y, _ = proj3d.proj_transform(*text.get_position_3d(), ax.get_proj())
    left, anchor = ax.transData.transform((x, y))
    width, height = text.get_window_extent().size
    drop = {"top": height, "center": height / 2}.get(text.get_verticalalignment(), 0)
    bottom = anchor - drop
    return Bbox.from_bounds(left, bottom, width, height)


@pytest.mark.parametrize(
    "axis", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)]
)
def test_the_rotation_axis_label_never_sits_on_a_coordinate_axis_label(axis):
    """Along x, y or z the rotation axis ends where that axis's own label is written."""
    from quatlesson.plotting import plot_rotation

    scene = plot_rotation(Quaternion.from_axis_angle(axis, 90, degrees=True))
    scene.figure.canvas.draw()
    boxes = {t.get_text().strip(): _box_on_screen(scene.ax, t) for t in scene.ax.texts}
    label = next(box for text, box in boxes.items() if text.startswith("axis,"))
    for name in "xyz":
        assert not label.overlaps(boxes[name]), f"'axis, 90°' overlaps the {name} label"
    plt.close(scene.figure)
