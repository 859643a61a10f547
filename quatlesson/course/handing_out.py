"""What students get of the package: per notebook handed out, *practice* or *graded*.

Used by ``make handout`` (tools/make_handout.py) and ``make student-repo``
(:mod:`quatlesson.course.student_repo`), so that both give students the same package.

- A **practice** notebook keeps its full checkers: ``check`` says at once whether an
  answer is right and names the classic mistakes. A determined student can then find the
  answers in the package, as with any self-checking worksheet.
- A **graded** notebook (:data:`GRADED_BY_DEFAULT`: the problem set) keeps none: each
  module of the package that holds its checkers is replaced, in the students' copy, by a
  module of the same name, written here, that registers the same exercise ids with judges
  of the answer's form only (:mod:`quatlesson.exercises.graded`). No answer, no named
  mistake, no example answer is left in it. The teacher's grader keeps the full checkers.

A module is replaced whole, so a notebook can be graded only when every exercise in its
checkers' modules is graded too, and the modules kept import nothing from them but the
text of what an answer may be (``*_ACCEPTS``). When that does not hold the hand-out is
refused with a message naming the module and what it shares.

Examples
--------
>>> graded_notebooks(["05_sample_question", "09_problem_set"])
['09_problem_set']
>>> graded_notebooks(["05_sample_question", "09_problem_set"], practice=["09_problem_set"])
[]
"""

from __future__ import annotations

import argparse
import ast
import importlib
from collections.abc import Iterable
from fnmatch import fnmatch
from pathlib import Path

from quatlesson.course.editions import read_edition

ROOT = Path(__file__).resolve().parents[2]
GRADED_BY_DEFAULT = ("09_problem_set",)
PACKAGE = "quatlesson"
#: The teacher's parts of the package, left out of what students get (the hand-out, the
#: class's repository): the grader and its kernel, the hand-out and the class's repository
#: themselves, the lecture's slides. What ``make lab`` needs (``editions``,
#: ``safe_writing``) stays. The grader's sandbox keeps them all: its kernel runs from there.
TEACHERS_PARTS = (
    "quatlesson/course/grade*.py",
    "quatlesson/course/limited_kernel.py",
    "quatlesson/course/handing_out.py",
    "quatlesson/course/student_repo.py",
    "quatlesson/course/student_repo_README.md",
    "quatlesson/course/presenting.py",
    "quatlesson/course/slide_layout.py",
    "quatlesson/course/student_solutions.py",
)


def graded_notebooks(
    notebooks: Iterable[str],
    graded: Iterable[str] | None = None,
    practice: Iterable[str] = (),
) -> list[str]:
    """The notebooks handed out graded: ``graded`` (None: :data:`GRADED_BY_DEFAULT`),
    less ``practice``. Names without ``.ipynb``; a name not among ``notebooks`` is refused.

    Examples
    --------
    >>> graded_notebooks(["00_start_here", "09_problem_set"], graded=["00_start_here"])
    ['00_start_here']
    >>> graded_notebooks(["00_start_here"], graded=["07"])
    Traceback (most recent call last):
    ...
    ValueError: no notebook '07' to hand out graded or as practice; the notebooks: 00_start_here
    """
    names = [name.removesuffix(".ipynb") for name in notebooks]
    if graded is None:
        graded = [name for name in GRADED_BY_DEFAULT if name in names]
    graded = [name.removesuffix(".ipynb") for name in graded]
    practice = [name.removesuffix(".ipynb") for name in practice]
    for name in graded + practice:
        if name not in names:
            raise ValueError(
                f"no notebook {name!r} to hand out graded or as practice; "
                f"the notebooks: {', '.join(names)}"
            )
    return [name for name in names if name in graded and name not in practice]


def checker_modules() -> dict[str, list[str]]:
    """Each module of the teacher's package that registers exercises, and their ids.

    Examples
    --------
    >>> checker_modules()["quatlesson.exercises.problem_set"][0]
    'ps-complex-2d'
    """
    from quatlesson.exercises import all_exercises

    modules: dict[str, list[str]] = {}
    for found in all_exercises():
        modules.setdefault(found.judge.__module__, []).append(found.id)
    return modules


