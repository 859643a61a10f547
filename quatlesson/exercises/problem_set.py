"""The problem set of notebook 09: problems that mix the whole course.

Each problem has a checker registered under an id ``ps-...``: the judge of its variants
(:mod:`quatlesson.exercises.variants.problem_set_judges`) on the notebook's own numbers, the
fixed variant (seed 0), so a student's own variant and the notebook's are judged by one
code path, naming the same mistakes. A judge knows the right answer and the answers the
classic slips produce (each computed the way the slip computes it), and names the slip it
recognises. A rotation given as ``-q`` counts as ``q``.

The problems, and the notebook each draws on:

==========================  ======================================================  =====
id                          the problem                                             from
==========================  ======================================================  =====
``ps-complex-2d``           turn the point (3, 1) by 120° with a complex number      01
``ps-inverse``              the inverse of q = 1 + 2i + 2j + 4k                      02
``ps-vector-to-vector``     the smallest turn taking (1, 1, 0) to (0, 1, 1)         03
``ps-composition-order``    where (1, 2, 3) goes: 90° about x, then 90° about y     04
``ps-sequence-of-turns``    the quaternion of three quarter turns x, y, z           04
``ps-read-rotation``        read the rotation of q = -0.5 + 0.5i + 0.5j + 0.5k       05
``ps-undo-rotation``        which point did q turn into (1, 2, 3)?                  03, 05
``ps-slerp-halfway``        halfway between two orientations, the shorter way       06
``ps-gimbal-lock``          at pitch 90°, the roll that does what yaw 40° does      07
``ps-small-step``           the step that, done 60 times, is a 120° turn            06
``ps-slerp-closed-form``    slerp's sine weights, a third of the way                06
``ps-sphere-opposite``      where −q lands on the projected 3-sphere                06
``ps-keyframe-sign``        a key's sign, chosen against the previous key           06
``ps-gimbal-axes-angle``    the angle between a gimbal's outer and inner axes       07
==========================  ======================================================  =====
"""

from __future__ import annotations

import numpy as np

from quatlesson.exercises.answers import ANGLE_RULE
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import Judge, exercise
from quatlesson.exercises.variants import FIXED_SEED, variant_from_seed
from quatlesson.exercises.variants import problem_set_judges as judges
from quatlesson.exercises.variants.judging import variant_judges
from quatlesson.exercises.variants.seeds import Numbers
from quatlesson.quaternion import Quaternion

QUATERNION_ACCEPTS = "a Quaternion, 4 numbers (w, x, y, z), or text such as '1 + 2i'"
POINT_ACCEPTS = "a point: 3 numbers (x, y, z), or a pure quaternion xi + yj + zk"


def fixed_numbers(exercise_id: str) -> Numbers:
    """The numbers of the notebook's own problem ``exercise_id`` (the fixed variant).

    Examples
    --------
    >>> fixed_numbers("ps-inverse")
    {'q': (1, 2, 2, 4)}
    """
    return variant_from_seed(exercise_id, FIXED_SEED).numbers


def fixed_checker(exercise_id: str, *, accepts: str, mistakes: str) -> Judge:
    """Register, as the checker of ``exercise_id``, its variant judge on the fixed
    variant's numbers; the task is the fixed variant's text. Returns the checker.

    Examples
    --------
    >>> from quatlesson.exercises.registry import check
    >>> check("ps-inverse", (0.04, -0.08, -0.08, -0.16)).correct
    True
    """
    judge, numbers = variant_judges()[exercise_id].judge, fixed_numbers(exercise_id)

    def on_the_fixed_variant(answer: object) -> Feedback:
        return judge(answer, numbers)

    on_the_fixed_variant.__name__ = on_the_fixed_variant.__qualname__ = judge.__name__
    summary = (judge.__doc__ or "").strip().split("\n\n")[0]
    on_the_fixed_variant.__doc__ = f"On the notebook's own numbers of {exercise_id!r}: {summary}"
    task = variant_from_seed(exercise_id, FIXED_SEED).text
    return exercise(exercise_id, task=task, accepts=accepts, mistakes=mistakes)(
        on_the_fixed_variant
    )


