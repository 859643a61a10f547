"""The view of notebook 00: the dot and cross products of two unit vectors.

``u`` lies along the x axis and ``v`` turns away from it in the xy plane by the angle θ.
The dot product ``u · v = cos θ`` shrinks as the cross product ``u × v = (0, 0, sin θ)``
grows along the z axis. ``dot_cross_frame(angle)`` draws one frame; ``dot_cross_widget()``
puts it behind a slider.
"""

from __future__ import annotations

import math

import ipywidgets as widgets
import numpy as np

from quatlesson.plotting import (
    ORIGINAL_COLOUR,
    ROTATED_COLOUR,
    ROTATION_AXIS_COLOUR,
    draw_vector_3d,
    set_description,
    space_axes,
)
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view
from quatlesson.widgets.rotation import format_point

#: The colour of the cross product's arrow: not blue, though it lies along z.
CROSS_COLOUR = ROTATION_AXIS_COLOUR


class DotCrossView(FrameView):
    """The vectors ``u = (1, 0, 0)`` and ``v`` at angle θ from it, and ``u × v``.

    Parameters
    ----------
    angle : float
        The angle θ between ``u`` and ``v``, in degrees.

    Attributes
    ----------
    u, v, cross : ndarray
        The two vectors and their cross product, as drawn.
    dot : float
        Their dot product.
    """

    def __init__(self, angle: float) -> None:
        ax = space_axes(limit=1.2, title="u · v and u × v")
        ax.view_init(elev=25, azim=-60)
        self.figure = ax.figure
        self.u = np.array([1.0, 0.0, 0.0])
        draw_vector_3d(ax, self.u, color=ORIGINAL_COLOUR, label="u")
        self.ax = ax
        self.v_arrow = draw_vector_3d(ax, self.u, color=ROTATED_COLOUR, label="v")
        self.cross_arrow = draw_vector_3d(ax, (0, 0, 0), color=CROSS_COLOUR, label="u × v")
        self.update(angle)

    def update(self, angle: float) -> None:
        """Turn ``v`` to ``angle`` degrees from ``u`` and redraw the cross product."""
        self.angle = float(angle)
        theta = math.radians(self.angle)
        self.v = np.array([math.cos(theta), math.sin(theta), 0.0])
        self.dot = float(np.dot(self.u, self.v))
        self.cross = np.cross(self.u, self.v)
        self.v_arrow.set_vector(self.v)
        self.cross_arrow.set_vector(self.cross)
        set_description(
            self.ax,
            f"The arrows u = (1, 0, 0) and v = {format_point(self.v, 2)}, {self.angle:.0f}° "
            f"apart in the x-y plane: u · v = {self.dot + 0.0:.2f}; the arrow u × v = "
            f"{format_point(self.cross, 2)} stands along z.",
        )

    def readout(self) -> str:
        """The angle, the vectors and both products, to 3 decimals."""
        return (
            f"θ = {self.angle:.0f}°   v = {format_point(self.v)}\n"
            f"u · v = cos θ = {self.dot + 0.0:.3f}\n"
            f"u × v = {format_point(self.cross)}, of length sin θ = "
            f"{float(np.linalg.norm(self.cross)):.3f}"
        )


def dot_cross_frame(angle: float) -> DotCrossView:
    """One frame of the dot-and-cross view, for ``angle`` degrees between ``u`` and ``v``.

    Examples
    --------
    >>> view = dot_cross_frame(90)
    >>> print(view.readout())
    θ = 90°   v = (0.000, 1.000, 0.000)
    u · v = cos θ = 0.000
    u × v = (0.000, 0.000, 1.000), of length sin θ = 1.000
    >>> view.close()
    """
    return DotCrossView(angle)


def dot_cross_widget(angle: float = 60.0) -> widgets.VBox:
    """The dot-and-cross view behind a slider for the angle between ``u`` and ``v``.

    Examples
    --------
    >>> box = dot_cross_widget(30)
    >>> box.children[0].children[0].value = 90
    >>> round(box.view.dot, 6) + 0.0
    0.0
    >>> box.view.close()
    """
    slider = angle_slider("θ (°)", angle, minimum=0, maximum=180, step=5)
    return interactive_view(DotCrossView(angle), {"angle": slider})
