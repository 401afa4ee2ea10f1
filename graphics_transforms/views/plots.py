"""matplotlib helpers in one house style; every function returns a Figure.

Figures are closed in pyplot before they are returned, so a notebook shows a
figure exactly once: as the cell's last expression. Output is deterministic
(no random state, fixed size and dpi, no dates in metadata).
"""

from __future__ import annotations

import numpy as np

__all__ = ["house_style", "plot_error_curve", "plot_angle_paths", "CYCLE"]

#: The colour cycle (x red, y green, z blue first, matching the 3D triads).
CYCLE = ["#d62728", "#2ca02c", "#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]

_STYLES = {
    "light": {"figure.facecolor": "white", "axes.facecolor": "white", "text.color": "#222222",
              "axes.labelcolor": "#222222", "xtick.color": "#333333", "ytick.color": "#333333",
              "axes.edgecolor": "#555555", "grid.color": "#dddddd"},
    "dark": {"figure.facecolor": "#1e1f24", "axes.facecolor": "#1e1f24", "text.color": "#e8e8e8",
             "axes.labelcolor": "#e8e8e8", "xtick.color": "#cccccc", "ytick.color": "#cccccc",
             "axes.edgecolor": "#aaaaaa", "grid.color": "#444444"},
}


def house_style(theme: str = "light") -> None:
    """Apply the house matplotlib style (called by :func:`views.setup`)."""
    import matplotlib as mpl
    from cycler import cycler

    mpl.rcParams.update({
        "figure.figsize": (6.0, 3.6), "figure.dpi": 96, "savefig.dpi": 96,
        "font.size": 10, "axes.titlesize": 11, "axes.grid": True, "grid.linewidth": 0.6,
        "axes.spines.top": False, "axes.spines.right": False, "lines.linewidth": 1.8,
        "axes.prop_cycle": cycler(color=CYCLE), "legend.frameon": False,
        "svg.hashsalt": "graphics-transforms", "figure.autolayout": True,
        **_STYLES[theme],
    })


def _new_figure(figsize=None):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=figsize)
    plt.close(fig)  # returned, displayed once by the caller
    return fig, ax


def _as_series(y, name):
    a = np.asarray(y, dtype=float)
    if a.ndim != 1:
        raise ValueError(f"expected {name} as a 1-D array, got shape {a.shape}")
    return a


def plot_error_curve(x, errors, xlabel: str = "step", ylabel: str = "error",
                     title: str | None = None, logy: bool = False, tolerance: float | None = None,
                     figsize=None):
    """Error against ``x``: one line per entry of ``errors`` (array or ``{label: array}``).

    ``tolerance`` draws a dashed horizontal line. With ``logy`` zeros are
    drawn at the smallest positive value shown (log scale cannot show 0).
    """
    x = _as_series(x, "x")
    series = errors if isinstance(errors, dict) else {None: errors}
    fig, ax = _new_figure(figsize)
    for label, y in series.items():
        y = _as_series(y, f"errors[{label!r}]" if label else "errors")
        if y.shape != x.shape:
            raise ValueError(f"expected errors of shape {x.shape} like x, got {y.shape}")
        if logy:
            pos = y[np.isfinite(y) & (y > 0)]
            floor = pos.min() if pos.size else 1e-16
            y = np.where(y > 0, y, floor)
        ax.plot(x, y, label=label)
    if tolerance is not None:
        ax.axhline(float(tolerance), color="#777777", linestyle="--", linewidth=1, label="tolerance")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if len(series) > 1 or None not in series or tolerance is not None:
        ax.legend()
    return fig


def plot_angle_paths(t, paths, labels=("x", "y", "z"), degrees: bool = True,
                     title: str | None = None, xlabel: str = "t", figsize=None):
    """Angles along a path: ``paths`` is an ``(n, k)`` array or ``{name: (n, k)}``.

    Each column is one angle (``labels``); several paths share colours per
    column and differ in line style. Input in radians, drawn in degrees
    unless ``degrees=False``.
    """
    t = _as_series(t, "t")
    series = paths if isinstance(paths, dict) else {None: paths}
    styles = ["-", "--", ":", "-."]
    fig, ax = _new_figure(figsize)
    for i, (name, p) in enumerate(series.items()):
        a = np.asarray(p, dtype=float)
        if a.ndim == 1:
            a = a[:, None]
        if a.ndim != 2 or a.shape[0] != t.shape[0]:
            raise ValueError(f"expected a path of shape ({t.shape[0]}, k), got {a.shape}")
        if degrees:
            a = np.degrees(a)
        for j in range(a.shape[1]):
            lab = labels[j] if j < len(labels) else f"angle {j}"
            ax.plot(t, a[:, j], color=CYCLE[j % len(CYCLE)], linestyle=styles[i % len(styles)],
                    label=lab if name is None else f"{name}: {lab}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("angle (°)" if degrees else "angle (rad)")
    if title:
        ax.set_title(title)
    ax.legend(ncol=2 if len(series) > 1 else 1)
    return fig
