"""The view of notebook 08: one increment ``Δ`` applied in a game or robot loop, in the
object's own axes (``q ← q Δ``) beside the world's axes (``q ← Δ q``).

The object is first tilted by ``tilt`` degrees about the world x axis; then ``Δ`` turns it
by ``turn`` degrees about z. On the left, z is the object's own z axis (a "local"
increment: what a gyroscope, a joystick's yaw or a robot's wheel speeds give); on the
right, the world's z axis (a "global" increment). ``increments_frame(tilt, turn)`` draws one
frame; ``increments_widget()`` puts it behind two sliders.
"""

from __future__ import annotations

import ipywidgets as widgets
import numpy as np

from quatlesson.plotting import (
    ROTATION_AXIS_COLOUR,
    Arrow3D,
    RotationScene,
    draw_solid,
    set_description,
)
from quatlesson.quaternion import Quaternion
from quatlesson.widgets._frame import FrameView, angle_slider, interactive_view
from quatlesson.widgets.composition import PANEL_LIMIT, _sparse, _three_d_axes
from quatlesson.widgets.rotation import format_point

Z_AXIS = np.array([0.0, 0.0, 1.0])

#: The axes an increment may turn about, by name.
AXIS_NAMES = {name: direction for name, direction in zip("xyz", np.eye(3))}

#: How far each increment's axis is drawn from the origin: to the edge of the panel.
AXIS_REACH = PANEL_LIMIT

#: The camera (elevation, azimuth in degrees): from the side, so that the tilted own z
#: axis, in the y-z plane, is seen at its full length rather than end on.
CAMERA = (15.0, 15.0)


