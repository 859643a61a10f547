"""Drive the course in a real JupyterLab, in Debian's headless Chromium, with Playwright.

Two parts, used by ``conftest.py`` and the browser tests:

- :class:`JupyterLab` and :func:`start_jupyter_lab`: a JupyterLab server on a free localhost
  port, with a token, its own settings, workspaces and Jupyter directories in a temporary
  folder (so nothing of the user's or the repository's is touched), and the app object
  exposed to the page as ``window.jupyterapp`` (as JupyterLab's own Playwright tests do).
- :class:`NotebookInLab`: one notebook open in a browser page: restart and run all, read the
  errors and the rendered widgets, move sliders, press Play, take a screenshot.

Facts this relies on are measured in ``/work/shared/TESTING-NOTES.md`` (kernel readiness,
selectors). Every wait polls a condition with a deadline; none is a fixed sleep.
"""

from __future__ import annotations

import ast
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
import warnings
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import quote

REPOSITORY = Path(__file__).resolve().parents[2]
# The notebooks under test: notebooks/ of the repository, or another folder of notebooks
# (e.g. student/, or a scratch copy) named by $QUATLESSON_NOTEBOOKS.
NOTEBOOKS = Path(os.environ.get("QUATLESSON_NOTEBOOKS", REPOSITORY / "notebooks")).resolve()
# Where in the browser tests' served folder the learner's edition is (as `make lab` builds
# learn/ beside notebooks/).
LEARNER_FOLDER = "learn"
# Debian's Chromium (``apt-get install chromium``); $QUATLESSON_CHROMIUM names another one.
CHROMIUM = Path(os.environ.get("QUATLESSON_CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--headless",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
INSTALL_HINT = "apt-get install chromium chromium-driver"
# A picture of a whole notebook costs the browser a second or more: by default only a test
# that fails takes one; with QUATLESSON_SCREENSHOTS=all every notebook run is pictured too.
SCREENSHOTS_OF_PASSING_TESTS = os.environ.get("QUATLESSON_SCREENSHOTS") == "all"

# JupyterLab settings for a quiet, predictable page: no news pop-up over the corner, no
# update check, and every cell attached to the page (no lazy "windowing") so that what
# is counted is what the notebook shows.
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/notification": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
    "@jupyterlab/notebook-extension/tracker": {"windowingMode": "none"},
    # A run notebook is never saved: the stored notebooks a test compares with stay as copied.
    "@jupyterlab/docmanager-extension/plugin": {"autosave": False},
}

# Which rendered element each kind of widget model gives, as checked in JupyterLab 4.6
# with ipywidgets 8.1 and ipympl 0.10 (the description label of every widget also has the
# class widget-label, so Label widgets are not counted by class).
WIDGET_SELECTORS = {
    "IntSliderModel": ".widget-slider",
    "FloatSliderModel": ".widget-slider",
    "FloatLogSliderModel": ".widget-slider",
    "IntRangeSliderModel": ".widget-slider",
    "FloatRangeSliderModel": ".widget-slider",
    "SelectionSliderModel": ".widget-slider",
    "SelectionRangeSliderModel": ".widget-slider",
    "PlayModel": ".widget-play",
    "OutputModel": ".widget-output",
    "DropdownModel": ".widget-dropdown",
    "CheckboxModel": ".widget-checkbox",
    "ButtonModel": ".widget-button",
    "ToggleButtonsModel": ".widget-toggle-buttons",
    "ToggleButtonModel": ".jupyter-widgets.widget-toggle-button",
    "RadioButtonsModel": ".widget-radio",
    "HTMLModel": ".widget-html",
    "HTMLMathModel": ".widget-htmlmath",
    "ImageModel": ".widget-image",
    "MPLCanvasModel": ".jupyter-matplotlib",
}

# A figure a widget can redraw: an Image widget (a PNG), an inline plot inside an Output
# widget, or an ipympl canvas.
FIGURE_SELECTOR = ".widget-image, .widget-output img, .jupyter-matplotlib-canvas-div canvas"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_FAILURE_TEXTS = ("Error displaying widget", "Loading widget")
STDERR_SELECTOR = '[data-mime-type="application/vnd.jupyter.stderr"]'


# --------------------------------------------------------------------------- the server


def free_port() -> int:
    """Return a TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def write_lab_settings(settings_dir: Path, settings: dict[str, dict]) -> None:
    """Write JupyterLab user settings, one ``<plugin>.jupyterlab-settings`` file each."""
    for plugin, values in settings.items():
        path = settings_dir / f"{plugin}.jupyterlab-settings"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values, indent=1), encoding="utf-8")


def write_server_config(config_dir: Path) -> None:
    """Server configuration for tests: two page-load requests that serve no test are off.

    The check that JupyterLab needs a rebuild (``/lab/api/build``) and the list of export
    formats (``/api/nbconvert``, asked by two plugins: the File menu's export submenu and
    the raw cell format chooser) each block the server for seconds on a busy machine, at
    every page load.
    """
    no_build = {"buildCheck": False, "buildAvailable": False}
    server = {"tornado_settings": {"page_config_data": no_build}}
    page = {
        "disabledExtensions": {
            "@jupyterlab/notebook-extension:export": True,
            "@jupyterlab/notebook-extension:update-raw-mimetype": True,
        }
    }
    (config_dir / "labconfig").mkdir(parents=True, exist_ok=True)
    (config_dir / "jupyter_server_config.json").write_text(json.dumps({"ServerApp": server}))
    (config_dir / "labconfig" / "page_config.json").write_text(json.dumps(page))


@dataclass
class JupyterLab:
    """A running JupyterLab server (see :func:`start_jupyter_lab`).

    ``url`` ends with a slash, e.g. ``http://127.0.0.1:41235/``; ``root_dir`` is the folder it
    serves; ``log_path`` receives the server's output (read it when something fails);
    ``runtime_dir`` holds its kernels' connection files and sockets, removed by :meth:`stop`.
    """

    url: str
    token: str
    root_dir: Path
    log_path: Path
    process: subprocess.Popen = field(repr=False)
    runtime_dir: Path | None = None

    def url_for(self, url_path: str) -> str:
        """Full URL of a page of this server, with the token, e.g. ``url_for("rise/a.ipynb")``."""
        separator = "&" if "?" in url_path else "?"
        return f"{self.url}{url_path}{separator}token={self.token}"

    def lab_url(self, notebook: str) -> str:
        """URL opening ``notebook`` (a path relative to ``root_dir``) in a fresh workspace."""
        return self.url_for(f"lab/tree/{quote(notebook)}?reset")

    def rise_url(self, notebook: str) -> str:
        """URL of the jupyterlab-rise slideshow of ``notebook``."""
        return self.url_for(f"rise/{quote(notebook)}")

    def api(self, method: str, api_path: str) -> object:
        """Call the server's REST API, e.g. ``api("GET", "api/sessions")``; return its JSON."""
        request = urllib.request.Request(
            self.url + api_path, method=method, headers={"Authorization": f"token {self.token}"}
        )
        with urllib.request.urlopen(request, timeout=30) as response:
            body = response.read()
        return json.loads(body) if body else None

    def shutdown_kernels(self) -> None:
        """Close every session and shut down every kernel, so the next notebook starts fresh."""
        for session in self.api("GET", "api/sessions"):
            self.api("DELETE", f"api/sessions/{session['id']}")
        for kernel in self.api("GET", "api/kernels"):
            self.api("DELETE", f"api/kernels/{kernel['id']}")

    def log_tail(self, lines: int = 40) -> str:
        """The last lines of the server's log."""
        text = self.log_path.read_text(encoding="utf-8", errors="replace")
        return "\n".join(text.splitlines()[-lines:])

    def stop(self) -> None:
        """Stop the server (it shuts its kernels down) and wait for it."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=5)
        if self.runtime_dir is not None:
            shutil.rmtree(self.runtime_dir, ignore_errors=True)


def start_jupyter_lab(
    root_dir: Path,
    work_dir: Path,
    *,
    settings: dict[str, dict] | None = None,
    extra_args: tuple[str, ...] = (),
    timeout: float = 90,
) -> JupyterLab:
    """Start JupyterLab serving ``root_dir``; keep its settings, logs and state in ``work_dir``.

    The server uses the Python running the tests (the project's venv), a random token, a
    free port on 127.0.0.1, ``--allow-root`` when run as root, and fresh Jupyter and IPython
    directories, so the user's own configuration and kernels do not leak in. Its kernels
    talk over Unix sockets, so that none loses a TCP port to another test while starting
    (see quatlesson/course/kernels.py); and if another process takes the server's own port
    before it listens, it starts again on another.
    ``settings`` replaces :data:`LAB_SETTINGS` (merge into a copy to add a plugin's).
    """
    work_dir.mkdir(parents=True, exist_ok=True)
    settings_dir = work_dir / "user-settings"
    write_lab_settings(settings_dir, LAB_SETTINGS if settings is None else settings)
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)
    env.setdefault("PYTHONHASHSEED", "0")
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    for name in ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "IPYTHONDIR"):
        env[name] = str(work_dir / name.lower())
    # A short path: a Unix socket's path has at most 107 characters, and a kernel's socket
    # is named like /tmp/lab-runtime-abcd1234/kernel-<its 36-character id>-ipc-1.
    runtime_dir = Path(tempfile.mkdtemp(prefix="lab-runtime-"))
    env["JUPYTER_RUNTIME_DIR"] = str(runtime_dir)
    write_server_config(work_dir / "jupyter_config_dir")
    for attempt in range(3):
        port = free_port()
        token = os.urandom(16).hex()
        command = [
            sys.executable,
            "-m",
            "jupyterlab",
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={port}",
            "--ServerApp.port_retries=0",
            "--ServerApp.open_browser=False",
            f"--IdentityProvider.token={token}",
            f"--ServerApp.root_dir={root_dir}",
            f"--LabApp.user_settings_dir={settings_dir}",
            f"--LabApp.workspaces_dir={work_dir / 'workspaces'}",
            "--LabApp.expose_app_in_browser=True",
            "--KernelManager.transport=ipc",
            *(["--allow-root"] if os.geteuid() == 0 else []),
            *extra_args,
        ]
        log_path = work_dir / "jupyterlab.log"
        with log_path.open("wb") as log:
            process = subprocess.Popen(
                command, cwd=root_dir, env=env, stdout=log, stderr=subprocess.STDOUT
            )
        lab = JupyterLab(
            f"http://127.0.0.1:{port}/", token, root_dir, log_path, process, runtime_dir
        )
        if wait_until_ready(lab, timeout):
            return lab
        if "already in use" not in lab.log_tail() or attempt == 2:
            raise RuntimeError(f"JupyterLab exited with {process.returncode}:\n{lab.log_tail()}")
    raise AssertionError("not reached")


def wait_until_ready(lab: JupyterLab, timeout: float) -> bool:
    """Wait until ``lab`` answers (True), or its server exits (False); raise after
    ``timeout`` seconds."""
    deadline = time.monotonic() + timeout
    while True:
        if lab.process.poll() is not None:
            return False
        try:
            lab.api("GET", "api/status")
            return True
        except (urllib.error.URLError, ConnectionError, TimeoutError):
            if time.monotonic() > deadline:
                lab.stop()
                raise RuntimeError(
                    f"JupyterLab not ready after {timeout} s:\n{lab.log_tail()}"
                ) from None
            time.sleep(0.25)


def copy_notebooks(source: Path, target: Path) -> Path:
    """Copy the notebooks folder to ``target`` (a scratch copy that running may modify)."""
    shutil.copytree(source, target, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    return target


# The Jupyter folders a `make lab` under test gets, fresh, so the user's own settings stay out.
JUPYTER_FOLDERS = ("JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR", "IPYTHONDIR")


@contextmanager
def make_command_lab(command: str, folder: Path) -> Iterator[str]:
    """Run ``make <command>`` (lab or teach) as a user would; yield the URL of 00_start_here.

    It runs in a fresh copy of the repository, ``folder / "repository"`` (with the venv
    running the tests linked in), so that `make lab` builds its learn/ there, not in the
    repository. Its Jupyter folders are ``folder/<name in lower case>`` (e.g. ``folder /
    "jupyter_config_dir"``: write settings there before calling); its output goes to
    ``folder / "lab.log"``. The server is stopped afterwards.
    """
    sys.path.insert(0, str(REPOSITORY / "tests"))
    from test_make_lab import answers, fresh_copy, make_environment, stop, wait_for_address

    copy = fresh_copy(folder / "repository")
    fresh = {name: str(folder / name.lower()) for name in JUPYTER_FOLDERS}
    log = folder / "lab.log"
    for _ in range(3):  # again if the port was taken, or the server stopped before it answered
        port = free_port()
        with log.open("w") as output:
            server = subprocess.Popen(
                # STAMP= : the copy's .venv is the tests' own, linked: never set up again here.
                [
                    "make",
                    "--no-print-directory",
                    command,
                    f"LAB_ARGS=--port={port} --no-browser",
                    "STAMP=",
                ],  # fmt: skip
                cwd=copy,
                env=make_environment(**fresh),
                stdout=output,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )
        try:
            address = wait_for_address(log, server)
            if address is not None and answers(server, *address):
                port = address[0]  # Jupyter takes the next port when the one given is taken
                break
        except BaseException:
            stop(server)
            raise
        stop(server)
    else:
        raise AssertionError(f"make {command} did not serve, three times:\n{log.read_text()}")
    try:
        yield f"http://127.0.0.1:{port}/lab/tree/00_start_here.ipynb?reset&token={address[1]}"
    finally:
        stop(server)  # make, the server and its kernels, also when make stopped early


# What `make lab` and `make teach` are watched for, in one page each (see made_lab).
POP_UPS = ".Toastify__toast, .jp-Dialog"
DECK_ELEMENTS = ".jp-Deck, .jp-Deck-Remote, [data-command='deck:toggle']"
WATCH_MS = 8000  # JupyterLab asks about news a moment after the page has loaded


def left_presenting(config_dir: Path) -> None:
    """The user settings a deck leaves behind while it runs (``active`` is saved there)."""
    settings = config_dir / "lab" / "user-settings" / "jupyterlab-slideshow"
    settings.mkdir(parents=True)
    (settings / "plugin.jupyterlab-settings").write_text(json.dumps({"active": True}))


def watch_make_command_lab(
    browser, command: str, folder: Path, screenshot: Path, deck_timeout_ms: float = WATCH_MS
) -> dict:
    """Run ``make <command>`` as a user would and watch the page it opens; say what showed.

    The Jupyter folders are fresh (``folder``), except that a deck was left presenting in
    them. The page (1280x720) is watched for :data:`WATCH_MS` ms once the notebook shows.
    Returns ``pop_ups`` (the texts of toasts and dialogs), ``presenting`` (did the
    notebook open as a deck within ``deck_timeout_ms``) and ``deck_elements`` (how many
    elements of the slideshow extension, its toolbar button included, the page has).
    """
    left_presenting(folder / "jupyter_config_dir")
    with make_command_lab(command, folder) as url:
        context = browser.new_context(viewport={"width": 1280, "height": 720})
        page = context.new_page()
        page.goto(url)
        page.wait_for_selector(".jp-NotebookPanel .jp-Cell", timeout=60_000)
        shown_at = time.monotonic()
        try:
            page.wait_for_selector(".jp-NotebookPanel.jp-Deck", timeout=deck_timeout_ms)
            presenting = True
        except Exception:  # Playwright's TimeoutError: no deck came up
            presenting = False
        # Also time for the kernel to finish starting: a server stopped while a kernel
        # starts may hang on its way out.
        page.wait_for_timeout(max(0, WATCH_MS - 1000 * (time.monotonic() - shown_at)))
        page.screenshot(path=str(screenshot))
        seen = {
            "pop_ups": page.locator(POP_UPS).all_inner_texts(),
            "presenting": presenting,
            "deck_elements": page.locator(DECK_ELEMENTS).count(),
        }
        context.close()
    return seen


def launch_chromium(playwright):
    """Launch Debian's Chromium headless (never Playwright's own downloaded browsers)."""
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)


def last_lines(text: str, count: int) -> str:
    """The last ``count`` non-blank lines of ``text`` (the end of a traceback says most)."""
    return "\n".join([line for line in text.splitlines() if line.strip()][-count:])


# ---------------------------------------------------------------- reading the notebook file


def read_cells(notebook_path: Path) -> list[dict]:
    """The cells of a stored notebook, in order."""
    return json.loads(notebook_path.read_text(encoding="utf-8"))["cells"]


def cell_tags(notebook_path: Path) -> list[list[str]]:
    """The tags of every cell of a stored notebook, in order."""
    return [list(cell.get("metadata", {}).get("tags", [])) for cell in read_cells(notebook_path)]


def stored_widget_views(notebook_path: Path) -> list[int]:
    """How many widget views each cell of a stored notebook displays (in its outputs)."""
    return [
        sum(WIDGET_VIEW in output.get("data", {}) for output in cell.get("outputs", []))
        for cell in read_cells(notebook_path)
    ]


# ----------------------------------------------------------------- the notebook in the page

# JavaScript run in the page. PANEL finds the notebook panel of a path among the open tabs.
PANEL = """
(path) => {
  for (const widget of window.jupyterapp.shell.widgets('main')) {
    if (widget.context && widget.context.path === path && widget.content
        && widget.content.widgets) { return widget; }
  }
  return null;
}
"""

APP_READY = "() => !!(window.jupyterapp && window.jupyterapp.shell)"
# Commands are started, not awaited: an awaited command that opens a dialog would block.
OPEN_DOCUMENT = (
    "(path) => { window.jupyterapp.commands.execute("
    "'docmanager:open', {path, factory: 'Notebook'}); }"
)
# Closed unsaved: the run's outputs are not the notebook's to keep.
CLOSE_DOCUMENT = (
    "(path) => { const panel = ("
    + PANEL
    + ")(path); if (panel) { panel.context.model.dirty = false; panel.dispose(); } }"
)
KERNEL_ID = (
    "(path) => { const panel = ("
    + PANEL
    + """)(path);
  const kernel = panel && panel.sessionContext.session && panel.sessionContext.session.kernel;
  return kernel ? kernel.id : null; }"""
)

KERNEL_READY = """
(args) => {
  const panel = document.getElementById(args.panelId);
  const name = panel && panel.querySelector('.jp-KernelName');
  const bar = document.querySelector('#jp-main-statusbar');
  return !!(name && !/No Kernel/.test(name.textContent) && bar && /Idle/.test(bar.textContent));
}
"""


def for_each_cell(body: str, prelude: str = "") -> str:
    """A page function ``(args) => [body for each cell]`` of the notebook ``args.panelId``.

    ``body`` is a JavaScript expression using ``cell`` (the cell's element) and ``args``.
    """
    return (
        "(args) => {\n" + prelude + "\n  return Array.from(document.getElementById(args.panelId)"
        ".querySelectorAll('.jp-Notebook .jp-Cell')).map(cell => (" + body + "));\n}"
    )


PROMPTS = for_each_cell(
    "cell.classList.contains('jp-CodeCell')"
    " ? cell.querySelector('.jp-InputPrompt').textContent.trim() : null"
)

# A short digest of what a figure shows, to compare figures without shipping PNGs to
# Python. Images are digested by their pixels, not their address: an Image widget gets a
# new blob: URL at every update, even when the picture is the same.
DIGEST = """
const digest = (text) => {
  let h = 5381;
  for (let i = 0; i < text.length; i++) { h = ((h * 33) ^ text.charCodeAt(i)) | 0; }
  return text.length + ':' + (h >>> 0).toString(16);
};
// An image's digest is kept with the address it was made from: the pixels behind one
// address never change, and encoding every picture again at each look costs seconds.
window.quatlessonSnapshotDigests = window.quatlessonSnapshotDigests || new WeakMap();
const pixels = (element) => {
  if (element.tagName !== 'IMG') { return digest(element.toDataURL()); }
  if (!element.complete || !element.naturalWidth) { return 'loading'; }
  const known = window.quatlessonSnapshotDigests.get(element);
  if (known && known.src === element.src) { return known.digest; }
  const canvas = document.createElement('canvas');
  canvas.width = element.naturalWidth;
  canvas.height = element.naturalHeight;
  canvas.getContext('2d').drawImage(element, 0, 0);
  const made = digest(canvas.toDataURL());
  window.quatlessonSnapshotDigests.set(element, {src: element.src, digest: made});
  return made;
};
const textWithoutWidgets = (element) => {
  const copy = element.cloneNode(true);
  copy.querySelectorAll('.jupyter-widgets').forEach(w => w.remove());
  return copy.textContent.trim();
};
"""

SNAPSHOT = for_each_cell(
    """{
    figures: Array.from(cell.querySelectorAll(args.figures)).map(pixels),
    texts: Array.from(cell.querySelectorAll('.widget-output, .widget-html, .widget-htmlmath'))
      .map(textWithoutWidgets).filter(t => t.length > 0),
    readouts: Array.from(cell.querySelectorAll('.widget-readout')).map(e => e.textContent.trim()),
  }""",
    prelude=DIGEST,
)

# The page function of NotebookInLab.wait_until_settled: look at the notebook every 80 ms
# (SNAPSHOT's look) until it is the same for ``quietMs`` and the kernel is idle. With
# ``changedFrom``, a look whose figures and texts are still those is not settled before
# ``patienceMs``: the readouts change at once, the kernel draws later.
SETTLE = (
    "async (args) => {\n  const look = ("
    + SNAPSHOT
    + ");\n  const kernelReady = ("
    + KERNEL_READY
    + """);
  const drawn = (snapshot) => JSON.stringify(snapshot.map(
    (cell) => ({figures: cell.figures, texts: cell.texts})));
  const pause = (ms) => new Promise((done) => setTimeout(done, ms));
  const start = performance.now();
  const before = args.changedFrom ? drawn(args.changedFrom) : null;
  let last = null, lastText = null, since = start;
  while (performance.now() - start < args.timeoutMs) {
    const now = look(args);
    const text = JSON.stringify(now);
    const time = performance.now();
    if (text !== lastText) {
      last = now; lastText = text; since = time;
    } else if (time - since >= args.quietMs
               && (before === null || drawn(now) !== before || time - start >= args.patienceMs)
               && kernelReady(args)) {
      return now;
    }
    await pause(80);
  }
  return last;
}"""
)

DOM_WIDGETS = for_each_cell(
    "Object.fromEntries(args.selectors.map("
    "s => [s, cell.querySelectorAll('.jp-Cell-outputArea ' + s).length]))"
)

CELL_PROBLEMS = for_each_cell(
    """{
    stderr: Array.from(cell.querySelectorAll(args.stderr)).map(e => e.textContent),
    widgetFailures: Array.from(cell.querySelectorAll('.jp-OutputArea-output'))
      .map(e => e.textContent.trim())
      .filter(t => args.failures.some(f => t.startsWith(f))),
  }"""
)

DISPLAYED_WIDGETS = (
    "(path) => { const panel = ("
    + PANEL
    + """)(path);
  const view = 'application/vnd.jupyter.widget-view+json';
  return panel.content.widgets.map(cell => cell.model.type !== 'code' ? [] :
    cell.model.outputs.toJSON()
      .filter(o => o.data && o.data[view]).map(o => o.data[view].model_id));
}"""
)

KERNEL_EXPRESSION = (
    "async (args) => { const panel = ("
    + PANEL
    + """)(args.path);
  const kernel = panel.sessionContext.session.kernel;
  const future = kernel.requestExecute({code: '', silent: true, store_history: false,
                                        user_expressions: {result: args.expression}});
  const reply = await future.done;
  const result = reply.content.user_expressions.result;
  if (result.status !== 'ok') { return {error: result.ename + ': ' + result.evalue}; }
  return {value: result.data['text/plain']};
}"""
)

# Python run in the kernel, in a fresh namespace: for each cell's displayed widget views,
# count the widget models it shows, following Box children and Output widgets' outputs.
WIDGET_TREE_SOURCE = """
import json
try:
    from ipywidgets.widgets.widget import _instances as instances
