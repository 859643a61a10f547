"""The 3-sphere view of notebook 06: a rotation of the F beside its point on the sphere.

Left, the F turned by ``angle`` about an axis (azimuth, elevation, as in notebook 03's
view). Right, the same rotation as a point of the 3-sphere, flattened into space by
stereographic projection (:mod:`quatlesson.sphere`): the origin is ``1`` (no turn), the
grey unit sphere holds the half turns, with ``i``, ``j``, ``k`` at the ends of the x, y, z
axes. The orange dot is ``q``, the hollow grey one ``−q`` (the same orientation, in the
opposite direction); the purple line is the path of the turn from 0° up to ``angle``.
Turn the angle past 360°: the F is back where it started, but the point is at ``−q``;
only at 720° does the path close into a loop.

``sphere_frame(angle, azimuth, elevation)`` draws one frame (testable, printable);
``sphere_widget()`` puts it behind three sliders.
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from quatlesson.animation import angle_frames
from quatlesson.plotting import (
    AXIS_COLOURS,
    ORIGINAL_COLOUR,
    ROTATED_COLOUR,
    ROTATION_AXIS_COLOUR,
    RotationScene,
    new_figure,
    set_description,
    space_axes,
)
from quatlesson.quaternion import Quaternion
from quatlesson.sphere import great_circle, inside_box, stereographic, stereographic_path
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view
from quatlesson.widgets.rotation import axis_from_angles, format_point

#: How far the sphere picture reaches along each axis.
SPHERE_LIMIT = 2.5

#: The steps of the drawn path, per 360°.
PATH_STEPS_PER_TURN = 72


def _unit_sphere_lines(ax: object) -> None:
    """Three great circles of the unit sphere (the half turns), faint, as its outline."""
    s = np.linspace(0.0, 2 * np.pi, 41)
    zero = np.zeros_like(s)
    for x, y, z in ((np.cos(s), np.sin(s), zero), (np.cos(s), zero, np.sin(s))):
        ax.plot(x, y, z, "-", color="#bbbbbb", linewidth=0.8)
    ax.plot(zero, np.cos(s), np.sin(s), "-", color="#bbbbbb", linewidth=0.8)


def _label_units(ax: object) -> None:
    """1 at the origin, and i, j, k at the ends of the axes, in the axes' colours."""
    ax.plot([0], [0], [0], "o", color="black", markersize=4)
    ax.text(0.08, 0.08, 0.08, "1", color="black")
    for name, end, colour in (
        ("i", (1, 0, 0), AXIS_COLOURS["x"]),
        ("j", (0, 1, 0), AXIS_COLOURS["y"]),
        ("k", (0, 0, 1), AXIS_COLOURS["z"]),
    ):
        ax.plot(*([0, value] for value in end), "-", color=colour, linewidth=1.5)
        ax.plot(*([value] for value in end), "o", color=colour, markersize=4)
        ax.text(*(1.12 * np.array(end)), name, color=colour, fontweight="bold")


