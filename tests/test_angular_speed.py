"""Tests of quatlesson.angular_speed: the speed and the axis of each frame-to-frame turn."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from quatlesson import Quaternion  # noqa: E402
from quatlesson.alternatives import euler_path, from_euler  # noqa: E402
from quatlesson.angular_speed import axis_swing, plot_angular_speed, step_axes  # noqa: E402
from quatlesson.animation import angle_frames, slerp_frames, successive_angles  # noqa: E402

TS = np.linspace(0, 1, 51)
Q0 = Quaternion(1.0, 0.0, 0.0, 0.0)
Q1 = from_euler(160, 80, 160, degrees=True)
DIRECT_AXIS = Q1.to_axis_angle()[0]


def test_step_axes_are_the_axes_of_each_small_turn():
    frames = angle_frames((1, 2, 2), [0, 10, 25, 40], degrees=True)
    assert np.allclose(step_axes(frames), np.tile(np.array([1, 2, 2]) / 3, (3, 1)))


def test_step_axes_take_the_shorter_turn_whatever_the_signs_of_the_frames():
    a = Quaternion.from_axis_angle((0, 0, 1), 10, degrees=True)
    b = Quaternion.from_axis_angle((0, 0, 1), 20, degrees=True)
    assert np.allclose(step_axes([a, -b]), [[0, 0, 1]])


def test_a_step_that_does_not_turn_has_no_axis():
    assert np.isnan(step_axes([Q0, Q0])).all()
    with pytest.raises(TypeError, match="frame 1"):
        step_axes([Q0, (1, 0, 0, 0)])


def test_slerp_keeps_its_axis_and_euler_stepping_swings_it():
    slerp_swing = axis_swing(slerp_frames(Q0, Q1, TS), DIRECT_AXIS)
    euler_swing = axis_swing(euler_path((0, 0, 0), (160, 80, 160), TS, degrees=True), DIRECT_AXIS)
    assert np.allclose(slerp_swing, 0, atol=1e-5)
    assert euler_swing.min() > 20 and euler_swing.max() > 130


def test_axis_swing_refuses_a_zero_axis():
    with pytest.raises(ValueError, match="not all zero"):
        axis_swing([Q0, Q1], (0, 0, 0))


def test_the_figure_plots_each_paths_speed_and_swing_frame_by_frame():
    paths = {
        "slerp": slerp_frames(Q0, Q1, TS),
        "Euler angles": euler_path((0, 0, 0), (160, 80, 160), TS, degrees=True),
    }
    figure = plot_angular_speed(paths, DIRECT_AXIS)
    speed_ax, swing_ax = figure.axes
    for line, frames in zip(speed_ax.get_lines(), paths.values()):
        assert np.allclose(line.get_xdata(), np.arange(1, 51))
        assert np.allclose(line.get_ydata(), successive_angles(frames, degrees=True))
    for line, frames in zip(swing_ax.get_lines(), paths.values()):
        assert np.allclose(line.get_ydata(), axis_swing(frames, DIRECT_AXIS))
    assert [t.get_text() for t in speed_ax.get_legend().get_texts()] == list(paths)
    assert all(ax.get_xlabel() == "frame" and ax.get_ylabel() for ax in figure.axes)
    plt.close(figure)


def test_too_many_paths_for_one_figure():
    with pytest.raises(ValueError, match="at most 3"):
        plot_angular_speed({str(n): [Q0, Q1] for n in range(4)}, (0, 0, 1))


def test_a_path_that_keeps_its_axis_draws_its_line_inside_the_frame():
    figure = plot_angular_speed({"slerp": slerp_frames(Q0, Q1, TS)}, DIRECT_AXIS)
    bottom, top = figure.axes[1].get_ylim()
    assert bottom < 0 < top and figure.axes[0].get_ylim()[0] == 0
    plt.close(figure)
