"""Tests of the widget machinery and of the views of notebooks 01 (plane) and 02 (products).

The frames are checked on their artists' data; the wrappers by moving their sliders.
"""

import cmath
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")

import ipywidgets as widgets  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from quatlesson import Quaternion, i, j, k  # noqa: E402
from quatlesson.plotting import arrow_end_2d, letter_f_outline  # noqa: E402
from quatlesson.widgets import (  # noqa: E402
    FrameView,
    angle_slider,
    format_complex,
    integer_slider,
    interactive_view,
    number_slider,
    picture_widget,
    plane_frame,
    plane_widget,
    products_frame,
    products_widget,
    readout_html,
)


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def sliders_of(box):
    """Every slider inside a widget box, in order."""
    found = []
    for child in box.children:
        if isinstance(child, (widgets.IntSlider, widgets.FloatSlider)):
            found.append(child)
        elif isinstance(child, widgets.Box):
            found.extend(sliders_of(child))
    return found


# ----- the plane view (notebook 01) -----------------------------------------------------


def test_the_seed_example_one_plus_two_i_turned_by_90_degrees_is_minus_two_plus_i():
    view = plane_frame(90, degrees=True)
    assert cmath.isclose(view.factor, 1j, abs_tol=1e-12)
    assert cmath.isclose(view.rotated_point, -2 + 1j, abs_tol=1e-12)
    assert np.allclose(arrow_end_2d(view.arrow), [-2, 1])
    assert np.allclose(view.dot.get_offsets(), [[-2, 1]])
    assert np.allclose(view.label.xy, (-2, 1))
    assert "(-2.000, 1.000)" in view.readout()


def test_the_drawn_f_is_the_f_multiplied_by_e_to_the_i_theta():
    view = plane_frame(math.pi / 3)
    expected = cmath.exp(1j * math.pi / 3) * view.shape
    drawn = view.polygon.get_xy()[: len(expected)]
    assert np.allclose(drawn[:, 0] + 1j * drawn[:, 1], expected)
    assert view.ax.get_title() == "z · e^(iθ), θ = 60°"
    # The unturned F stays where it was, drawn faint under the turned one.
    original = view.ax.patches[0].get_xy()[: len(view.shape)]
    assert np.allclose(original[:, 0] + 1j * original[:, 1], 1.6 * letter_f_outline())


def test_turning_keeps_every_length_from_the_origin():
    view = plane_frame(37, degrees=True)
    assert np.allclose(abs(view.rotated_shape), abs(view.shape))


def test_a_full_turn_brings_everything_back():
    view = plane_frame(360, degrees=True)
    assert np.allclose(view.rotated_shape, view.shape)


def test_angles_are_radians_unless_degrees_is_asked_for():
    assert plane_frame(math.pi / 2).angle_degrees == pytest.approx(90)
    assert plane_frame(90, degrees=True).angle_degrees == pytest.approx(90)


def test_update_moves_the_artists_and_adds_none():
    view = plane_frame(0)
    patches = len(view.ax.patches)
    view.update(math.pi)
    assert len(view.ax.patches) == patches
    assert np.allclose(arrow_end_2d(view.arrow), [-1, -2])


@pytest.mark.parametrize("bad", ["90", None, True])
def test_the_plane_view_refuses_an_angle_that_is_not_a_number(bad):
    view = plane_frame(0)
    with pytest.raises(TypeError, match="the angle must be a number"):
        view.update(bad)


def test_the_plane_view_refuses_an_infinite_angle():
    with pytest.raises(ValueError, match="finite"):
        plane_frame(math.inf)


def test_the_readout_states_the_numbers_the_frame_shows():
    assert plane_frame(90, degrees=True).readout() == (
        "θ = 90°   e^(iθ) = 0.000 + 1.000i\n"
        "z = 1.000 + 2.000i  →  z · e^(iθ) = -2.000 + 1.000i, the point (-2.000, 1.000)"
    )


def test_format_complex_never_writes_minus_zero():
    assert format_complex(-1e-17 - 1e-17j) == "0.000 + 0.000i"
    assert format_complex(1 - 2.5j, digits=1) == "1.0 - 2.5i"


def test_the_plane_widget_redraws_when_its_slider_moves():
    box = plane_widget(30)
    (slider,) = sliders_of(box)
    picture, readout = box.children[1], box.children[2]
    first = picture.value
    slider.value = 90
    assert box.view.angle_degrees == 90
    assert cmath.isclose(box.view.rotated_point, -2 + 1j, abs_tol=1e-12)
    # The first picture is a PNG; while a slider moves they are JPEG (widgets/live.py).
    assert first[:4] == b"\x89PNG" and picture.value != first
    assert picture.format == "jpeg" and picture.value[:2] == b"\xff\xd8"
    assert "-2.000 + 1.000i" in readout.value


# ----- the products view (notebook 02) --------------------------------------------------


def test_the_seed_quaternions_give_the_products_of_the_page():
    view = products_frame((1, 2, 0, 0), (3, 0, 4, 0))
    assert view.pq == Quaternion(3, 6, 4, 8)
    assert view.qp == Quaternion(3, 6, 4, -8)
    heights_pq = [bar.get_height() for bar in view.pq_bars]
    heights_qp = [bar.get_height() for bar in view.qp_bars]
    assert heights_pq == [3, 6, 4, 8]
    assert heights_qp == [3, 6, 4, -8]
    assert view.ax.get_title() == "p q and q p are different"


