"""Widget helpers: angle sliders (degrees in the UI), a matrix display, layout.

Thin on purpose: the math lives in controllers and the core, the wiring in
:func:`graphics_transforms.views.connect`.
"""

from __future__ import annotations

import html

import ipywidgets as W
import numpy as np

from ._env import environment

__all__ = [
    "AngleSlider", "angle_slider", "main_slider", "MatrixDisplay", "matrix_html",
    "StatusLine", "Panel", "layout", "rounded", "MAIN_SLIDER_CLASS", "VIEW_CLASS",
]

#: CSS class of the live view's Image (DOM contract with the browser test).
VIEW_CLASS = "gt-view3d"
#: CSS class of the notebook's main slider (DOM contract with the browser test).
MAIN_SLIDER_CLASS = "gt-main-slider"

CONTROL_WIDTH = "300px"


class AngleSlider(W.FloatSlider):
    """A slider in **degrees** whose :attr:`radians` is what controllers get."""

    @property
    def radians(self) -> float:
        return float(np.radians(self.value))


def angle_slider(description: str, value_deg: float = 0.0, min: float = -180.0,
                 max: float = 180.0, step: float = 1.0, **kwargs) -> AngleSlider:
    """An :class:`AngleSlider` from ``min`` to ``max`` degrees (readout in degrees)."""
    vals = [float(v) for v in (value_deg, min, max, step)]
    if not all(np.isfinite(vals)) or not (vals[1] < vals[2]) or vals[3] <= 0:
        raise ValueError(f"expected finite min < max and step > 0, got min={min!r}, "
                         f"max={max!r}, step={step!r}")
    opts = dict(readout_format=".0f", continuous_update=True,
                style={"description_width": "70px"},
                layout=W.Layout(width=CONTROL_WIDTH))
    opts.update(kwargs)
    return AngleSlider(value=float(np.clip(vals[0], vals[1], vals[2])), min=vals[1], max=vals[2],
                       step=vals[3], description=f"{description} (°)" if "°" not in description
                       else description, **opts)


def main_slider(slider):
    """Mark ``slider`` as the notebook's main slider (CSS class ``gt-main-slider``)."""
    slider.add_class(MAIN_SLIDER_CLASS)
    return slider


def rounded(M, digits: int = 3) -> np.ndarray:
    """``M`` rounded to ``digits``, with ``-0.0`` turned into ``0.0``.

    For printed cell output that nbval compares: ``np.round`` keeps the sign
    of zero, so ``-0.`` vs ``0.`` would differ between two correct methods.
    """
    return np.round(np.asarray(M, dtype=float), digits) + 0.0


def _fmt(x: float, digits: int) -> str:
    s = f"{x:.{digits}f}"
    if float(s) == 0.0:
        s = f"{0.0:.{digits}f}"  # no "-0.000"
    return s


def matrix_html(M, digits: int = 3, label: str | None = None) -> str:
    """An HTML table showing ``M`` (any 2-D shape) as a bracketed matrix, rounded."""
    a = np.asarray(M, dtype=float)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise ValueError(f"expected a 2-D matrix, got shape {a.shape}")
    rows = []
    for i, row in enumerate(a):
        cells = "".join(
            f'<td style="padding:1px 6px;text-align:right">'
            f'{"NaN" if not np.isfinite(v) else _fmt(v, digits)}</td>' for v in row)
        rows.append(f"<tr>{cells}</tr>")
    head = (f'<span style="margin-right:6px;font-style:italic">{html.escape(label)} =</span>'
            if label else "")
    table = ('<table style="border-collapse:collapse;border-left:2px solid #444;'
             'border-right:2px solid #444;border-radius:4px;font-family:monospace;'
             f'font-size:13px;line-height:1.25">{"".join(rows)}</table>')
    return f'<div class="gt-matrix" style="display:flex;align-items:center">{head}{table}</div>'


class MatrixDisplay(W.HTML):
    """An HTML widget showing a matrix, updated in place: ``display.matrix = M``."""

    def __init__(self, matrix=None, digits: int = 3, label: str | None = "M", **kwargs):
        self._digits = int(digits)
        self._label = label
        self._matrix = np.eye(4) if matrix is None else np.array(matrix, dtype=float)
        super().__init__(value=matrix_html(self._matrix, self._digits, label), **kwargs)
        self.add_class("gt-matrix-display")

    @property
    def matrix(self) -> np.ndarray:
        return self._matrix.copy()

    @matrix.setter
    def matrix(self, M) -> None:
        self._matrix = np.array(M, dtype=float)
        self.value = matrix_html(self._matrix, self._digits, self._label)


class StatusLine(W.HTML):
    """One line under a view: callback errors show here as a short message."""

    def __init__(self, **kwargs):
        super().__init__(value="", **kwargs)
        self.add_class("gt-status")
        self.is_error = False
        self.message = ""

    def error(self, message: str) -> None:
        self.is_error = True
        self.message = message
        self.value = (f'<span style="color:#b00020">&#9888; {html.escape(message)}</span>')

    def info(self, message: str) -> None:
        self.is_error = False
        self.message = message
        self.value = f'<span style="color:#555">{html.escape(message)}</span>'

    def clear(self) -> None:
        self.is_error = False
        self.message = ""
        self.value = ""


class Panel(W.Box):
    """The live view beside its controls; displays as widget + PNG + fixed text.

    Its ``_repr_mimebundle_`` adds an ``image/png`` of the current frame (what
    GitHub, nbconvert and an unexecuted notebook show) and a deterministic
    ``text/plain`` (what nbval compares) to the widget-view mime. Without a
    frontend (``environment()["mode"] == "static"``) only the PNG and the text
    are emitted.
    """

    def __init__(self, view, children, **kwargs):
        super().__init__(children=children, **kwargs)
        self._gt_view = view
        self.add_class("gt-panel")

    def text(self) -> str:
        w, h = self._gt_view.scene.size
        n = len(self._gt_controls) if hasattr(self, "_gt_controls") else 0
        return (f"[3D view {w}×{h} with {n} control(s): run the notebook in "
                "JupyterLab to move it; the picture shows the current pose]")

    def _repr_mimebundle_(self, **kwargs):
        if environment()["mode"] == "live":
            data = super()._repr_mimebundle_(**kwargs) or {}
            if isinstance(data, tuple):
                data = data[0]
            data = dict(data)
        else:
            data = {}
        data["image/png"] = self._gt_view.png_base64()
        data["text/plain"] = self.text()
        return data


def layout(view, controls=(), side: str = "right", width: str = CONTROL_WIDTH) -> Panel:
    """The view (with its status line) beside ``controls`` (fixed sizes).

    ``side`` is where the controls go: ``"right"`` or ``"bottom"``. Make it the
    last expression of the cell to display it.
    """
    if side not in ("right", "bottom"):
        raise ValueError(f"expected side 'right' or 'bottom', got {side!r}")
    controls = list(controls)
    left = W.VBox([view.image, view.status], layout=W.Layout(flex="0 0 auto"))
    col = W.VBox(controls, layout=W.Layout(width=width if side == "right" else "auto",
                                           padding="0 0 0 12px" if side == "right" else "6px 0 0 0",
                                           flex="0 0 auto"))
    box_layout = W.Layout(display="flex", flex_flow="row" if side == "right" else "column",
                          align_items="flex-start")
    panel = Panel(view, [left, col] if controls else [left], layout=box_layout)
    panel._gt_controls = controls
    return panel
