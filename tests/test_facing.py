"""Tests of quatlesson.facing: how squarely a frame of the F faces the camera."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from mpl_toolkits.mplot3d import proj3d  # noqa: E402

from quatlesson import Quaternion  # noqa: E402
from quatlesson.facing import facing_angle, line_of_sight  # noqa: E402
from quatlesson.plotting import letter_f_solid, space_axes  # noqa: E402

IDENTITY = Quaternion(1.0, 0.0, 0.0, 0.0)


def test_the_line_of_sight_is_where_matplotlib_puts_its_camera():
    # Points on the line from the middle to the camera all land on one spot of the picture.
    ax = space_axes()
    for elevation, azimuth in ((30, -60), (10, 40), (-20, 170)):
        ax.view_init(elev=elevation, azim=azimuth)
        projection = ax.get_proj()
        middle = proj3d.proj_transform(0, 0, 0, projection)[:2]
        along = proj3d.proj_transform(*(0.5 * line_of_sight(elevation, azimuth)), projection)[:2]
        assert np.allclose(middle, along, atol=1e-9)
    plt.close(ax.figure)


def test_the_front_normal_is_the_front_face_of_the_f():
    f = letter_f_solid()
    front = f.vertices[list(f.faces[0])]
    assert np.allclose(front[:, 1], front[0, 1]) and front[0, 1] < 0


def test_face_on_edge_on_and_back():
    assert facing_angle(IDENTITY, elevation=0, azimuth=-90) == pytest.approx(0)
    half_turn = Quaternion.from_axis_angle((0, 0, 1), 180, degrees=True)
    assert facing_angle(half_turn, elevation=0, azimuth=-90) == pytest.approx(180)
    quarter = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    assert facing_angle(quarter, elevation=0, azimuth=-90) == pytest.approx(90)


def test_frame_9_of_the_angle_animation_is_edge_on_and_frame_3_is_not():
    # Why notebook 06 shows frame 3: frame 9 (90° about (1, 1, 1)) shows the F's edge.
    frame_9 = Quaternion.from_axis_angle((1, 1, 1), 90, degrees=True)
    frame_3 = Quaternion.from_axis_angle((1, 1, 1), 30, degrees=True)
    assert abs(facing_angle(frame_9) - 90) < 10
    assert abs(facing_angle(frame_3) - 90) > 30


def test_a_non_quaternion_is_refused():
    with pytest.raises(TypeError, match="Quaternion"):
        facing_angle((1, 0, 0, 0))