def _right(exercise_id: str) -> object:
    """The right answer of the notebook's own ``exercise_id``."""
    return variant_judges()[exercise_id].right(fixed_numbers(exercise_id))


# ----- the checkers, in the notebook's order ------------------------------------------------

judge_complex_2d = fixed_checker(
    "ps-complex-2d",
    accepts="a complex number x + yj, or two numbers (x, y)",
    mistakes="clockwise (e^{-iθ}); degrees given to cos/sin; adding instead of "
    "multiplying; multiplying by i (90°)",
)
judge_inverse = fixed_checker(
    "ps-inverse", accepts=QUATERNION_ACCEPTS, mistakes="q* alone; q* / |q|; q / |q|²; -q or -q⁻¹"
)
judge_vector_to_vector = fixed_checker(
    "ps-vector-to-vector",
    accepts=QUATERNION_ACCEPTS,
    mistakes="the axis v × u (the turn back); the full angle; the axis u × v not "
    "normalised; degrees given to cos/sin; a rotation that takes u to v but turns further",
)
judge_composition_order = fixed_checker(
    "ps-composition-order",
    accepts=POINT_ACCEPTS,
    mistakes="the order reversed; q* p q (both turns the other way); ij = -k (JPL) used; "
    "one turn only",
)
judge_sequence_of_turns = fixed_checker(
    "ps-sequence-of-turns",
    accepts=QUATERNION_ACCEPTS,
    mistakes="the order reversed (or JPL's ij = -k); adding the quaternions; the full angle "
    "in each",
)
judge_read_rotation = fixed_checker(
    "ps-read-rotation",
    accepts="(axis, angle): 3 numbers then an angle, e.g. ((1, 0, 0), 30)",
    mistakes="half the angle; the rotation the other way; the axis not normalised",
)
judge_undo_rotation = fixed_checker(
    "ps-undo-rotation",
    accepts=POINT_ACCEPTS,
    mistakes="q p' q* (turning again instead of back); the point unchanged",
)
judge_slerp_halfway = fixed_checker(
    "ps-slerp-halfway",
    accepts=QUATERNION_ACCEPTS,
    mistakes="the long way round (q1 used with its sign as written); half the relative "
    "turn without q0; the average (q0 + q1)/2 not normalised",
)
judge_gimbal_lock = fixed_checker(
    "ps-gimbal-lock",
    accepts="an angle: a number of degrees, or text such as '-40°' or '-2*pi/9'; " + ANGLE_RULE,
    mistakes="+40° (the sign); 0 (no roll can do it)",
)
judge_small_step = fixed_checker(
    "ps-small-step",
    accepts=QUATERNION_ACCEPTS,
    mistakes="q / 60 (not a rotation); the step backwards; 4° or 1° steps (the half angle "
    "counted twice or not at all)",
)
judge_slerp_closed_form = fixed_checker(
    "ps-slerp-closed-form",
    accepts=QUATERNION_ACCEPTS,
    mistakes="nlerp's weights 2/3 and 1/3; t and 1 − t swapped; the unnormalised chord",
)
judge_sphere_opposite = fixed_checker(
    "ps-sphere-opposite", accepts=POINT_ACCEPTS, mistakes="−p; p itself; −p doubled"
)
judge_keyframe_sign = fixed_checker(
    "ps-keyframe-sign",
    accepts=QUATERNION_ACCEPTS + " (here the sign matters)",
    mistakes="k2 as stored (or chosen against the first key, which keeps it); not of norm 1",
)
judge_gimbal_axes_angle = fixed_checker(
    "ps-gimbal-axes-angle",
    accepts="an angle: a number of degrees, or text such as '30°'; " + ANGLE_RULE,
    mistakes="the pitch itself; 90° (at rest); 0° (gimbal lock); 115° (arrows, not lines)",
)


# ----- the notebook's own problems, their answers and named mistakes (for the tests) --------

