"""Working alone: ``hint(id)``, ``solution(id)``, ``progress()``, and a ``check`` that keeps
a record of what is done.

Which edition of the course a notebook belongs to is read from the kernel's working
folder, which is the notebook's own folder (see :func:`quatlesson.course.editions.read_edition`):

- in the **learner's edition** (``learn/``), every ``check`` that says correct is recorded
  in ``progress.json`` there, and ``solution(id)`` shows the worked solution;
  ``another(id)`` gives a new variant of an exercise that has them, which ``check``,
  ``solution(id)`` and ``progress()`` then serve (:mod:`~quatlesson.exercises.practice_variants`),
  as many times as wanted;
- in the **student's** and the **teacher's** edition nothing is written to disk:
  ``progress()`` counts this kernel's correct checks. ``solution(id)`` says where the
  solution is: in the teacher's edition, in the exercise's own cell; in the student's
  (homework) edition, nowhere yet: the teacher releases the solutions after the deadline.
  There ``another(id)`` says it is for practice, and the exercise stays the one handed out.

None of these functions raises on what a student types: a wrong id, a number or None
gets a message saying what is expected.

Examples
--------
>>> print(hint("dot-product"))  # doctest: +ELLIPSIS
Hint 1 of 3 for 'dot-product': Multiply the matching parts of u and v...
>>> print(hint(None))
hint needs an exercise id, as text such as 'dot-product'; got None.
"""

from __future__ import annotations

import difflib
import json
from pathlib import Path

from quatlesson.course.editions import (
    PROGRESS_FILE,
    PROGRESS_LOCK,
    SOLUTIONS_FILE,
    STATE_FOLDER,
    UNREADABLE_MARK,
    Edition,
    read_edition,
)
from quatlesson.course.safe_writing import keep_aside, locked, write_atomically
from quatlesson.exercises import practice_variants, registry
from quatlesson.exercises.feedback import Feedback
from quatlesson.exercises.hints import HINTS
from quatlesson.exercises.variants import Variant


class Note:
    """A message shown in a notebook as plain text (no quotes around it).

    Examples
    --------
    >>> Note("Hint 1 of 2: look at the signs.")
    Hint 1 of 2: look at the signs.
    """

    def __init__(self, text: str) -> None:
        self.text = text

    def __str__(self) -> str:
        return self.text

    def __repr__(self) -> str:
        return self.text

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Note) and other.text == self.text


# What this kernel has seen: hints given, exercises checked correct, notes already said.
_hints_given: dict[str, int] = {}
_done_this_session: dict[str, None] = {}  # a dict keeps the order they were done in
_said: set[str] = set()


def _edition() -> Edition:
    return read_edition(Path.cwd())


def _known_id(exercise_id: object, asked_by: str) -> tuple[str | None, Note | None]:
    """(the id, None) when it names an exercise, else (None, a message saying what is wrong)."""
    known = [found.id for found in registry.all_exercises()]
    if not isinstance(exercise_id, str):
        return None, Note(
            f"{asked_by} needs an exercise id, as text such as {known[0]!r}; got {exercise_id!r}."
        )
    if exercise_id in known:
        return exercise_id, None
    close = difflib.get_close_matches(exercise_id, known, n=1)
    suggestion = f" Did you mean {close[0]!r}?" if close else ""
    return None, Note(
        f"There is no exercise {exercise_id!r}.{suggestion} "
        f"The id is the text in the exercise cell's check(...) line, e.g. {known[0]!r}."
    )


# ----- check, recording -------------------------------------------------------------------


def check(exercise_id: str, answer: object) -> Feedback:
    """Judge ``answer`` (see :func:`quatlesson.exercises.registry.check`) and, when it is
    correct, record the exercise as done. Never raises.

    Examples
    --------
    >>> check("dot-product", 32).correct
    True
    >>> print(check("dot-product", ...))  # doctest: +ELLIPSIS
    … Not answered yet. ...
    """
    variant = None if _graded_here(exercise_id) else practice_variants.in_front(exercise_id)
    if variant is None:
        feedback = registry.check(exercise_id, answer)
    else:  # a variant from another(id), or the student's own: judged on its numbers
        feedback = practice_variants.check_current(exercise_id, answer)
    if feedback.correct:
        _done_this_session[exercise_id] = None
        edition = _edition()
        if edition.kind == "learner":
            seed = None if variant is None else variant.seed
            _record(edition.folder / PROGRESS_FILE, exercise_id, seed)
    return feedback


def _graded_here(exercise_id: object) -> bool:
    """True when this copy of the course only receives answers to ``exercise_id`` (a
    graded hand-out, :mod:`quatlesson.exercises.graded`): no variant is judged here either."""
    found = {one.id: one for one in registry.all_exercises()}.get(exercise_id)
    return found is not None and found.judge.__module__ == "quatlesson.exercises.graded"


