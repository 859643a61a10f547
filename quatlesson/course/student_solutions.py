"""Each student's worked solutions of their own numbers, for release after the deadline.

``make solutions STUDENTS="alice bob"`` (or ``ROSTER=file``, one student a line, or
``SUBMISSIONS=folder``, the students the grader finds there, a file's stem or an nbgrader
folder) writes, beside the usual pages, ``solutions/students/<student>/<notebook>.html`` for
every notebook that declares variants: the teacher's notebook run with that student's own
variants (the course's seed rule, :mod:`quatlesson.exercises.variants.seeds`), so each
worked solution computes from the numbers that student was given, and each check judges it.

Nothing a teacher has is lost: a page that is there already and differs is kept aside as
``<notebook>.previous.html`` (``.previous-2`` and so on), and the command says so.

The pages are drawn by ``tools/build_slides.py`` (its ``--solutions`` page), which calls
:func:`write_student_pages` when it is given students.
"""

from __future__ import annotations

import json
import re
import tempfile
from collections.abc import Callable
from pathlib import Path

import nbformat

from quatlesson.course.editions import declares_variants
from quatlesson.course.safe_writing import free_name, write_atomically
from quatlesson.exercises.variants.seeds import student_key

#: The command-line options that name students, and what each takes.
STUDENT_OPTIONS = {
    "--students": "names or ids, separated by spaces",
    "--roster": "a file with one student a line",
    "--submissions": "a folder of submissions, as make grade reads it",
}

#: Where the students' pages go, inside the solutions folder.
STUDENTS_FOLDER = "students"

#: How long one notebook may run for one student, in seconds.
TIMEOUT = 300

#: ``build_page(notebook, output, exporter, edition)``: writes ``output/<stem>.html``.
PageBuilder = Callable[..., Path]


class StudentsProblem(ValueError):
    """The students asked for cannot be read (a roster or folder missing, a name unusable)."""


def split_student_options(arguments: list[str]) -> tuple[list[str], dict[str, str]]:
    """The arguments without the student options, and those options.

    Examples
    --------
    >>> split_student_options(["--solutions", "--students", "alice bob", "notebooks", "out"])
    (['--solutions', 'notebooks', 'out'], {'--students': 'alice bob'})
    >>> split_student_options(["--roster=class.txt", "a", "b"])
    (['a', 'b'], {'--roster': 'class.txt'})
    """
    rest, options = [], {}
    items = iter(arguments)
    for argument in items:
        name, equals, value = argument.partition("=")
        if name not in STUDENT_OPTIONS:
            rest.append(argument)
            continue
        if not equals:
            value = next(items, "")
        if not value.strip():
            raise StudentsProblem(f"{name} needs {STUDENT_OPTIONS[name]}")
        options[name] = value
    return rest, options


def students_asked(options: dict[str, str]) -> list[str]:
    """The students the options name, in the order given, each once (``Alice`` and
    ``alice`` are one student: the seed rule reads them alike).

    Examples
    --------
    >>> students_asked({"--students": "alice  bob Alice"})
    ['alice', 'bob']
    """
    names = options.get("--students", "").split()
    if "--roster" in options:
        names += roster_names(Path(options["--roster"]))
    if "--submissions" in options:
        names += submitters(Path(options["--submissions"]))
    kept: dict[str, str] = {}
    for name in names:
        kept.setdefault(student_key(name), name)
    return list(kept.values())


def roster_names(path: Path) -> list[str]:
    """The students of a roster file: one a line; blank lines and ``#`` comments skipped.

    Examples
    --------
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     roster = Path(folder) / "class.txt"
    ...     _ = roster.write_text("# week 9\\nalice\\n\\n bob smith \\n")
    ...     roster_names(roster)
    ['alice', 'bob smith']
    """
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise StudentsProblem(
            f"the roster {path} could not be read ({type(error).__name__}): give a text file "
            "with one student a line, e.g. make solutions ROSTER=class.txt"
        ) from None
    names = (" ".join(line.split()) for line in lines)
    return [name for name in names if name and not name.startswith("#")]


def submitters(folder: Path) -> list[str]:
    """The students of a folder of submissions, named as the grader names them.

    Examples
    --------
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     _ = (Path(folder) / "bob.ipynb").write_text("{}")
    ...     submitters(Path(folder))
    ['bob']
    """
    # the grader's module, imported here: it is left out of the copy students get
    from quatlesson.course.grade_submissions import find_submissions

    try:
        return [found.student for found in find_submissions(folder)]
    except FileNotFoundError as error:
        raise StudentsProblem(str(error)) from None


def folder_name(student: str) -> str:
    """The folder of a student's pages: their name, with anything a path cannot hold
    replaced by ``_``.

    Examples
    --------
    >>> folder_name("alice"), folder_name("Bob Smith"), folder_name("../x")
    ('alice', 'Bob_Smith', '_x')
    """
    name = re.sub(r"[^\w@.-]+", "_", student.strip()).strip(".")
    name = re.sub(r"^[_.]+(?=.)", "_", name)
    if not name or name in {"_", ".", ".."}:
        raise StudentsProblem(f"{student!r} cannot name a folder: give a name or an id")
    return name


