"""The teacher's guide's commands work as written: the class's repository, pushed.

docs/teaching.md's section "A whole class: Binder or a JupyterHub" opens with the shell
lines that make the class's repository and push it. They are run here as a teacher would
type them, in a scratch folder, on a git with no settings at all (HOME and the XDG folder
empty, no system file): so no ``init.defaultBranch`` helps, and a new repository starts on
git's own default (``master`` on Debian's git 2.39). Two things stand in for what a test
cannot use: ``make student-repo`` is a copy of a built class repository, and
``<your class's repository>`` is a local bare repository. The bare repository must then
hold the commit on the branch that the guide's Binder and nbgitpuller links name.
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

import pytest

from quatlesson.course import student_repo

ROOT = Path(__file__).resolve().parents[1]
GUIDE = ROOT / "docs" / "teaching.md"
SECTION = "## A whole class: Binder or a JupyterHub"
PLACEHOLDER = "<your class's repository>"


def section(text: str, heading: str = SECTION) -> str:
    """The text of the guide under ``heading``, up to the next heading of its level.

    Example
    -------
    >>> section("## A\\nx\\n### a\\ny\\n## B\\nz\\n", "## A")
    '\\nx\\n### a\\ny\\n'
    """
    start = text.index(heading + "\n") + len(heading)
    following = re.search(r"(?m)^## ", text[start:])
    return text[start : start + following.start()] if following else text[start:]


def shell_lines(text: str) -> list[str]:
    """The lines of the first fenced code block of ``text``.

    Example
    -------
    >>> shell_lines("Do this:\\n\\n```\\nmake a\\ncd b\\n```\\n")
    ['make a', 'cd b']
    """
    match = re.search(r"(?ms)^```[^\n]*\n(.*?)^```", text)
    assert match, "no shell block in the guide's section"
    return match.group(1).splitlines()


def branches_in_links(text: str) -> dict[str, str]:
    """The branch each of the section's links names: Binder's and nbgitpuller's.

    Example
    -------
    >>> links = "https://mybinder.org/v2/gh/O/R/dev?urlpath=x HUB/git-pull?repo=y&branch=dev&u"
    >>> branches_in_links(links)
    {'binder': 'dev', 'nbgitpuller': 'dev'}
    """
    binder = re.search(r"mybinder\.org/v2/gh/[^/\s]+/[^/\s]+/([^?/\s`]+)", text)
    puller = re.search(r"git-pull\?[^\s`]*?branch=([^&\s`]+)", text)
    assert binder and puller, "the section has no Binder or no nbgitpuller link"
    return {"binder": binder.group(1), "nbgitpuller": puller.group(1)}


def as_run_here(lines: list[str], built: Path, bare: Path) -> str:
    """The guide's lines as a script, ``make student-repo`` and the placeholder replaced."""
    script = "\n".join(lines)
    assert "make student-repo" in script and PLACEHOLDER in script
    script = script.replace("make student-repo", f"cp -R '{built}' student-repo")
    return "set -e\n" + script.replace(PLACEHOLDER, f"'{bare}'") + "\n"


def git_without_settings(home: Path) -> dict[str, str]:
    """An environment where git reads no settings file; a name for the commit only."""
    env = {name: value for name, value in os.environ.items() if not name.startswith("GIT_")}
    home.mkdir(exist_ok=True)
    env.update(HOME=str(home), XDG_CONFIG_HOME=str(home / ".config"), GIT_CONFIG_NOSYSTEM="1")
    for who in ("AUTHOR", "COMMITTER"):
        env[f"GIT_{who}_NAME"] = "A Teacher"
        env[f"GIT_{who}_EMAIL"] = "teacher@example.org"
    return env


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> Path:
    """The class's repository, as `make student-repo` writes it."""
    return student_repo.write_student_repo(
        ROOT / "notebooks", tmp_path_factory.mktemp("built") / "student-repo"
    )


def test_the_binder_and_nbgitpuller_links_name_the_same_branch():
    branches = branches_in_links(section(GUIDE.read_text(encoding="utf-8")))
    assert branches["binder"] == branches["nbgitpuller"], branches


def test_the_guides_lines_push_the_class_repository_on_the_links_branch(built, tmp_path):
    text = section(GUIDE.read_text(encoding="utf-8"))
    bare = tmp_path / "class.git"
    env = git_without_settings(tmp_path / "empty-home")
    subprocess.run(["git", "init", "--quiet", "--bare", str(bare)], env=env, check=True)
    scratch = tmp_path / "teacher"
    scratch.mkdir()
    run = subprocess.run(
        ["bash", "-c", as_run_here(shell_lines(text), built, bare)],
        cwd=scratch, env=env, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert run.returncode == 0, f"the guide's lines fail as written:\n{run.stderr[-3000:]}"
    branch = branches_in_links(text)["binder"]
    pushed = subprocess.run(
        ["git", "--git-dir", str(bare), "ls-tree", "-r", "--name-only", f"refs/heads/{branch}"],
        env=env, capture_output=True, text=True,
    )  # fmt: skip
    assert pushed.returncode == 0, f"the class's repository has no branch {branch!r}"
    files = sorted(p.relative_to(built).as_posix() for p in built.rglob("*") if p.is_file())
    assert pushed.stdout.split() == files


def test_git_here_starts_a_repository_on_another_branch_than_main(tmp_path):
    """Why the guide names the branch: without settings, git's first branch is not main."""
    env = git_without_settings(tmp_path / "empty-home")
    subprocess.run(["git", "init", "--quiet", str(tmp_path / "new")], env=env, check=True)
    head = (tmp_path / "new" / ".git" / "HEAD").read_text(encoding="utf-8")
    if head.strip() == "ref: refs/heads/main":
        pytest.skip("this git starts on main by itself: the test above proves less here")
    assert head.strip() == "ref: refs/heads/master"
