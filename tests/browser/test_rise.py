"""Slides in a real browser, with the network cut off (only this machine answers).

- the live RISE slideshow of a notebook (``/rise/<path>``, the jupyterlab-rise extension)
  shows its first slide with the math typeset, and asks nothing of the internet;
- the static deck of ``make slides`` does the same from a file;
- widgets in front of a class: JupyterLab's Presentation Mode runs them live; inside RISE
  they do not render with ipywidgets 8 (see docs/teaching.md).

Fixtures (``jupyter_lab``, ``lab_root``, ``page``, ``open_notebook``) are in conftest.py.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import ipywidgets
import nbformat
import pytest

REPOSITORY = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPOSITORY / "tools"))

import build_slides  # noqa: E402  (tools/ is a folder of scripts, not a package)

pytestmark = pytest.mark.browser

FIRST_SLIDE_MATH = ".reveal .slides section.present mjx-container"
IPYWIDGETS_MAJOR = int(ipywidgets.__version__.split(".")[0])


def cell(kind: str, slide_type: str, source: str) -> nbformat.NotebookNode:
    make = nbformat.v4.new_markdown_cell if kind == "markdown" else nbformat.v4.new_code_cell
    made = make(source)
    made.metadata["slideshow"] = {"slide_type": slide_type}
    return made


def write_notebook(path: Path, cells: list[nbformat.NotebookNode]) -> str:
    """Write a small notebook for a test; return its name (relative to the server root)."""
    notebook = nbformat.v4.new_notebook(
        cells=cells,
        metadata={
            "rise": {"theme": "white"},
            "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
        },
    )
    nbformat.write(notebook, path)
    return path.name


def math_notebook(folder: Path) -> str:
    return write_notebook(
        folder / "rise_math.ipynb",
        [
            cell(
                "markdown",
                "slide",
                "# Half angles\n\n$q = \\cos\\frac{\\theta}{2} + \\sin\\frac{\\theta}{2}\\,u$",
            ),
            cell("code", "fragment", "print(2 + 2)"),
            cell("markdown", "slide", "$$i^2 = j^2 = k^2 = ijk = -1$$"),
        ],
    )


def widget_notebook(folder: Path) -> str:
    """A slider driving a plot through ``interact``, the course's usual widget."""
    return write_notebook(
        folder / "rise_widgets.ipynb",
        [
            cell("markdown", "slide", "# A slider\n\n$\\theta$ turns the line"),
            cell(
                "code",
                "-",
                "%matplotlib inline\n"
                "import matplotlib.pyplot as plt\n"
                "import ipywidgets as widgets\n"
                "\n"
                "@widgets.interact(turns=(1, 5))\n"
                "def draw(turns=2):\n"
                "    plt.plot(range(turns))\n"
                "    plt.show()",
            ),
        ],
    )


def first_slide_has_math(path: Path) -> bool:
    """Does the notebook's first slide (its cells up to the next slide) contain $...$?"""
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    first = [cells[0]]
    for later in cells[1:]:
        if later["metadata"].get("slideshow", {}).get("slide_type") == "slide":
            break
        first.append(later)
    return any(c["cell_type"] == "markdown" and "$" in "".join(c["source"]) for c in first)


def course_notebook_with_math() -> str:
    """The name of the first notebook of the course whose first slide shows math."""
    for path in sorted((REPOSITORY / "notebooks").glob("*.ipynb")):
        if first_slide_has_math(path):
            return path.name
    pytest.fail("no notebook in notebooks/ has math on its first slide")


def cut_off_network(page, allowed: tuple[str, ...]) -> list[str]:
    """Abort every request not starting with one of ``allowed``; return the aborted URLs."""
    refused: list[str] = []
    allowed = (*allowed, "data:", "blob:")

    def route(request_route) -> None:
        url = request_route.request.url
        if url.startswith(allowed):
            request_route.continue_()
        else:
            refused.append(url)
            request_route.abort()

    page.route("**/*", route)
    return refused


def wait_for(condition, timeout: float, what: str):
    deadline = time.monotonic() + timeout
    while not (value := condition()):
        if time.monotonic() > deadline:
            raise AssertionError(f"{what} (waited {timeout:.0f} s)")
        time.sleep(0.2)
    return value


@pytest.fixture
def rise_page(page, jupyter_lab):
    """The page, offline but for the JupyterLab server; kernels shut down afterwards."""
    refused = cut_off_network(page, (jupyter_lab.url, jupyter_lab.url.replace("http", "ws", 1)))
    yield page, refused
    jupyter_lab.shutdown_kernels()


def open_slideshow(page, jupyter_lab, name: str) -> None:
    page.goto(jupyter_lab.rise_url(name))
    page.wait_for_selector(FIRST_SLIDE_MATH, timeout=60_000)


