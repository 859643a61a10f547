"""Every exercise's worked solution shows its working, step by step (issue 23).

``solution(id)`` prints an exercise's solution region (the code between ``### BEGIN
SOLUTION`` and ``### END SOLUTION``) as the worked solution. A student who asks for it needs
the steps, not only the final value or one package call. The standard, checked on the
solution region of every exercise cell of ``notebooks/*.ipynb``:

1. Its last statement is ``answer = ...``, and that expression reads at least one name the
   region assigned before it: the answer is computed from the steps, never typed in.
2. Besides that statement there are at least :data:`STEPS` statements, of which at least
   :data:`NAMED` assign a name: each intermediate value has a name a student can print.
3. At least :data:`COMMENTS` comments (a comment line, or a comment at the end of a line):
   each step is said in words.

The region must also leave nothing the rest of the notebook relies on (a separate test): a
name it assigns must not be read by a later cell outside the solution regions before that
cell assigns it itself, since in the learner's and student's editions the region is gone
and the two editions would compute different things.

An exercise whose answer is a single fact with no working to show (e.g. "which order?"
answered by a name) may be listed in :data:`SINGLE_FACTS` with the reason; every entry must
still be needed, and still be an exercise.

Run it on some notebooks only with ``-k``, e.g. ``-k "03_rotating or 05_sample"``.
"""

from __future__ import annotations

import ast
import io
import tokenize

import nbformat
import pytest
from notebook_runs import NOTEBOOKS

from quatlesson.course.editions import exercise_of, has_solution, solution_code

STEPS = 3
NAMED = 2
COMMENTS = 2

# {exercise id: why its answer is a single fact, with no working to show}
SINGLE_FACTS: dict[str, str] = {}


def _code(source: str) -> str:
    """A cell's code as Python reads it: IPython's %magics and !commands left out."""
    return "\n".join(
        "" if line.lstrip().startswith(("%", "!")) else line for line in source.splitlines()
    )


def _solutions() -> list[tuple[str, str, str]]:
    """(notebook stem, exercise id, solution code) of every exercise cell."""
    found = []
    for path in NOTEBOOKS:
        notebook = nbformat.read(path, as_version=4)
        for cell in notebook.cells:
            if cell.cell_type == "code" and has_solution(cell.source):
                found.append((path.stem, exercise_of(cell.source), solution_code(cell.source)))
    return found


SOLUTIONS = _solutions()


def shortfalls(code: str) -> list[str]:
    """What a solution region lacks of the standard of this module's docstring ([] if none).

    >>> for problem in shortfalls("answer = 1 / 1j\\n"):
    ...     print(problem)
    answer = ... reads no name of the steps above it
    0 statements besides answer = ... (3 needed)
    0 steps assign a name (2 needed)
    0 comments (2 needed)
    >>> shortfalls(
    ...     "# the quarter turn\\nturn = 1j\\n# its inverse\\nback = 1 / turn\\n"
    ...     "print(turn * back)\\nanswer = back\\n"
    ... )
    []
    """
    try:
        statements = ast.parse(code).body
    except SyntaxError as error:
        return [f"does not parse: {error}"]
    problems = []
    last = statements[-1] if statements else None
    is_answer = (
        isinstance(last, ast.Assign)
        and len(last.targets) == 1
        and isinstance(last.targets[0], ast.Name)
        and last.targets[0].id == "answer"
    )
    steps = statements[:-1] if is_answer else statements
    named = {
        target.id
        for step in steps
        for node in ast.walk(step)
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store)
        for target in [node]
    }
    if not is_answer:
        problems.append("its last statement is not answer = ...")
    elif not {node.id for node in ast.walk(last.value) if isinstance(node, ast.Name)} & named:
        problems.append("answer = ... reads no name of the steps above it")
    if len(steps) < STEPS:
        problems.append(f"{len(steps)} statements besides answer = ... ({STEPS} needed)")
    assigning = [s for s in steps if isinstance(s, (ast.Assign, ast.AugAssign, ast.AnnAssign))]
    if len(assigning) < NAMED:
        problems.append(f"{len(assigning)} steps assign a name ({NAMED} needed)")
    words = tokenize.generate_tokens(io.StringIO(code).readline)
    comments = sum(token.type == tokenize.COMMENT for token in words)
    if comments < COMMENTS:
        problems.append(f"{comments} comments ({COMMENTS} needed)")
    return problems


