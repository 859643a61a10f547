"""Every student can use it (issue 26): colour is never the only cue, every figure is
described, the widgets announce what changes, quaternions can be read aloud."""

from __future__ import annotations

import html
import importlib
import itertools
import os

os.environ.setdefault("MPLBACKEND", "Agg")

import ipywidgets as widgets  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from colour_vision import VISIONS, delta_e_2000, delta_e_lab  # noqa: E402

from quatlesson import Quaternion  # noqa: E402
from quatlesson.plotting import (  # noqa: E402
    AXIS_COLOURS,
    BACK_COLOUR,
    FRONT_COLOUR,
    ORIGINAL_COLOUR,
    ROTATED_COLOUR,
    ROTATION_AXIS_COLOUR,
    SIDE_COLOUR,
    figure_description,
    plot_plane,
    plot_rotation,
)
from quatlesson.widgets.rotation import rotation_frame, rotation_widget  # noqa: E402

#: The smallest CIEDE2000 distance between colours that must be told apart.
MINIMUM_DIFFERENCE = 10.0

#: The colours that must be told apart, group by group.
MUST_DIFFER = {
    "the axes": {**AXIS_COLOURS, "rotation axis": ROTATION_AXIS_COLOUR},
    "before and after": {"before": ORIGINAL_COLOUR, "after": ROTATED_COLOUR},
    "the F's faces": {"front": FRONT_COLOUR, "back": BACK_COLOUR, "sides": SIDE_COLOUR},
}

PAIRS = [
    (group, first, second, vision)
    for group, colours in MUST_DIFFER.items()
    for first, second in itertools.combinations(colours, 2)
    for vision in VISIONS
]


