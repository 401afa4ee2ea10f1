"""Helpers for the browser test: a throw-away JupyterLab server, page scripts, pixel checks.

Nothing here imports Playwright at module level, so this file can be imported (and the
tests collected) on a machine without the browser stack; the fixtures in ``conftest.py``
decide whether to skip or fail.

The DOM contract the notebooks follow (see issue 3 and ``notebooks/00_start_here.ipynb``):

- the live 3D view is an ``ipywidgets.Image`` with CSS class ``gt-view3d``;
- each notebook's main slider is an ipywidgets ``IntSlider``/``FloatSlider`` with CSS
  class ``gt-main-slider``; in ipywidgets 8 its handle is ``.gt-main-slider .noUi-handle``
  (a noUiSlider handle: ``role="slider"``, focusable, arrow keys move it one step).
"""

from __future__ import annotations

import io
import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
NOTEBOOKS = REPO / "notebooks"
#: What ``make lab`` / ``make notebook`` put on JUPYTER_CONFIG_PATH: nbgrader's tools off.
STUDENT_SERVER_CONFIG = REPO / "tools" / "student-server"
#: The two clients one Jupyter server serves: JupyterLab (``/lab``) and Notebook 7
#: (``/tree``, ``/notebooks/<path>``).
CLIENTS = ("lab", "notebook7")
SCREENSHOTS = REPO / "tests" / "screenshots"
VENV_PYTHON = REPO / ".venv" / "bin" / "python"

VIEW_SELECTOR = ".gt-view3d"
# what draws each view: the first child of its box, a k3d plot (a <canvas> inside: WebGL, the
# default) or an ipywidgets Image (<img>: PNG frames, GT_VIEWS_MODE=png)
VIEW_IMG_SELECTOR = ".gt-view3d > :first-child"
SLIDER_SELECTOR = ".gt-main-slider"
HANDLE_SELECTOR = ".gt-main-slider .noUi-handle"

#: axe-core, installed from npm by ``make test`` (the Makefile's AXE target) beside the venv.
AXE_JS = Path(os.environ.get("GT_AXE_JS",
                             REPO / ".venv" / "axe" / "node_modules" / "axe-core" / "axe.min.js"))
#: What the accessibility audit audits: every rendered output of the notebook (the project's
#: own HTML: views, panels, figures), not JupyterLab's or Notebook 7's chrome.
OUTPUT_SELECTOR = ".jp-OutputArea-output"
AXE_FAIL_IMPACTS = ("serious", "critical")

DEMO_NAME = "_gt_browser_demo.ipynb"  # the harness' own notebook (see make_demo_notebook)
RESULTS: list[dict] = []  # filled by the tests, printed by conftest's terminal summary

CHROMIUM = os.environ.get("GT_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    # WebGL without a GPU: ANGLE on SwiftShader (software Vulkan), as the k3d views need
    "--use-gl=angle",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-default-apps",
    "--disable-extensions",
    "--mute-audio",
]

# Environment variables that belong to the pytest process and must not reach the
# kernels: MPLBACKEND=Agg would stop ipykernel choosing its inline backend, and the
# off-screen flag would make the kernel look like nbval/CI rather than a user's lab.
_STRIP_ENV = ("MPLBACKEND", "PYVISTA_OFF_SCREEN", "JUPYTER_TOKEN", "JPY_SESSION_NAME")


def python_exe() -> str:
    return str(VENV_PYTHON if VENV_PYTHON.exists() else Path(sys.executable))


def notebooks_dir() -> Path:
    """``notebooks/``, or ``$GT_BROWSER_NOTEBOOKS`` (to point the test at other notebooks)."""
    return Path(os.environ.get("GT_BROWSER_NOTEBOOKS", NOTEBOOKS))