QUARTER_X, QUARTER_Y, QUARTER_Z = (
    Quaternion.from_axis_angle(axis, 90, degrees=True) for axis in np.eye(3)
)

COMPLEX_POINT = complex(*fixed_numbers("ps-complex-2d")["point"])
COMPLEX_ANSWER = _right("ps-complex-2d")
COMPLEX_MISTAKES = judges.complex_mistakes(fixed_numbers("ps-complex-2d"))

INVERSE_Q = Quaternion(*fixed_numbers("ps-inverse")["q"])
INVERSE_ANSWER = _right("ps-inverse")
INVERSE_MISTAKES = judges.inverse_mistakes(fixed_numbers("ps-inverse"))

VECTOR_FROM, VECTOR_TO = (
    np.array(fixed_numbers("ps-vector-to-vector")[name], dtype=float) for name in ("u", "v")
)
VECTOR_ANSWER = _right("ps-vector-to-vector")
VECTOR_MISTAKES = judges.vector_mistakes(fixed_numbers("ps-vector-to-vector"))

ORDER_POINT = fixed_numbers("ps-composition-order")["point"]
ORDER_ANSWER = _right("ps-composition-order")
ORDER_MISTAKES = judges.order_mistakes(fixed_numbers("ps-composition-order"))

SEQUENCE_ANSWER = _right("ps-sequence-of-turns")
SEQUENCE_MISTAKES = judges.sequence_mistakes(fixed_numbers("ps-sequence-of-turns"))

READ_Q = Quaternion(*fixed_numbers("ps-read-rotation")["q"])

UNDO_Q = Quaternion(*fixed_numbers("ps-undo-rotation")["q"])
UNDO_SEEN = fixed_numbers("ps-undo-rotation")["seen"]
UNDO_ANSWER = _right("ps-undo-rotation")
UNDO_MISTAKES = judges.undo_mistakes(fixed_numbers("ps-undo-rotation"))

SLERP_FROM, SLERP_TO = judges.orientations(fixed_numbers("ps-slerp-halfway"))
SLERP_ANSWER = _right("ps-slerp-halfway")
SLERP_MISTAKES = judges.slerp_mistakes(fixed_numbers("ps-slerp-halfway"))

GIMBAL_YAW = fixed_numbers("ps-gimbal-lock")["yaw"]

STEP_COUNT = fixed_numbers("ps-small-step")["steps"]
STEP_ANSWER = _right("ps-small-step")
STEP_TURN = Quaternion.from_axis_angle(
    fixed_numbers("ps-small-step")["axis"], fixed_numbers("ps-small-step")["degrees"], degrees=True
)
STEP_MISTAKES = judges.small_step_mistakes(fixed_numbers("ps-small-step"))

CLOSED_FORM_END = Quaternion.from_axis_angle(
    fixed_numbers("ps-slerp-closed-form")["axis"],
    fixed_numbers("ps-slerp-closed-form")["degrees"],
    degrees=True,
)
CLOSED_FORM_ANSWER = _right("ps-slerp-closed-form")
CLOSED_FORM_MISTAKES = judges.closed_form_mistakes(fixed_numbers("ps-slerp-closed-form"))

OPPOSITE_GIVEN = np.array(fixed_numbers("ps-sphere-opposite")["p"], dtype=float)
OPPOSITE_ANSWER = _right("ps-sphere-opposite")
OPPOSITE_MISTAKES = judges.sphere_mistakes(fixed_numbers("ps-sphere-opposite"))

KEY_PREVIOUS, KEY_STORED, KEY_ANSWER = judges.keys_of(fixed_numbers("ps-keyframe-sign"))

GIMBAL_PITCH = fixed_numbers("ps-gimbal-axes-angle")["pitch"]
GIMBAL_AXES_MISTAKES = judges.gimbal_axes_mistakes(fixed_numbers("ps-gimbal-axes-angle"))
GIMBAL_AXES_ANSWER = _right("ps-gimbal-axes-angle")