def _say_once(text: str, about: str = "") -> None:
    """Print ``text`` unless it, or a note ``about`` the same thing, was said already."""
    key = about or text
    if key not in _said:
        _said.add(key)
        print(text)


def _progress_lock(path: Path) -> Path:
    return path.parent / STATE_FOLDER / PROGRESS_LOCK


def _recorded(path: Path) -> tuple[list[str], dict[str, list[int]]]:
    """The exercises recorded as done in ``path`` and the variants solved (their seeds,
    per exercise), read holding the progress lock."""
    try:
        with locked(_progress_lock(path)):
            return _read_progress(path), _read_variants(path)
    except OSError as error:
        _say_once(f"(Your progress in {path} could not be read: {error}.)")
        return [], {}


def _read_progress(path: Path) -> list[str]:
    """The exercises recorded as done in ``path``; a missing file gives [].

    Call it holding the progress lock. A file that is not ``{"done": [ids...]}`` is kept
    aside, as ``progress.unreadable.json`` (then ``progress.unreadable-2.json``, and so
    on: every such copy is kept), the ids that can be read from it are kept, and a note
    says so, once.
    """
    if not path.exists():
        return []
    try:
        done = json.loads(path.read_text(encoding="utf-8"))["done"]
        if isinstance(done, list) and all(isinstance(item, str) for item in done):
            return done
        problem = "its list of exercises done is not a list of exercise ids"
    except (OSError, ValueError, KeyError, TypeError) as error:
        done, problem = [], f"{type(error).__name__}: {error}"
    valid = [item for item in done if isinstance(item, str)] if isinstance(done, list) else []
    try:
        kept = f" It is kept as {keep_aside(path, UNREADABLE_MARK).name}."
    except OSError:
        kept = ""
    readable = f" The {len(valid)} exercises done it names are kept." if valid else ""
    _say_once(
        f"(Your progress file {path.name} could not be read ({problem}).{kept}{readable} "
        "Starting a new record of your progress.)",
        about="unreadable progress",
    )
    return valid


def _read_variants(path: Path) -> dict[str, list[int]]:
    """The variants solved that ``path`` records, ``{"variants": {id: [seeds...]}}``
    beside ``"done"``; whatever cannot be read as that counts as none. Call it holding
    the progress lock, after :func:`_read_progress` (which says what is wrong with a file)."""
    try:
        variants = json.loads(path.read_text(encoding="utf-8")).get("variants", {})
        return {
            exercise_id: [seed for seed in seeds if isinstance(seed, int)]
            for exercise_id, seeds in variants.items()
            if isinstance(exercise_id, str) and isinstance(seeds, list)
        }
    except (OSError, ValueError, AttributeError):
        return {}


def _record(path: Path, exercise_id: str, seed: int | None = None) -> None:
    """Add ``exercise_id`` to the progress file (and, given the ``seed`` of the variant
    solved, that variant), holding the progress lock, so that two kernels recording at
    once both keep theirs; a file that cannot be written only says so."""
    try:
        with locked(_progress_lock(path)):
            done, variants = _read_progress(path), _read_variants(path)
            seeds = variants.get(exercise_id, [])
            if exercise_id in done and (seed is None or seed in seeds):
                return
            if seed is not None and seed not in seeds:
                variants[exercise_id] = [*seeds, seed]
            done = done if exercise_id in done else [*done, exercise_id]
            write_atomically(path, _progress_text(done, variants))
    except OSError as error:
        _say_once(f"(Your progress could not be saved in {path}: {error}.)")


def _progress_text(done: list[str], variants: dict[str, list[int]]) -> str:
    """The progress file's text: ``{"done": [...]}``, and the variants solved if any.

    Examples
    --------
    >>> print(_progress_text(["dot-product"], {}))
    {
     "done": [
      "dot-product"
     ]
    }
    <BLANKLINE>
    """
    record: dict[str, object] = {"done": done}
    if any(variants.values()):
        record["variants"] = {id: seeds for id, seeds in variants.items() if seeds}
    return json.dumps(record, indent=1) + "\n"


# ----- hint, solution ---------------------------------------------------------------------


def hint(exercise_id: str) -> Note:
    """The next hint for an exercise: each call gives one more, never the answer.

    Examples
    --------
    >>> print(hint("other-quaternion"))  # doctest: +ELLIPSIS
    Hint 1 of 2 for 'other-quaternion': In p' = q p q*, q appears twice...
    >>> print(hint(3))
    hint needs an exercise id, as text such as 'dot-product'; got 3.
    """
    exercise, problem = _known_id(exercise_id, "hint")
    if problem:
        return problem
    steps = HINTS.get(exercise, ())
    if not steps:
        return Note(f"There are no hints for {exercise!r} yet.")
    given = _hints_given.get(exercise, 0)
    if given < len(steps):
        _hints_given[exercise] = given + 1
        return Note(f"Hint {given + 1} of {len(steps)} for {exercise!r}: {steps[given]}")
    listed = "\n".join(f"{number}. {step}" for number, step in enumerate(steps, start=1))
    more = (
        f"\nsolution({exercise!r}) shows the worked solution."
        if _edition().kind == "learner"
        else ""
    )
    return Note(f"That was every hint for {exercise!r}:\n{listed}{more}")