def notebook_paths() -> list[Path]:
    """Every notebook to test, in name order (the test parametrizes over this)."""
    return sorted(notebooks_dir().glob("*.ipynb"))


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class JupyterLab:
    """A Jupyter server on 127.0.0.1 with a random token, isolated from the user's config.

    It serves both clients: JupyterLab at ``lab`` and Jupyter Notebook 7 at ``tree`` /
    ``notebooks/<path>`` (:meth:`client_url`). ``root`` is served as the root dir (the
    caller passes a temporary copy of ``notebooks/``); ``base_url`` is ``/`` for the laptop
    case and ``/user/student/`` for the JupyterHub case. Config, data, runtime, settings and
    workspace dirs all live in ``state`` so nothing the user configured leaks in and nothing
    is left behind. ``student=True`` serves it as ``make lab`` does for a student: with
    ``tools/student-server`` on ``JUPYTER_CONFIG_PATH`` (nbgrader's tools switched off).
    """

    def __init__(self, root: Path, state: Path, base_url: str = "/", student: bool = False) -> None:
        if not base_url.startswith("/") or not base_url.endswith("/"):
            raise ValueError(f"base_url must start and end with '/', got {base_url!r}")
        self.root = Path(root)
        self.state = Path(state)
        self.base_url = base_url
        self.student = student
        self.token = secrets.token_hex(24)
        self.port = 0
        self.proc: subprocess.Popen | None = None
        self.log_path = self.state / "jupyterlab.log"

    # -- urls -----------------------------------------------------------------------
    @property
    def origin(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def url(self, path: str = "", **query: str) -> str:
        q = "&".join(f"{k}={v}" if v != "" else k for k, v in query.items())
        return f"{self.origin}{self.base_url}{path}" + (f"?{q}" if q else "")

    def client_url(self, client: str, path: str = "") -> str:
        """The page that opens ``path`` (a notebook, or the file browser if empty) in ``client``."""
        if client == "lab":
            return self.url("lab" + (f"/tree/{path}" if path else ""), reset="", token=self.token)
        if client == "notebook7":
            return self.url(f"notebooks/{path}" if path else "tree", token=self.token)
        raise ValueError(f"expected a client in {CLIENTS}, got {client!r}")

    def status(self, path: str) -> int:
        """The HTTP status of GET ``path`` (under the base URL), with the token."""
        req = urllib.request.Request(self.url(path), headers={"Authorization": f"token {self.token}"})
        try:
            with urllib.request.urlopen(req, timeout=10.0) as r:
                return r.status
        except urllib.error.HTTPError as exc:
            return exc.code

    def api(self, path: str, method: str = "GET", timeout: float = 5.0):
        req = urllib.request.Request(
            self.url(f"api/{path}"), method=method,
            headers={"Authorization": f"token {self.token}"},
        )
        with urllib.request.urlopen(req, timeout=timeout) as r:
            body = r.read()
        return json.loads(body) if body else None

    # -- set-up ---------------------------------------------------------------------
    def _write_config(self) -> dict:
        cfg_dir = self.state / "config"
        for sub in ("config", "data", "runtime", "settings", "workspaces", "ipython"):
            (self.state / sub).mkdir(parents=True, exist_ok=True)
        config = {
            "ServerApp": {
                "ip": "127.0.0.1",
                "port": self.port,
                "port_retries": 0,
                "open_browser": False,
                "root_dir": str(self.root),
                "base_url": self.base_url,
                "allow_remote_access": False,
                "terminals_enabled": False,
                "log_level": "WARN",
                # containers and CI often run as root; the server still binds loopback only
                "allow_root": hasattr(os, "geteuid") and os.geteuid() == 0,
            },
            "IdentityProvider": {"token": self.token},
            "LabApp": {
                # lets page scripts call window.jupyterapp.commands.execute(...)
                "expose_app_in_browser": True,
                # no network: no news feed, no update check, no PyPI extension listing
                "news_url": None,
                "check_for_updates_class": "jupyterlab.NeverCheckForUpdate",
                "extension_manager": "readonly",
                "workspaces_dir": str(self.state / "workspaces"),
                "user_settings_dir": str(self.state / "settings"),
            },
            "LabServerApp": {"workspaces_dir": str(self.state / "workspaces")},
            # Notebook 7: the same (window.jupyterapp for the page scripts)
            "JupyterNotebookApp": {"expose_app_in_browser": True},
        }
        for name in ("jupyter_server_config.json", "jupyter_lab_config.json"):
            p = cfg_dir / name
            p.write_text(json.dumps(config, indent=1))
            p.chmod(0o600)  # the token is in it
        # User settings: never fetch news, never check for updates, no toasts.
        notif = self.state / "settings" / "@jupyterlab" / "apputils-extension"
        notif.mkdir(parents=True, exist_ok=True)
        (notif / "notification.jupyterlab-settings").write_text(
            json.dumps({"fetchNews": "false", "checkForUpdates": False})
        )
        env = {k: v for k, v in os.environ.items()
               if k not in _STRIP_ENV and not k.startswith("PYTEST_")}
        env.update(
            JUPYTER_CONFIG_DIR=str(cfg_dir),
            JUPYTER_DATA_DIR=str(self.state / "data"),
            JUPYTER_RUNTIME_DIR=str(self.state / "runtime"),
            JUPYTERLAB_SETTINGS_DIR=str(self.state / "settings"),
            JUPYTERLAB_WORKSPACES_DIR=str(self.state / "workspaces"),
            IPYTHONDIR=str(self.state / "ipython"),
            JUPYTER_PLATFORM_DIRS="1",
            # Kernels inherit this: VTK renders off screen through EGL, no X server.
            VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow",
            PYTHONUNBUFFERED="1",
            NO_PROXY="127.0.0.1,localhost",
        )
        if self.base_url != "/":
            # what JupyterHub's single-user server puts in the kernel's environment
            env.update(JUPYTERHUB_SERVICE_PREFIX=self.base_url,
                       JUPYTERHUB_USER=self.base_url.rstrip("/").rsplit("/", 1)[-1])
        if self.student:  # exactly what the Makefile's STUDENT_ENV does
            env["JUPYTER_CONFIG_PATH"] = os.pathsep.join(
                [str(STUDENT_SERVER_CONFIG)] + ([os.environ["JUPYTER_CONFIG_PATH"]]
                                               if os.environ.get("JUPYTER_CONFIG_PATH") else []))
        env.pop("DISPLAY", None)
        return env

    def start(self, timeout: float = 60.0, attempts: int = 3) -> "JupyterLab":
        last = ""
        for _ in range(attempts):
            self.port = free_port()
            env = self._write_config()
            log = open(self.log_path, "ab")
            self.proc = subprocess.Popen(
                [python_exe(), "-m", "jupyter", "lab", "--no-browser"],
                cwd=self.root, env=env, stdout=log, stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL, start_new_session=True,
            )
            log.close()
            deadline = time.monotonic() + timeout
            while time.monotonic() < deadline:
                if self.proc.poll() is not None:
                    break
                try:
                    self.api("status", timeout=2.0)
                    return self
                except (urllib.error.URLError, ConnectionError, OSError):
                    time.sleep(0.25)  # a server is not something one can wait_for
            last = self.log_tail()
            self.stop()
        raise RuntimeError(f"JupyterLab did not answer on {self.origin}:\n{last}")

    def log_tail(self, n: int = 40) -> str:
        try:
            lines = self.log_path.read_text(errors="replace").splitlines()
        except OSError:
            return ""
        return "\n".join(lines[-n:]).replace(self.token, "<token>")

    def shutdown_kernels(self) -> None:
        try:
            for k in self.api("kernels"):
                self.api(f"kernels/{k['id']}", method="DELETE", timeout=10.0)
        except Exception:
            pass

    def stop(self, timeout: float = 20.0) -> None:
        if self.proc is None:
            return
        if self.proc.poll() is None:
            self.shutdown_kernels()
            try:
                self.api("shutdown", method="POST", timeout=5.0)
            except Exception:
                self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
        self.proc = None


def copy_notebooks(dest: Path, extra: list[Path] | None = None) -> Path:
    """A temporary copy of ``notebooks/`` (running cells must never touch the committed ones)."""
    src = notebooks_dir()
    if src.is_dir():
        shutil.copytree(src, dest, ignore=shutil.ignore_patterns(
            ".ipynb_checkpoints", "__pycache__"), dirs_exist_ok=True)
    dest.mkdir(parents=True, exist_ok=True)
    for p in extra or []:
        shutil.copy2(p, dest / p.name)
    return dest


def make_release(base: Path) -> tuple[dict[str, Path], str]:
    """The student copies of every notebook, made by nbgrader as ``make lab`` makes them.

    Runs ``tools/make_course.py <base>/course --student-dir <base>/student`` (which calls
    ``nbgrader generate_assignment``, then copies each release into one flat folder with
    its links pointed at the files beside it) over :func:`notebooks_dir` and returns
    ``({notebook file name: path of its student copy}, log)``; a notebook nbgrader could not
    release is missing from the dict (the log says why).
    """
    course, student = Path(base) / "course", Path(base) / "student"
    proc = subprocess.run(
        [python_exe(), str(REPO / "tools" / "make_course.py"), str(course),
         "--notebooks", str(notebooks_dir()), "--student-dir", str(student)],
        capture_output=True, text=True, timeout=600, check=False,
        env={k: v for k, v in os.environ.items() if k not in _STRIP_ENV},
    )
    found = {}
    for nb in notebook_paths():
        path = student / nb.name
        if path.exists():
            found[nb.name] = path
    return found, proc.stdout + proc.stderr


# -- the harness' own demo notebook --------------------------------------------------------
_DEMO_CELLS = [
    "# Browser-test demo: a cone turned by a slider",
    """\
# Set up: VTK renders off screen through EGL, before pyvista is imported
import os
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
import asyncio, io
import numpy as np
import pyvista as pv
import ipywidgets as widgets
from PIL import Image as PILImage""",
    """\
# Build the scene once; the slider only changes the actor's matrix
plotter = pv.Plotter(off_screen=True, window_size=(400, 300))
plotter.set_background("white")
actor = plotter.add_mesh(pv.Cone(direction=(1, 0, 0), height=2, radius=0.6, resolution=24),
                         color="tomato", name="cone")
plotter.add_mesh(pv.Cube(center=(0, 0, -1.2), x_length=3, y_length=3, z_length=0.1),
                 color="lightsteelblue", name="floor")
plotter.camera_position = [(4, 3, 3), (0, 0, 0), (0, 0, 1)]

def frame_png():
    plotter.render()
    buf = io.BytesIO()
    PILImage.fromarray(plotter.screenshot(return_img=True)).save(buf, format="png")
    return buf.getvalue()""",
    """\
# Wire it: slider messages arrive on a kernel subshell thread; render on the main loop
slider = widgets.IntSlider(value=0, min=-180, max=180, step=10, description="yaw (deg)")
slider.add_class("gt-main-slider")
view = widgets.Image(value=frame_png(), format="png", width=400, height=300)
box = widgets.Box([view])  # the DOM contract: the picture is the first child of .gt-view3d
box.add_class("gt-view3d")
loop = asyncio.get_event_loop()
pending = {}

def redraw():
    deg = pending.pop("deg")
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    actor.user_matrix = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    view.value = frame_png()

def on_value(change):
    first = "deg" not in pending
    pending["deg"] = change["new"]  # coalesce values that pile up during a drag
    if first:
        loop.call_soon_threadsafe(redraw)

slider.observe(on_value, "value")
# a dropdown (a <select>: its arrow keys must stay with it too) and the keyboard guard
choice = widgets.Dropdown(options=["a", "b", "c"], value="a", description="choice")
choice.add_class("gt-demo-dropdown")
from graphics_transforms.views import keyboard
widgets.VBox([slider, box, choice, keyboard.guard()])""",
]


# Broken variants, to check that the test fails when it should (see make_demo_notebook).
_DEMO_BREAKS = {
    # the black-view trap of GUIDE section 6: render on the comm thread
    "direct": ("    if first:\n        loop.call_soon_threadsafe(redraw)",
               "    redraw()"),
    # the view never follows the slider
    "static": ("    if first:\n        loop.call_soon_threadsafe(redraw)", "    pending.clear()"),
    # the callback raises (lands on iopub, not in a cell output)
    "callback_error": ("    deg = pending.pop(\"deg\")",
                       "    deg = pending.pop(\"deg\")\n    if deg > 20: raise ValueError('bad pose')"),
    # every new frame is black
    "black": ("    view.value = frame_png()",
              "    buf = io.BytesIO(); PILImage.new('RGB', (400, 300)).save(buf, 'png')\n"
              "    view.value = buf.getvalue()"),
    # no keyboard guard: in Notebook 7 the notebook takes the slider's arrow keys
    "no_keyguard": ("widgets.VBox([slider, box, choice, keyboard.guard()])",
                    "widgets.VBox([slider, box, choice])"),
}


def make_demo_notebook(path: Path, variant: str = "ok") -> Path:
    """Write a tiny notebook that follows the DOM contract (used to test the harness).

    The panel holds the slider, the view, a dropdown (``.gt-demo-dropdown``) and
    ``views.keyboard.guard()``.

    ``variant`` other than ``"ok"`` breaks it on purpose: ``direct`` (renders on the comm
    thread: the black-view trap), ``static``, ``callback_error``, ``black``,
    ``no_keyguard`` (no keyboard guard: Notebook 7 takes the arrow keys), ``cell_error``
    (a cell raises) and ``foreign_port`` (an iframe from another localhost port: fine on a
    laptop, blocked in hub mode); ``no_kernelspec`` is a working notebook without kernelspec
    metadata (JupyterLab opens its kernel picker, which the test must dismiss). Run the test against such notebooks with
    ``GT_BROWSER_NOTEBOOKS=<dir>``; every variant but ``ok`` must fail (``foreign_port``
    only in hub mode).
    """
    sources = list(_DEMO_CELLS)
    if variant in _DEMO_BREAKS:
        old, new = _DEMO_BREAKS[variant]
        assert old in sources[3], variant
        sources[3] = sources[3].replace(old, new)
    elif variant == "cell_error":
        sources.append("# Oops\n1 / 0")
    elif variant == "foreign_port":
        sources.append("from IPython.display import IFrame\n"
                       "IFrame('http://localhost:9/view', width=200, height=100)")
    elif variant not in ("ok", "no_kernelspec"):
        raise ValueError(f"unknown demo variant {variant!r}")
    cells = []
    for i, src in enumerate(sources):
        kind = "markdown" if src.startswith("#") and i == 0 else "code"
        cell = {"cell_type": kind, "metadata": {}, "source": src.splitlines(True), "id": f"c{i}"}
        if kind == "code":
            cell.update(execution_count=None, outputs=[])
        cells.append(cell)
    nb = {
        "cells": cells,
        "metadata": {
            "kernelspec": {"display_name": "Python 3 (ipykernel)", "language": "python",
                           "name": "python3"},
            "language_info": {"name": "python"},
        },
        "nbformat": 4, "nbformat_minor": 5,
    }
    if variant == "no_kernelspec":  # JupyterLab asks for a kernel: the test must accept it
        del nb["metadata"]["kernelspec"]
    path.write_text(json.dumps(nb, indent=1))
    return path


# -- pixels ---------------------------------------------------------------------------------
def axe_unavailable() -> str | None:
    """Why the axe-core audit cannot run here (None: it can)."""
    if not AXE_JS.is_file():
        return (f"axe-core not found at {AXE_JS} (make test installs it from npm when npm "
                "exists: apt-get install nodejs npm)")
    return None


def axe_outputs(page) -> dict:
    """Run axe-core on the open notebook's output areas; serious/critical violations only.

    Returns ``{"outputs": n, "version": ..., "violations": [...], "seconds": ...}``, or
    ``{"skipped": reason}`` when axe-core is missing; under ``GT_REQUIRE_BROWSER=1`` a
    missing axe-core is a failure (``pytest.fail``), as a missing Chromium is.
    """
    reason = axe_unavailable()
    if reason is not None:
        import pytest

        if os.environ.get("GT_REQUIRE_BROWSER") == "1":
            pytest.fail(f"accessibility audit required (GT_REQUIRE_BROWSER=1) but {reason}",
                        pytrace=False)
        print(f"\nskipping the accessibility audit: {reason}", file=sys.stderr)
        return {"skipped": reason}
    t0 = time.monotonic()
    if not page.evaluate("() => typeof window.axe !== 'undefined'"):
        page.add_script_tag(path=str(AXE_JS))
    report = page.evaluate(JS_AXE_OUTPUTS, [OUTPUT_SELECTOR, list(AXE_FAIL_IMPACTS)])
    report["seconds"] = time.monotonic() - t0
    return report


def axe_message(report: dict) -> str:
    """The violations of :func:`axe_outputs`, one line per node: rule, impact, target, HTML."""
    lines = []
    for v in report.get("violations", []):
        for n in v["nodes"]:
            lines.append(f"- {v['id']} ({v['impact']}: {v['help']}) at {n['target']}: "
                         f"{n['html']}\n    {n['summary']}")
    return "\n".join(lines)


def load_rgb(png: bytes):
    import numpy as np
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


def frame_stats(png: bytes) -> dict:
    """How much is in a frame: grey-level std and the number of distinct colours."""
    import numpy as np

    a = load_rgb(png)
    grey = a.mean(axis=2)
    colours = np.unique(a.reshape(-1, 3), axis=0).shape[0]
    return {"shape": a.shape[:2], "std": float(grey.std()), "colours": int(colours),
            "mean": float(grey.mean())}


def colour_overlap(a: bytes, b: bytes) -> float:
    """Overlap (0..1) of two frames' colour histograms (8 levels per channel).

    Turning a model or orbiting the camera keeps the background and the model's colours,
    so consecutive frames of one scene overlap a lot (about 0.9 and up); a black, blank or
    garbage frame (the black-view trap of GUIDE section 6 also yields noise) overlaps a real
    render by almost nothing (about 0.01 measured).
    """
    import numpy as np

    def hist(png):
        k = load_rgb(png) // 32
        idx = (k[..., 0] * 64 + k[..., 1] * 8 + k[..., 2]).ravel()
        return np.bincount(idx, minlength=512) / idx.size

    return float(np.minimum(hist(a), hist(b)).sum())


def frame_diff(a: bytes, b: bytes) -> dict:
    """Fraction of pixels that changed (any channel by more than 8 levels) and mean |diff|."""
    import numpy as np

    x, y = load_rgb(a), load_rgb(b)
    if x.shape != y.shape:
        return {"changed": 1.0, "mean_abs": float("inf"), "same_shape": False}
    d = np.abs(x - y)
    return {"changed": float((d.max(axis=2) > 8).mean()), "mean_abs": float(d.mean()),
            "same_shape": True}


# -- page scripts ---------------------------------------------------------------------------
# Open a notebook in the running lab, remember its panel, and hook the kernel's iopub
# channel so that errors raised anywhere (cells, widget callbacks after a slider move,
# background tasks) are collected, not only those rendered in a cell.
# JupyterLab opens the notebook with its docmanager; Notebook 7's page /notebooks/<path>
# has opened it already (its shell's current widget). The argument is the path (JupyterLab)
# or [path, client].

# Whether a keyboard guard (graphics_transforms.views.keyboard) runs on the page.
JS_HAS_KEYGUARD = "() => !!window.__gtKeyGuard"

# The notebook's active cell and the main slider handle's place on screen (a key press that
# went to the notebook moves the first or scrolls the page).
JS_KEY_STATE = """
() => {
  const g = window.__gt, h = g.panel.node.querySelector('%s');
  return {active: g.panel.content.activeCellIndex, y: h ? h.getBoundingClientRect().y : null,
          value: h ? h.getAttribute('aria-valuenow') : null};
}
""" % HANDLE_SELECTOR

JS_KERNEL_IDLE = """
() => {
  const s = window.__gt && window.__gt.panel.sessionContext;
  const k = s && s.session && s.session.kernel;
  return !!(k && k.status === 'idle' && s.isReady);
}
"""

JS_DIALOG = "() => !!document.querySelector('.jp-Dialog')"

JS_RUN_ALL = """
async () => {
  const app = window.jupyterapp, g = window.__gt;
  app.shell.activateById(g.panel.id);
  await app.commands.execute('notebook:clear-all-cell-outputs');
  g.runDone = false;
  app.commands.execute('notebook:run-all-cells').then(
    (ok) => { g.runResult = ok; g.runDone = true; },
    (err) => { g.runResult = String(err); g.runDone = true; g.errors.push('run-all failed: ' + err); });
}
"""

# Done when run-all resolved, every non-empty code cell has an execution count, no
# prompt shows [*] and the kernel is idle -- or as soon as an error arrived.
JS_RUN_FINISHED = """
() => {
  const g = window.__gt;
  if (g.errors.length) return true;
  const s = g.panel.sessionContext, k = s.session && s.session.kernel;
  if (!g.runDone || !k || k.status !== 'idle') return false;
  for (const cell of g.panel.content.widgets) {
    const m = cell.model;
    if (m.type !== 'code' || !m.sharedModel.getSource().trim()) continue;
    if (m.executionCount === null || m.executionCount === undefined) return false;
  }
  return ![...g.panel.node.querySelectorAll('.jp-InputPrompt')].some(e => e.textContent.includes('*'));
}
"""

# Everything the page says went wrong, from the model and from the DOM.
JS_PROBLEMS = """
() => {
  const g = window.__gt, out = [...g.errors];
  let cellsRun = 0, codeCells = 0;
  g.panel.content.widgets.forEach((cell, i) => {
    const m = cell.model;
    if (m.type !== 'code') return;
    codeCells += 1;
    if (m.executionCount !== null) cellsRun += 1;
    for (const o of m.outputs.toJSON()) {
      if (o.output_type === 'error') out.push(`cell ${i}: ${o.ename}: ${o.evalue}`);
      if (o.output_type === 'stream' && o.name === 'stderr' && String(o.text).includes('Traceback'))
        out.push(`cell ${i}: traceback on stderr`);
    }
  });
  const node = g.panel.node;
  node.querySelectorAll('.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]')
    .forEach(e => { if (e.textContent.includes('Traceback')) out.push('DOM stderr: ' + e.textContent.slice(0, 400)); });
  // the views layer's status line (class gt-status) shows callback errors as a warning sign
  node.querySelectorAll('.gt-status').forEach(e => {
    if (e.textContent.includes('\u26a0')) out.push('status line: ' + e.textContent.slice(0, 200));
  });
  node.querySelectorAll('.jp-OutputArea-output').forEach(e => {
    const t = e.textContent;
    if (t.includes('Error displaying widget')) out.push('DOM: ' + t.slice(0, 200));
  });
  if (document.body.innerText.includes('Traceback (most recent call last)') &&
      !out.some(s => s.includes('Traceback')))
    out.push('page text contains a traceback');
  return {problems: out, cellsRun, codeCells, stderr: g.stderr.join('').slice(0, 2000)};
}
"""

# Installed before every view check: is a view drawn (an <img> loaded, or a WebGL canvas that
# has drawn at least once), and a hook that stamps every WebGL draw call on its canvas.
JS_VIEW_HELPERS = """
(() => {
  if (window.__gtViewReady) return;
  for (const C of [window.WebGL2RenderingContext, window.WebGLRenderingContext]) {
    if (!C || C.prototype.__gtHooked) continue;
    for (const f of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced']) {
      const orig = C.prototype[f];
      if (!orig) continue;
      C.prototype[f] = function (...args) {
        const c = this.canvas; c.__gtDraws = (c.__gtDraws || 0) + 1; c.__gtLastDraw = performance.now();
        if (window.__gtOnDraw) window.__gtOnDraw(c);
        return orig.apply(this, args);
      };
    }
    C.prototype.__gtHooked = true;
  }
  window.__gtCanvas = (v) => v.tagName === 'CANVAS' ? v : v.querySelector('canvas');
  window.__gtViewReady = (v) => {
    if (v.tagName === 'IMG') return !!(v.getAttribute('src') && v.complete && v.naturalWidth > 0);
    const c = window.__gtCanvas(v);
    return !!(c && c.width > 0 && c.height > 0);
  };
})()
"""

# Draw calls each view's WebGL canvas has made so far (JS_VIEW_HELPERS counts them); None for
# a PNG view (an <img>: its pixels change without a draw call).
JS_DRAW_COUNTS = """
() => [...document.querySelectorAll('%s')].map(v => {
  if (v.tagName === 'IMG') return null;
  const c = window.__gtCanvas(v);
  return c ? (c.__gtDraws || 0) : null;
})
""" % VIEW_IMG_SELECTOR

JS_OPEN = """
async (arg) => {
  %s;
  const [path, client] = Array.isArray(arg) ? arg : [arg, 'lab'];
  const app = window.jupyterapp;
  await app.started; await app.restored;
  let panel = null;
  if (client === 'lab') {
    panel = await app.commands.execute('docmanager:open', {path, factory: 'Notebook'});
  } else {
    const t0 = Date.now();
    while (!((panel = app.shell.currentWidget) && panel.context && panel.content
             && panel.context.path === path)) {
      if (Date.now() - t0 > 30000) throw new Error('Notebook 7 did not open ' + path + ' within 30 s');
      await new Promise(r => setTimeout(r, 100));
    }
  }
  window.__gt = {panel, errors: [], stderr: [], runDone: false, runResult: null};
  await Promise.race([panel.context.ready, new Promise((_, reject) => setTimeout(
    () => reject(new Error('notebook ' + path + ' did not load within 30 s')), 30000))]);
  panel.sessionContext.iopubMessage.connect((_, msg) => {
    const t = msg.header.msg_type, c = msg.content;
    if (t === 'error') window.__gt.errors.push(`${c.ename}: ${c.evalue}\\n` + (c.traceback || []).join('\\n'));
    if (t === 'stream' && c.name === 'stderr') {
      window.__gt.stderr.push(c.text);
      // a traceback, or the views layer's logged callback failure ("update failed: ValueError: ...")
      if (c.text.includes('Traceback') || /\\bfailed: \\w*(Error|Exception)\\b/.test(c.text))
        window.__gt.errors.push(c.text);
    }
  });
  app.shell.activateById(panel.id);
  return panel.id;
}
""" % JS_VIEW_HELPERS.strip()


JS_WIDGETS = """
() => {
  const node = window.__gt.panel.node;
  const views = [...document.querySelectorAll('%(img)s')];
  return {
    widgets: node.querySelectorAll('.jp-OutputArea-output .jupyter-widgets').length,
    sliders: node.querySelectorAll('%(slider)s').length,
    handles: node.querySelectorAll('%(handle)s').length,
    viewElements: node.querySelectorAll('%(view)s').length,
    views: views.length,
    viewsReady: views.filter(v => window.__gtViewReady(v)).length,
    canvases: views.filter(v => v.tagName !== 'IMG').length,
  };
}
""" % {"img": VIEW_IMG_SELECTOR, "view": VIEW_SELECTOR, "slider": SLIDER_SELECTOR,
       "handle": HANDLE_SELECTOR}

JS_VIEWS_READY = """
() => {
  const views = [...document.querySelectorAll('%s')];
  return views.length > 0 && !!window.__gtViewReady && views.every(v => window.__gtViewReady(v));
}
""" % VIEW_IMG_SELECTOR

# Arm a latency probe: time of the keydown on the handle, of the first src change of any
# view (index in document order, as Playwright's locator counts them), and of that new
# image's load (decoded, about to be painted).
# Arm a latency probe: time of the keydown on the handle, of the first change of any view
# (an <img>'s src, or the first WebGL draw call on a view's canvas; index in document order,
# as Playwright's locator counts them), and of the frame painted after it.
JS_ARM_PROBE = """
() => {
  const handle = window.__gt.panel.node.querySelector('%(handle)s');
  const views = [...document.querySelectorAll('%(img)s')];
  const p = {key: null, src: null, load: null, paint: null, view: null, value: handle.getAttribute('aria-valuenow')};
  if (window.__gtProbe && window.__gtProbe.cleanup) window.__gtProbe.cleanup();
  const onKey = () => { if (p.key === null) p.key = performance.now(); };
  handle.addEventListener('keydown', onKey, true);
  const painted = () => requestAnimationFrame(() => requestAnimationFrame(() => { p.paint = performance.now(); }));
  const canvases = views.map(v => v.tagName === 'IMG' ? null : window.__gtCanvas(v));
  window.__gtOnDraw = (c) => {
    const i = canvases.indexOf(c);
    if (i < 0 || p.key === null || p.src !== null) return;
    p.src = p.load = performance.now(); p.view = i;
    painted();  // the frame after this draw call is the first one painted with the new matrices
  };
  const obs = views.map((img, i) => {
    if (img.tagName !== 'IMG') return () => {};
    const onLoad = () => {
      if (p.view !== i || p.load !== null) return;
      p.load = performance.now();
      painted();  // the frame after the load is the first one painted with the new image
    };
    img.addEventListener('load', onLoad);
    const mo = new MutationObserver(() => {
      if (p.key !== null && p.src === null) { p.src = performance.now(); p.view = i; }
    });
    mo.observe(img, {attributes: true, attributeFilter: ['src']});
    return () => { mo.disconnect(); img.removeEventListener('load', onLoad); };
  });
  p.cleanup = () => { handle.removeEventListener('keydown', onKey, true); obs.forEach(f => f());
                      window.__gtOnDraw = null; };
  window.__gtProbe = p;
  return {value: p.value, min: handle.getAttribute('aria-valuemin'), max: handle.getAttribute('aria-valuemax')};
}
""" % {"handle": HANDLE_SELECTOR, "img": VIEW_IMG_SELECTOR}

JS_PROBE_DONE = "() => (window.__gtProbe && window.__gtProbe.paint !== null) || window.__gt.errors.length > 0"

JS_PROBE_RESULT = """
() => {
  const p = window.__gtProbe;
  const h = window.__gt.panel.node.querySelector('%s');
  return {key: p.key, src: p.src, load: p.load, paint: p.paint, view: p.view, before: p.value,
          after: h.getAttribute('aria-valuenow')};
}
""" % HANDLE_SELECTOR

# Run All in a student release stops at the first unanswered exercise: done when run-all
# resolved, the kernel is idle and no prompt shows [*] (errors do not end the wait here).
JS_RUN_SETTLED = """
() => {
  const g = window.__gt, s = g.panel.sessionContext, k = s.session && s.session.kernel;
  if (!g.runDone || !k || k.status !== 'idle') return false;
  return ![...g.panel.node.querySelectorAll('.jp-InputPrompt')].some(e => e.textContent.includes('*'));
}
"""

# Per cell: type, execution count, nbgrader role, error outputs.
JS_CELLS = """
() => window.__gt.panel.content.widgets.map((cell, i) => {
  const m = cell.model;
  const nbg = (m.getMetadata && m.getMetadata('nbgrader')) || {};
  const outs = m.type === 'code' ? m.outputs.toJSON() : [];
  return {i, type: m.type, count: m.type === 'code' ? m.executionCount : null,
          empty: !m.sharedModel.getSource().trim(), solution: !!nbg.solution, grade: !!nbg.grade,
          errors: outs.filter(o => o.output_type === 'error').map(o => o.ename + ': ' + o.evalue)};
})
"""

# What the page reports, per cell, leaving out the cells in ``skip`` (a release's unanswered
# exercises): the kernel's iopub errors (cell null), rendered tracebacks on stderr, the views'
# status-line warnings, "Error displaying widget".
JS_PROBLEMS_EXCEPT = """
(skip) => {
  const g = window.__gt, out = g.errors.map(text => ({cell: null, text}));
  g.panel.content.widgets.forEach((cell, i) => {
    if (skip.includes(i)) return;
    cell.node.querySelectorAll('.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]')
      .forEach(e => { if (e.textContent.includes('Traceback'))
        out.push({cell: i, text: 'DOM stderr: ' + e.textContent.slice(0, 400)}); });
    cell.node.querySelectorAll('.gt-status').forEach(e => { if (e.textContent.includes('\u26a0'))
        out.push({cell: i, text: 'status line: ' + e.textContent.slice(0, 200)}); });
    cell.node.querySelectorAll('.jp-OutputArea-output').forEach(e => {
      if (e.textContent.includes('Error displaying widget'))
        out.push({cell: i, text: 'DOM: ' + e.textContent.slice(0, 200)}); });
  });
  return out;
}
"""

JS_SHUTDOWN = """
async () => {
  const g = window.__gt;
  if (!g) return;
  try { await g.panel.sessionContext.shutdown(); } catch (e) {}
}
"""

# An element's box, and whether it sits wholly inside the viewport.
# axe-core on the notebook panel's output areas (after page.add_script_tag(path=AXE_JS)):
# its violations, each with the nodes (target selector, HTML, axe's summary) inside them.
JS_AXE_OUTPUTS = """
async ([selector, impacts]) => {
  const panel = window.__gt.panel, nodes = [...panel.node.querySelectorAll(selector)];
  // the outputs the notebook's model holds (an Output widget's own outputs come on top)
  const expected = panel.content.widgets.reduce(
    (n, c) => n + (c.model.type === 'code' ? c.model.outputs.length : 0), 0);
  if (!nodes.length) return {outputs: 0, expected, violations: []};
  // preload: false -- no fetching of every stylesheet of the page for the one rule that
  // needs it (css-orientation-lock, about the page, not the outputs); halves the time
  const r = await axe.run({include: nodes},
                          {resultTypes: ['violations'], iframes: false, preload: false});
  return {outputs: nodes.length, expected, version: axe.version, violations: r.violations
    .filter(v => impacts.includes(v.impact))
    .map(v => ({id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.map(n => ({
      target: n.target.join(' '), html: n.html.slice(0, 300),
      summary: (n.failureSummary || '').slice(0, 300)}))}))};
}
"""

JS_RECT = """
(el) => {
  const r = el.getBoundingClientRect();
  return {x: r.x, y: r.y, w: r.width, h: r.height,
          inside: r.width > 0 && r.height > 0 && r.top >= 0 && r.left >= 0 &&
                  r.bottom <= window.innerHeight && r.right <= window.innerWidth};
}
"""

# Scroll the notebook cell by cell until the main slider's handle is in the page: a windowed
# notebook (Notebook 7 keeps only the cells near the viewport attached) shows a cell's widgets
# only once it is scrolled to. Returns whether the handle was found.
JS_FIND_HANDLE = """
async () => {
  const nb = window.__gt.panel.content, sel = '%s';
  for (let i = 0; i < nb.widgets.length && !document.querySelector(sel); i++) {
    await nb.scrollToItem(i, 'start');
    await new Promise(r => setTimeout(r, 60));
  }
  const h = document.querySelector(sel);
  if (h) h.scrollIntoView({block: 'center'});
  return !!h;
}
""" % HANDLE_SELECTOR

# True once an element's box has not moved for 3 animation frames (JupyterLab's
# content-visibility windowing re-lays out cells as they scroll into view; a screenshot
# taken before that settles captures the wrong region).
JS_SETTLED = """
(el) => {
  const r = el.getBoundingClientRect(), k = [r.x, r.y, r.width, r.height].join();
  if (el.__gtBox === k) el.__gtSame = (el.__gtSame || 0) + 1; else { el.__gtBox = k; el.__gtSame = 0; }
  return el.__gtSame >= 3 && r.width > 0 && r.height > 0;
}
"""