def modules_to_replace(graded_ids: set[str]) -> dict[str, list[str]]:
    """The checker modules that hold graded exercises, each with its exercise ids.

    Raises ``ValueError`` when such a module holds exercises that are not graded.

    Examples
    --------
    >>> ids = checker_modules()["quatlesson.exercises.problem_set"]
    >>> list(modules_to_replace(set(ids)))
    ['quatlesson.exercises.problem_set']
    """
    chosen = {}
    for module, ids in checker_modules().items():
        if not graded_ids & set(ids):
            continue
        practice = [exercise for exercise in ids if exercise not in graded_ids]
        if practice:
            raise ValueError(
                f"{module} checks graded exercises and also {', '.join(practice)}, which "
                "are handed out as practice: grade their notebooks too, or hand this one "
                "out as practice"
            )
        chosen[module] = ids
    return chosen


def imported_names(package_dir: Path, module: str, skip: set[str]) -> dict[str, list[str]]:
    """Which names each file of the package (but the modules in ``skip``) imports from
    ``module`` with ``from module import ...``.

    Examples
    --------
    >>> imported_names(ROOT / PACKAGE, "quatlesson.exercises.problem_set", set())
    {'quatlesson/exercises/alternatives.py': ['QUATERNION_ACCEPTS']}
    """
    found = {}
    for path in sorted(package_dir.rglob("*.py")):
        name = module_name(path.relative_to(package_dir.parent))
        if name in skip:
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names = [
            alias.name
            for node in ast.walk(tree)
            if isinstance(node, ast.ImportFrom) and node.module == module
            for alias in node.names
        ]
        if names:
            found[path.relative_to(package_dir.parent).as_posix()] = names
    return found


def module_name(relative: Path) -> str:
    """``quatlesson/exercises/start.py`` as the module ``quatlesson.exercises.start``.

    Examples
    --------
    >>> module_name(Path("quatlesson/exercises/start.py"))
    'quatlesson.exercises.start'
    """
    return ".".join(relative.with_suffix("").parts)


def kept_texts(module: str, wanted: Iterable[str]) -> dict[str, str]:
    """The text constants ``wanted`` of ``module`` that a graded stand-in must keep: only
    the ``*_ACCEPTS`` ones, which say what an answer may be; any other name is refused.

    Examples
    --------
    >>> kept_texts("quatlesson.exercises.problem_set", ["POINT_ACCEPTS"])["POINT_ACCEPTS"][:8]
    'a point:'
    """
    loaded = importlib.import_module(module)
    texts = {}
    for name in wanted:
        value = getattr(loaded, name, None)
        if not (name.endswith("_ACCEPTS") and isinstance(value, str)):
            raise ValueError(
                f"{module} cannot be replaced for graded homework: {name} is imported from "
                "it elsewhere in the package (move it to a module without answers)"
            )
        texts[name] = value
    return texts


def stand_in_source(module: str, ids: list[str], texts: dict[str, str]) -> str:
    """The text of the module that replaces ``module`` in a graded hand-out.

    Examples
    --------
    >>> source = stand_in_source("quatlesson.exercises.start", ["dot-product"], {})
    >>> "register_graded(\\n    'dot-product',\\n" in source
    True
    """
    from quatlesson.exercises import all_exercises

    tasks = {found.id: found.task for found in all_exercises()}
    lines = [
        f'"""The exercises checked in {module}, handed out graded.',
        "",
        "This copy of the course does not hold their checkers: ``check`` says whether an",
        "answer is well formed and that it will be graded after the deadline, the same for a",
        "right and a wrong answer. Written by the course's hand-out (make handout).",
        '"""',
        "",
        "from quatlesson.exercises.graded import register_graded",
        "",
    ]
    lines += [f"{name} = {value!r}" for name, value in texts.items()]
    lines += [""] if texts else []
    lines += [
        f"register_graded(\n    {exercise!r},\n    {tasks[exercise]!r},\n)" for exercise in ids
    ]
    return "\n".join(lines) + "\n"


def exercises_of(edition_dir: Path) -> dict[str, list[str]]:
    """Each notebook of an edition folder (name without ``.ipynb``) and its exercise ids."""
    return {
        name.removesuffix(".ipynb"): ids
        for name, ids in read_edition(edition_dir).exercises.items()
    }


