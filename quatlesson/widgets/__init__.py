"""Widget views: sliders and pictures that answer at once, each built on a plain function.

Every view here has two halves:

1. **A frame**: a subclass of :class:`FrameView` that draws its figure once, in
   ``__init__``, and then *moves its artists in place* in ``update(**values)``;
   ``readout()`` returns, as text, the numbers the frame shows. A function
   ``<name>_frame(values...)`` makes one. It needs no browser: tests build it and look at
   the artists' coordinates, and a notebook's plain cell prints its readout, so strict
   nbval checks the numbers the picture shows.
2. **A thin wrapper** ``<name>_widget(...)``: makes the controls and hands them and the
   frame to :func:`interactive_view`, which calls ``update`` with the controls' values on
   every change and refreshes the picture and the readout.

The picture follows the notebook's matplotlib backend. Under ``%matplotlib inline`` it is
an ``ipywidgets.Image`` re-rendered as PNG (40-60 ms a frame for one panel on the course's
machine, when it is not busy: see ``benchmarks/bench_frames.py``); under
``%matplotlib widget`` (ipympl) it is the figure's own canvas, which a student can turn
with the mouse. Either way the same view code runs.

How to add a view (e.g. for notebook 03, in ``quatlesson/widgets/rotation.py``)::

    from quatlesson import Quaternion
    from quatlesson.plotting import plot_rotation
    from quatlesson.widgets import FrameView, angle_slider, interactive_view

    class AxisAngleView(FrameView):
        def __init__(self, angle):
            self.scene = plot_rotation(Quaternion(1, 0, 0, 0))   # draw once
            self.figure = self.scene.figure
            self.update(angle)

        def update(self, angle):                                  # move in place
            self.q = Quaternion.from_axis_angle((0, 0, 1), angle, degrees=True)
            self.scene.update(self.q)

        def readout(self):
            return f"q = {self.q}"

    def axis_angle_frame(angle):
        return AxisAngleView(angle)

    def axis_angle_widget(angle=30):
        return interactive_view(AxisAngleView(angle), {"angle": angle_slider("θ (°)", angle)})

The box :func:`interactive_view` returns is a :class:`ViewBox`: its stored output carries,
beside the widget, the frame as a picture (PNG, ``<img>`` with the description as alt
text, the description and readout as text), what a notebook not yet run, a static deck
and GitHub show.

In the notebook: the widget cell ``axis_angle_widget()`` gets the tag
``nbval-ignore-output``; next to it a plain cell prints
``axis_angle_frame(90).readout()`` (and may show the figure with :func:`show_figure`).
Add a line for the new view to ``benchmarks/bench_frames.py``.

Importing this package imports matplotlib and ipywidgets (``import quatlesson`` does not).
"""

from quatlesson.widgets._frame import (
    PICTURE_DPI,
    FrameView,
    ViewBox,
    angle_slider,
    frame_bundle,
    integer_slider,
    interactive_view,
    number_slider,
    picture_widget,
    readout_html,
    refresh_picture,
    show_figure,
    uses_widget_canvas,
)
from quatlesson.widgets.plane import PlaneRotationView, format_complex, plane_frame, plane_widget
from quatlesson.widgets.products import ProductsView, products_frame, products_widget

__all__ = [
    "PICTURE_DPI",
    "FrameView",
    "PlaneRotationView",
    "ProductsView",
    "ViewBox",
    "angle_slider",
    "format_complex",
    "frame_bundle",
    "integer_slider",
    "interactive_view",
    "number_slider",
    "picture_widget",
    "plane_frame",
    "plane_widget",
    "products_frame",
    "products_widget",
    "readout_html",
    "refresh_picture",
    "show_figure",
    "uses_widget_canvas",
]
