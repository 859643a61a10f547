"""The exercises of notebook 00: the dot and cross products of u = (1, 2, 3), v = (4, 5, 6).

Examples
--------
>>> from quatlesson.exercises import check
>>> check("dot-product", 32).correct
True
>>> check("cross-product", (3, -6, 3)).correct
False
"""

from __future__ import annotations

import numpy as np

from quatlesson.exercises.answers import (
    expected,
    find_mistake,
    mistake,
    read_number,
    read_vector3,
    read_whole_number,
    verdict,
)
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise

U = np.array([1.0, 2.0, 3.0])
V = np.array([4.0, 5.0, 6.0])

_PART_BY_PART = U * V  # (4, 10, 18): multiplied, but not added up

# ----- dot-product -------------------------------------------------------------------------


MISTAKES_DOT = [
    (
        _PART_BY_PART,
        mistake(
            "the products part by part, not yet added up",
            "The dot product is one number: multiply the matching parts, then add them.",
        ),
    ),
    (
        U + V,
        mistake(
            "the sum u + v",
            "The dot product multiplies the matching parts and adds the three products: "
            "one number.",
        ),
    ),
    (
        np.cross(U, V),
        mistake(
            "the cross product",
            "The dot product is a number, not a vector: u_x v_x + u_y v_y + u_z v_z.",
        ),
    ),
]


@exercise(
    "dot-product",
    task="Compute the dot product of u = (1, 2, 3) and v = (4, 5, 6).",
    accepts="the number 32",
    mistakes="the products part by part (4, 10, 18) not added up; the cross product given; "
    "the sum u + v",
)
def judge_dot_product(answer: object) -> Feedback:
    """Judge the dot product u · v."""
    vector = read_vector3(answer)
    if not isinstance(vector, Feedback):
        known = find_mistake(vector, MISTAKES_DOT)
        if known is not None:
            return known
        return expected("a number", "12", answer, "a vector: the dot product is one number")
    return verdict(
        read_whole_number(answer, "a whole number (u and v have whole parts)", "12"),
        float(np.dot(U, V)),
        "u · v = 1·4 + 2·5 + 3·6 = 32.",
        [],
        "Not the dot product. Multiply the matching parts of u and v and add the three products.",
    )


# ----- cross-product -----------------------------------------------------------------------

MISTAKES_CROSS = [
    (
        np.cross(V, U),
        mistake(
            "v × u, the product in the other order",
            "Swapping the order of a cross product flips its sign. Start from u: "
            "(u_y v_z - u_z v_y, u_z v_x - u_x v_z, u_x v_y - u_y v_x).",
        ),
    ),
    (
        np.cross(U, V) * (1, -1, 1),
        mistake(
            "the middle component with the wrong sign",
            "The y part is u_z v_x - u_x v_z (the cycle z → x), not u_x v_z - u_z v_x: "
            "each part follows the cycle x → y → z → x.",
        ),
    ),
    (
        _PART_BY_PART,
        mistake(
            "the products part by part",
            "The cross product mixes the parts: its x part uses only the y and z parts of u and v.",
        ),
    ),
]


@exercise(
    "cross-product",
    task="Compute the cross product u × v of u = (1, 2, 3) and v = (4, 5, 6).",
    accepts="the vector (-3, 6, -3)",
    mistakes="v × u, (3, -6, 3): the order reversed; the part-by-part products (4, 10, 18); "
    "the dot product, a number; the middle component's sign",
)
def judge_cross_product(answer: object) -> Feedback:
    """Judge the cross product u × v."""
    if not isinstance(read_number(answer), Feedback):
        return mistake(
            "a single number, such as the dot product",
            "The cross product is a vector of three numbers, perpendicular to u and v.",
        )
    return verdict(
        read_vector3(answer, "a vector (x, y, z)", "(1, 0, 2)"),
        np.cross(U, V),
        "u × v = (2·6 - 3·5, 3·4 - 1·6, 1·5 - 2·4) = (-3, 6, -3), perpendicular to both.",
        MISTAKES_CROSS,
        "Not the cross product. Use (u_y v_z - u_z v_y, u_z v_x - u_x v_z, u_x v_y - u_y v_x), "
        "and check that your answer is perpendicular to u: its dot product with u is 0.",
    )
