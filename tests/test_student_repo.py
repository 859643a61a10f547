"""`make student-repo`: the class's repository for Binder, a JupyterHub or nbgitpuller.

Checked here: what it holds (the student's edition, a student README, an environment with
only what the notebooks need, nbgitpuller), that it never overwrites a folder, the build
plan repo2docker makes of it (``--no-build``: no Docker needed), and what its postBuild
installs, run into a fresh virtual environment: the package, non-editably (imported from
another folder, with HOME elsewhere and the repository folder gone, as on a hub that
mounts each student's home folder over it), and the course's JupyterLab extension, which
that environment's JupyterLab lists as enabled.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from fresh_venv import fresh_venv
from test_lab_extension import LABEXTENSIONS, NAME, SOURCE, files_of, package

from quatlesson.course import student_repo

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
# What a student never needs: the course's test, slide and grading tools.
TEACHER_TOOLS = {"pytest", "nbval", "hypothesis", "scipy", "playwright", "ruff",
                 "jupyter-repo2docker", "sphinx-revealjs", "jupyter-server-mathjax",
                 "jupyterlab-rise", "jupyterlab-slideshow", "nbgrader"}  # fmt: skip


@pytest.fixture(scope="module")
def repo(tmp_path_factory) -> Path:
    return student_repo.write_student_repo(
        ROOT / "notebooks", tmp_path_factory.mktemp("class") / "student-repo"
    )


def listed_lab_extensions(python: Path, env: dict[str, str]) -> str:
    """What `jupyter labextension list` says with ``python``'s JupyterLab, colours left out."""
    code = "import sys; from jupyterlab.labextensions import main; sys.exit(main())"
    listed = subprocess.run(
        [str(python), "-c", code, "list"], env=env, capture_output=True, text=True, timeout=120
    )
    assert listed.returncode == 0, listed.stderr[-2000:]
    return re.sub(r"\x1b\[[0-9;]*m", "", listed.stdout + listed.stderr)


def packages(environment: dict) -> set[str]:
    names = set()
    for entry in environment["dependencies"]:
        for requirement in entry["pip"] if isinstance(entry, dict) else [entry]:
            names.add(requirement.split("=")[0].lower())
    return names


def test_it_holds_the_students_edition_and_a_student_readme(repo):
    assert sorted(p.name for p in (repo / "notebooks").glob("*.ipynb")) == [
        p.name for p in NOTEBOOKS
    ]
    for notebook in (repo / "notebooks").glob("*.ipynb"):
        assert "BEGIN SOLUTION" not in notebook.read_text(encoding="utf-8"), notebook.name
    readme = (repo / "README.md").read_text(encoding="utf-8")
    for told in ("answer = ...", "check(", "hint(", "progress()", "Not answered yet",
                 "bash postBuild"):  # fmt: skip
        assert told in readme
    assert "make teach" not in readme and "make grade" not in readme  # not the teacher's
    assert (repo / "quatlesson" / "__init__.py").is_file()
    assert not list(repo.rglob("__pycache__"))


def test_it_holds_none_of_the_teachers_parts(repo):
    """No grader, hand-out or slide builder: only what the students' notebooks use."""
    course = sorted(p.name for p in (repo / "quatlesson" / "course").iterdir())
    assert course == ["__init__.py", "editions.py", "safe_writing.py"]


def test_its_environment_has_only_what_the_notebooks_need(repo):
    environment = yaml.safe_load((repo / "environment.yml").read_text(encoding="utf-8"))
    names = packages(environment)
    assert names == {
        "python",
        "pip",
        *student_repo.NOTEBOOK_PACKAGES,
        *student_repo.HELD_BACK,
        "nbgitpuller",
    }
    assert not names & TEACHER_TOOLS
    pins = student_repo.pinned_versions(ROOT / "constraints.txt")
    assert f"numpy={pins['numpy']}" in environment["dependencies"]
    assert f"jsonschema={pins['jsonschema']}" in environment["dependencies"]


def test_post_build_installs_the_package_not_editable(repo):
    post_build = repo / "postBuild"
    assert os.access(post_build, os.X_OK)
    commands = [line for line in post_build.read_text().splitlines() if "pip install" in line]
    assert commands == ["python -m pip install --no-deps ."]


