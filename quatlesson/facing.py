"""Is a frame of the F seen face-on or edge-on? The angle between its front and the camera.

A 3D figure shows the scene from one direction. A frame in which the F's board points its
edge at the camera shows a thin strip, not an F, so a notebook that prints one frame of an
animation picks one where the F faces the camera. :func:`facing_angle` says how squarely.

Examples
--------
>>> from quatlesson import Quaternion
>>> round(facing_angle(Quaternion(1.0, 0.0, 0.0, 0.0)), 1)
41.4
"""

from __future__ import annotations

import math

import numpy as np

from quatlesson.quaternion import Quaternion, _number

#: matplotlib's default 3D view, in degrees, which every figure of the course uses.
DEFAULT_ELEVATION = 30.0
DEFAULT_AZIMUTH = -60.0

#: The outward normal of the F's front (orange) face before it is turned: the F of
#: :func:`quatlesson.plotting.letter_f_solid` is read from the side y < 0.
FRONT_NORMAL = (0.0, -1.0, 0.0)


def line_of_sight(
    elevation: float = DEFAULT_ELEVATION, azimuth: float = DEFAULT_AZIMUTH
) -> np.ndarray:
    """The unit vector from the middle of a 3D figure towards its camera.

    matplotlib places the camera at ``elevation`` degrees above the x-y plane and
    ``azimuth`` degrees round the z axis from x (``ax.elev`` and ``ax.azim``).

    Examples
    --------
    >>> line_of_sight(90, 0).round(6) + 0.0
    array([0., 0., 1.])
    """
    elevation = math.radians(_number(elevation, "elevation", "an angle in degrees"))
    azimuth = math.radians(_number(azimuth, "azimuth", "an angle in degrees"))
    return np.array(
        [
            math.cos(elevation) * math.cos(azimuth),
            math.cos(elevation) * math.sin(azimuth),
            math.sin(elevation),
        ]
    )


def facing_angle(
    q: Quaternion, elevation: float = DEFAULT_ELEVATION, azimuth: float = DEFAULT_AZIMUTH
) -> float:
    """The angle, in degrees, between the F's front turned by ``q`` and the camera.

    0° means the front is seen face-on, 90° that the F is seen edge-on (a thin strip),
    180° that its back (brown) is seen face-on. Anything well away from 90° shows the F.

    Parameters
    ----------
    q : Quaternion
        The unit quaternion the F is turned by.
    elevation, azimuth : float
        The camera's direction in degrees, as ``ax.elev`` and ``ax.azim`` of the figure.

    Examples
    --------
    Seen from the +x side, the upright F shows its edge; a quarter turn about z shows
    its front:

    >>> round(facing_angle(Quaternion(1.0, 0.0, 0.0, 0.0), elevation=0, azimuth=0), 6)
    90.0
    >>> quarter_turn = Quaternion.from_axis_angle((0, 0, 1), 90, degrees=True)
    >>> round(facing_angle(quarter_turn, elevation=0, azimuth=0), 6)
    0.0
    """
    if not isinstance(q, Quaternion):
        raise TypeError(f"facing_angle needs a Quaternion, got {type(q).__name__}")
    front = q.rotate(FRONT_NORMAL)
    cosine = float(np.clip(front @ line_of_sight(elevation, azimuth), -1.0, 1.0))
    return math.degrees(math.acos(cosine))
