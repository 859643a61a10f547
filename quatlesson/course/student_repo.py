"""The class's repository: the student's edition, for Binder, a JupyterHub or nbgitpuller.

Used by ``make student-repo``. It writes one folder (``student-repo/`` by default) to push
as a Git repository of its own:

- ``notebooks/``: the student's edition (as ``make student``: no solution, none on request);
- ``quatlesson/`` and ``pyproject.toml``: the helper package with its checkers, less the
  teacher's parts (the grader, the hand-out, this module, the lecture's slides), less those
  of the notebooks handed out graded (``--graded``, by default the problem set; see
  :mod:`quatlesson.course.handing_out`), whose checkers only check an answer's form;
- ``README.md``: for the student (how to open, answer, check, get a hint, see progress);
- ``environment.yml``: only what the notebooks need, at the course's pinned versions, and
  nbgitpuller (so the hub's links that pull this repository work); no test, slide or
  grading tool;
- ``postBuild``: installs the package **non-editably** (``pip install --no-deps .``) into
  the image's Python, so ``import quatlesson`` works from any folder, also on a hub that
  mounts each student's own home folder over the repository's copy; the course's
  quiet JupyterLab settings; and the course's JupyterLab extension, from
  ``jupyter/labextensions/quatlesson-access`` (it names the widgets' slider handles, Play
  buttons and live pictures for screen readers).

repo2docker (Binder, and the image builders of most hubs) reads ``environment.yml`` and
then runs ``postBuild``. An existing folder is never overwritten: the command refuses.

Usage: python -m quatlesson.course.student_repo notebooks student-repo [--graded NAME ...]
       [--practice NAME ...]
"""

from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

from quatlesson.course.editions import write_student_edition
from quatlesson.course.handing_out import (
    TEACHERS_PARTS,
    add_choice_options,
    graded_notebooks,
    readme_for,
    students_package,
)

ROOT = Path(__file__).resolve().parents[2]
#: Left out besides the teacher's parts: the hand-out's tests run notebooks with
#: ``kernels``, and the class's repository has no tests.
LEFT_OUT = (*TEACHERS_PARTS, "quatlesson/course/kernels.py")
# What the notebooks import or need to be shown: pyproject.toml's own dependencies.
NOTEBOOK_PACKAGES = ("numpy", "matplotlib", "ipywidgets", "ipympl", "ipykernel", "jupyterlab")
# Held back as constraints.txt holds them, in every environment.yml, though the notebooks do
# not import them: a newer jsonschema adds a second to every start of JupyterLab.
HELD_BACK = ("jsonschema",)
NBGITPULLER = "nbgitpuller==1.3.0"  # the version seen working with JupyterLab 4.6 here
README = Path(__file__).resolve().parent / "student_repo_README.md"
# The course's JupyterLab extension, prebuilt (screen-reader names for the widgets).
LAB_EXTENSION = Path("jupyter", "labextensions", "quatlesson-access")

POST_BUILD = """#!/bin/bash
# repo2docker (Binder, JupyterHub images) runs this once, after environment.yml.
# The course's package, installed as a copy in the image's Python (not --editable): it
# imports from any folder, even when the hub mounts each student's home folder over this
# one. Its dependencies are already there, pinned by environment.yml, so --no-deps.
set -euo pipefail
python -m pip install --no-deps .
# JupyterLab without the news question or the update check (the course's settings).
prefix="${NB_PYTHON_PREFIX:-$(python -c 'import sys; print(sys.prefix)')}"
settings="$prefix/share/jupyter/lab/settings"
mkdir -p "$settings"
cp jupyter/overrides.json "$settings/"
# The course's JupyterLab extension (it names the widgets' slider handles, Play buttons and
# live pictures for screen readers), prebuilt: copied where JupyterLab finds extensions.
labextensions="$prefix/share/jupyter/labextensions"
mkdir -p "$labextensions"
rm -rf "$labextensions/quatlesson-access"
cp -R jupyter/labextensions/quatlesson-access "$labextensions/quatlesson-access"
"""


def pinned_versions(constraints: Path) -> dict[str, str]:
    """Package name (lower case, ``-`` for ``_``) to version, from a constraints file.

    Example
    -------
    >>> pinned_versions(ROOT / "constraints.txt")["numpy"].count(".")
    2
    """
    pins = {}
    for line in constraints.read_text(encoding="utf-8").splitlines():
        if "==" in line:
            name, version = line.split("==")
            pins[name.strip().lower().replace("_", "-")] = version.strip()
    return pins


