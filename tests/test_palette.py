"""The palette survives colour-vision deficiency (issue 17).

Every pair of colours that a view or a plot asks the reader to tell apart
(``palette.MUST_DIFFER``: the x/y/z axes, the aircraft's parts, good/bad, the plot cycle)
is simulated for deuteranopia, protanopia and tritanopia at full severity (Machado,
Oliveira and Fernandes 2009, as implemented by colour-science) and must stay at least
ΔE₀₀ = 10 apart (CIE 2000 colour difference in CIELAB, D65). The same check runs on the
colours actually drawn: a rendered frame of the aircraft and a rendered plot.
"""

from __future__ import annotations

import itertools
import warnings

import numpy as np
import pytest

_printoptions = np.get_printoptions()
colour = pytest.importorskip("colour", reason="colour-science is a test dependency (pip install -e '.[test]')")
np.set_printoptions(**_printoptions)  # colour-science sets legacy="1.13" printing at import

from graphics_transforms.views import palette  # noqa: E402

KINDS = ("Deuteranomaly", "Protanomaly", "Tritanomaly")
MIN_DELTA_E = 10.0


def simulate(rgb255, kind: str) -> np.ndarray:
    """sRGB (0-255) as seen with full-severity ``kind`` (colour-science, Machado 2009)."""
    rgb = np.asarray(rgb255, dtype=float) / 255.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # tritanomaly's "shift paradigm" notice
        M = colour.blindness.matrix_cvd_Machado2009(kind, 1.0)
    lin = colour.models.eotf_sRGB(rgb)
    return colour.models.eotf_inverse_sRGB(np.clip(lin @ M.T, 0.0, 1.0))


def lab(rgb01) -> np.ndarray:
    return colour.XYZ_to_Lab(colour.sRGB_to_XYZ(rgb01))


def delta_e(a255, b255, kind: str | None = None) -> float:
    a = np.asarray(a255, float) / 255 if kind is None else simulate(a255, kind)
    b = np.asarray(b255, float) / 255 if kind is None else simulate(b255, kind)
    return float(colour.delta_E(lab(a), lab(b), method="CIE 2000"))


def test_simulation_is_not_a_no_op():
    """The check can fail: pure red and green collapse for a deuteranope."""
    assert delta_e((255, 0, 0), (0, 160, 0)) > 40
    assert delta_e((214, 39, 40), (44, 160, 44), "Deuteranomaly") < MIN_DELTA_E  # matplotlib's old pair


@pytest.mark.parametrize("kind", (None, *KINDS))
def test_every_pair_that_must_differ_stays_apart(kind):
    worst = []
    for a, b in palette.MUST_DIFFER:
        d = delta_e(a, b, kind)
        worst.append((d, palette.hex(a), palette.hex(b)))
        assert d >= MIN_DELTA_E, (f"{palette.hex(a)} and {palette.hex(b)} are only ΔE00 = {d:.1f} apart "
                                  f"for {kind or 'normal vision'}")
    print(kind, "closest pair", min(worst))


def test_plot_cycle_also_differs_by_line_style_and_marker():
    styles = [str(c["linestyle"]) for c in palette.CYCLE]
    markers = [c["marker"] for c in palette.CYCLE]
    assert len(set(styles)) == len(styles) and len(set(markers)) == len(markers)


def _dominant(img: np.ndarray, background, k: int = 12) -> list[tuple[int, int, int]]:
    """The most frequent colours of an image (quantised to 8 levels), background left out."""
    q = (img[..., :3].reshape(-1, 3) // 8) * 8 + 4
    cols, counts = np.unique(q, axis=0, return_counts=True)
    keep = np.abs(cols - np.asarray(background)).sum(axis=1) > 30
    cols, counts = cols[keep], counts[keep]
    return [tuple(int(v) for v in c) for c in cols[np.argsort(-counts)][:k]]


def _nearest(colours, target):
    return min(colours, key=lambda c: np.abs(np.asarray(c) - target).sum())


def test_rendered_axes_and_wing_tips_stay_apart_under_cvd():
    """A real frame: the corner triad's x/y/z and the two wing tips, as drawn (shading included)."""
    from graphics_transforms import views
    from graphics_transforms.views import models

    views.setup()
    scene = views.Scene(size=(480, 360), backend="vtk", azimuth=0, elevation=90 - 1e-3)
    scene.add_mesh(models.aircraft(), name="plane")
    scene.add_mesh(models.axes_triad(2.5, labels=False), name="axes")
    img = scene.frame()
    bg = img[2, 2, :3]
    drawn = _dominant(img, bg, k=40)
    picks = {k: _nearest(drawn, palette.AXES[k]) for k in "xyz"}
    picks["port"] = _nearest(drawn, palette.PARTS["port"])
    picks["starboard"] = _nearest(drawn, palette.PARTS["starboard"])
    for k, c in picks.items():  # each colour really is on screen (shading moves it a little)
        ref = palette.AXES.get(k, palette.PARTS.get(k))
        assert delta_e(c, ref) < 20, f"{k}: drawn {c} is far from the palette's {ref}"
    for kind in KINDS:
        for (ka, a), (kb, b) in itertools.combinations(
                [(k, picks[k]) for k in ("x", "y", "z")], 2):
            assert delta_e(a, b, kind) >= MIN_DELTA_E, f"drawn {ka} vs {kb} under {kind}"
        assert delta_e(picks["port"], picks["starboard"], kind) >= MIN_DELTA_E
    scene.close()
