"""Exercises of notebook 02 beyond the lecture page's own: Hamilton's ijk, and the
inverse of a quaternion.

Examples
--------
>>> from quatlesson.exercises import check
>>> check("ijk-product", -1).correct
True
>>> check("inverse-q1", (0.2, -0.4, 0, 0)).correct
True
"""

from __future__ import annotations

import math

from quatlesson.exercises.answers import close, find_mistake, mistake, read_quaternion
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import exercise
from quatlesson.quaternion import Quaternion, i, j, k

# ----- ijk-product -------------------------------------------------------------------------

MISTAKES_IJK = [
    (
        Quaternion(1),
        mistake(
            "+1, from ij = -k (the JPL convention)",
            "Check the first step: with Hamilton's rules (this course's) i j = k, not -k, and "
            "then k k = k² = -1.",
        ),
    ),
    (
        k,
        mistake("i j alone", "i j = k is the first step; the product still needs the k."),
    ),
    (
        -k,
        mistake("j i, or i j with the sign flipped", "i j = k: the cycle i → j → k is positive."),
    ),
    (
        Quaternion(0),
        mistake("zero", "No product of units is zero: each of i, j, k has length 1."),
    ),
]


@exercise(
    "ijk-product",
    task="Compute the product i j k (the rule Hamilton carved in the stone of Brougham Bridge).",
    accepts="-1, as a number, a Quaternion or text '-1'",
    mistakes="+1 (ij = -k, JPL's convention, used); k (i j alone); -k; 0",
)
def judge_ijk_product(answer: object) -> Feedback:
    """Judge the product ijk."""
    q = read_quaternion(answer, "the product i j k")
    if isinstance(q, Feedback):
        return q
    if close(q, i * j * k):
        return Feedback(
            True,
            "(i j) k = k k = -1, and i (j k) = i i = -1 too: the product is associative. "
            "With i² = j² = k² = -1 this is Hamilton's whole rule.",
        )
    return find_mistake(
        q,
        MISTAKES_IJK,
        otherwise=Feedback(
            False, "Not ijk. Multiply two at a time: first i j (a unit), then that times k."
        ),
    )


# ----- inverse-q1 --------------------------------------------------------------------------

Q1 = Quaternion(1, 2, 0, 0)
INVERSE_Q1 = Q1.conjugate() / Q1.norm_squared()

MISTAKES_INVERSE = [
    (
        Q1.conjugate(),
        mistake(
            "the conjugate q1*",
            "q1 q1* = |q1|² = 5, not 1: divide the conjugate by |q1|².",
        ),
    ),
    (
        Q1.conjugate() / math.sqrt(5),
        mistake(
            "the conjugate divided by |q1|",
            "q1 q1* = |q1|², so divide by |q1|² = 5, the norm squared, not by |q1| = √5.",
        ),
    ),
    (
        Q1 / Q1.norm_squared(),
        mistake(
            "q1 divided by |q1|²",
            "The inverse uses the conjugate: q1⁻¹ = q1* / |q1|², with the sign of i flipped.",
        ),
    ),
    (
        Quaternion(1, 0.5, 0, 0),
        mistake(
            "one over each component",
            "Quaternions are not divided component by component. Use q1⁻¹ = q1* / |q1|², "
            "so that q1 q1⁻¹ = q1 q1* / |q1|² = 1.",
        ),
    ),
    (-Q1, mistake("-q1", "The negative undoes an addition, not a product: q1 (-q1) = -q1².")),
]


@exercise(
    "inverse-q1",
    task="Compute the inverse of q1 = 1 + 2i: the quaternion q1⁻¹ with q1 q1⁻¹ = 1.",
    accepts="q1* / |q1|² = (0.2, -0.4, 0, 0), as a Quaternion, 4 numbers or text '0.2 - 0.4i'",
    mistakes="the conjugate not divided; divided by |q1| instead of |q1|²; q1 instead of "
    "its conjugate; one over each component; -q1",
)
def judge_inverse_q1(answer: object) -> Feedback:
    """Judge the inverse of q1."""
    q = read_quaternion(answer, "the inverse of q1")
    if isinstance(q, Feedback):
        return q
    if close(q, INVERSE_Q1):
        return Feedback(
            True,
            "q1⁻¹ = q1* / |q1|² = (1 - 2i)/5 = 0.2 - 0.4i, and q1 q1⁻¹ = (1 + 4)/5 = 1.",
        )
    return find_mistake(
        q,
        MISTAKES_INVERSE,
        otherwise=Feedback(
            False,
            "Not the inverse. Check your answer: q1 times it should give 1. Start from the "
            "conjugate q1* and think about what q1 q1* is.",
        ),
    )
