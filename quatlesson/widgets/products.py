"""The view of notebook 02: two quaternions p and q, and both products p q and q p.

``products_frame(p, q)`` draws one frame (testable, printable); ``products_widget()``
puts it behind eight sliders, one per component.
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np
from matplotlib.ticker import MaxNLocator

from quatlesson.plotting import AXIS_COLOURS, ROTATED_COLOUR, ROTATION_AXIS_COLOUR, new_figure
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, integer_slider, interactive_view

#: The names of the four components, as the bar chart labels them.
COMPONENT_NAMES = ("1", "i", "j", "k")


def _as_quaternion(value: object, name: str) -> Quaternion:
    """A Quaternion from a Quaternion or four numbers, or a clear error."""
    if isinstance(value, Quaternion):
        return value
    try:
        return Quaternion(*value)
    except TypeError:
        raise TypeError(
            f"{name} must be a Quaternion or four numbers (w, x, y, z), got {value!r}"
        ) from None


class ProductsView(FrameView):
    """The components of p q and q p side by side, as bars: where they differ, and how.

    Parameters
    ----------
    p, q : Quaternion or four numbers
        The two quaternions to multiply.

    Attributes
    ----------
    p, q, pq, qp : Quaternion
        The factors and both products.
    pq_bars, qp_bars : matplotlib BarContainer
        The bars; each bar's height is one component.

    Examples
    --------
    >>> from quatlesson import i, j
    >>> view = ProductsView(i, j)
    >>> print(view.pq, view.qp)
    k -k
    >>> view.close()
    """

    def __init__(self, p: object, q: object) -> None:
        self.figure = new_figure((5.0, 3.2))
        self.ax = self.figure.add_subplot()
        places = np.arange(4)
        self.pq_bars = self.ax.bar(
            places - 0.2, np.zeros(4), 0.4, color=ROTATED_COLOUR, label="p q"
        )
        self.qp_bars = self.ax.bar(
            places + 0.2, np.zeros(4), 0.4, color=ROTATION_AXIS_COLOUR, label="q p"
        )
        self.ax.set_xticks(places, COMPONENT_NAMES)
        for tick, colour in zip(self.ax.get_xticklabels()[1:], AXIS_COLOURS.values()):
            tick.set_color(colour)  # i, j, k go with the x, y, z axes
        self.ax.axhline(0, color="black", linewidth=0.8)
        self.ax.set_xlabel("component (coefficient of 1, i, j, k)")
        self.ax.set_ylabel("value")
        self.ax.yaxis.set_major_locator(MaxNLocator(5, integer=True))
        self.ax.legend(loc="upper right")
        self.figure.tight_layout()
        self.update(p, q)

    def update(self, p: object, q: object) -> None:
        """Show the products of new factors ``p`` and ``q``."""
        self.p = _as_quaternion(p, "p")
        self.q = _as_quaternion(q, "q")
        self.pq = self.p * self.q
        self.qp = self.q * self.p
        for bars, product in ((self.pq_bars, self.pq), (self.qp_bars, self.qp)):
            for bar, value in zip(bars, product):
                bar.set_height(float(value))
        largest = max(1.0, *(abs(float(c)) for c in (*self.pq, *self.qp)))
        self.ax.set_ylim(-1.2 * largest, 1.2 * largest)
        same = "the same" if self.pq == self.qp else "different"
        self.ax.set_title(f"p q and q p are {same}")

    def readout(self) -> str:
        """p, q, both products, and their difference p q − q p."""
        return (
            f"p = {self.p}\nq = {self.q}\n"
            f"p q = {self.pq}\nq p = {self.qp}\n"
            f"p q - q p = {self.pq - self.qp}"
        )


def products_frame(p: object, q: object) -> ProductsView:
    """One frame of the products view for ``p`` and ``q``.

    Examples
    --------
    >>> view = products_frame((1, 2, 0, 0), (3, 0, 4, 0))
    >>> print(view.readout())
    p = 1 + 2i
    q = 3 + 4j
    p q = 3 + 6i + 4j + 8k
    q p = 3 + 6i + 4j - 8k
    p q - q p = 16k
    >>> view.close()
    """
    return ProductsView(p, q)


def products_widget(
    p: object = (1, 2, 0, 0), q: object = (3, 0, 4, 0), limit: int = 5
) -> widgets.VBox:
    """Eight sliders (the whole-number components of p and q) and both products.

    Examples
    --------
    >>> box = products_widget()
    >>> print(box.view.pq)
    3 + 6i + 4j + 8k
    >>> box.view.close()
    """
    p = _as_quaternion(p, "p")
    q = _as_quaternion(q, "q")
    controls = {}
    for name, quaternion in (("p", p), ("q", q)):
        for part, value in zip(COMPONENT_NAMES, quaternion):
            controls[f"{name}{part}"] = integer_slider(
                f"{name}: {part}" if part == "1" else part, int(value), -limit, limit
            )
    rows = widgets.VBox(
        [widgets.HBox([controls[f"{name}{part}"] for part in COMPONENT_NAMES]) for name in "pq"]
    )

    def to_quaternions(**values: int) -> dict:
        return {
            name: Quaternion(*(values[f"{name}{part}"] for part in COMPONENT_NAMES))
            for name in "pq"
        }

    return interactive_view(ProductsView(p, q), controls, convert=to_quaternions, layout=rows)