def test_it_carries_the_courses_jupyterlab_extension(repo):
    """Issue 26: the screen-reader names of the widgets reach the class too."""
    assert files_of(repo / SOURCE.relative_to(ROOT)) == files_of(SOURCE)


def test_an_existing_folder_is_never_overwritten(tmp_path):
    target = tmp_path / "student-repo"
    target.mkdir()
    (target / "notes.txt").write_text("the teacher's")
    with pytest.raises(FileExistsError, match="Move it away"):
        student_repo.write_student_repo(ROOT / "notebooks", target)
    assert [p.name for p in target.iterdir()] == ["notes.txt"]
    assert student_repo.main([str(ROOT / "notebooks"), str(target)]) == 1


def test_repo2docker_plans_a_conda_build_then_post_build(repo):
    repo2docker = Path(sys.executable).parent / "repo2docker"
    plan = subprocess.run(
        [str(repo2docker), "--no-build", "--debug", str(repo)],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    text = plan.stdout + plan.stderr
    assert plan.returncode == 0, text[-3000:]
    assert "Building conda environment for python=3.11" in text  # the conda buildpack
    assert '--file "environment.yml"' in text
    assert "RUN ./postBuild" in text
    assert "requirements.txt" not in text and "pip install -e" not in text


def test_its_post_build_installs_what_works_from_anywhere(repo, tmp_path):
    """The repository's own postBuild, run as repo2docker runs it (its Python first on PATH,
    NB_PYTHON_PREFIX naming it), into a fresh venv: the package is installed non-editably
    (it imports with the repository folder gone and HOME elsewhere) and the course's
    JupyterLab extension is where that Python's JupyterLab finds it, enabled."""
    copy = shutil.copytree(repo, tmp_path / "checkout")
    venv = tmp_path / "venv"
    python, site = fresh_venv(venv)
    env = {**os.environ, "HOME": str(tmp_path / "other-home")}
    env.pop("PYTHONPATH", None)
    built = subprocess.run(
        ["bash", "postBuild"], cwd=copy, capture_output=True, text=True, timeout=300,
        env=env | {"PATH": f"{python.parent}{os.pathsep}{env['PATH']}",
                   "NB_PYTHON_PREFIX": str(venv), "PIP_DISABLE_PIP_VERSION_CHECK": "1"},
    )  # fmt: skip
    assert built.returncode == 0, built.stderr[-3000:]
    shutil.rmtree(copy)  # like a home folder mounted over the repository
    assert files_of(venv / LABEXTENSIONS / NAME) == files_of(SOURCE)
    listed = listed_lab_extensions(python, env)
    enabled = f"{venv / LABEXTENSIONS}\n        {NAME} v{package()['version']} enabled OK"
    assert enabled in listed, listed
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = "import json, quatlesson; print(json.dumps([quatlesson.__file__]))"
    where = subprocess.run(
        [str(python), "-c", code], cwd=elsewhere, env=env, capture_output=True, text=True
    )
    assert where.returncode == 0, where.stderr[-2000:]
    [path] = json.loads(where.stdout)
    assert Path(path).is_relative_to(site), f"imported {path}, not the installed copy"


def test_the_problem_set_is_graded_by_default_so_its_answers_stay_out(repo):
    """Issue 22: the repository holds no checker of a graded notebook, no teacher's test."""
    stand_in = (repo / "quatlesson/exercises/problem_set.py").read_text(encoding="utf-8")
    assert "register_graded(" in stand_in and "_ANSWER" not in stand_in
    assert not (repo / "tests").exists()
    readme = (repo / "README.md").read_text(encoding="utf-8")
    assert "`09_problem_set` is graded homework" in readme


def test_a_notebook_handed_out_as_practice_keeps_its_checkers(tmp_path):
    repo = student_repo.write_student_repo(
        ROOT / "notebooks", tmp_path / "practice", practice=["09_problem_set"]
    )
    name = "quatlesson/exercises/problem_set.py"
    assert (repo / name).read_bytes() == (ROOT / name).read_bytes()
    assert student_repo.main([str(ROOT / "notebooks"), str(tmp_path / "x"), "--graded", "7"]) == 1
