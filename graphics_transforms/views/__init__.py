"""Views layer: live 3D scenes, widgets and plots for the notebooks.

Imported lazily (``from graphics_transforms import views``); the core never
imports it. Importing this package is cheap: pyvista, ipywidgets and
matplotlib are loaded only when a name that needs them is first used, so
:func:`setup` can configure VTK *before* pyvista is imported.

Quick start (the first cells of every notebook)
-----------------------------------------------
::

    from graphics_transforms import views
    views.setup()                                   # off screen, theme, size

    scene = views.Scene()
    scene.add_mesh(views.models.aircraft(), name="plane")
    view = views.LiveView(scene)                    # PNG frames in an ipywidgets.Image
    ctl = views.FixedAnglesController()             # holds the angles, computes .matrix
    yaw = views.main_slider(views.angle_slider("yaw z", 0, -180, 180))
    shown = views.MatrixDisplay(ctl.matrix)

    def update(yaw):                                # runs on the kernel's main thread
        ctl.set(z=yaw)                              # radians arrive here
        scene.set_matrix("plane", ctl.matrix)
        shown.value = ctl.matrix

    views.connect({"yaw": yaw}, update, view)       # slider -> update -> one new frame
    views.layout(view, [yaw, shown])                # the cell's last line displays it

Rendered matrices in static cells, world axes, reveal buttons
-------------------------------------------------------------
::

    views.show_matrix(M, label="M", digits=3)       # instead of print(M): last expression
    views.show_matrices({"V": V, "P": P})           # several in one row

Both show the bracketed matrix of :class:`MatrixDisplay` (HTML: aligned,
rounded, no ``-0.000``) and have a ``text/plain`` of the rounded numpy text
(``M = [[ 0.  0.  1.  0.] ...``, fixed print options) that nbval compares.

World axes that do not hide the model (call after adding the model)::

    scene.add_world_axes("corner")   # small triad in the frame's bottom-left corner,
                                     # turns with the camera, never covers a model
    scene.add_world_axes("origin")   # thin triad at the origin, tips and labels
                                     # beyond every actor added so far (scale=...)
    models.axes_triad(s, thin=True)  # the mesh itself: hairline shafts at any scale

Camera that covers the sliders' ranges (nothing cut off at a slider's end)::

    from graphics_transforms.views.scene import moved_corners
    scene.fit_to(moved_corners(mesh, [translate(4, 0, 0), translate(-4, 0, 0)]))

Predict-then-reveal that survives *Run All* (nothing reveals until a click)::

    def answer():                    # runs on the main thread, may move sliders
        yaw.value = 90
        return views.show_matrix(plane.matrix, label="M")
    views.reveal("Reveal: yaw = 90°", answer)       # last expression; .reveal() in tests

Static fallback of :func:`layout` (what GitHub, nbconvert and an unexecuted
notebook show): a ``text/html`` with the frame as an inline PNG beside the
controls' state (slider descriptions and values, :class:`MatrixDisplay` and
``HTML`` captions; :func:`controls_html`), plus the ``image/png`` and the
fixed ``text/plain``. nbval compares ``text/html`` (it skips only
``image/png``, ``image/jpeg`` and the widget-view mime), so
``tests/nbval_sanitize.cfg`` replaces the inline PNG's base64; the rest of the
HTML is deterministic.

Design: why an ``ipywidgets.Image`` and not trame / WebGL
---------------------------------------------------------
A :class:`LiveView` renders with ``pyvista.Plotter(off_screen=True)`` (VTK through
EGL, no X server), encodes the frame as PNG and puts it into an
``ipywidgets.Image``. Mouse drag (orbit) and wheel (zoom) come back through
``ipyevents``. Frames and events travel over the kernel's own comm channel, so
the view works the same on a laptop, on Binder and on JupyterHub (the browser
only ever talks to the Jupyter server's address, whatever its base URL), needs
no WebGL and no extra port. pyvista's trame backends draw into an iframe served
from ``localhost:<random port>``, which a hub user's browser cannot reach without
extra proxy configuration, so they are never chosen here (no trame backend is
offered at all; a static picture is the fallback everywhere).

Measured here (2 shared cores, Mesa llvmpipe through EGL): one update (callback
+ render + PNG + push) costs about 10 ms of CPU at 480x360 and 18 ms at
800x600; wall-clock median 4-9 ms at 480x360 on a quiet machine
(``benchmarks/bench_views.py``). In headless Chromium a key press on the main
slider gives a loaded new frame after about 80-100 ms (median), locally and
under a hub base URL. The PNG encoder is a minimal one (row filter 0 + zlib
level 1, about 1 ms): Pillow took 7-10 ms for the same bytes.

Which mode is chosen, and why
-----------------------------
:func:`setup` decides ``environment()["mode"]``:

- ``"live"`` in a Jupyter kernel started for a browser (JupyterLab, Notebook 7,
  Binder, JupyterHub, VS Code): views display as the live widget, with a PNG
  and a short text next to it in the same output;
- ``"static"`` when the kernel's parent is nbconvert / nbclient / pytest (nbval)
  / papermill, or outside a kernel: views display as the PNG and the text only
  (nothing would render a widget there). ``GT_VIEWS_MODE=live|static``
  overrides. In doubt it says "live" (an unused widget costs nothing; a lost
  live view would).

The black-view trap (GUIDE §6) and how it is avoided
----------------------------------------------------
With ipykernel 7 and JupyterLab 4.6, widget messages can arrive on a *subshell*
thread, but VTK's EGL window renders correctly only from the thread that
created it (the kernel's main thread); rendering from the callback thread gives
black or noisy frames after the first. So :func:`connect` and the orbit handler
never render in the callback: they mark the view dirty and schedule **one**
update on the main thread's asyncio loop with ``loop.call_soon_threadsafe``;
events that pile up during a drag coalesce into that single update, which reads
the widgets' newest values. When the change happens on the main thread already
(a notebook cell or nbval setting ``slider.value``), the update runs at once, so
the effect is immediate and deterministic.

How to write a notebook cell with a live view
---------------------------------------------
- One :func:`setup` call in the first code cell; it prints nothing.
- Build the scene, controller and sliders in one cell and end the cell with
  ``views.layout(view, controls)`` (or ``view`` alone) as its **last expression**.
  The output then holds the live widget *and* the static fallback (a PNG of
  the current frame, the HTML of that PNG beside the controls' state, and a
  fixed one-line ``text/plain``). nbval skips ``image/png`` and the widget-view
  mime (``application/vnd.jupyter.widget-view+json``) and compares the text and
  the HTML (inline PNG sanitized), which are deterministic, so such a cell
  needs **no** ``# NBVAL_IGNORE_OUTPUT``.
- Do not ``print`` inside slider callbacks (that output would land in whatever
  cell ran last); show numbers with :class:`MatrixDisplay` or a widget.
- Cells that move a slider for the reader (``yaw.value = 30``) then print
  rounded numbers are fine: the update ran synchronously before the print.
  Show matrices with ``views.show_matrix(M, label=...)`` as the cell's last
  expression (rendered; rounded text for nbval); when printing, use
  ``views.rounded(M)`` (``np.round`` plus ``-0.0 -> 0.0``):
  plain ``np.round`` prints ``-0.`` for some zeros, which nbval would flag
  when the math changes in an immaterial way.
- Don't display ``plotter.show()`` or raw pyvista objects: their output is not
  deterministic.
- After executing, run ``python tools/clean_notebooks.py notebooks/NAME.ipynb``:
  it strips widget state and widget-view mime, so an unexecuted notebook opened
  in JupyterLab (or on GitHub) shows the committed PNG instead of
  "model not found", and the file stays small.

DOM contract (for the browser test)
-----------------------------------
The live view's Image has CSS class ``gt-view3d``; the notebook's main slider
has class ``gt-main-slider`` (:func:`main_slider`); a :func:`reveal` button has
class ``gt-reveal``.
"""