def solution(exercise_id: str) -> Note:
    """The worked solution of an exercise, in the learner's edition only.

    In the student's edition (homework) it says, without raising, that the worked
    solutions come from the teacher after the deadline.

    Examples
    --------
    >>> print(solution(None))
    solution needs an exercise id, as text such as 'dot-product'; got None.
    """
    exercise, problem = _known_id(exercise_id, "solution")
    if problem:
        return problem
    edition = _edition()
    if edition.kind == "teacher":
        return Note(
            f"This is the teacher's edition: the solution of {exercise!r} is in its exercise "
            "cell, between ### BEGIN SOLUTION and ### END SOLUTION."
        )
    if edition.kind != "learner":
        return Note(
            "Solutions are not part of this edition of the course (the student's edition). "
            "Worked solutions are not available in this edition: your teacher releases them "
            f"after the deadline. Until then, hint({exercise!r}) gives hints, one step at a time."
        )
    of_variant = practice_variants.current_solution(exercise)
    if of_variant is not None:  # the variant another(id) put in front of the learner
        return Note(of_variant)
    path = edition.folder / STATE_FOLDER / SOLUTIONS_FILE
    try:
        found = json.loads(path.read_text(encoding="utf-8"))[exercise]
        code, notebook = found["code"], found["notebook"]
    except KeyError:
        return Note(f"This edition has no worked solution for {exercise!r}.")
    except (OSError, ValueError, TypeError) as error:
        return Note(
            f"The solutions file {path} could not be read ({type(error).__name__}); "
            "`make lab` builds it again."
        )
    task = {found.id: found for found in registry.all_exercises()}[exercise]
    return Note(
        f"Worked solution of {exercise!r} ({notebook}). {task.task}\n\n{code}\n\n"
        f"The checker accepts {task.accepts}. Put this in the exercise cell and run it."
    )


# ----- progress ---------------------------------------------------------------------------


def progress(notebook: str | None = None) -> Note:
    """Which exercises are done: per notebook, or for one notebook (its name, no .ipynb).

    Examples
    --------
    >>> print(progress(7))
    progress takes a notebook's name, such as '03_rotating_a_point', or nothing; got 7.
    """
    edition = _edition()
    done, variants = set(_done_this_session), {}
    if edition.kind == "learner":
        recorded, variants = _recorded(edition.folder / PROGRESS_FILE)
        done |= set(recorded)
    if notebook is None:
        names = list(edition.exercises)
    elif isinstance(notebook, str) and notebook.removesuffix(".ipynb") in edition.exercises:
        names = [notebook.removesuffix(".ipynb")]
    elif isinstance(notebook, str):
        known = ", ".join(edition.exercises) or "none here"
        return Note(f"There is no notebook {notebook!r} in this edition. Notebooks: {known}.")
    else:
        return Note(
            "progress takes a notebook's name, such as '03_rotating_a_point', or nothing; "
            f"got {notebook!r}."
        )
    lines = [_where(edition)]
    lines += [_notebook_line(name, edition.exercises[name], done) for name in names]
    lines.append(practice_variants.solved_line(variants))
    return Note("\n".join(line for line in lines if line))


def _where(edition: Edition) -> str:
    if edition.kind == "learner":
        return f"Your progress (recorded in {PROGRESS_FILE} beside your notebooks):"
    return (
        f"Exercises checked correct since the kernel started (the {edition.kind}'s edition "
        "keeps no record on disk):"
    )


def _notebook_line(name: str, exercises: list[str], done: set[str]) -> str:
    marks = "  ".join(("✓ " if exercise in done else "· ") + exercise for exercise in exercises)
    count = sum(exercise in done for exercise in exercises)
    return f"{name}: {count} of {len(exercises)} done   {marks}".rstrip()


# ----- another ----------------------------------------------------------------------------


def another(exercise_id: str) -> Variant | Note:
    """A new variant of an exercise, for practice in the learner's edition: ``check``,
    ``solution`` and ``progress`` then serve it. Call it again for one more.

    In the student's edition (homework) it changes nothing and says so: the exercise to
    hand in stays the one handed out (as here: a folder that is no edition counts as the
    student's).

    Examples
    --------
    >>> print(another("ps-inverse"))  # doctest: +ELLIPSIS
    another(id) is for practice, in the learner's edition. This is homework: the exercise ...
    """
    if _edition().kind == "student":
        return Note(
            "another(id) is for practice, in the learner's edition. This is homework: "
            "the exercise stays the one handed out."
        )
    fresh = practice_variants.another(exercise_id)
    return Note(fresh) if isinstance(fresh, str) else fresh