def environment_yml(pins: dict[str, str], python: str = "3.11") -> str:
    """The student repository's environment.yml: the notebooks' packages and nbgitpuller.

    Example
    -------
    >>> pins = {name: "1.0" for name in NOTEBOOK_PACKAGES + HELD_BACK}
    >>> print(environment_yml(pins).splitlines()[0])
    # The environment of the class's repository (repo2docker: Binder, JupyterHub images).
    """
    packages = NOTEBOOK_PACKAGES + HELD_BACK
    missing = [name for name in packages if name not in pins]
    if missing:
        raise ValueError(f"constraints.txt pins no version of {missing}: add them there")
    conda = "\n".join(f"  - {name}={pins[name]}" for name in packages)
    return (
        "# The environment of the class's repository (repo2docker: Binder, JupyterHub images).\n"
        "# Only what the notebooks need, at the versions the course was tested with; then\n"
        "# postBuild installs the quatlesson package itself.\n"
        "name: quatlesson\n"
        "channels:\n  - conda-forge\n"
        f"dependencies:\n  - python={python}\n  - pip\n{conda}\n"
        "  - pip:\n"
        "      # nbgitpuller: the hub's links that pull this repository into a student's home\n"
        f"      - {NBGITPULLER}\n"
    )


def write_student_repo(
    source: Path | str,
    target: Path | str,
    root: Path = ROOT,
    graded: list[str] | None = None,
    practice: list[str] = (),
) -> Path:
    """Write the class's repository from the teacher's notebooks in ``source`` into ``target``.

    ``graded`` and ``practice`` name the notebooks handed out graded or as practice (see
    :func:`quatlesson.course.handing_out.graded_notebooks`: by default the problem set is
    graded, and its checkers are not in the repository). Raises ``FileExistsError`` when
    ``target`` exists: nothing of a teacher's is overwritten.

    Example
    -------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     repo = write_student_repo(ROOT / "notebooks", Path(folder) / "student-repo")
    ...     sorted(path.name for path in repo.iterdir())[:4]
    ['README.md', 'environment.yml', 'jupyter', 'notebooks']
    """
    source, target = Path(source), Path(target)
    if target.exists():
        raise FileExistsError(
            f"{target} exists: nothing was written. Move it away (or give another folder), "
            "then run the command again"
        )
    write_student_edition(source, target / "notebooks")
    names = [path.stem for path in sorted(Path(source).glob("*.ipynb"))]
    chosen = graded_notebooks(names, graded, practice)
    package = students_package(target / "notebooks", chosen, root, leave_out=LEFT_OUT)
    for name, data in package.items():
        (target / name).parent.mkdir(parents=True, exist_ok=True)
        (target / name).write_bytes(data)
    shutil.copy(root / "pyproject.toml", target / "pyproject.toml")
    (target / "jupyter").mkdir()
    shutil.copy(root / "jupyter" / "overrides.json", target / "jupyter" / "overrides.json")
    shutil.copytree(root / LAB_EXTENSION, target / LAB_EXTENSION)
    readme = readme_for(README.read_text(encoding="utf-8"), chosen)
    (target / "README.md").write_text(readme, encoding="utf-8")
    pins = pinned_versions(root / "constraints.txt")
    (target / "environment.yml").write_text(environment_yml(pins), encoding="utf-8")
    post_build = target / "postBuild"
    post_build.write_text(POST_BUILD, encoding="utf-8")
    post_build.chmod(0o755)  # repo2docker runs postBuild only when it is executable
    return target


def main(arguments: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m quatlesson.course.student_repo", description=__doc__.split("\n")[0]
    )
    parser.add_argument("source", type=Path, help="the teacher's notebooks")
    parser.add_argument("target", type=Path, help="the folder to write (must not exist)")
    add_choice_options(parser)
    options = parser.parse_args(sys.argv[1:] if arguments is None else arguments)
    try:
        repo = write_student_repo(
            options.source, options.target, graded=options.graded, practice=options.practice
        )
    except (FileExistsError, FileNotFoundError, ValueError) as error:
        print(f"student-repo: {error}", file=sys.stderr)
        return 1
    count = sum(1 for path in repo.rglob("*") if path.is_file())
    print(f"wrote {repo}/ ({count} files): push it as the class's repository (see its README.md)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
