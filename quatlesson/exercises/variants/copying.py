"""The grader's side of variants: each student judged on their own variant, and answers
that are wrong for their own variant but right for another student's.

The student is the one the grader knows from the submission (the file's stem, or the
nbgrader folder), never the name the notebook's ``student = ...`` line gives; a line
naming someone else is flagged (:func:`student_line_flag`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.registry import check
from quatlesson.exercises.variants.judging import check_variant
from quatlesson.exercises.variants.seeds import has_variants, student_key, variant_of


def judge_for_student(exercise_id: str, answer: object, student: str) -> Feedback:
    """Judge ``answer`` on ``student``'s own variant (an exercise without variants: as
    ``check`` does). Never raises.

    Examples
    --------
    >>> from quatlesson.exercises.variants.judging import solve
    >>> bobs = solve(variant_of("ps-inverse", "bob"))
    >>> judge_for_student("ps-inverse", bobs, "bob").correct
    True
    >>> judge_for_student("dot-product", 32, "alice").correct
    True
    """
    if not has_variants(exercise_id):
        return check(exercise_id, answer)
    return check_variant(exercise_id, answer, variant_of(exercise_id, student))


@dataclass(frozen=True)
class Copy:
    """An answer of ``student``, wrong for their variant, right for ``matches``'s."""

    exercise_id: str
    student: str
    matches: str

    def __str__(self) -> str:
        return (
            f"{self.exercise_id}: {self.student}'s answer matches the answer of "
            f"{self.matches}'s variant"
        )


def copies(answers_by_student: Mapping[str, Mapping[str, object]]) -> list[Copy]:
    """Per exercise with variants, each student whose answer is wrong for their own
    variant but right for another student's (whose numbers differ), and that student.

    Examples
    --------
    >>> from quatlesson.exercises.variants.judging import variant_judges
    >>> bobs = variant_judges()["ps-inverse"].right(variant_of("ps-inverse", "bob").numbers)
    >>> [str(c) for c in copies({"alice": {"ps-inverse": bobs}, "bob": {"ps-inverse": bobs}})]
    ["ps-inverse: alice's answer matches the answer of bob's variant"]
    """
    found = []
    exercise_ids = {e for answers in answers_by_student.values() for e in answers}
    for exercise_id in sorted(filter(has_variants, exercise_ids)):
        variants = {s: variant_of(exercise_id, s) for s in answers_by_student}
        for student, answers in answers_by_student.items():
            if exercise_id not in answers:
                continue
            answer, own = answers[exercise_id], variants[student]
            if check_variant(exercise_id, answer, own).correct or answer is Ellipsis:
                continue
            for other, theirs in variants.items():
                if theirs.numbers == own.numbers:
                    continue
                if check_variant(exercise_id, answer, theirs).correct:
                    found.append(Copy(exercise_id, student, other))
    return found


def student_line_flag(submitter: str, written: object) -> str | None:
    """A note for the teacher when the notebook's ``student = ...`` line names someone
    other than the submitter (``None``, or the same name tidied, is no note).

    Examples
    --------
    >>> student_line_flag("alice", "Alice ") is None
    True
    >>> student_line_flag("alice", "bob")
    "the notebook's student line says 'bob', not alice: judged on alice's variant"
    """
    if written is None or student_key(written) == student_key(submitter):
        return None
    return (
        f"the notebook's student line says {str(written)!r}, not {submitter}: judged on "
        f"{submitter}'s variant"
    )