def test_i_times_j_is_k_but_j_times_i_is_minus_k():
    view = products_frame(i, j)
    assert view.pq == k and view.qp == -k
    assert view.readout().splitlines()[2:] == ["p q = k", "q p = -k", "p q - q p = 2k"]


def test_a_real_factor_commutes_and_the_title_says_so():
    view = products_frame((2, 0, 0, 0), (1, 2, 3, 4))
    assert view.pq == view.qp
    assert view.ax.get_title() == "p q and q p are the same"


def test_the_products_view_keeps_its_bars_inside_the_axes():
    view = products_frame((5, 5, 5, 5), (5, -5, 5, -5))
    bottom, top = view.ax.get_ylim()
    for bar in (*view.pq_bars, *view.qp_bars):
        assert bottom < bar.get_height() < top


def test_the_products_view_refuses_what_is_not_a_quaternion_clearly():
    view = products_frame(i, j)
    with pytest.raises(TypeError, match="p must be a Quaternion or four numbers"):
        view.update("ij", j)


def test_the_products_widget_multiplies_what_its_sliders_say():
    box = products_widget()
    sliders = sliders_of(box)
    assert [s.value for s in sliders] == [1, 2, 0, 0, 3, 0, 4, 0]
    sliders[1].value = 0  # p = 1
    assert box.view.p == Quaternion(1, 0, 0, 0)
    assert box.view.pq == box.view.qp == Quaternion(3, 0, 4, 0)
    assert "p q - q p = 0" in box.children[-1].value
    # The sliders give whole numbers, so the products stay exact.
    assert all(type(c) is int for c in box.view.pq)


# ----- the machinery --------------------------------------------------------------------


class Refusing(FrameView):
    """A view with no figure that refuses negative numbers, as a real view refuses bad input."""

    def __init__(self, n):
        self.update(n)

    def update(self, n):
        if n < 0:
            raise ValueError("n must not be negative")
        self.n = n

    def readout(self):
        return f"n = {self.n}"


def test_a_view_without_a_figure_is_just_controls_and_a_readout():
    slider = integer_slider("n", 1)
    box = interactive_view(Refusing(1), {"n": slider})
    assert len(box.children) == 2
    slider.value = 2
    assert box.children[1].value == readout_html("n = 2")
    assert "<pre style='margin: 0'>n = 2</pre>" in box.children[1].value


def test_a_refused_value_is_shown_in_red_and_the_view_keeps_its_last_frame():
    slider = integer_slider("n", 1)
    box = interactive_view(Refusing(1), {"n": slider})
    slider.value = -2
    assert "n must not be negative" in box.children[1].value
    assert "#cf222e" in box.children[1].value
    assert box.view.n == 1


def test_an_inline_figure_is_shown_as_a_png_image():
    view = plane_frame(0)
    picture = picture_widget(view.figure)
    assert isinstance(picture, widgets.Image) and picture.value[:4] == b"\x89PNG"
    # Shown at its own size (4.5 inches at PICTURE_DPI), not stretched to the page.
    assert int.from_bytes(picture.value[16:20], "big") == 450
    assert picture.layout.width == "450px"


def test_with_ipympl_the_figure_canvas_itself_is_the_picture():
    code = (
        "import matplotlib; matplotlib.use('module://ipympl.backend_nbagg')\n"
        "from quatlesson.widgets import plane_widget\n"
        "box = plane_widget(0)\n"
        "box.children[0].children[0].value = 90\n"
        "print(type(box.children[1]).__name__, round(box.view.rotated_point.real, 6))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.split() == ["Canvas", "-2.0"], result.stderr


def test_the_sliders_look_the_same_everywhere():
    angle = angle_slider("θ (°)", 45)
    assert (angle.min, angle.max, angle.value, angle.description) == (-180, 180, 45, "θ (°)")
    number = number_slider("a_x", 0.5)
    assert (number.min, number.max, number.value) == (-1, 1, 0.5)
    whole = integer_slider("w", 2, -5, 5)
    assert (whole.min, whole.max, whole.value) == (-5, 5, 2)


def test_the_base_view_must_be_given_its_update_and_readout():
    with pytest.raises(NotImplementedError):
        FrameView().update(n=1)
    with pytest.raises(NotImplementedError):
        FrameView().readout()


def test_frames_are_not_held_by_pyplot_and_outlive_a_gone_ipython_shell():
    # pyplot hooks into the IPython shell that exists when it picks its backend; once that
    # shell is cleared (a test's shell), plt.ioff() fails. new_figure must not need it,
    # and (Agg/inline) leaves no figure in pyplot for a later plt.subplots cell to re-show.
    code = (
        "from IPython.core.interactiveshell import InteractiveShell\n"
        "import matplotlib.pyplot as plt\n"
        "InteractiveShell.instance(); plt.close(plt.figure()); InteractiveShell.clear_instance()\n"
        "from quatlesson.widgets import plane_frame\n"
        "from quatlesson.widgets.vectors import dot_cross_frame\n"
        "views = [plane_frame(0), dot_cross_frame(30)]\n"
        "print(len(plt.get_fignums()), round(float(views[1].v_arrow.end[1]), 6))\n"
    )
    env = {key: value for key, value in os.environ.items() if key != "MPLBACKEND"}
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert result.stdout.split() == ["0", "0.5"], result.stderr