class SphereView(FrameView):
    """The F turned by ``angle`` about an axis, beside ``q`` and ``−q`` on the 3-sphere.

    Parameters
    ----------
    angle : float
        The angle in degrees, from −720 to 720.
    azimuth, elevation : float
        The axis direction in degrees (see :func:`~quatlesson.widgets.rotation.axis_from_angles`).

    Attributes
    ----------
    q : Quaternion
        The rotation, ``cos(θ/2) + sin(θ/2) a``.
    point, opposite : ndarray or None
        Where ``q`` and ``−q`` land (None for the one that is ``−1``, at infinity).
    path : ndarray
        The projected path of the turn from 0° to ``angle`` (NaN where it leaves the picture).

    Examples
    --------
    >>> view = SphereView(180, 0, 0)
    >>> view.point.round(6) + 0.0, view.opposite.round(6) + 0.0
    (array([1., 0., 0.]), array([-1.,  0.,  0.]))
    >>> view.close()
    """

    def __init__(self, angle: float = 120.0, azimuth: float = 30.0, elevation: float = 30.0):
        self.figure = new_figure((9.0, 4.6))
        left = self.figure.add_subplot(1, 2, 1, projection="3d")
        self.ax = self.figure.add_subplot(1, 2, 2, projection="3d")
        self.scene = RotationScene(Quaternion(1.0), show_original=True, ax=left)
        space_axes(limit=SPHERE_LIMIT, title="", ax=self.ax)
        self.ax.set_xlabel("i (x)", color=AXIS_COLOURS["x"])
        self.ax.set_ylabel("j (y)", color=AXIS_COLOURS["y"])
        self.ax.set_zlabel("k (z)", color=AXIS_COLOURS["z"])
        _unit_sphere_lines(self.ax)
        _label_units(self.ax)
        (self.path_line,) = self.ax.plot([], [], [], "-", color=ROTATION_AXIS_COLOUR, linewidth=2)
        (self.q_dot,) = self.ax.plot([], [], [], "o", color=ROTATED_COLOUR, markersize=9)
        (self.minus_dot,) = self.ax.plot(
            [], [], [], "o", markerfacecolor="none", color=ORIGINAL_COLOUR, markersize=9
        )
        self.update(angle, azimuth, elevation)

    def update(self, angle: float, azimuth: float, elevation: float) -> None:
        """Turn to ``angle`` about the axis (azimuth, elevation), all in degrees."""
        self.angle_degrees, self.azimuth, self.elevation = float(angle), azimuth, elevation
        self.axis = axis_from_angles(azimuth, elevation)
        self.q = Quaternion.from_axis_angle(self.axis, self.angle_degrees, degrees=True)
        steps = max(2, int(abs(self.angle_degrees) / 360 * PATH_STEPS_PER_TURN) + 1)
        turn = angle_frames(self.axis, np.linspace(0, self.angle_degrees, steps), degrees=True)
        self.path = inside_box(stereographic_path(turn, limit=4 * SPHERE_LIMIT), SPHERE_LIMIT)
        self.point, self.opposite = _projected(self.q), _projected(-self.q)
        self.path_line.set_data_3d(*self.path.T)
        for dot, point in ((self.q_dot, self.point), (self.minus_dot, self.opposite)):
            shown = point if point is not None and np.abs(point).max() <= SPHERE_LIMIT else None
            dot.set_data_3d(*([[], [], []] if shown is None else [[value] for value in shown]))
        self.scene.update(self.q, axis_angle=(self.axis, self.angle_degrees))
        self.ax.set_title(f"q on the 3-sphere, projected: {self.angle_degrees:.0f}°")
        set_description(self.ax, self._sphere_words())

    def _sphere_words(self) -> str:
        """The right panel in words: where q and -q land."""
        where = [_where(name, point) for name, point in (("q", self.point), ("−q", self.opposite))]
        return (
            f"q on the 3-sphere, projected, after {self.angle_degrees:.0f}°: the path of the "
            f"turn from 1 at the origin, {where[0]} (filled dot), {where[1]} (hollow dot)."
        )

    def readout(self) -> str:
        """q and −q, where each lands, and how far from the origin."""
        lines = [
            f"θ = {self.angle_degrees:.0f}° about a = {format_point(self.axis)}:  q = {self.q}"
        ]
        for name, point in (("q", self.point), ("-q", self.opposite)):
            if point is None:
                lines.append(f"{name:>2} = -1 lands at infinity (the point projected from)")
            else:
                off = ", off the picture" if np.abs(point).max() > SPHERE_LIMIT else ""
                lines.append(
                    f"{name:>2} lands at {format_point(point)}, "
                    f"{np.linalg.norm(point):.3f} from the origin{off}"
                )
        return "\n".join(lines)


def _where(name: str, point: np.ndarray | None) -> str:
    """Where a point of the sphere view lands, in words, saying when it is off the picture."""
    if point is None:
        return f"{name} at infinity"
    if np.abs(point).max() > SPHERE_LIMIT:
        return f"{name} off the picture at {format_point(point, 2)} (the path runs to the edge)"
    return f"{name} at {format_point(point, 2)}"


def _projected(q: Quaternion) -> np.ndarray | None:
    try:
        return stereographic(q)
    except ValueError:  # q = -1: at infinity
        return None


def sphere_frame(angle: float, azimuth: float = 30.0, elevation: float = 30.0) -> SphereView:
    """One frame of the 3-sphere view (angles in degrees).

    Examples
    --------
    >>> view = sphere_frame(90, 0, 90)
    >>> print(view.readout())
    θ = 90° about a = (0.000, 0.000, 1.000):  q = 0.707107 + 0.707107k
     q lands at (0.000, 0.000, 0.414), 0.414 from the origin
    -q lands at (0.000, 0.000, -2.414), 2.414 from the origin
    >>> view.close()
    """
    return SphereView(angle, azimuth, elevation)