def students_package(
    edition_dir: Path,
    graded: list[str],
    root: Path = ROOT,
    leave_out: Iterable[str] = (),
) -> dict[str, bytes]:
    """Every file of the package as students get it: path (``quatlesson/...``) to bytes.

    The modules holding the checkers of the ``graded`` notebooks of ``edition_dir`` are
    replaced by stand-ins (:func:`stand_in_source`); the files matching a pattern of
    ``leave_out`` (e.g. :data:`TEACHERS_PARTS`) are left out; every other file is copied.

    Examples
    --------
    >>> import tempfile
    >>> from quatlesson.course.editions import write_student_edition
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = write_student_edition(ROOT / "notebooks", folder)
    ...     files = students_package(Path(folder), ["09_problem_set"])
    ...     handed_out = students_package(Path(folder), [], leave_out=TEACHERS_PARTS)
    >>> b"_ANSWER" in files["quatlesson/exercises/problem_set.py"]
    False
    >>> "quatlesson/course/grade.py" in handed_out, "quatlesson/course/grade.py" in files
    (False, True)
    """
    package_dir = root / PACKAGE
    files = {
        path.relative_to(root).as_posix(): path.read_bytes()
        for path in sorted(package_dir.rglob("*"))
        if path.is_file() and "__pycache__" not in path.parts and path.suffix != ".pyc"
        and not any(fnmatch(path.relative_to(root).as_posix(), part) for part in leave_out)
    }  # fmt: skip
    by_notebook = exercises_of(edition_dir)
    graded_ids = {exercise for name in graded for exercise in by_notebook.get(name, [])}
    replaced = modules_to_replace(graded_ids)
    for module, ids in replaced.items():
        wanted = {
            name
            for names in imported_names(package_dir, module, set(replaced)).values()
            for name in names
        }
        source = stand_in_source(module, ids, kept_texts(module, sorted(wanted)))
        files[module.replace(".", "/") + ".py"] = source.encode("utf-8")
        if module in VARIANT_JUDGES:  # the same answers, for every student's numbers
            files[VARIANT_JUDGES[module]] = VARIANT_JUDGES_LEFT_OUT.encode("utf-8")
    return files


#: The module of variant judges (right answers and worked solutions for any numbers) that
#: goes with a checkers' module: when that one is replaced, this one is emptied.
VARIANT_JUDGES = {
    "quatlesson.exercises.problem_set": "quatlesson/exercises/variants/problem_set_judges.py",
}

#: What the students get instead of a module of variant judges of graded exercises.
VARIANT_JUDGES_LEFT_OUT = (
    '"""Left out of this copy: its exercises are graded homework here, judged by your teacher."""\n'
)


# ----- the teacher's choice, on the command line; the students' README ---------------------

GRADED_PLACE = "{graded notebooks}"


def add_choice_options(parser: argparse.ArgumentParser) -> None:
    """Add ``--graded NAME ...`` and ``--practice NAME ...`` to a command's options.

    Examples
    --------
    >>> parser = argparse.ArgumentParser()
    >>> add_choice_options(parser)
    >>> parser.parse_args(["--practice", "09_problem_set"])
    Namespace(graded=None, practice=['09_problem_set'])
    """
    parser.add_argument(
        "--graded", nargs="*", metavar="NAME", default=None,
        help="notebooks handed out graded: check says only whether an answer is well formed "
        f"(default: {' '.join(GRADED_BY_DEFAULT)})",
    )  # fmt: skip
    parser.add_argument(
        "--practice", nargs="*", metavar="NAME", default=[],
        help="notebooks handed out as practice: check says at once whether an answer is right",
    )  # fmt: skip


def readme_for(text: str, graded: list[str]) -> str:
    """The students' README with the line :data:`GRADED_PLACE` saying what is graded.

    Examples
    --------
    >>> print(readme_for("{graded notebooks}", ["09_problem_set"]))  # doctest: +ELLIPSIS
    In this copy, `09_problem_set` is graded homework: there ...
    >>> print(readme_for("{graded notebooks}", []))
    In this copy no notebook is graded homework: every check answers at once.
    """
    if not graded:
        sentence = "In this copy no notebook is graded homework: every check answers at once."
    else:
        names = ", ".join(f"`{name}`" for name in graded)
        verb = "is" if len(graded) == 1 else "are"
        sentence = (
            f"In this copy, {names} {verb} graded homework: there `check` cannot tell a right "
            'answer from a wrong one. It says "✉ Received. Well formed: ..." when your answer '
            "is readable and of the right form (a number, a point, a unit quaternion, an axis "
            "and an angle...), or what is wrong with its form; your teacher grades the answers "
            "after the deadline. `progress()` does not count them."
        )
    return text.replace(GRADED_PLACE, sentence)
