"""Running notebooks in a fresh kernel and reading what they show: shared by the tests of
the editions (test_student_version.py, test_editions.py).

After Run All, the same kernel asks for help as a student stuck on each exercise would:
one more cell, tagged ``asks-for-help``, calls ``hint(id)`` and ``solution(id)`` for each
exercise of the notebook, with no import of its own (the notebook's first code cell must
have offered them). :func:`errors_by_cell` reports that cell when it fails (a NameError)
or when a reply is no real help for the folder's edition (see :func:`help_problems`), so
every test that runs an edition's notebooks checks its help too, in the same run.
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

import nbformat
from nbclient import NotebookClient

from quatlesson.course.editions import exercise_cells, read_edition
from quatlesson.course.kernels import UnixSocketKernelManager

ROOT = Path(__file__).resolve().parent.parent
# The course's notebooks. 00_start_here is always expected, so that an empty folder fails
# instead of passing without testing anything.
START_HERE = ROOT / "notebooks" / "00_start_here.ipynb"
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb")) or [START_HERE]
NOT_ANSWERED = "… Not answered yet."
CORRECT = "✓ Correct"
HELP_TAG = "asks-for-help"
# What each edition's solution(id) says: the learner's shows the solution, the student's
# says when it comes, the teacher's where it is.
SOLUTION_REPLIES = {
    "learner": "Worked solution of",
    "student": "your teacher releases them after the deadline",
    "teacher": "This is the teacher's edition",
}
HINT_REPLIES = ("Hint ", "That was every hint")


def help_cell(exercises: list[str], edition: str) -> dict:
    """The cell that asks for a hint and the solution of each exercise, after Run All."""
    ask = "(str(hint(exercise)), str(solution(exercise)))"
    source = f"{{exercise: {ask} for exercise in {exercises!r}}}"
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata.update({"tags": [HELP_TAG], "edition": edition})
    return cell


def run_notebook(notebook: dict, folder: Path) -> dict:
    """Run every cell in a fresh kernel working in ``folder``, then ask for help in it (a
    last cell, see :func:`help_cell`); errors are recorded, not raised."""
    # reads() also joins a source stored as a list of lines, which nbclient needs as text
    node = nbformat.reads(json.dumps(notebook), as_version=4)
    exercises = list(exercise_cells(node))
    if exercises:
        node.cells.append(help_cell(exercises, read_edition(folder).kind))
    run_every_cell(node, folder)
    return node


def run_every_cell(node: nbformat.NotebookNode, folder: Path) -> None:
    """Run every cell of ``node`` in a fresh kernel working in ``folder``, in place; an
    error is recorded in its cell's outputs, not raised."""
    NotebookClient(
        node,
        timeout=300,
        kernel_name="python3",
        kernel_manager_class=UnixSocketKernelManager,
        allow_errors=True,
        record_timing=False,
        resources={"metadata": {"path": str(folder)}},
    ).execute()


def tagged(cell: dict, tag: str) -> bool:
    return tag in cell.get("metadata", {}).get("tags", [])


def errors_by_cell(notebook: dict) -> dict[int, str]:
    """{cell index: exception name} for the cells whose run ended in an error, except the
    cells tagged raises-exception (they fail in every edition, by design); and the cell
    asking for help, when its replies are no real help (:func:`help_problems`)."""
    found = {}
    for index, cell in enumerate(notebook["cells"]):
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error" and not tagged(cell, "raises-exception"):
                found[index] = f"{output['ename']}: {output['evalue']}"
        if tagged(cell, HELP_TAG) and index not in found and help_problems(cell):
            found[index] = "asking for help: " + "; ".join(help_problems(cell))
    return found


def help_replies(cell: dict) -> dict[str, tuple[str, str]]:
    """{exercise id: (what hint(id) said, what solution(id) said)}, from the help cell."""
    try:
        return ast.literal_eval(shown_text(cell))
    except (ValueError, SyntaxError):  # no reply, or not the dict the cell builds
        return {}


def help_problems(cell: dict) -> list[str]:
    """What is wrong with the replies of the help cell: a hint that is no hint, or a
    solution(id) that is not what its edition should say."""
    expected = SOLUTION_REPLIES[cell["metadata"]["edition"]]
    replies = help_replies(cell)
    problems = [] if replies else ["no reply at all"]
    for exercise, (hint, solution) in replies.items():
        if not hint.startswith(HINT_REPLIES):
            problems.append(f"hint({exercise!r}) said {hint!r}")
        if expected not in solution:
            problems.append(f"solution({exercise!r}) said {solution!r}, not {expected!r}")
    return problems


def shown_text(cell: dict) -> str:
    """The plain text a cell's outputs show (printed text and text/plain results)."""
    return "".join(
        "".join(output.get("data", {}).get("text/plain", "")) + "".join(output.get("text", ""))
        for output in cell.get("outputs", [])
    )