except ImportError:
    from ipywidgets import Widget
    instances = Widget.widgets
VIEW = "application/vnd.jupyter.widget-view+json"

def walk(model_id, counts):
    widget = instances.get(model_id)
    name = "<closed widget>" if widget is None else widget._model_name
    counts[name] = counts.get(name, 0) + 1
    if widget is None:
        return
    for child in getattr(widget, "children", None) or ():
        walk(child.model_id, counts)
    if name == "OutputModel":
        for output in widget.outputs:
            nested = output.get("data", {}).get(VIEW, {}).get("model_id")
            if nested:
                walk(nested, counts)

def count_cells(cells):
    result = []
    for model_ids in cells:
        counts = {}
        for model_id in model_ids:
            walk(model_id, counts)
        result.append(counts)
    return result

result = json.dumps(count_cells(CELLS))
"""


class NotebookInLab:
    """One notebook open in JupyterLab in a Playwright ``page``.

    ``path`` is relative to the server's root. Cells are numbered as in the .ipynb (0 first).
    Call :meth:`open` first, then :meth:`restart_and_run_all`.
    """

    #: Errors the page logged in the browser's console since Run All (e.g. a widget view
    #: that could not be made); shown with a failing test's problems.
    console_errors: list[str]
    #: What :meth:`LabSession.run`'s ``before_running`` saw before Run All (None without it).
    seen_before_running: object = None

    def __init__(self, page, lab: JupyterLab, path: str):
        self.page = page
        self.lab = lab
        self.path = path
        self.panel_id = ""
        self.console_errors: list[str] = []
        page.on("console", self._record_console)

    def _record_console(self, message) -> None:
        if message.type == "error":
            self.console_errors.append(message.text)

    def _in_page(self, function: str, **args):
        """Evaluate a page function ``(args) => ...`` with ``args.panelId`` set."""
        return self.page.evaluate(function, {"panelId": self.panel_id, **args})

    def _poll(self, condition, timeout: float, what: str, interval: float = 0.2):
        """Call ``condition()`` until it returns something truthy; return that."""
        deadline = time.monotonic() + timeout
        while True:
            value = condition()
            if value:
                return value
            if time.monotonic() > deadline:
                raise TimeoutError(f"{self.path}: {what} (waited {timeout:.0f} s)")
            time.sleep(interval)

    # ------------------------------------------------------------------ open and run

    def open(self, timeout: float = 90) -> None:
        """Open the notebook and wait until its kernel is idle.

        In a page that already shows this server's JupyterLab the notebook opens in a new
        tab of it (loading JupyterLab takes seconds); otherwise the page loads JupyterLab
        on a fresh workspace with the notebook.
        """
        if self.page.url.startswith(self.lab.url + "lab") and self.page.evaluate(APP_READY):
            self.page.evaluate(OPEN_DOCUMENT, self.path)
        else:
            self.page.goto(self.lab.lab_url(self.path))
            self.page.wait_for_function(APP_READY, timeout=timeout * 1000)
        panel_id = f"(path) => {{ const panel = ({PANEL})(path); return panel && panel.id; }}"
        self.panel_id = self._poll(
            lambda: self.page.evaluate(panel_id, self.path),
            timeout,
            "the notebook's tab did not open",
        )
        self.page.wait_for_selector(f"#{self.panel_id} .jp-Cell", timeout=timeout * 1000)
        self._poll(self._kernel_ready_or_choose, timeout, "the kernel did not become idle")
        self.page.evaluate(
            "() => window.jupyterapp.shell.leftCollapsed"
            " || window.jupyterapp.commands.execute('application:toggle-left-area')"
        )

    def close(self) -> None:
        """Close the notebook's tab without saving it (and stop listening to the console)."""
        self.page.remove_listener("console", self._record_console)
        self.page.evaluate(CLOSE_DOCUMENT, self.path)
        self._poll(
            lambda: not self.page.evaluate(f"(path) => !!({PANEL})(path)", self.path),
            30,
            "the notebook's tab did not close",
        )

    def is_running(self) -> bool:
        """Is the notebook still open, with its kernel alive and idle?"""
        kernel = self.page.evaluate(KERNEL_ID, self.path)
        alive = {found["id"] for found in self.lab.api("GET", "api/kernels")}
        return kernel in alive and bool(self._in_page(KERNEL_READY))

    def _kernel_ready_or_choose(self) -> bool:
        """Accept JupyterLab's kernel chooser if a notebook has no kernelspec; is it idle?"""
        chooser = self.page.locator(".jp-Dialog", has_text="Select Kernel")
        if chooser.count():
            chooser.locator(".jp-mod-accept").click()
        return self._in_page(KERNEL_READY)

    def menu(self, menu: str, item: str) -> None:
        """Click ``item`` in the menu bar's ``menu`` (as a student would)."""
        self.page.locator(".lm-MenuBar-itemLabel", has_text=menu).click()
        label = re.compile(f"^{re.escape(item)}…?$")  # "Run All Cells", not "Restart … Cells"
        self.page.locator(".lm-Menu-itemLabel", has_text=label).first.click()

    def prompts(self) -> list[str | None]:
        """The input prompt of every cell ('[3]:', '[*]:', '[ ]:'); None for markdown cells."""
        return self._in_page(PROMPTS)

    def restart_and_run_all(self, timeout: float = 180) -> None:
        """Clear the outputs, then Kernel > Restart Kernel and Run All Cells, and wait.

        Returns when every code cell has an execution count and the kernel is idle, or when
        execution stopped early (an error): then the cells left unrun are reported.
        """
        self._clear_outputs()
        self.menu("Kernel", "Restart Kernel and Run All Cells")
        self.page.locator(".jp-Dialog .jp-mod-accept").click()
        self._wait_for_run_all(timeout)

    def run_all(self, timeout: float = 180) -> None:
        """Clear the outputs, then Run > Run All Cells, and wait (see restart_and_run_all).

        Right after :meth:`open` the kernel is a fresh one: this is then the same as
        restarting it, without starting a second kernel.
        """
        self._clear_outputs()
        self.menu("Run", "Run All Cells")
        self._wait_for_run_all(timeout)

    def _clear_outputs(self) -> None:
        """Edit > Clear Outputs of All Cells: what is shown next is the run's own."""
        self.console_errors.clear()  # what came before is about the stored outputs
        self.menu("Edit", "Clear Outputs of All Cells")
        self._poll(
            lambda: all(p in (None, "[ ]:") for p in self.prompts()), 20, "outputs not cleared"
        )

    def _wait_for_run_all(self, timeout: float) -> None:
        """Wait until every code cell has run, or say which never ran when the run stopped."""
        settled_since = None
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            prompts = [p for p in self.prompts() if p is not None]
            idle = self._in_page(KERNEL_READY)
            if idle and all(p.startswith("[") and p[1:-2].isdigit() for p in prompts):
                return
            stopped = idle and "[*]:" not in prompts and "[ ]:" not in prompts[:1]
            if not stopped:
                settled_since = None
            elif settled_since is None:
                settled_since = time.monotonic()
            elif time.monotonic() - settled_since > 3:
                unrun = [i for i, p in enumerate(self.prompts()) if p == "[ ]:"]
                shown = {
                    cell: [last_lines(text, 3) for text in texts]
                    for cell, texts in self.errors_shown().items()
                }
                raise AssertionError(
                    f"{self.path}: Run All stopped early; cells never run: {unrun}; "
                    f"errors shown (last lines): {shown}"
                )
            time.sleep(0.25)
        raise TimeoutError(f"{self.path}: Run All did not finish in {timeout} s: {self.prompts()}")

    def scroll_through(self) -> None:
        """Scroll the notebook from top to bottom and back (cells render when seen)."""
        scroller = f"#{self.panel_id} .jp-WindowedPanel-outer"
        self.page.evaluate(
            """async (selector) => {
                 const el = document.querySelector(selector);
                 for (let y = 0; y <= el.scrollHeight; y += el.clientHeight / 2) {
                   el.scrollTop = y;
                   await new Promise(r => requestAnimationFrame(() => setTimeout(r, 30)));
                 }
                 el.scrollTop = 0;
               }""",
            scroller,
        )

    # ------------------------------------------------------------------ what is shown

    def cell_problems(self) -> list[dict]:
        """Per cell: the texts of its stderr outputs (errors, warnings), failed widget views."""
        return self._in_page(
            CELL_PROBLEMS, stderr=STDERR_SELECTOR, failures=list(WIDGET_FAILURE_TEXTS)
        )

    def errors_shown(self, allowed_cells: set[int] = frozenset()) -> dict[int, list[str]]:
        """Error or warning outputs (also inside widgets), by cell, except in ``allowed_cells``."""
        return {
            index: problems["stderr"]
            for index, problems in enumerate(self.cell_problems())
            if problems["stderr"] and index not in allowed_cells
        }

    def widget_failures(self) -> dict[int, list[str]]:
        """Widget views showing 'Error displaying widget' or stuck on 'Loading widget', by cell."""
        return {
            index: problems["widgetFailures"]
            for index, problems in enumerate(self.cell_problems())
            if problems["widgetFailures"]
        }

    def kernel_eval(self, expression: str) -> str:
        """Evaluate a Python expression in the notebook's kernel (silently); return its repr."""
        reply = self.page.evaluate(KERNEL_EXPRESSION, {"path": self.path, "expression": expression})
        if "error" in reply:
            raise RuntimeError(f"{self.path}: kernel expression failed: {reply['error']}")
        return reply["value"]

    def displayed_widget_ids(self) -> list[list[str]]:
        """Per cell, the model ids of the widget views among its outputs (in the page)."""
        return self.page.evaluate(DISPLAYED_WIDGETS, self.path)

    def widgets_created(self) -> list[Counter]:
        """Per cell, the widget models its displayed views show, counted in the kernel."""
        displayed = self.displayed_widget_ids()
        source = WIDGET_TREE_SOURCE.replace("CELLS", json.dumps(displayed))
        expression = f"(lambda ns: (exec({source!r}, ns), ns['result'])[1])({{}})"
        counts = json.loads(ast.literal_eval(self.kernel_eval(expression)))
        return [Counter(cell) for cell in counts]

    def widgets_rendered(self) -> list[Counter]:
        """Per cell, how many rendered elements of each kind of :data:`WIDGET_SELECTORS`."""
        counts = self._in_page(DOM_WIDGETS, selectors=sorted(set(WIDGET_SELECTORS.values())))
        return [Counter({k: v for k, v in cell.items() if v}) for cell in counts]

    def widget_count_mismatches(self, timeout: float = 20) -> dict[int, str]:
        """Cells where the rendered widgets differ from what the kernel displayed ({} if none).

        Waits up to ``timeout`` for the views to render before reporting.
        """

        def mismatches() -> dict[int, str]:
            found = {}
            for index, (created, rendered) in enumerate(
                zip(self.widgets_created(), self.widgets_rendered())
            ):
                expected = Counter()
                for model, number in created.items():
                    if model in WIDGET_SELECTORS:
                        expected[WIDGET_SELECTORS[model]] += number
                    elif model == "<closed widget>":
                        expected[model] += number
                if expected != rendered:
                    found[index] = f"kernel displayed {dict(expected)}, page shows {dict(rendered)}"
            return found

        deadline = time.monotonic() + timeout
        while True:
            found = mismatches()
            if not found or time.monotonic() > deadline:
                return found
            time.sleep(0.5)

    def snapshot(self) -> list[dict]:
        """Per cell: digests of its redrawable figures, its widget texts, its slider readouts."""
        return self._in_page(SNAPSHOT, figures=FIGURE_SELECTOR)

    # ------------------------------------------------------------------ interacting

    def cell_index_of(self, locator) -> int:
        """The index of the cell that contains the element ``locator``."""
        return locator.evaluate(
            "(e, panelId) => Array.from(document.getElementById(panelId)"
            ".querySelectorAll('.jp-Notebook .jp-Cell')).indexOf(e.closest('.jp-Cell'))",
            self.panel_id,
        )

    def sliders(self):
        """Locators of every rendered slider (``.widget-slider``), in page order."""
        return self.page.locator(f"#{self.panel_id} .jp-Cell-outputArea .widget-slider").all()

    def plays(self):
        """Locators of every rendered Play widget, in page order."""
        return self.page.locator(f"#{self.panel_id} .jp-Cell-outputArea .widget-play").all()

    def wait_until_settled(
        self,
        timeout: float = 10,
        quiet: float = 0.25,
        changed_from: list[dict] | None = None,
        patience: float = 2,
    ) -> list[dict]:
        """Wait until the kernel is idle and nothing shown has changed for ``quiet`` s.

        With ``changed_from`` (the snapshot before a slider moved), a page whose figures and
        texts still show exactly that is not taken as settled for ``patience`` s: the
        slider's own readout changes at once, but the kernel may not have drawn yet.
        Returns the settled snapshot (see :meth:`snapshot`), or the last one after
        ``timeout`` s. The waiting is done in the page, in one call (see ``SETTLE``): a
        call from here for each look would cost more than the look.
        """
        return self._in_page(
            SETTLE,
            figures=FIGURE_SELECTOR,
            timeoutMs=1000 * timeout,
            quietMs=1000 * quiet,
            patienceMs=1000 * patience,
            changedFrom=changed_from,
        )

    def press_slider_key(self, slider) -> None:
        """Focus the slider's handle and press ArrowRight (ArrowLeft when at its maximum)."""
        handle = slider.locator(".noUi-handle").first
        handle.scroll_into_view_if_needed()
        at_max = handle.evaluate(
            "h => Number(h.getAttribute('aria-valuenow'))"
            " >= Number(h.getAttribute('aria-valuemax'))"
        )
        handle.focus()
        self.page.keyboard.press("ArrowLeft" if at_max else "ArrowRight")

    def drag_slider(self, slider, distance: float = 50) -> None:
        """Drag the slider's handle with the mouse by ``distance`` px, toward the far end."""
        handle = slider.locator(".noUi-handle").first
        handle.scroll_into_view_if_needed()
        box = handle.bounding_box()
        track = slider.locator(".noUi-target").first.bounding_box() or box
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
        vertical = track["height"] > track["width"]
        if vertical:
            toward = -distance if y > track["y"] + track["height"] / 2 else distance
            target = (x, y + toward)
        else:
            toward = -distance if x > track["x"] + track["width"] / 2 else distance
            target = (x + toward, y)
        self.page.mouse.move(x, y)
        self.page.mouse.down()
        self.page.mouse.move(*target, steps=4)  # a drag: the handle passes through values
        self.page.mouse.up()

    def screenshot(self, path: Path, width: int = 1280, max_height: int = 16000) -> Path:
        """Save a picture of the whole notebook (the page is made as tall as the notebook)."""
        scroller = f"#{self.panel_id} .jp-WindowedPanel-outer"
        old = self.page.viewport_size
        height = self.page.evaluate(
            "(s) => { const e = document.querySelector(s); return e.scrollHeight; }", scroller
        )
        self.page.set_viewport_size({"width": width, "height": min(max_height, height + 200)})
        self.page.evaluate("(s) => { document.querySelector(s).scrollTop = 0; }", scroller)
        self.page.wait_for_timeout(500)
        path.parent.mkdir(parents=True, exist_ok=True)
        self.page.screenshot(path=str(path))
        self.page.set_viewport_size(old)
        return path


