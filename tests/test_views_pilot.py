"""The pilot notebook's live scene, driven without a browser.

The notebook's own code cells are executed here (so the test follows the
notebook), then every slider is swept over its whole range, ends and singular
points included (pitch = ±90° is gimbal lock): no exception, no error on the
status line, the aircraft actor's ``user_matrix`` finite and equal to the
controller's matrix, and a new frame pushed for every change.
"""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

pytest.importorskip("pyvista")
nbformat = pytest.importorskip("nbformat")

from graphics_transforms import views  # noqa: E402

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "notebooks" / "00_start_here.ipynb"


@pytest.fixture(scope="module")
def pilot():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    ns: dict = {}
    for cell in nb.cells:
        if cell.cell_type == "code":
            exec(compile(cell.source, f"{NOTEBOOK.name}", "exec"), ns)
    yield ns
    ns["scene"].close()


def test_pilot_has_the_dom_contract(pilot):
    assert "gt-view3d" in pilot["view"].image._dom_classes
    assert "gt-main-slider" in pilot["yaw"]._dom_classes
    panel = views.layout(pilot["view"], [pilot["yaw"]])
    assert panel._repr_mimebundle_()["image/png"]


def _sweep_values(s):
    lo, hi = s.min, s.max
    special = [lo, hi, 0.0, -90.0, 90.0, -89.0, 89.0, lo + s.step, hi - s.step]
    return sorted({float(v) for v in np.r_[np.linspace(lo, hi, 25), special] if lo <= v <= hi})


@pytest.mark.parametrize("name", ["yaw", "pitch", "roll"])
@pytest.mark.parametrize("others", [0.0, 90.0, -90.0])
def test_sweep_every_slider(pilot, name, others):
    view, scene, plane = pilot["view"], pilot["scene"], pilot["plane"]
    sliders = {k: pilot[k] for k in ("yaw", "pitch", "roll")}
    for k, s in sliders.items():  # the other sliders at a singular setting
        if k != name:
            s.value = others
    n_errors = len(views.ERRORS)
    s = sliders[name]
    for v in _sweep_values(s):
        pushed, old = view.frames_pushed, s.value
        s.value = v
        assert view.frames_pushed == pushed + (v != old)  # one frame per change
        M = np.array(scene.actors["plane"].user_matrix, dtype=float)
        assert np.all(np.isfinite(M)), (name, v)
        np.testing.assert_allclose(M, plane.matrix, atol=1e-12)
        R = M[:3, :3]
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)
        np.testing.assert_allclose(pilot["shown"].matrix, plane.matrix)
    assert len(views.ERRORS) == n_errors and not view.status.is_error
    for s in sliders.values():
        s.value = 0.0
    np.testing.assert_allclose(np.array(scene.actors["plane"].user_matrix), np.eye(4), atol=1e-12)


def test_slider_mapping_matches_the_text(pilot):
    """yaw turns about y, pitch about x, roll about z (as the notebook says)."""
    plane = pilot["plane"]
    for name, axis in (("yaw", 1), ("pitch", 0), ("roll", 2)):
        pilot[name].value = 30.0
        R = plane.matrix[:3, :3]
        e = np.zeros(3)
        e[axis] = 1.0
        np.testing.assert_allclose(R @ e, e, atol=1e-12)  # the axis is fixed
        assert not np.allclose(R, np.eye(3))
        pilot[name].value = 0.0


def test_gimbal_lock_claim_in_the_text(pilot):
    """'with yaw 90°, pitch +30° looks exactly like roll -30°' (FIGURE 21)."""
    plane, yaw, pitch, roll = pilot["plane"], pilot["yaw"], pilot["pitch"], pilot["roll"]
    yaw.value = 90
    pitch.value = 30
    A = plane.matrix
    pitch.value = 0
    roll.value = -30
    np.testing.assert_allclose(plane.matrix, A, atol=1e-12)
    roll.value = 0
    yaw.value = 0