def notebooks_with_variants(notebooks: list[Path]) -> list[Path]:
    """The notebooks among ``notebooks`` that declare variants (each student has their own
    numbers there; elsewhere the usual page is every student's).

    Examples
    --------
    >>> [p.name for p in notebooks_with_variants(sorted(Path("notebooks").glob("0*.ipynb")))]
    ... # doctest: +SKIP
    ['09_problem_set.ipynb']
    """
    return [path for path in notebooks if declares_variants(_read_json(path))]


def _read_json(path: Path) -> dict:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}


def student_notebook(notebook: Path, student: str) -> nbformat.NotebookNode:
    """The teacher's ``notebook`` run with ``student``'s own variants: its first code cell
    calls ``use_student``, so each problem prints the student's numbers, each worked
    solution computes from them and each check judges that variant.

    Examples
    --------
    >>> node = student_notebook(Path("notebooks/09_problem_set.ipynb"), "alice")
    ... # doctest: +SKIP
    """
    from nbclient import NotebookClient

    from quatlesson.course.kernels import UnixSocketKernelManager

    node = nbformat.read(notebook, as_version=4)
    first = next(cell for cell in node.cells if cell.cell_type == "code")
    first.source += (
        f"\n\nfrom quatlesson.exercises import use_student\n\nuse_student({student!r})"
        f"  # {student}'s own numbers"
    )
    node.cells.insert(0, nbformat.v4.new_markdown_cell(heading(student, notebook.stem)))
    client = NotebookClient(
        node,
        timeout=TIMEOUT,
        kernel_name="python3",
        kernel_manager_class=UnixSocketKernelManager,
        resources={"metadata": {"path": str(notebook.parent)}},
    )
    client.execute()
    return node


def heading(student: str, name: str) -> str:
    """The first cell of a student's page.

    Examples
    --------
    >>> print(heading("alice", "09_problem_set"))  # doctest: +ELLIPSIS
    **Worked solutions for alice**: 09_problem_set with alice's own numbers...
    """
    return (
        f"**Worked solutions for {student}**: {name} with {student}'s own numbers (the "
        "course's seed rule gives each student their own), each solution computed from "
        "them and checked."
    )


def write_student_pages(
    notebooks: list[Path],
    output: Path,
    options: dict[str, str],
    build_page: PageBuilder,
    edition: str = "teacher",
) -> list[Path]:
    """Write each student's page of each notebook with variants, under
    ``output/students/<student>/``; a page there already that differs is kept aside first,
    and said. Returns the pages written (or left as they were).
    """
    students = students_asked(options)
    chosen = notebooks_with_variants(notebooks)
    if not students or not chosen:
        what = "no students were named" if not students else "no notebook declares variants"
        print(f"students' solutions: none written ({what})")
        return []
    pages = []
    for student in students:
        folder = output / STUDENTS_FOLDER / folder_name(student)
        for notebook in chosen:
            page = folder / f"{notebook.stem}.html"
            print(f"{student}: running {notebook.name} with {student}'s numbers", flush=True)
            text = _drawn(student_notebook(notebook, student), notebook.stem, build_page, edition)
            print(f"{student}: {write_keeping_previous(page, text)}", flush=True)
            pages.append(page)
    print(
        f"{len(pages)} students' pages, for {len(students)} students, in "
        f"{output / STUDENTS_FOLDER}/ (open them in a browser; no internet needed)"
    )
    return pages


def _drawn(node: nbformat.NotebookNode, stem: str, build_page: PageBuilder, edition: str) -> str:
    """The page's HTML, drawn by ``build_page`` from the run notebook in a scratch folder."""
    with tempfile.TemporaryDirectory() as scratch:
        source = Path(scratch) / f"{stem}.ipynb"
        nbformat.write(node, source)
        built = build_page(source, Path(scratch) / "page", None, edition)
        return shared_assets(built.read_text(encoding="utf-8"))


def shared_assets(page: str) -> str:
    """A student's page, two folders down, using the usual pages' ``_assets`` (MathJax),
    so that it is not copied once a student.

    Examples
    --------
    >>> shared_assets('<script src="_assets/mathjax/MathJax.js"></script>')
    '<script src="../../_assets/mathjax/MathJax.js"></script>'
    """
    return page.replace('"_assets/', '"../../_assets/')


def write_keeping_previous(page: Path, text: str) -> str:
    """Write ``text`` to ``page``; a different page there already is kept aside first.
    Returns what was done, as the command says it.

    Examples
    --------
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     page = Path(folder) / "09.html"
    ...     print(write_keeping_previous(page, "one"))  # doctest: +ELLIPSIS
    ...     print(write_keeping_previous(page, "one"))  # doctest: +ELLIPSIS
    ...     print(write_keeping_previous(page, "two"))  # doctest: +ELLIPSIS
    wrote .../09.html
    .../09.html unchanged
    wrote .../09.html (the page that was there is kept as .../09.previous.html)
    """
    try:
        before = page.read_text(encoding="utf-8")
    except FileNotFoundError:
        before = None
    except (OSError, UnicodeDecodeError):
        before = ""  # unreadable: kept aside all the same
    if before == text:
        return f"{page} unchanged"
    kept = ""
    if before is not None:
        aside = free_name(page, ".previous")
        page.rename(aside)
        kept = f" (the page that was there is kept as {aside})"
    write_atomically(page, text)
    return f"wrote {page}{kept}"
