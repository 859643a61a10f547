"""Variants of the problem set (issue 24): the seed rule, seed 0 is today's problem, and
every drawn variant is fair.

Fair, for 1,000 seeds of each generator: the right answer is judged correct, and so is the
answer the worked solution computes; every named mistake's answer is named as that
mistake (so it differs from the right answer and from the other mistakes by more than the
checker's tolerance); and the variant avoids the degenerate cases its exercise is not
about, each checked here from the numbers, apart from the generator's own code.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import quatlesson.exercises  # noqa: F401  (registers the checkers)
from quatlesson.exercises import problem_set
from quatlesson.exercises.answers import TOLERANCE, close
from quatlesson.exercises.registry import all_exercises, check
from quatlesson.exercises.variants import (
    Variant,
    generators,
    seed_of,
    student_key,
    variant_from_seed,
    variant_of,
)
from quatlesson.exercises.variants.judging import check_variant, variant_judges
from quatlesson.quaternion import Quaternion
from tests.variant_fairness import (
    assert_fair,
    assert_seed_0_is_the_notebooks_problem,
    turn_degrees,
    unfair,
)

SEEDS = range(1, 1001)
PROBLEM_SET_IDS = [found.id for found in all_exercises() if found.id.startswith("ps-")]


def _dot(a, b) -> float:
    return float(np.dot(np.asarray(a, dtype=float), np.asarray(b, dtype=float)))


def _angle(a, b) -> float:
    cosine = _dot(a, b) / math.sqrt(_dot(a, a) * _dot(b, b))
    return math.degrees(math.acos(max(-1.0, min(1.0, cosine))))


def _not_a_multiple_of(degrees: float, step: float) -> bool:
    return abs(math.remainder(degrees, step)) > 1e-6


#: For each exercise: the degenerate cases it is not about, as (what, is it so?).
DEGENERATE = {
    "ps-complex-2d": lambda n: [
        ("the point at the origin", n["point"] == (0, 0)),
        ("a turn by a multiple of 90°", not _not_a_multiple_of(n["degrees"], 90)),
    ],
    "ps-inverse": lambda n: [
        ("|q| = 1 (then q⁻¹ = q*)", abs(_dot(n["q"], n["q"]) - 1) < 1e-9),
        ("a real q (no vector part)", not any(n["q"][1:])),
        ("w = 0 (then q* = -q)", n["q"][0] == 0),
    ],
    "ps-vector-to-vector": lambda n: [
        ("u and v on one line", np.linalg.norm(np.cross(n["u"], n["v"])) < 1e-9),
        (
            "|u × v| = 1 (normalising changes nothing)",
            abs(np.linalg.norm(np.cross(n["u"], n["v"])) - 1) < 1e-9,
        ),
        ("120° (the full angle is the turn back)", abs(_angle(n["u"], n["v"]) - 120) < 1e-6),
    ],  # fmt: skip
    "ps-composition-order": lambda n: [
        ("two turns about one axis", n["first_axis"] == n["second_axis"]),
        (
            "the point on an axis of a turn",
            any(
                abs(abs(_dot(n["point"], a)) - np.linalg.norm(n["point"])) < 1e-9
                for a in (n["first_axis"], n["second_axis"])
            ),
        ),
    ],  # fmt: skip
    "ps-sequence-of-turns": lambda n: [
        ("two turns about one axis", len(set(n["axes"])) < 3),
        ("a half turn (the order may not matter)", 180 in n["degrees"]),
    ],
    "ps-read-rotation": lambda n: [
        ("no turn, or a half turn", turn_degrees(n["q"]) in (0, 180)),
        ("w ≥ 0 (nothing to mind about its sign)", n["q"][0] >= 0),
        (
            "240° (half of it is the turn back)",
            abs(math.degrees(2 * math.atan2(np.linalg.norm(n["q"][1:]), n["q"][0])) - 240) < 1e-6,
        ),
    ],  # fmt: skip
    "ps-undo-rotation": lambda n: [
        (
            "no turn, or a half turn",
            turn_degrees(n["q"]) < 1e-6 or abs(turn_degrees(n["q"]) - 180) < 1e-6,
        ),
        ("the point on the axis", _angle(n["q"][1:], n["seen"]) in (0, 180)),
    ],  # fmt: skip
    "ps-slerp-halfway": lambda n: [
        ("q0 · q1 ≥ 0 (no shorter way to choose)", _dot(n["q0"], n["q1"]) >= -1e-3),
        ("one orientation twice", abs(abs(_dot(n["q0"], n["q1"])) - 1) < 1e-3),
    ],
    "ps-gimbal-lock": lambda n: [
        ("a pitch other than ±90°", abs(n["pitch"]) != 90),
        ("yaw 0° or 180° (the sign cannot matter)", not _not_a_multiple_of(n["yaw"], 180)),
    ],
    "ps-small-step": lambda n: [
        ("a turn of 180° or more (two ways to share it)", n["degrees"] >= 180),
        ("no turn", n["degrees"] == 0),
        ("one step", n["steps"] < 2),
    ],
    "ps-slerp-closed-form": lambda n: [
        ("t = 1/2 (t and 1 − t alike)", abs(n["t"] - 0.5) < 1e-9),
        ("t at an end", n["t"] <= 0 or n["t"] >= 1),
        ("q1 = ±1 or further than 180°", not 0 < n["degrees"] <= 180),
    ],
    "ps-sphere-opposite": lambda n: [
        ("p at the origin", _dot(n["p"], n["p"]) < 1e-9),
        ("|p| = 1 (then −q lands at −p)", abs(_dot(n["p"], n["p"]) - 1) < 1e-9),
        ("|p|² = 1/2 (then −q lands at −2p)", abs(_dot(n["p"], n["p"]) - 0.5) < 1e-9),
    ],
    "ps-keyframe-sign": lambda n: [
        ("k1 · k2 ≥ 0 (no flip)", _dot(n["k1"], n["k2"]) > -0.1),
        ("k0 · k2 ≤ 0 (the first key would flip it too)", n["k2"][0] < 0.1),
    ],
    "ps-gimbal-axes-angle": lambda n: [
        ("pitch 0° or ±90°", n["pitch"] % 90 == 0),
        ("pitch 45° (the answer is the pitch)", abs(n["pitch"]) == 45),
    ],
}


def test_every_problem_of_the_set_has_a_generator_and_a_judge():
    problem_set_generators = [id for id in generators() if id.startswith("ps-")]
    assert problem_set_generators == PROBLEM_SET_IDS  # the lessons': test_lesson_variants
    assert sorted(id for id in variant_judges() if id.startswith("ps-")) == sorted(PROBLEM_SET_IDS)
    assert sorted(DEGENERATE) == sorted(PROBLEM_SET_IDS)


def test_the_seed_rule():
    assert seed_of(None, "ps-inverse") == 0
    assert seed_of(" Alice  Smith", "ps-inverse") == seed_of("alice smith", "ps-inverse")
    assert seed_of("alice", "ps-inverse") != seed_of("bob", "ps-inverse")
    assert seed_of("alice", "ps-inverse") != seed_of("alice", "ps-undo-rotation")
    assert student_key("  Bob\tJones ") == "bob jones"
    assert variant_of("ps-inverse", "alice") == variant_of("ps-inverse", "ALICE")


def test_the_seed_rule_is_stable_across_runs():
    """The seed and the numbers depend on nothing but the student and the exercise (no
    hash randomisation, no clock): pinned here so that a change of the rule shows."""
    import hashlib

    digest = hashlib.sha256(b"alice:ps-inverse").digest()
    assert seed_of("alice", "ps-inverse") == int.from_bytes(digest[:8], "big")
    assert variant_of("ps-inverse", "alice").numbers == variant_of("ps-inverse", "alice").numbers


@pytest.mark.parametrize("exercise_id", PROBLEM_SET_IDS)
def test_seed_0_is_the_notebooks_problem(exercise_id):
    """The fixed variant's text is the registered task's, and its judge agrees with the
    problem set's checker on the right answer and on each named mistake's answer."""
    assert_seed_0_is_the_notebooks_problem(exercise_id)


def test_seed_0_keeps_the_constants_of_the_problem_set():
    numbers = {i: variant_from_seed(i, 0).numbers for i in PROBLEM_SET_IDS}
    assert complex(*numbers["ps-complex-2d"]["point"]) == problem_set.COMPLEX_POINT
    assert Quaternion(*numbers["ps-inverse"]["q"]) == problem_set.INVERSE_Q
    assert close(numbers["ps-vector-to-vector"]["u"], problem_set.VECTOR_FROM)
    assert Quaternion(*numbers["ps-read-rotation"]["q"]) == problem_set.READ_Q
    assert Quaternion(*numbers["ps-undo-rotation"]["q"]) == problem_set.UNDO_Q
    assert close(Quaternion(*numbers["ps-slerp-halfway"]["q1"]), problem_set.SLERP_TO)
    assert numbers["ps-gimbal-lock"]["yaw"] == problem_set.GIMBAL_YAW
    assert numbers["ps-small-step"]["steps"] == problem_set.STEP_COUNT
    assert close(numbers["ps-sphere-opposite"]["p"], problem_set.OPPOSITE_GIVEN)
    assert numbers["ps-gimbal-axes-angle"]["pitch"] == problem_set.GIMBAL_PITCH


def test_the_fixed_reading_cannot_tell_half_the_angle_from_the_turn_back():
    """Found by the fairness check, and kept as it is (seed 0 is today's problem): at 240°,
    half the angle, 120° about the same axis, is also the turn the other way, so the
    problem set's checker names it so. Drawn variants avoid 240°."""
    variant = variant_from_seed("ps-read-rotation", 0)
    half, _, _ = variant_judges()["ps-read-rotation"].slips(variant.numbers)
    assert check("ps-read-rotation", half[0]).mistake == "the rotation the other way"


def _unfair(variant: Variant) -> list[str]:
    """What is unfair about ``variant`` (see ``variant_fairness.unfair``), and a named
    mistake's answer within the tolerance of the right one."""
    exercise_id = variant.exercise_id
    problems = unfair(variant, DEGENERATE[exercise_id])
    judge = variant_judges()[exercise_id]
    right = judge.right(variant.numbers)
    for answer, name in judge.slips(variant.numbers):
        if _too_close(answer, right, either_sign=exercise_id not in SIGN_MATTERS):
            problems.append(f"the answer of {name!r} is within {TOLERANCE} of the right one")
    return problems


#: The exercises whose answer is a quaternion as a number, not as a rotation.
SIGN_MATTERS = {"ps-inverse", "ps-keyframe-sign"}


def _too_close(answer: object, right: object, either_sign: bool) -> bool:
    """Within the tolerance of the right answer (for a rotation, of either sign)."""
    if isinstance(answer, tuple) and len(answer) == 2 and isinstance(answer[0], tuple):
        return False  # an (axis, angle) pair: the judge's verdict above says enough
    if either_sign and isinstance(answer, Quaternion) and isinstance(right, Quaternion):
        return close(answer, right) or close(answer, -right)
    try:
        return close(answer, right)
    except (TypeError, ValueError):
        return False


@pytest.mark.parametrize("exercise_id", PROBLEM_SET_IDS)
def test_a_thousand_variants_are_fair(exercise_id):
    assert_fair(exercise_id, SEEDS, _unfair)


@pytest.mark.parametrize("exercise_id", PROBLEM_SET_IDS)
def test_variants_differ_between_students(exercise_id):
    """60 students get many different variants, not a handful."""
    drawn = {repr(variant_of(exercise_id, f"student{n}").numbers) for n in range(60)}
    assert len(drawn) >= 12, drawn


@pytest.mark.parametrize("exercise_id", PROBLEM_SET_IDS)
def test_a_variants_text_shows_its_numbers(exercise_id):
    """Two students' texts differ where their numbers do (the text is built from them)."""
    variants = [variant_of(exercise_id, f"student{n}") for n in range(20)]
    by_numbers = {repr(v.numbers): v.text for v in variants}
    assert len(set(by_numbers.values())) == len(by_numbers)


def test_check_variant_never_raises():
    variant = variant_of("ps-inverse", "alice")
    for answer in (None, "abc", float("nan"), [1, 2], object(), "1 + 2i", ..., (1, 2, 3, 4)):
        feedback = check_variant("ps-inverse", answer, variant)
        assert feedback.correct is False
    assert not check_variant("ps-undo-rotation", (1, 2, 3), variant).correct  # wrong variant
    assert not check_variant("no-such-exercise", 1, variant).correct


def test_a_wrong_answer_for_one_variant_can_be_right_for_another():
    alice, bob = variant_of("ps-inverse", "alice"), variant_of("ps-inverse", "bob")
    assert alice.numbers != bob.numbers
    bobs_answer = variant_judges()["ps-inverse"].right(bob.numbers)
    assert check_variant("ps-inverse", bobs_answer, bob).correct
    assert not check_variant("ps-inverse", bobs_answer, alice).correct
