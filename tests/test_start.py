"""Notebook 00's exercises (dot and cross products) and its dot-and-cross view."""

import numpy as np
import pytest

from quatlesson import Quaternion
from quatlesson.exercises import check
from quatlesson.widgets.vectors import dot_cross_frame, dot_cross_widget


@pytest.mark.parametrize("answer", [32, 32.0, np.int64(32), np.dot([1, 2, 3], [4, 5, 6])])
def test_dot_product_accepts_32(answer):
    assert check("dot-product", answer).correct


@pytest.mark.parametrize(
    "answer, named",
    [([4, 10, 18], "part by part"), ((-3, 6, -3), "cross product")],
)
def test_dot_product_names_the_mistake(answer, named):
    feedback = check("dot-product", answer)
    assert not feedback.correct
    assert named in feedback.message
    assert "32" not in feedback.message


@pytest.mark.parametrize("answer", [(-3, 6, -3), np.array([-3, 6, -3]), Quaternion(0, -3, 6, -3)])
def test_cross_product_accepts_the_vector(answer):
    assert check("cross-product", answer).correct


@pytest.mark.parametrize(
    "answer, named",
    [((3, -6, 3), "other order"), ([4, 10, 18], "part by part"), (32, "single number")],
)
def test_cross_product_names_the_mistake(answer, named):
    feedback = check("cross-product", answer)
    assert not feedback.correct
    assert named in feedback.message
    assert "-3, 6, -3" not in feedback.message


@pytest.mark.parametrize("angle", [0, 30, 60, 90, 135, 180])
def test_frame_draws_v_and_the_cross_product(angle):
    view = dot_cross_frame(angle)
    theta = np.radians(angle)
    assert np.allclose(view.v_arrow.end, (np.cos(theta), np.sin(theta), 0))
    assert np.allclose(view.cross_arrow.end, (0, 0, np.sin(theta)))
    assert view.dot == pytest.approx(np.cos(theta))
    assert f"θ = {angle}°" in view.readout()
    view.close()


def test_moving_the_slider_redraws_the_frame():
    box = dot_cross_widget(30)
    slider = box.children[0].children[0]
    picture, readout = box.children[1], box.children[2]
    before = (picture.value, readout.value)
    slider.value = 120
    assert np.allclose(box.view.v_arrow.end, (np.cos(np.radians(120)), np.sin(np.radians(120)), 0))
    assert picture.value != before[0]
    assert "θ = 120°" in readout.value and readout.value != before[1]
    box.view.close()