class LabSession:
    """One page showing one JupyterLab for every browser test, one notebook open at a time.

    Loading JupyterLab in a page takes seconds, and so does a notebook's Restart and Run
    All: :meth:`open` opens a notebook in the page that is already there, and :meth:`run`
    gives the notebook *after* Run All, running it only when the last run is not the one
    open (tests that check different things of the same run share it).
    """

    def __init__(self, context, lab: JupyterLab, viewport: dict[str, int]):
        self.context = context
        self.lab = lab
        self.viewport = viewport
        self.page = None
        self.notebook: NotebookInLab | None = None
        self.ran = False  # has self.notebook been run with Restart and Run All?

    def open(self, path: str) -> NotebookInLab:
        """Close what is open, open ``path`` with an idle kernel of its own; return it."""
        self.close()
        if self.page is None or self.page.is_closed():
            self.page = self.context.new_page()
        self.page.bring_to_front()
        self.page.set_viewport_size(self.viewport)
        self.notebook = NotebookInLab(self.page, self.lab, path)
        self.notebook.open()
        return self.notebook

    def run(
        self, path: str, before_running: Callable[[NotebookInLab], object] | None = None
    ) -> NotebookInLab:
        """``path`` run top to bottom in a fresh kernel: the last run if still the one open.

        ``before_running(notebook)``, if given, looks at the notebook just opened, before
        Run All (it shows its stored outputs, untrusted); what it returns is kept as
        ``notebook.seen_before_running``. The notebook is then always opened afresh.
        """
        notebook = self.notebook
        shared = self.ran and notebook and notebook.path == path and before_running is None
        if shared and notebook.is_running():
            self.page.bring_to_front()
            self.page.set_viewport_size(self.viewport)
            return notebook
        notebook = self.open(path)
        seen = before_running(notebook) if before_running else None
        try:
            notebook.run_all()  # its kernel has just started: as good as restarted
        except AssertionError as stopped:
            # Seen once in four runs of make test on a machine slowed to a third: Run All
            # left the last cells unscheduled, with no error shown. Once, in a fresh kernel,
            # it runs again; a second stop fails the test. The first is reported either way.
            warnings.warn(f"Run All again, after: {stopped}", stacklevel=2)
            notebook = self.open(path)
            notebook.run_all()
        notebook.seen_before_running = seen
        self.ran = True
        return notebook

    def close(self) -> None:
        """Close the open notebook, if any, and shut its server's kernels down."""
        notebook, self.notebook, self.ran = self.notebook, None, False
        if notebook is not None and not notebook.page.is_closed():
            try:
                notebook.close()
            except Exception:  # a broken page: start again from a fresh one
                notebook.page.close()
                self.page = None
        self.lab.shutdown_kernels()