def sphere_widget(
    angle: float = 120.0, azimuth: float = 30.0, elevation: float = 30.0
) -> widgets.VBox:
    """Sliders for the angle (−720° to 720°) and the axis, turning the F and its point."""
    controls = {
        "angle": angle_slider("angle θ (°)", angle, -720, 720, 5),
        "azimuth": angle_slider("axis azimuth (°)", azimuth, -180, 180, 5),
        "elevation": angle_slider("axis elevation (°)", elevation, -90, 90, 5),
    }
    return interactive_view(SphereView(angle, azimuth, elevation), controls)


#: Line styles for the named paths of :func:`sphere_picture`, in order.
PICTURE_STYLES = (
    (ROTATION_AXIS_COLOUR, "-"),
    ("#8c564b", "--"),
    ("#333333", ":"),
    ("#17becf", "-."),
)


def sphere_picture(
    paths: dict[str, list[Quaternion]],
    points: dict[str, Quaternion] | None = None,
    title: str = "unit quaternions, projected",
    great_circles: dict[str, tuple[Quaternion, Quaternion]] | None = None,
):
    """Paths and points of the 3-sphere, projected, on the unit sphere of half turns.

    Parameters
    ----------
    paths : dict of name -> list of Quaternion
        Each drawn as a line (broken where it nears ``−1``, cut at the picture's edge),
        named in the legend.
    points : dict of name -> Quaternion, optional
        Each drawn as a dot with its name beside it (left out if it lands off the picture).
    great_circles : dict of name -> (q0, q1), optional
        The whole great circle through ``q0`` and ``q1`` (the circle slerp from ``q0`` to
        ``q1`` runs along), drawn thin and dashed in the colour of the first path.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from quatlesson.animation import angle_frames
    >>> figure = sphere_picture({"turn": angle_frames((0, 0, 1), [0, 90])}, {"q": Quaternion(1.0)})
    >>> figure.axes[0].get_legend().get_texts()[0].get_text()
    'turn'
    >>> import matplotlib.pyplot as plt; plt.close(figure)
    """
    if len(paths) > len(PICTURE_STYLES):
        raise ValueError(f"at most {len(PICTURE_STYLES)} paths fit one picture, got {len(paths)}")
    ax = space_axes(limit=PICTURE_LIMIT, title=title, figsize=(5.2, 5.2))
    _unit_sphere_lines(ax)
    _label_units(ax)
    for name, (q0, q1) in (great_circles or {}).items():
        ax.plot(
            *_cut(great_circle(q0, q1)).T, "--", color=PICTURE_STYLES[0][0], linewidth=1, label=name
        )
    for (name, frames), (colour, style) in zip(paths.items(), PICTURE_STYLES):
        ax.plot(*_cut(frames).T, style, color=colour, linewidth=2.5, label=name)
    for name, q in (points or {}).items():
        point = stereographic(q)
        if np.abs(point).max() > PICTURE_LIMIT:
            continue
        ax.scatter(*([value] for value in point), color=ROTATED_COLOUR, s=30)
        ax.text(*_label_place(point), name, color="black", fontweight="bold")
    ax.legend(loc="upper left", fontsize=8)
    return ax.figure


#: How far :func:`sphere_picture` reaches along each axis (a great circle through two
#: quarter turns reaches 2.73 from the origin).
PICTURE_LIMIT = 3.0


def _cut(frames: list[Quaternion]) -> np.ndarray:
    """The projected path of ``frames``, cut at the edge of :func:`sphere_picture`."""
    return inside_box(stereographic_path(frames, limit=4 * PICTURE_LIMIT), PICTURE_LIMIT)


def _label_place(point: np.ndarray) -> np.ndarray:
    """Where a point's name goes: outwards from the origin, off the paths through it."""
    distance = float(np.linalg.norm(point))
    outwards = point / distance if distance > 1e-9 else np.array([1.0, 1.0, 1.0]) / np.sqrt(3)
    return np.clip(point + 0.3 * outwards + (0, 0, 0.15), -PICTURE_LIMIT, PICTURE_LIMIT)