# ------------------------------------------------------------------- the RISE slideshow


def test_rise_shows_the_first_slide_with_math_offline(
    rise_page, jupyter_lab, lab_root, artifacts_dir
):
    page, refused = rise_page
    open_slideshow(page, jupyter_lab, math_notebook(lab_root))
    present = page.locator(".reveal .slides section.present").first
    assert "Half angles" in present.text_content()
    assert present.locator("mjx-container").count() >= 1
    page.screenshot(path=str(artifacts_dir / "rise_math.png"))
    assert refused == []


def test_rise_presents_a_course_notebook_offline(rise_page, jupyter_lab, lab_root, artifacts_dir):
    page, refused = rise_page
    name = course_notebook_with_math()
    open_slideshow(page, jupyter_lab, name)
    page.screenshot(path=str(artifacts_dir / f"rise_{Path(name).stem}.png"))
    assert page.locator(".reveal .slides section").count() >= 2
    assert refused == []


@pytest.mark.xfail(
    IPYWIDGETS_MAJOR >= 8,
    strict=True,
    raises=AssertionError,  # only "no slider rendered": a cell that never ran is a failure
    reason="ipywidgets 8 does not render inside jupyterlab-rise 0.43.1 (its page lacks "
    "@jupyterlab/console; upstream jupyterlab-contrib/rise#119); renders with ipywidgets 7.8.5",
)
def test_widgets_render_inside_rise(rise_page, jupyter_lab, lab_root, artifacts_dir):
    page, _ = rise_page
    open_slideshow(page, jupyter_lab, widget_notebook(lab_root))
    code = page.locator(".jp-CodeCell").first
    prompt = code.locator(".jp-InputPrompt")

    def started() -> bool:
        return prompt.text_content().strip() in ("[*]:", "[1]:")

    deadline = time.monotonic() + 60
    while not started():
        # Shift+Enter is lost while the slideshow is still starting: press it again.
        if time.monotonic() > deadline:
            raise RuntimeError("the cell did not run in RISE (waited 60 s)")
        code.locator(".jp-InputArea-editor").click(force=True)
        page.keyboard.press("Shift+Enter")
        pressed = time.monotonic()
        while not started() and time.monotonic() - pressed < 3:
            time.sleep(0.1)
    try:
        wait_for(lambda: prompt.text_content().strip() == "[1]:", 60, "")
    except AssertionError:
        raise RuntimeError("the cell did not finish running in RISE (waited 60 s)") from None
    page.screenshot(path=str(artifacts_dir / "rise_widgets.png"))
    wait_for(lambda: page.locator(".widget-slider").count(), 10, "no slider rendered in RISE")


# ------------------------------------------------------ widgets live: Presentation Mode


def test_presentation_mode_runs_widgets_live(open_notebook, lab_root, artifacts_dir):
    notebook = open_notebook(widget_notebook(lab_root))
    toggle = "() => window.jupyterapp.commands.execute('application:toggle-presentation-mode')"
    notebook.page.evaluate(toggle)
    try:
        assert notebook.page.locator(".jp-mod-presentationMode").count()
        notebook.restart_and_run_all()
        [slider] = wait_for(notebook.sliders, 20, "no slider rendered in Presentation Mode")
        before = notebook.wait_until_settled()
        notebook.press_slider_key(slider)
        after = notebook.wait_until_settled(changed_from=before)
        assert [c["readouts"] for c in after] != [c["readouts"] for c in before]
        assert [c["figures"] for c in after] != [c["figures"] for c in before]
        notebook.screenshot(artifacts_dir / "presentation_mode.png")
        assert notebook.widget_failures() == {}
    finally:  # the page is shared with the next tests
        notebook.page.evaluate(toggle)


# ---------------------------------------------------------- the static deck, from a file


def test_static_deck_shows_math_offline(browser, tmp_path, artifacts_dir):
    [deck] = build_slides.build_all([tmp_path / math_notebook(tmp_path)], tmp_path / "slides")
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    page = context.new_page()
    refused = cut_off_network(page, ("file://",))
    page.goto(deck.as_uri())
    page.wait_for_selector(".reveal.ready", timeout=30_000)
    page.wait_for_selector(".reveal .slides section.present .MathJax", timeout=30_000)
    assert "Half angles" in page.locator(".reveal .slides section.present").first.text_content()
    page.keyboard.press("ArrowRight")  # the fragment: the printed 4
    page.wait_for_selector(".reveal .slides section.present .fragment.visible", timeout=10_000)
    page.screenshot(path=str(artifacts_dir / "static_deck.png"))
    context.close()
    assert refused == []
