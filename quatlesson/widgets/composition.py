"""The views of notebook 04: two rotations one after the other, and the single
quaternion ``q2 q1`` that does both, with its axis and angle.

* ``composition_frame(axis1, angle1, axis2, angle2)`` draws one frame (testable,
  printable): on the left the F after the first rotation, on the right after both,
  with the axis and angle of the combination; ``composition_widget()`` puts it behind
  two axis menus and two angle sliders.
* ``plot_both_orders(q1, q2)`` draws "first q1, then q2" beside "first q2, then q1", to
  show that the order matters.
"""

from __future__ import annotations

from collections.abc import Sequence

import ipywidgets as widgets
import numpy as np
from mpl_toolkits.mplot3d import Axes3D

from quatlesson.plotting import RotationScene, new_figure
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view
from quatlesson.widgets.rotation import format_point, sparse_ticks

#: The axes offered in the widget's menus.
AXES = {
    "x": (1.0, 0.0, 0.0),
    "y": (0.0, 1.0, 0.0),
    "z": (0.0, 0.0, 1.0),
    "(1, 1, 1)": (1.0, 1.0, 1.0),
}

#: How far the axes of the two panels reach (the F fits in the unit ball).
PANEL_LIMIT = 1.3

#: The point whose two journeys the readouts print.
TEST_POINT = (1.0, 0.0, 2.0)


def axis_and_angle_text(q: Quaternion) -> str:
    """``q``'s rotation in words: ``'120.0° about (0.577, 0.577, -0.577)'``, or no turn.

    Examples
    --------
    >>> axis_and_angle_text(Quaternion(0.5, 0.5, 0.5, -0.5))
    '120.0° about (0.577, 0.577, -0.577)'
    >>> axis_and_angle_text(Quaternion(-1.0, 0, 0, 0))
    'no turn (0°)'
    """
    axis, angle = q.to_axis_angle(degrees=True)
    if angle < 1e-9:
        return "no turn (0°)"
    return f"{angle:.1f}° about {format_point(axis)}"


def _read_axis(name: object) -> object:
    """An axis by its name in ``AXES``; anything else is passed on as a direction."""
    if not isinstance(name, str):
        return name
    if name not in AXES:
        raise ValueError(f"unknown axis {name!r}: choose one of {', '.join(AXES)}")
    return AXES[name]


def _three_d_axes(figsize: tuple[float, float]) -> tuple[object, Axes3D, Axes3D]:
    figure = new_figure(figsize)
    left = figure.add_subplot(1, 2, 1, projection="3d")
    right = figure.add_subplot(1, 2, 2, projection="3d")
    return figure, left, right


def _sparse(*scenes: RotationScene) -> None:
    for scene in scenes:
        sparse_ticks(scene.ax, PANEL_LIMIT)


class CompositionView(FrameView):
    """First q1, then q2: the F after q1 (left) and after both (right).

    The right panel draws the single rotation ``q = q2 q1`` from the start: the faint F
    is where it began, the coloured F where both rotations leave it, and the purple axis
    with its angle is the combination's, read off ``q``.

    Parameters
    ----------
    axis1, axis2 : str or three numbers
        The axes, by name (a key of ``AXES``) or as a direction.
    angle1, angle2 : float
        The angles, in degrees.

    Attributes
    ----------
    q1, q2, q : Quaternion
        The two rotations and their composition ``q2 * q1``.
    first, both : RotationScene
        The left panel (turned by q1) and the right one (turned by q).

    Examples
    --------
    >>> view = CompositionView("x", 90, "y", 90)
    >>> print(view.q)
    0.5 + 0.5i + 0.5j - 0.5k
    >>> view.close()
    """

    def __init__(
        self,
        axis1: str | Sequence[float] = "x",
        angle1: float = 90.0,
        axis2: str | Sequence[float] = "y",
        angle2: float = 90.0,
    ) -> None:
        self.figure, left, right = _three_d_axes((8.5, 4.4))
        identity = Quaternion(1.0, 0.0, 0.0, 0.0)
        self.first = RotationScene(identity, show_original=True, ax=left, limit=PANEL_LIMIT)
        self.both = RotationScene(identity, show_original=True, ax=right, limit=PANEL_LIMIT)
        _sparse(self.first, self.both)
        self.update(axis1, angle1, axis2, angle2)

    def update(
        self,
        axis1: str | Sequence[float],
        angle1: float,
        axis2: str | Sequence[float],
        angle2: float,
    ) -> None:
        """Show first ``angle1`` about ``axis1``, then ``angle2`` about ``axis2``."""
        self.names = (str(axis1), str(axis2))
        self.q1 = Quaternion.from_axis_angle(_read_axis(axis1), angle1, degrees=True)
        self.q2 = Quaternion.from_axis_angle(_read_axis(axis2), angle2, degrees=True)
        self.angles = (float(angle1), float(angle2))
        self.q = self.q2 * self.q1
        # The left panel draws q1's axis and angle as set (-90° about x stays so).
        axis = np.asarray(_read_axis(axis1), dtype=float)
        self.first.update(self.q1, axis_angle=(axis / np.linalg.norm(axis), self.angles[0]))
        self.both.update(self.q)
        self.first.ax.set_title(f"first q1: {angle1:.0f}° about {self.names[0]}")
        self.both.ax.set_title(f"then q2: together q2 q1 =\n{axis_and_angle_text(self.q)}")

    def readout(self) -> str:
        """q1, q2, their composition with its axis and angle, and the other order."""
        p = TEST_POINT
        other = self.q1 * self.q2
        return (
            f"q1 = {self.q1}   ({self.angles[0]:.0f}° about {self.names[0]})\n"
            f"q2 = {self.q2}   ({self.angles[1]:.0f}° about {self.names[1]})\n"
            f"first q1, then q2: q2 q1 = {self.q}, {axis_and_angle_text(self.q)}\n"
            f"    p = {format_point(p)} → {format_point(self.q.rotate(p))}\n"
            f"first q2, then q1: q1 q2 = {other}, {axis_and_angle_text(other)}\n"
            f"    p = {format_point(p)} → {format_point(other.rotate(p))}"
        )


