"""Endless practice: ``another(id)`` gives a new variant of an exercise, and the learner's
``check`` then judges that variant, as many times as wanted.

This module keeps, per exercise, the variant in front of the learner (the fixed one until
``another`` or :func:`use_student` is called) and the variants solved. The learner's
``check``, ``solution`` and ``progress`` (in ``self_study``) ask it:
:func:`check_current`, :func:`current_solution`, :func:`solved_line`. While the fixed
variant is in front, they leave it to the notebook's own checker and worked solution, so
a notebook nobody asked for another variant of reads exactly as it always has.
"""

from __future__ import annotations

import os
import random
from collections.abc import Iterable, Mapping

from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.variants.judging import check_variant, solution_text
from quatlesson.exercises.variants.seeds import (
    FIXED_SEED,
    Variant,
    generators,
    has_variants,
    variant_from_seed,
    variant_of,
)

#: The variant in front of the learner, per exercise (absent: the fixed one, seed 0).
_current: dict[str, Variant] = {}
#: The seeds of the variants solved in this kernel, per exercise.
_solved: dict[str, set[int]] = {}
_draw = random.SystemRandom()


def another(exercise_id: str) -> Variant | str:
    """A new variant of ``exercise_id``, put in front of the learner: ``check`` judges it
    from now on. Shows its task with its numbers; ``.numbers`` holds them.

    Examples
    --------
    >>> fresh = another("ps-inverse")
    >>> current_variant("ps-inverse") is fresh and fresh.seed != 0
    True
    >>> print(another("dot-product"))  # doctest: +ELLIPSIS
    'dot-product' has no variants; these do: ps-complex-2d, ...
    >>> forget()
    """
    if not has_variants(exercise_id):
        return f"{exercise_id!r} has no variants; these do: {', '.join(generators())}."
    previous = current_variant(exercise_id)
    for _ in range(20):  # a fresh seed seldom gives the same numbers; try again if it does
        fresh = variant_from_seed(exercise_id, _draw.randrange(1, 2**63))
        if fresh.numbers != previous.numbers:
            break
    _current[exercise_id] = fresh
    return fresh


def current_variant(exercise_id: str) -> Variant:
    """The variant in front of the learner (the fixed one until ``another`` is called).

    Examples
    --------
    >>> current_variant("ps-inverse").seed
    0
    """
    return _current.get(exercise_id) or variant_from_seed(exercise_id, 0)


def problem(exercise_id: str) -> dict:
    """The numbers of the problem in front of the student, its task printed with them:
    the fixed variant in the teacher's edition, the student's own once ``use_student``
    was called, a new one after ``another``. A notebook with variants computes from these
    numbers, never from numbers typed into its prose.

    Examples
    --------
    >>> numbers = problem("ps-inverse")
    q = 1 + 2i + 2j + 4k. Give its inverse q⁻¹, the quaternion with q q⁻¹ = 1.
    >>> numbers
    {'q': (1, 2, 2, 4)}
    >>> use_student("alice")
    >>> alices = problem("ps-inverse")  # doctest: +ELLIPSIS
    q = ...
    >>> alices == variant_of("ps-inverse", "alice").numbers
    True
    >>> forget()
    """
    variant = current_variant(exercise_id)
    print(variant.text)
    return dict(variant.numbers)


def in_front(exercise_id: object) -> Variant | None:
    """The variant in front of the learner when it is not the notebook's own (``another``
    or :func:`use_student` put it there); ``None`` otherwise, and for an exercise without
    variants: the notebook's own checker and solution serve it, with the notebook's words.

    Examples
    --------
    >>> in_front("ps-inverse") is None
    True
    >>> another("ps-inverse") == in_front("ps-inverse")
    True
    >>> forget()
    """
    if not has_variants(exercise_id):
        return None
    variant = current_variant(exercise_id)
    return None if variant.seed == FIXED_SEED else variant


