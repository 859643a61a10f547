"""The local-versus-global increments view of notebook 08, without a browser."""

from __future__ import annotations

import numpy as np
import pytest

from quatlesson import Quaternion, isclose
from quatlesson.widgets.increments import increments_frame, increments_widget


@pytest.fixture
def view():
    frame = increments_frame(90, 90)
    yield frame
    frame.close()


def test_the_local_increment_multiplies_on_the_right_and_the_global_on_the_left(view):
    tilt = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    turn = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    assert isclose(view.local, tilt * turn) and isclose(view.world, turn * tilt)
    assert not isclose(view.local, view.world, 1e-3)


def test_a_local_turn_keeps_the_objects_own_z_axis_and_a_global_one_the_worlds(view):
    own_z_at_start = view.start.rotate((0, 0, 1))
    np.testing.assert_allclose(view.local.rotate((0, 0, 1)), own_z_at_start, atol=1e-12)
    np.testing.assert_allclose(view.world.rotate((0, 0, 1)), [1, 0, 0], atol=1e-12)


def test_the_panels_draw_the_two_results_and_the_tilted_start(view):
    np.testing.assert_allclose(
        view.local_scene.solid_artist.vertices, view.local_scene.solid.rotated(view.local).vertices
    )
    np.testing.assert_allclose(
        view.world_scene.solid_artist.vertices, view.world_scene.solid.rotated(view.world).vertices
    )
    for artist in view.start_artists:
        assert isclose(artist.q, view.start)


def test_the_turn_axis_arrow_on_the_left_is_the_objects_own_z(view):
    np.testing.assert_allclose(view.local_axis.end, 1.3 * np.array([0, -1, 0]), atol=1e-12)


def test_update_moves_the_frame_and_the_titles_follow(view):
    view.update(tilt=0, turn=45)
    assert isclose(view.local, view.world)  # no tilt: both axes are the same z
    assert "45° about its own z" in view.local_scene.ax.get_title()
    assert "own z → (0.000, 0.000, 1.000)" in view.readout()


def test_the_widget_redraws_when_a_slider_moves():
    box = increments_widget()
    box.children[0].children[1].value = 30  # the increment slider
    assert isclose(box.view.increment, Quaternion.from_axis_angle((0, 0, 1), 30, degrees=True))
    box.view.close()
