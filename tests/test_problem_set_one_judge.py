"""The problem set has one set of judges, and its words fit every variant (issue 24).

- The checker of the notebook's own problem (``check(id, ...)``, the fixed variant) is the
  variant judge at seed 0: the same verdict and the same words, for right answers, every
  named mistake and strange answers.
- A hint names no number of one variant: each number in it is in every variant's task.
- For many seeds, no verdict or worked solution shown for a variant states a number of the
  notebook's own problem that this variant's task does not have, in a sentence the fixed
  variant's verdict has word for word (text typed for the fixed numbers, not computed).
"""

from __future__ import annotations

import re

import pytest

import quatlesson.exercises  # noqa: F401  (registers the checkers)
from quatlesson.exercises.hints import HINTS
from quatlesson.exercises.registry import all_exercises, check
from quatlesson.exercises.variants import FIXED_SEED, generators, variant_from_seed, variant_of
from quatlesson.exercises.variants.copying import judge_for_student
from quatlesson.exercises.variants.judging import check_variant, solution_text, variant_judges

PROBLEM_SET_IDS = [found.id for found in all_exercises() if found.id.startswith("ps-")]
SEEDS = range(1, 301)
STRANGE = ["abc", None, (9, 9, 9, 9), (1, 2, 3), ((0, 0, 1), 45), 7, 1 + 2j]

#: A number as the course's texts write one, with its sign: 120, -90, ±90, 0.707, 1/3 (not
#: the 4 of "4-vectors"; "1 - t" is 1).
NUMBER = re.compile(r"(?<![\w.·])(?:[-±](?=\d))?\d+(?:\.\d+)?(?:/\d+)?(?![\w/]|-\w)")

#: Numbers every variant's method uses, whatever its numbers (0, 1, 2 in θ/2, 1 − t, ...).
METHOD_NUMBERS = {"0", "1", "2"}
#: slerp(q0, q1, 0.5) is halfway for every variant.
HINT_METHOD_NUMBERS = {"ps-slerp-halfway": {"0.5"}}


def numbers_in(text: str) -> set[str]:
    """The numbers written in ``text``.

    >>> sorted(numbers_in("turn (3, -1) by 120°: 4-vectors, q ** (1/60), 0.707, ±90, 1 - t"))
    ['-1', '0.707', '1', '1/60', '120', '3', '±90']
    """
    return set(NUMBER.findall(text))


def answers_to(exercise_id: str, numbers) -> list:
    """The right answer, each named mistake's answer, and strange answers."""
    judge = variant_judges()[exercise_id]
    return [judge.right(numbers), *(value for value, _ in judge.slips(numbers)), *STRANGE]


def verdicts(exercise_id: str, seed: int) -> list[str]:
    """What a student of that variant reads: each verdict, then the worked solution."""
    variant = variant_from_seed(exercise_id, seed)
    answers = answers_to(exercise_id, variant.numbers)
    return [check_variant(exercise_id, answer, variant).message for answer in answers] + [
        solution_text(variant)
    ]


def sentences(text: str) -> set[str]:
    """The sentences and lines of ``text``, but the answer readers' "e.g. (1, 2); got ..."
    (the same examples of a form for every exercise, whatever its numbers)."""
    parts = (part.strip() for part in re.split(r"(?<=\.)\s|\n", text))
    return {part for part in parts if len(part) > 20 and "; got " not in part}


# ----- one set of judges --------------------------------------------------------------------


@pytest.mark.parametrize("exercise_id", PROBLEM_SET_IDS)
def test_the_notebooks_checker_is_the_variant_judge_at_seed_0(exercise_id):
    fixed = variant_from_seed(exercise_id, FIXED_SEED)
    for answer in answers_to(exercise_id, fixed.numbers):
        by_check, by_variant = check(exercise_id, answer), check_variant(exercise_id, answer, fixed)
        assert (by_check.correct, by_check.message) == (by_variant.correct, by_variant.message)
    task = next(found.task for found in all_exercises() if found.id == exercise_id)
    assert task == fixed.text


def test_a_student_is_judged_by_the_same_judge_on_their_own_numbers():
    for exercise_id in PROBLEM_SET_IDS:
        alices = variant_of(exercise_id, "alice")
        right = variant_judges()[exercise_id].right(alices.numbers)
        assert judge_for_student(exercise_id, right, "alice") == check_variant(
            exercise_id, right, alices
        )


def test_not_answered_and_unreadable_answers_read_alike_in_both():
    fixed = variant_from_seed("ps-inverse", FIXED_SEED)
    for answer in (..., "abc", object()):
        assert check("ps-inverse", answer) == check_variant("ps-inverse", answer, fixed)


# ----- words that fit every variant ---------------------------------------------------------


@pytest.mark.parametrize("exercise_id", PROBLEM_SET_IDS)
def test_no_hint_names_a_number_of_one_variant(exercise_id):
    tasks = [variant_from_seed(exercise_id, seed).text for seed in (FIXED_SEED, *SEEDS)]
    in_every_task = set.intersection(*(numbers_in(task) for task in tasks))
    allowed = in_every_task | METHOD_NUMBERS | HINT_METHOD_NUMBERS.get(exercise_id, set())
    # ±x holds for every variant whose task has x or -x
    allowed |= {f"±{x}" for x in {n.lstrip("-") for n in in_every_task_up_to_sign(tasks)}}
    for step in HINTS[exercise_id]:
        assert numbers_in(step) <= allowed, (step, numbers_in(step) - allowed)


def in_every_task_up_to_sign(tasks: list[str]) -> set[str]:
    """The numbers that every task has, with one sign or the other."""
    return set.intersection(*({n.lstrip("-") for n in numbers_in(task)} for task in tasks))


@pytest.mark.parametrize("exercise_id", PROBLEM_SET_IDS)
def test_no_verdict_states_a_number_of_the_fixed_variant_typed_into_its_words(exercise_id):
    fixed_words = set().union(*(sentences(text) for text in verdicts(exercise_id, FIXED_SEED)))
    fixed_numbers = numbers_in(variant_from_seed(exercise_id, FIXED_SEED).text) - METHOD_NUMBERS
    found = []
    for seed in SEEDS[:100]:
        own = numbers_in(variant_from_seed(exercise_id, seed).text)
        for text in verdicts(exercise_id, seed):
            for sentence in sentences(text) & fixed_words:
                stray = numbers_in(sentence) & fixed_numbers - own
                if stray:
                    found.append((seed, sorted(stray), sentence))
    assert not found, found[:3]


def test_every_problem_of_the_set_is_covered():
    assert sorted(PROBLEM_SET_IDS) == sorted(e for e in generators() if e.startswith("ps-"))