from __future__ import annotations

from importlib import import_module as _import_module

from ._env import setup, environment, FRONTEND_ENV_VARS  # no pyvista import here

#: Public name -> submodule that defines it (imported on first use).
_LAZY = {
    "Scene": "scene",
    "LiveView": "live",
    "connect": "live",
    "Panel": "widgets",
    "layout": "widgets",
    "angle_slider": "widgets",
    "AngleSlider": "widgets",
    "main_slider": "widgets",
    "MatrixDisplay": "widgets",
    "StatusLine": "widgets",
    "matrix_html": "widgets",
    "rounded": "widgets",
    "show_matrix": "widgets",
    "show_matrices": "widgets",
    "matrix_text": "widgets",
    "controls_html": "widgets",
    "Reveal": "widgets",
    "reveal": "widgets",
    "yaw_pitch_roll_sliders": "widgets",
    "aircraft_scene": "live",
    "Controller": "controllers",
    "FixedAnglesController": "controllers",
    "AxisAngleController": "controllers",
    "MatrixController": "controllers",
    "plot_error_curve": "plots",
    "plot_angle_paths": "plots",
    "house_style": "plots",
    "ERRORS": "_runtime",
}
_SUBMODULES = {"models", "scene", "live", "widgets", "controllers", "plots"}

__all__ = ["setup", "environment", *sorted(_LAZY), *sorted(_SUBMODULES)]


def __getattr__(name: str):
    if name in _LAZY:
        mod = _import_module(f".{_LAZY[name]}", __name__)
        return getattr(mod, name)
    if not name.startswith("_"):
        # any submodule (models, plots, and the per-notebook modules such as
        # spaces or homogeneous) is importable as an attribute
        from importlib.util import find_spec

        if find_spec(f"{__name__}.{name}") is not None:
            return _import_module(f".{name}", __name__)
    raise AttributeError(f"module 'graphics_transforms.views' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