def check_current(exercise_id: str, answer: object) -> Feedback | None:
    """Judge ``answer`` on the variant in front of the learner, and count it solved when
    right; ``None`` when that is the notebook's own (the fixed one) or the exercise has no
    variants: ``check`` judges it as before.

    Examples
    --------
    >>> check_current("ps-inverse", (1, 0, 0, 0)) is None  # the fixed one: check judges it
    True
    >>> variant = another("ps-inverse")
    >>> from quatlesson.exercises.variants.judging import solve
    >>> check_current("ps-inverse", solve(variant)).correct
    True
    >>> check_current("dot-product", 32) is None
    True
    >>> forget()
    """
    variant = in_front(exercise_id)
    if variant is None:
        return None
    feedback = check_variant(exercise_id, answer, variant)
    if feedback.correct:
        _solved.setdefault(exercise_id, set()).add(variant.seed)
    return feedback


def current_solution(exercise_id: str) -> str | None:
    """The worked solution of the variant in front of the learner, for the learner's
    ``solution(id)``; ``None`` when that is the notebook's own (its solution serves) or
    the exercise has no variants.

    Examples
    --------
    >>> current_solution("ps-inverse") is None
    True
    >>> use_student("alice")
    >>> print(current_solution("ps-inverse"))  # doctest: +ELLIPSIS
    Worked solution of your variant of 'ps-inverse'. q = ...
    >>> forget()
    """
    variant = in_front(exercise_id)
    return None if variant is None else solution_text(variant)


def variants_solved(exercise_id: str) -> int:
    """How many different variants of ``exercise_id`` were solved in this kernel.

    Examples
    --------
    >>> variants_solved("ps-inverse")
    0
    """
    return len(_solved.get(exercise_id, ()))


def solved_seeds() -> dict[str, list[int]]:
    """The seeds of the variants solved in this kernel, per exercise (to record them).

    Examples
    --------
    >>> solved_seeds()
    {}
    """
    return {exercise_id: sorted(seeds) for exercise_id, seeds in _solved.items() if seeds}


def solved_line(recorded: Mapping[str, Iterable[int]] | None = None) -> str:
    """The line ``progress()`` adds: the variants solved per exercise, in this kernel and
    in the ``recorded`` seeds (the learner's progress file); "" when none.

    Examples
    --------
    >>> from quatlesson.exercises.variants.judging import solve
    >>> _ = check_current("ps-inverse", solve(another("ps-inverse")))
    >>> solved_line()
    'Variants solved (another(id) gives a new one): ps-inverse 1'
    >>> solved_line({"ps-inverse": [7, 8]})
    'Variants solved (another(id) gives a new one): ps-inverse 3'
    >>> forget()
    """
    every: dict[str, set[int]] = {}
    for exercise_id, seeds in [*(recorded or {}).items(), *_solved.items()]:
        every.setdefault(exercise_id, set()).update(seeds)
    counts = [f"{exercise_id} {len(seeds)}" for exercise_id, seeds in every.items() if seeds]
    if not counts:
        return ""
    return "Variants solved (another(id) gives a new one): " + ", ".join(counts)


def student_of(student: object, environ: dict | None = None) -> object:
    """The student a notebook's ``student = ...`` line names; left ``None``, the
    JupyterHub user (``JUPYTERHUB_USER``) if there is one.

    Examples
    --------
    >>> student_of(None, {"JUPYTERHUB_USER": "alice"}), student_of("bob", {}), student_of(None, {})
    ('alice', 'bob', None)
    """
    environ = os.environ if environ is None else environ
    if student is None:
        return environ.get("JUPYTERHUB_USER") or None
    return student


def use_student(student: object) -> None:
    """Put ``student``'s own variant of every exercise in front of them (the first code
    cell of the student's edition calls it with its ``student`` line).

    Examples
    --------
    >>> use_student("alice")
    >>> current_variant("ps-inverse") == variant_of("ps-inverse", "alice")
    True
    >>> forget()
    """
    student = student_of(student)
    if student is None:
        print(NO_STUDENT_YET)
    for exercise_id in generators():
        _current[exercise_id] = variant_of(exercise_id, student)


#: What the first cell says while its ``student = None`` line is not filled in.
NO_STUDENT_YET = (
    "student = None: these are the course's example numbers, not yours. Write your name or "
    "id there as your teacher knows it (the name of the notebook you hand in), e.g. "
    'student = "alice", and run the notebook again: you are graded on your own numbers.'
)


def forget() -> None:
    """Back to the fixed variants, nothing solved (as in a new kernel)."""
    _current.clear()
    _solved.clear()
