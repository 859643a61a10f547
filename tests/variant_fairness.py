"""The checks of variants that tests/test_variants.py (the problem set's) and
tests/test_lesson_variants.py (the lesson notebooks') share.

- seed 0 is the notebook's own problem: its text is the registered task's, and its judge
  agrees with the notebook's checker on the right answer and on every named mistake's;
- a drawn variant is fair: it avoids the degenerate cases its exercise is not about (each
  test file lists them, checked from the numbers apart from the generator's own code), its
  right answer and its worked solution's are judged correct, and each named mistake's
  answer is named as that mistake.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import quatlesson.exercises  # noqa: F401  (registers the checkers)
from quatlesson.exercises.registry import all_exercises, check
from quatlesson.exercises.variants import Variant, variant_from_seed
from quatlesson.exercises.variants.judging import check_variant, solve, variant_judges
from quatlesson.quaternion import Quaternion

#: The degenerate cases of an exercise, from a variant's numbers: (what, is it so?) pairs.
Degenerate = Callable[[dict], list[tuple[str, bool]]]


def assert_seed_0_is_the_notebooks_problem(exercise_id: str) -> None:
    """The fixed variant's text is the registered task's, and its judge and the notebook's
    checker give the same verdict on the right answer, the worked solution's answer and
    each named mistake's answer."""
    variant = variant_from_seed(exercise_id, 0)
    task = {found.id: found.task for found in all_exercises()}[exercise_id]
    assert variant.text == task, (variant.text, task)
    judge = variant_judges()[exercise_id]
    answers = [judge.right(variant.numbers), solve(variant)]
    answers += [answer for answer, _ in judge.slips(variant.numbers)]
    for answer in answers:
        ours, theirs = check_variant(exercise_id, answer, variant), check(exercise_id, answer)
        assert (ours.correct, ours.mistake) == (theirs.correct, theirs.mistake), answer
    right = judge.right(variant.numbers)
    assert check(exercise_id, right).correct, f"the notebook's checker refuses {right!r}"


def unfair(variant: Variant, degenerate: Degenerate) -> list[str]:
    """What is unfair about ``variant``: [] when nothing is."""
    exercise_id = variant.exercise_id
    judge = variant_judges()[exercise_id]
    problems = [what for what, so in degenerate(variant.numbers) if so]
    if not check_variant(exercise_id, judge.right(variant.numbers), variant).correct:
        problems.append("its right answer is not judged correct")
    if not check_variant(exercise_id, solve(variant), variant).correct:
        problems.append("the worked solution's answer is not judged correct")
    for answer, name in judge.slips(variant.numbers):
        named = check_variant(exercise_id, answer, variant).mistake
        if named != name:
            problems.append(f"the answer of {name!r} is judged {named!r}")
    return problems


def assert_fair(
    exercise_id: str, seeds: Iterable[int], unfair_of: Callable[[Variant], list[str]]
) -> None:
    """No variant of ``seeds`` is unfair (``unfair_of(variant)`` says what is); the message
    counts the unfair ones and shows the first, its numbers and what is wrong."""
    found = {}
    for seed in seeds:
        variant = variant_from_seed(exercise_id, seed)
        problems = unfair_of(variant)
        if problems:
            found[seed] = (variant.numbers, problems)
    assert not found, f"{len(found)} unfair variants, e.g. {next(iter(found.items()))}"


def turn_degrees(q: object) -> float:
    """How far the quaternion ``q`` (any norm but 0) turns, 0° to 180°."""
    return math.degrees(2 * math.acos(min(1.0, abs(Quaternion(*q).normalized().w))))