class IncrementsView(FrameView):
    """The F tilted about x, then turned about z (or ``turn_axis``): its own (left) or the
    world's (right).

    The faint F is the tilted start; the purple arrow is the line the increment turns
    about, drawn in world coordinates (on the left ``q_start`` applied to z), from one edge
    of the panel to the other, so that it sticks out of the F.

    Parameters
    ----------
    tilt : float
        The first turn, about the world x axis, in degrees.
    turn : float
        The increment ``Δ``: a turn about z, in degrees.
    turn_axis : {"z", "y", "x"}
        The axis of the increment, by name (notebook 04 turns about y).

    Attributes
    ----------
    start, increment : Quaternion
        ``q_start`` (the tilt) and ``Δ`` (the turn about z).
    local, world : Quaternion
        ``q_start Δ`` and ``Δ q_start``.
    local_scene, world_scene : RotationScene
        The two panels.

    Examples
    --------
    >>> view = IncrementsView(90, 90)
    >>> print(view.local)
    0.5 + 0.5i - 0.5j + 0.5k
    >>> print(view.world)
    0.5 + 0.5i + 0.5j + 0.5k
    >>> view.close()
    """

    def __init__(self, tilt: float = 60.0, turn: float = 90.0, turn_axis: str = "z") -> None:
        if turn_axis not in AXIS_NAMES:
            raise ValueError(f"turn_axis must be one of 'x', 'y', 'z', got {turn_axis!r}")
        self.axis_name, self.turn_axis = turn_axis, AXIS_NAMES[turn_axis]
        self.figure, left, right = _three_d_axes((8.5, 4.4))
        identity = Quaternion(1.0, 0.0, 0.0, 0.0)
        self.local_scene = RotationScene(identity, show_axis=False, ax=left, limit=PANEL_LIMIT)
        self.world_scene = RotationScene(identity, show_axis=False, ax=right, limit=PANEL_LIMIT)
        _sparse(self.local_scene, self.world_scene)
        solid = self.local_scene.solid
        self.start_artists = [
            draw_solid(scene.ax, solid, identity, alpha=0.15)
            for scene in (self.local_scene, self.world_scene)
        ]
        # Each increment's axis is a whole line through the F: dashed behind the origin, an
        # arrow in front, reaching past the F (which fits in a ball of radius 0.9) to the
        # edge of the panel, so its tip is never hidden inside the F.
        self.local_axis, self.world_axis = (
            Arrow3D(ax, Z_AXIS, color=ROTATION_AXIS_COLOUR, label=label, linewidth=3)
            for ax, label in ((left, f"own {turn_axis}"), (right, f"world's {turn_axis}"))
        )
        self.axis_lines = [
            ax.plot([], [], [], "--", color=ROTATION_AXIS_COLOUR, linewidth=2)[0]
            for ax in (left, right)
        ]
        for scene in (self.local_scene, self.world_scene):
            scene.ax.view_init(*CAMERA)
        self.update(tilt, turn)

    def update(self, tilt: float, turn: float) -> None:
        """Tilt by ``tilt`` degrees about x, then turn by ``turn`` degrees about z (or the
        view's ``turn_axis``)."""
        self.tilt, self.turn = float(tilt), float(turn)
        self.start = Quaternion.from_axis_angle((1, 0, 0), tilt, degrees=True)
        self.increment = Quaternion.from_axis_angle(self.turn_axis, turn, degrees=True)
        self.local = self.start * self.increment
        self.world = self.increment * self.start
        for artist in self.start_artists:
            artist.set_rotation(self.start)
        self.local_scene.update(self.local)
        self.world_scene.update(self.world)
        for arrow, line, axis in zip(
            (self.local_axis, self.world_axis),
            self.axis_lines,
            (self.start.rotate(self.turn_axis), self.turn_axis),
        ):
            arrow.set_vector(AXIS_REACH * axis)
            line.set_data_3d(*np.outer([-AXIS_REACH, 0.0], axis).T)
        name, own = self.axis_name, format_point(self.start.rotate(self.turn_axis), 2)
        self.local_scene.ax.set_title(f"q ← q Δ: {self.turn:.0f}° about its own {name}")
        self.world_scene.ax.set_title(f"q ← Δ q: {self.turn:.0f}° about the world's {name}")
        start = f"The faint F is turned {self.tilt:.0f}° about x"
        for scene, words in (
            (self.local_scene, f"then {self.turn:.0f}° about its own {name} axis, now along {own}"),
            (self.world_scene, f"then {self.turn:.0f}° about the world's {name} axis"),
        ):
            set_description(scene.ax, f"{start}; {words} (purple). {scene.description()}")

    def readout(self) -> str:
        """The start, the increment, both products, and where the F's own z axis points."""
        own_z_local = self.local.rotate(Z_AXIS)
        own_z_world = self.world.rotate(Z_AXIS)
        return (
            f"q_start = {self.start}   ({self.tilt:.0f}° about x)\n"
            f"Δ = {self.increment}   ({self.turn:.0f}° about {self.axis_name})\n"
            f"local,  q_start Δ = {self.local}   its own z → {format_point(own_z_local)}\n"
            f"global, Δ q_start = {self.world}   its own z → {format_point(own_z_world)}"
        )


def increments_frame(tilt: float, turn: float, turn_axis: str = "z") -> IncrementsView:
    """One frame of the local-versus-global view (angles in degrees).

    Examples
    --------
    >>> view = increments_frame(90, 90)
    >>> print(view.readout())
    q_start = 0.707107 + 0.707107i   (90° about x)
    Δ = 0.707107 + 0.707107k   (90° about z)
    local,  q_start Δ = 0.5 + 0.5i - 0.5j + 0.5k   its own z → (0.000, -1.000, 0.000)
    global, Δ q_start = 0.5 + 0.5i + 0.5j + 0.5k   its own z → (1.000, 0.000, 0.000)
    >>> view.close()
    """
    return IncrementsView(tilt, turn, turn_axis)


def increments_widget(tilt: float = 60.0, turn: float = 90.0) -> widgets.VBox:
    """Two sliders, the tilt about x and the increment about z, and both ways of applying it.

    Examples
    --------
    >>> box = increments_widget()
    >>> print(box.view.increment)
    0.707107 + 0.707107k
    >>> box.view.close()
    """
    view = IncrementsView(tilt, turn)
    controls = {
        "tilt": angle_slider("tilt about x (°)", tilt),
        "turn": angle_slider("increment Δ about z (°)", turn),
    }
    return interactive_view(view, controls)
