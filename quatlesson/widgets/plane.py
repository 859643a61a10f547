"""The view of notebook 01: a shape in the plane turned by multiplying with e^{iθ}.

``plane_frame(angle)`` draws one frame (testable, printable); ``plane_widget()`` puts it
behind an angle slider.
"""

from __future__ import annotations

import cmath
import math

import ipywidgets as widgets
import numpy as np

from quatlesson.plotting import (
    ORIGINAL_COLOUR,
    ROTATED_COLOUR,
    draw_arrow_2d,
    draw_points_2d,
    draw_polygon_2d,
    letter_f_outline,
    plane_axes,
    set_arrow_2d,
    set_description,
)
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view


def format_complex(z: complex, digits: int = 3) -> str:
    """A complex number written ``x + yi`` with ``digits`` decimals (never ``-0.000``).

    Examples
    --------
    >>> format_complex((1 + 2j) * 1j)
    '-2.000 + 1.000i'
    >>> format_complex(cmath.exp(1j * math.pi / 2))
    '0.000 + 1.000i'
    """
    x = round(z.real, digits) + 0.0
    y = round(z.imag, digits) + 0.0
    sign = "-" if y < 0 else "+"
    return f"{x:.{digits}f} {sign} {abs(y):.{digits}f}i"


class PlaneRotationView(FrameView):
    """A letter F and the point z = 1 + 2i, turned by θ: every point multiplied by e^{iθ}.

    The unturned F and point are drawn faint and dashed; the turned ones in orange, with
    an arrow from the origin to the turned point.

    Parameters
    ----------
    angle : float
        The angle θ, in radians unless ``degrees=True`` (positive: anticlockwise).
    degrees : bool
        Read ``angle`` (here and in :meth:`update`) in degrees.
    point : complex
        The point to follow (the lecture page's 1 + 2i by default).

    Attributes
    ----------
    factor : complex
        e^{iθ}, the number everything is multiplied by.
    shape, rotated_shape : ndarray of complex
        The F's corners before and after.
    point, rotated_point : complex
        The followed point before and after.
    polygon, arrow, dot, label
        The artists of the turned F, the arrow to the turned point, its dot and label.

    Examples
    --------
    >>> view = PlaneRotationView(90, degrees=True)
    >>> format_complex(view.rotated_point)
    '-2.000 + 1.000i'
    >>> view.close()
    """

    def __init__(self, angle: float = 0.0, degrees: bool = False, point: complex = 1 + 2j) -> None:
        self.degrees = degrees
        self.point = complex(point)
        self.shape = 1.6 * letter_f_outline()
        ax = plane_axes(limit=3.0, figsize=(4.5, 4.5))
        self.ax = ax
        self.figure = ax.figure
        draw_polygon_2d(ax, self.shape, color=ORIGINAL_COLOUR, alpha=0.25, linestyle="--")
        draw_points_2d(ax, [self.point], labels=["z"], color=ORIGINAL_COLOUR)
        self.polygon = draw_polygon_2d(ax, self.shape, color=ROTATED_COLOUR)
        self.arrow = draw_arrow_2d(ax, self.point)
        self.dot = draw_points_2d(ax, [self.point])
        self.label = ax.annotate(
            "z·e^(iθ)", (0, 0), xytext=(5, 5), textcoords="offset points", color=ROTATED_COLOUR
        )
        self.update(angle)

    def update(self, angle: float) -> None:
        """Turn the F and the point by ``angle`` (units as chosen when the view was made)."""
        if not isinstance(angle, (int, float)) or isinstance(angle, bool):
            raise TypeError(f"the angle must be a number, got {angle!r}")
        theta = math.radians(angle) if self.degrees else float(angle)
        if not math.isfinite(theta):
            raise ValueError(f"the angle must be a finite number, got {angle!r}")
        self.angle_degrees = float(math.degrees(theta))
        self.factor = cmath.exp(1j * theta)
        self.rotated_shape = self.factor * self.shape
        self.rotated_point = self.factor * self.point
        self.polygon.set_xy(np.column_stack([self.rotated_shape.real, self.rotated_shape.imag]))
        set_arrow_2d(self.arrow, self.rotated_point)
        self.dot.set_offsets([[self.rotated_point.real, self.rotated_point.imag]])
        self.label.xy = (self.rotated_point.real, self.rotated_point.imag)
        self.ax.set_title(f"z · e^(iθ), θ = {self.angle_degrees:.0f}°")
        w = self.rotated_point
        set_description(
            self.ax,
            f"The F and the point z = {format_complex(self.point)} turned by "
            f"θ = {self.angle_degrees:.0f}° about the origin: z · e^(iθ) = {format_complex(w)}, "
            f"the point ({w.real + 0.0:.3f}, {w.imag + 0.0:.3f}). The unturned F is dashed grey.",
        )

    def readout(self) -> str:
        """θ, e^{iθ}, and where z goes, with 3 decimals."""
        w = self.rotated_point
        return (
            f"θ = {self.angle_degrees:.0f}°   e^(iθ) = {format_complex(self.factor)}\n"
            f"z = {format_complex(self.point)}  →  z · e^(iθ) = {format_complex(w)}, "
            f"the point ({w.real + 0.0:.3f}, {w.imag + 0.0:.3f})"
        )


def plane_frame(angle: float, degrees: bool = False, point: complex = 1 + 2j) -> PlaneRotationView:
    """One frame of the plane view: the F and ``point`` turned by ``angle``.

    Examples
    --------
    >>> view = plane_frame(90, degrees=True)
    >>> print(view.readout())
    θ = 90°   e^(iθ) = 0.000 + 1.000i
    z = 1.000 + 2.000i  →  z · e^(iθ) = -2.000 + 1.000i, the point (-2.000, 1.000)
    >>> view.close()
    """
    return PlaneRotationView(angle, degrees=degrees, point=point)


def plane_widget(angle: float = 30.0, point: complex = 1 + 2j) -> widgets.VBox:
    """An angle slider (degrees) turning the F and ``point`` in the plane.

    Examples
    --------
    >>> box = plane_widget(45)
    >>> box.view.angle_degrees
    45.0
    >>> box.view.close()
    """
    view = PlaneRotationView(angle, degrees=True, point=point)
    return interactive_view(view, {"angle": angle_slider("θ (°)", angle)})