@pytest.mark.parametrize(
    ("lab1", "lab2", "expected"),
    [  # Sharma, Wu and Dalal (2005), the test data of CIEDE2000: pairs 1, 7, 17, 25, 34
        ((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
        ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
        ((50.0, 2.5, 0.0), (73.0, 25.0, -18.0), 27.1492),
        ((60.2574, -34.0099, 36.2677), (60.4626, -34.1751, 39.4387), 1.2644),
        ((2.0776, 0.0795, -1.135), (0.9033, -0.0636, -0.5514), 0.9082),
    ],
)
def test_the_colour_difference_is_ciede2000(lab1, lab2, expected):
    assert delta_e_lab(np.array(lab1), np.array(lab2)) == pytest.approx(expected, abs=1e-4)


def test_the_simulations_keep_grey_and_merge_red_and_green():
    for vision in VISIONS:
        assert delta_e_2000("#808080", "#808080", vision) == 0
    # The old palette's red and green x and y axes, nearly one colour with deuteranopia.
    assert delta_e_2000("#d62728", "#2ca02c", "deuteranopia") < 5


@pytest.mark.parametrize(("group", "first", "second", "vision"), PAIRS)
def test_colours_that_must_be_told_apart_stay_apart(group, first, second, vision):
    colours = MUST_DIFFER[group]
    difference = delta_e_2000(colours[first], colours[second], vision)
    assert difference >= MINIMUM_DIFFERENCE, (
        f"{group}: {first} and {second} differ by only {difference:.1f} (CIEDE2000) with {vision}"
    )


def test_the_f_says_which_face_you_see():
    scene = plot_rotation(Quaternion(1.0))
    shown = lambda: [t.get_text() for t in scene.solid_artist.labels if t.get_visible()]  # noqa: E731
    assert shown() == ["front"]  # the default view looks at the front (-y) side
    scene.update(Quaternion.from_axis_angle((0, 0, 1), 180, degrees=True))
    assert shown() == ["back"]
    plt.close(scene.figure)


def test_the_axes_and_points_carry_their_names():
    scene = plot_rotation(Quaternion(1.0))
    texts = {t.get_text().strip() for t in scene.ax.texts}
    assert {"x", "y", "z"} <= texts
    plt.close(scene.figure)
    view = rotation_frame(90, 0, 90)
    assert {"p", "p'"} <= {t.get_text().strip() for t in view.ax.texts}
    view.close()


def test_a_rotation_is_described_from_its_numbers():
    scene = plot_rotation(Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True))
    assert figure_description(scene.figure) == (
        "The F turned 90° about (1.00, 0.00, 0.00): its top points along −y, "
        "its arms along +x, its front faces −z."
    )
    scene.update(Quaternion(1.0))
    assert figure_description(scene.figure).startswith("The F, not turned: its top points along +z")
    plt.close(scene.figure)


def test_the_plane_figure_names_its_points():
    figure = plot_plane(points=[1 + 2j, -2 + 1j], labels=["c", "c'"], title="A quarter turn")
    assert figure_description(figure) == (
        "A quarter turn. The complex plane with the points c at (1, 2), c' at (-2, 1)."
    )
    plt.close(figure)


def test_two_panels_are_described_left_then_right():
    figure = plt.figure()
    for place, degrees in ((1, 90), (2, 180)):
        q = Quaternion.from_axis_angle((0, 0, 1), degrees, degrees=True)
        plot_rotation(q, ax=figure.add_subplot(1, 2, place, projection="3d"))
    text = figure_description(figure)
    assert text.startswith("Two panels. Left: The F turned 90° about (0.00, 0.00, 1.00)")
    assert "Right: The F turned 180°" in text
    plt.close(figure)


def test_the_widget_announces_its_new_picture_and_numbers():
    box = rotation_widget()
    picture, readout = box.children[1], box.children[2]
    assert 'aria-live="polite"' in readout.value and 'role="status"' in readout.value
    assert "p&#x27; = (2.00, 0.00, -1.00)" in readout.value
    assert html.escape(box.view.description()) in readout.value
    box.children[0].children[2].value = 180  # the angle
    assert "The F turned 180°" in readout.value
    assert "p&#x27; = (-1.00, 0.00, -2.00)" in readout.value
    # No tooltip on the picture: ipywidgets 8's Image view fails to render with one.
    assert picture.tooltip is None
    box.view.close()


def sliders_in(box: widgets.Widget) -> list[widgets.Widget]:
    """Every slider inside ``box``, however deep its rows and columns nest."""
    if isinstance(box, (widgets.FloatSlider, widgets.IntSlider)):
        return [box]
    return [slider for child in getattr(box, "children", ()) for slider in sliders_in(child)]


#: Every widget the notebooks show, by its module in quatlesson.widgets.
COURSE_WIDGETS = {
    "rotation_widget": "rotation",
    "reading_widget": "rotation",
    "composition_widget": "composition",
    "gimbal_widget": "gimbal",
    "gimbal_rings_widget": "gimbal_rings",
    "increments_widget": "increments",
    "sphere_widget": "sphere",
    "plane_widget": "plane",
    "products_widget": "products",
    "dot_cross_widget": "vectors",
    "step_angle_widget": "animation",
    "path_widget": "animation",
}


@pytest.mark.parametrize("name", COURSE_WIDGETS)
def test_every_slider_says_what_it_changes_and_in_which_unit(name):
    """A screen reader announces a slider by its description: an angle's says (°)."""
    box = getattr(importlib.import_module(f"quatlesson.widgets.{COURSE_WIDGETS[name]}"), name)()
    sliders = sliders_in(box)
    assert sliders, f"the {name} widget has no slider"
    for slider in sliders:
        assert slider.description.strip() and slider.tooltip, slider
        if "in degrees" in slider.tooltip:
            assert "(°)" in slider.description, f"{name}: {slider.description!r} has no unit"
    box.view.close()


@pytest.fixture
def notebook_shell():
    """An IPython shell showing figures inline, as a notebook's kernel does."""
    from IPython.core.interactiveshell import InteractiveShell
    from matplotlib_inline.backend_inline import select_figure_formats

    from quatlesson.described_figures import show_with_alt_text

    shell = InteractiveShell.instance()
    select_figure_formats(shell, {"png"})
    show_with_alt_text()
    yield shell
    InteractiveShell.clear_instance()


def test_a_figure_in_a_notebook_carries_its_description_as_alt_text(notebook_shell):
    scene = plot_rotation(Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True))
    data, _ = notebook_shell.display_formatter.format(scene.figure)
    description = figure_description(scene.figure)
    assert data["text/plain"] == description
    assert data["text/html"].startswith('<img src="data:image/png;base64,')
    assert data["text/html"].endswith(f'alt="{description}">')
    assert "image/png" in data
    plt.close(scene.figure)


def test_a_figure_the_course_did_not_describe_keeps_its_text(notebook_shell):
    figure = plt.figure()
    figure.add_subplot().set_title("mine")
    data, _ = notebook_shell.display_formatter.format(figure)
    assert data["text/plain"] == "<Figure size 640x480 with 1 Axes>"
    assert 'alt="mine."' in data["text/html"]
    plt.close(figure)


def test_exported_html_shows_the_description_not_a_placeholder(notebook_shell):
    import nbformat
    from nbconvert import HTMLExporter

    scene = plot_rotation(Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True))
    data, _ = notebook_shell.display_formatter.format(scene.figure)
    cell = nbformat.v4.new_code_cell("scene.figure", execution_count=1)
    cell.outputs = [nbformat.v4.new_output("display_data", data=data)]
    page, _ = HTMLExporter().from_notebook_node(nbformat.v4.new_notebook(cells=[cell]))
    assert f'alt="{figure_description(scene.figure)}"' in page
    assert "No description has been provided" not in page
    plt.close(scene.figure)


@pytest.mark.parametrize(
    ("q", "words"),
    [
        (Quaternion(0.707, 0, 0.707, 0), "0.707 plus 0.707 j"),
        (Quaternion(0, 0, 0, -1), "minus k"),
        (Quaternion(1, 2, 3, 4), "1 plus 2 i plus 3 j plus 4 k"),
        (Quaternion(0, 0, 0, 0), "0"),
    ],
)
def test_a_quaternion_can_be_read_aloud(q, words):
    assert q.spoken() == words