def composition_frame(
    axis1: str | Sequence[float], angle1: float, axis2: str | Sequence[float], angle2: float
) -> CompositionView:
    """One frame of the composition view (angles in degrees).

    Examples
    --------
    >>> view = composition_frame("x", 90, "y", 90)
    >>> print(view.readout())
    q1 = 0.707107 + 0.707107i   (90° about x)
    q2 = 0.707107 + 0.707107j   (90° about y)
    first q1, then q2: q2 q1 = 0.5 + 0.5i + 0.5j - 0.5k, 120.0° about (0.577, 0.577, -0.577)
        p = (1.000, 0.000, 2.000) → (0.000, -2.000, -1.000)
    first q2, then q1: q1 q2 = 0.5 + 0.5i + 0.5j + 0.5k, 120.0° about (0.577, 0.577, 0.577)
        p = (1.000, 0.000, 2.000) → (2.000, 1.000, 0.000)
    >>> view.close()
    """
    return CompositionView(axis1, angle1, axis2, angle2)


def composition_widget(
    axis1: str = "x", angle1: float = 90.0, axis2: str = "y", angle2: float = 90.0
) -> widgets.VBox:
    """Two rotations (an axis menu and an angle slider each) and their composition.

    Examples
    --------
    >>> box = composition_widget()
    >>> print(box.view.q)
    0.5 + 0.5i + 0.5j - 0.5k
    >>> box.view.close()
    """
    view = CompositionView(axis1, angle1, axis2, angle2)
    menu_style = {
        "style": {"description_width": "initial"},
        "layout": widgets.Layout(width="160px"),
    }
    controls = {
        "axis1": widgets.Dropdown(
            options=list(AXES), value=axis1, description="q1 axis", **menu_style
        ),
        "angle1": angle_slider("q1 angle (°)", angle1),
        "axis2": widgets.Dropdown(
            options=list(AXES), value=axis2, description="q2 axis", **menu_style
        ),
        "angle2": angle_slider("q2 angle (°)", angle2),
    }
    rows = widgets.VBox(
        [
            widgets.HBox([controls["axis1"], controls["angle1"]]),
            widgets.HBox([controls["axis2"], controls["angle2"]]),
        ]
    )
    return interactive_view(view, controls, layout=rows)


class BothOrders:
    """ "First q1, then q2" beside "first q2, then q1": the F turned by ``q2 q1`` (left)
    and by ``q1 q2`` (right), each panel with its combination's axis and angle.

    Attributes
    ----------
    figure
        The matplotlib figure.
    left, right : RotationScene
        The two panels; ``left.q`` is ``q2 * q1`` and ``right.q`` is ``q1 * q2``.
    """

    def __init__(self, q1: Quaternion, q2: Quaternion, name1: str, name2: str) -> None:
        self.figure, left_ax, right_ax = _three_d_axes((8.5, 4.4))
        self.left = RotationScene(q2 * q1, show_original=True, ax=left_ax, limit=PANEL_LIMIT)
        self.right = RotationScene(q1 * q2, show_original=True, ax=right_ax, limit=PANEL_LIMIT)
        _sparse(self.left, self.right)
        self.left.ax.set_title(f"first {name1}, then {name2}:\n{axis_and_angle_text(self.left.q)}")
        self.right.ax.set_title(
            f"first {name2}, then {name1}:\n{axis_and_angle_text(self.right.q)}"
        )


def plot_both_orders(
    q1: Quaternion, q2: Quaternion, name1: str = "q1", name2: str = "q2"
) -> BothOrders:
    """Draw the two orders of two rotations side by side.

    Examples
    --------
    >>> qx = Quaternion.from_axis_angle((1, 0, 0), 90, degrees=True)
    >>> qy = Quaternion.from_axis_angle((0, 1, 0), 90, degrees=True)
    >>> orders = plot_both_orders(qx, qy, "x", "y")
    >>> orders.left.ax.get_title()
    'first x, then y:\\n120.0° about (0.577, 0.577, -0.577)'
    >>> import matplotlib.pyplot as plt; plt.close(orders.figure)
    """
    return BothOrders(q1, q2, name1, name2)


__all__ = [
    "AXES",
    "BothOrders",
    "CompositionView",
    "axis_and_angle_text",
    "composition_frame",
    "composition_widget",
    "plot_both_orders",
]
