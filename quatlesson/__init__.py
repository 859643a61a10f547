"""quatlesson: the helper package of the quaternion course.

The core, imported here, is light (numpy only)::

    from quatlesson import Quaternion, i, j, k, isclose, slerp

The plotting, widget and exercise modules load matplotlib and ipywidgets only when
you import them: ``quatlesson.plotting``, ``quatlesson.widgets``, ``quatlesson.exercises``.
"""

from quatlesson.quaternion import (
    MATRIX_TOLERANCE,
    UNIT_TOLERANCE,
    Quaternion,
    i,
    isclose,
    j,
    k,
    same_rotation,
    slerp,
)

__all__ = [
    "MATRIX_TOLERANCE",
    "UNIT_TOLERANCE",
    "Quaternion",
    "i",
    "isclose",
    "j",
    "k",
    "same_rotation",
    "slerp",
]