@pytest.mark.parametrize(
    ("notebook", "exercise", "code"),
    SOLUTIONS,
    ids=[f"{notebook}-{exercise}" for notebook, exercise, _ in SOLUTIONS],
)
def test_the_worked_solution_shows_its_working(notebook, exercise, code):
    problems = shortfalls(code)
    if exercise in SINGLE_FACTS:
        assert problems, f"{exercise} now shows its working: take it out of SINGLE_FACTS"
        return
    assert problems == [], (
        f"{notebook}, {exercise}: the worked solution does not show its working: "
        + "; ".join(problems)
        + f"\n--- its code:\n{code}"
    )


def test_every_single_fact_is_an_exercise():
    assert set(SINGLE_FACTS) <= {exercise for _, exercise, _ in SOLUTIONS}


# ----- what the rest of a notebook reads ---------------------------------------------------


def _bound_inside(node: ast.AST) -> set[str]:
    """Names bound by the comprehensions, lambdas and functions within ``node``."""
    bound = set()
    for inner in ast.walk(node):
        if isinstance(inner, ast.comprehension):
            bound |= {n.id for n in ast.walk(inner.target) if isinstance(n, ast.Name)}
        elif isinstance(inner, (ast.Lambda, ast.FunctionDef, ast.AsyncFunctionDef)):
            arguments = inner.args
            every = arguments.posonlyargs + arguments.args + arguments.kwonlyargs
            every += [a for a in (arguments.vararg, arguments.kwarg) if a]
            bound |= {argument.arg for argument in every}
            if not isinstance(inner, ast.Lambda):
                bound |= {
                    n.id
                    for statement in inner.body
                    for n in ast.walk(statement)
                    if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store)
                }
    return bound


def _reads(node: ast.AST) -> set[str]:
    loaded = {
        n.id for n in ast.walk(node) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)
    }
    return loaded - _bound_inside(node)


def _stores(node: ast.AST) -> set[str]:
    return {
        n.id for n in ast.walk(node) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store)
    }


def _read_before_assigned(statements: list[ast.stmt], names: set[str]) -> tuple[set[str], set[str]]:
    """(names of ``names`` read before being assigned, names of ``names`` left unassigned)."""
    read: set[str] = set()
    for statement in statements:
        if isinstance(statement, (ast.For, ast.AsyncFor)):
            read |= _reads(statement.iter) & names
            names = names - _stores(statement.target)
            found, names = _read_before_assigned(statement.body + statement.orelse, names)
            read |= found
        elif isinstance(statement, (ast.If, ast.While)):
            read |= _reads(statement.test) & names
            found, names = _read_before_assigned(statement.body + statement.orelse, names)
            read |= found
        elif isinstance(statement, (ast.With, ast.AsyncWith)):
            for item in statement.items:
                read |= _reads(item.context_expr) & names
                if item.optional_vars is not None:
                    names = names - _stores(item.optional_vars)
            found, names = _read_before_assigned(statement.body, names)
            read |= found
        elif isinstance(statement, ast.Try):
            found, left = _read_before_assigned(statement.body, names)
            read |= found
            for handler in statement.handlers:
                found, _ = _read_before_assigned(handler.body, names - {handler.name})
                read |= found
            found, names = _read_before_assigned(statement.orelse + statement.finalbody, left)
            read |= found
        elif isinstance(statement, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            read |= _reads(statement) & names
            names = names - {statement.name}
        else:
            value = getattr(statement, "value", None)
            if isinstance(statement, ast.AugAssign):
                read |= {
                    n.id for n in ast.walk(statement.target) if isinstance(n, ast.Name)
                } & names
            read |= _reads(statement if value is None else value) & names
            if isinstance(statement, ast.Assign):
                read |= {r for t in statement.targets for r in _reads(t)} & names
            names = names - _stores(statement)
    return read, names


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[path.stem for path in NOTEBOOKS])
def test_no_later_cell_reads_a_name_only_a_solution_assigns(path):
    notebook = nbformat.read(path, as_version=4)
    left_by: dict[str, str] = {}  # name -> the exercise whose solution assigned it last
    problems = []
    for number, cell in enumerate(notebook.cells):
        if cell.cell_type != "code":
            continue
        if has_solution(cell.source):
            exercise = exercise_of(cell.source)
            names = _stores(ast.parse(solution_code(cell.source))) - {"answer"}
            left_by.update(dict.fromkeys(names, exercise))
            continue
        statements = ast.parse(_code(cell.source)).body
        read, left = _read_before_assigned(statements, set(left_by))
        problems += [
            f"cell {number} reads {name!r}, last assigned by the solution of {left_by[name]}"
            for name in sorted(read)
        ]
        left_by = {name: exercise for name, exercise in left_by.items() if name in left}
    assert problems == [], f"{path.name}: " + "; ".join(problems)
