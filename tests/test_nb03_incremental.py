"""Notebook 03's demos, figures and checkers (views.incremental, exercises.incremental).

The demos are driven as a reader drives them: every widget's ``.value`` set across its
whole range, asserting that no callback failed, nothing non-finite reached the scene and
nothing shows a NaN. The lab's frame slider must only look up precomputed frames.
"""

import json
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import graphics_transforms as gt
from graphics_transforms import views

views.setup()

from graphics_transforms import drift as d
from graphics_transforms.exercises import incremental as ex
from graphics_transforms.views import incremental as nb
from graphics_transforms.views.demo import projected_points
from graphics_transforms.views.widgets import MAIN_SLIDER_CLASS

NOTEBOOK = Path(__file__).resolve().parent.parent / "notebooks" / "03_incremental_rotation.ipynb"


def _options(w):
    if hasattr(w, "options"):
        return [o[1] if isinstance(o, tuple) else o for o in w.options]
    if isinstance(w.value, bool):
        return [not w.value, w.value]
    return list(np.linspace(w.min, w.max, 9)) + [w.min, w.max]


def _assert_clean(demo, n_errors, where=""):
    new = views.ERRORS[n_errors:]
    assert not new, f"{where}: callbacks failed: {new[:3]}"
    assert not demo.view.status.is_error, f"{where}: {demo.view.status.message}"
    for name, M in demo.scene.matrices.items():
        assert np.all(np.isfinite(M)), (where, name)
    for name, mesh in demo.scene.meshes.items():
        if demo.scene.actors[name].GetVisibility():
            assert np.all(np.isfinite(np.asarray(mesh.points))), (where, name)


def _in_image(demo, name):
    w, h = demo.scene.size
    xy = projected_points(demo.scene, name)
    return bool(np.all((xy[:, 0] >= 0) & (xy[:, 0] <= w) & (xy[:, 1] >= 0) & (xy[:, 1] <= h)))


# --------------------------------------------------------------------------- FIGURE 14


def test_start_controller_is_ry_times_t():
    c = nb.StartController(x=3.0, angle=np.radians(30))
    np.testing.assert_allclose(c.matrix, gt.rotate_y(np.radians(30)) @ gt.translate(3, 0, 0))
    centre = c.matrix @ [0, 0, 0, 1]
    np.testing.assert_allclose(centre[:3], Rotation.from_rotvec([0, np.radians(30), 0])
                               .apply([3, 0, 0]), atol=1e-12)


def test_start_view_sweep_and_framing():
    demo = nb.StartView()
    n0 = len(views.ERRORS)
    for name, w in demo.controls.items():
        start = w.value
        for v in _options(w):
            w.value = v
            _assert_clean(demo, n0, f"{name} = {v}")
            demo.scene.frame()
            for actor in ("moon", "planet", "path"):
                assert _in_image(demo, actor), (name, v, actor)
        w.value = start
    assert not [w for w in demo.controls.values() if MAIN_SLIDER_CLASS in w._dom_classes]


# --------------------------------------------------------------------------- the lab


@pytest.fixture(scope="module")
def lab():
    return nb.DriftLab()


def test_lab_has_the_main_slider_and_it_changes_the_picture(lab):
    main = [k for k, w in lab.controls.items() if MAIN_SLIDER_CLASS in w._dom_classes]
    assert main == ["frame"]
    before = lab.view.image.value
    lab.controls["frame"].value = 360
    assert lab.view.image.value != before
    lab.controls["frame"].value = 1000


def test_lab_frame_sweep_is_a_lookup(lab, monkeypatch):
    def no_compute(*a, **k):
        raise AssertionError("a frame change must not run an experiment")

    monkeypatch.setattr(d, "run_drift", no_compute)
    n0 = len(views.ERRORS)
    for f in nb.LAB_FRAMES:
        lab.controls["frame"].value = int(f)
        _assert_clean(lab, n0, f"frame {f}")
        assert "nan" not in lab.table.value.lower()
        for m in lab.controller.shown:  # float32, true size: every moon on screen, drawn
            assert lab.scene.actors[f"moon_{m}"].GetVisibility()
            assert _in_image(lab, f"moon_{m}"), (f, m)
        assert _in_image(lab, "planet") and _in_image(lab, "ghost")
    for mag in nb.MAGNIFY_OPTIONS:
        lab.controls["magnify"].value = mag
        _assert_clean(lab, n0, f"magnify {mag}")
    lab.controls["magnify"].value = 1
    lab.controls["frame"].value = 1000


def test_lab_moons_follow_the_experiments(lab):
    lab.controls["frame"].value = 72
    c = lab.controller
    exact = d.exact_points(c.points, c.step, 72)
    np.testing.assert_allclose(lab.scene.meshes["ghost"].points, exact, atol=1e-12)
    np.testing.assert_allclose(exact, Rotation.from_rotvec([0, np.radians(72), 0]).apply(c.points),
                               atol=1e-12)
    for m in c.shown:
        run = c.runs[m]
        np.testing.assert_allclose(lab.scene.meshes[f"moon_{m}"].points,
                                   run.points[run.index(72)], atol=1e-12)
    lab.controls["magnify"].value = 1000
    for m in c.shown:
        run = c.runs[m]
        i = run.index(72)
        E = run.exact(i)
        np.testing.assert_allclose(lab.scene.meshes[f"moon_{m}"].points,
                                   E + 1000 * (run.points[i] - E), atol=1e-9)
    assert "errors drawn ×1,000" in lab.info.GetInput()
    lab.controls["magnify"].value = 1
    assert "true size" in lab.info.GetInput()
    lab.controls["frame"].value = 1000


def test_lab_float16_reports_the_overflow_and_draws_no_nan(lab):
    lab.controls["precision"].value = "float16"
    lab.controls["frame"].value = 100_000
    c = lab.controller
    for m in ("points", "matrix"):
        assert not lab.scene.actors[f"moon_{m}"].GetVisibility()
        assert not lab.scene.actors[f"trail_{m}"].GetVisibility()
        assert f"overflowed at frame {c.runs[m].overflow_frame:,}" in lab.table.value
    assert "overflowed at frame" in lab.warning.GetInput()
    assert lab.scene.actors["moon_rebuilt"].GetVisibility()  # FIGURE 17 is fine
    html = re.sub(r"data:image/png;base64,[^\"]+", "PNG", lab._repr_mimebundle_()["text/html"])
    assert "overflowed at frame" in html and "nan" not in html.lower()
    lab.controls["frame"].value = 1000
    assert lab.scene.actors["moon_matrix"].GetVisibility()
    assert c.moon("matrix")["note"] == ""  # still on screen at frame 1000, visibly off the path
    r = c.row("matrix")
    assert r["radius"] > 0.1 and r["overflow"] is None
    lab.controls["precision"].value = "float32"


@pytest.mark.parametrize("name", ["step", "precision", "repair", "every"])
def test_lab_sweep_the_experiment_controls(lab, name):
    """Every position of the controls that start new experiments: no error, no NaN, no traceback."""
    saved = {k: w.value for k, w in lab.controls.items()}
    for k in ("show_points", "show_rebuilt"):  # FIGURE 16 alone: one experiment per position
        lab.controls[k].value = name == "precision"
    if name == "every":
        lab.controls["repair"].value = "SVD (nearest)"
    n0 = len(views.ERRORS)
    for v in _options(lab.controls[name]):
        lab.controls[name].value = v
        for f in (0, 360, 100_000):
            lab.controls["frame"].value = f
            _assert_clean(lab, n0, f"{name} = {v}, frame {f}")
            html = lab.table.value
            assert "nan" not in html.lower() and "inf" not in html.lower()
            for m in lab.controller.shown:  # a hidden moon is always explained
                if not lab.scene.actors[f"moon_{m}"].GetVisibility():
                    assert any(nb.METHOD_STYLE[m][0] in n for n in lab.controller.notes)
    for k, v in saved.items():
        lab.controls[k].value = v


def test_lab_toggles_add_the_cousins(lab):
    n0 = len(views.ERRORS)
    for key in ("show_first_order", "show_quaternion"):
        lab.controls[key].value = True
        lab.controls["frame"].value = 100_000
        _assert_clean(lab, n0, key)
    assert "first order" in lab.table.value and "quaternion" in lab.table.value
    assert any("first order" in n for n in lab.controller.notes)  # radius ×4e6: out of the picture
    for key in ("show_first_order", "show_quaternion"):
        lab.controls[key].value = False
    lab.controls["frame"].value = 1000
    assert "first order" not in lab.table.value


def test_lab_progress_bar_shows_only_while_computing(lab, monkeypatch):
    seen = []
    orig = lab._progress

    def spy(f):
        seen.append((f, lab.progress.layout.visibility))
        orig(f)

    monkeypatch.setattr(lab, "_progress", spy)
    lab.controls["step"].value = 2.0  # new experiments
    assert seen and all(vis == "visible" for _, vis in seen)
    assert lab.progress.layout.visibility == "hidden"
    seen.clear()
    lab.controls["frame"].value = 360  # a lookup: no progress
    assert not seen
    lab.controls["step"].value = 1.0


def test_lab_controller_rejects_bad_values():
    c = nb.DriftLabController()
    for kw, match in ((dict(frame=17), "recorded frame"), (dict(step_deg=3), "step among"),
                      (dict(precision="float8"), "precision among"),
                      (dict(repair="qr"), "repair among"), (dict(every=0), "every among"),
                      (dict(magnify=2), "magnify among"), (dict(shown=["euler"]), "methods")):
        with pytest.raises(ValueError, match=match):
            c.set(**kw)


def test_lab_summary_and_static_fallback(lab):
    lab.controls["frame"].value = 100_000
    text = lab.controller.summary()
    assert text.startswith("frame 100,000, float32, step 1°")
    run = lab.controller.runs["matrix"]
    assert f"{run.at(100_000)['orthogonality']:.1e}" in text
    bundle = lab._repr_mimebundle_()
    assert "image/png" in bundle and bundle["text/plain"].startswith("[3D view")
    html = bundle["text/html"]
    assert html.count("data:image/png;base64,") == 2  # the 3D frame and the plot
    assert "gt-lab-table" in html and "frame 100,000" in html
    assert bundle == lab._repr_mimebundle_()  # deterministic
    lab.controls["frame"].value = 1000


def test_lab_plot_marker_follows_the_frame(lab):
    lab.controls["frame"].value = 10
    a = lab.plot_marker.value
    lab.controls["frame"].value = 10_000
    b = lab.plot_marker.value
    xa = [float(v) for v in re.findall(r"left:([\d.]+)px", a)]
    xb = [float(v) for v in re.findall(r"left:([\d.]+)px", b)]
    assert len(xa) == len(xb) == 4 and all(q > p for p, q in zip(xa, xb))
    lab.controls["frame"].value = 0
    assert "left:" not in lab.plot_marker.value  # frame 0 has no place on a log axis
    lab.controls["frame"].value = 1000


def test_lab_numbers_are_the_checkers_numbers(lab):
    """The lab and the checkers share one cache: the student reads the checker's numbers."""
    run = nb.lab_run("matrix", 1, "float32", "svd", 500)
    assert run is ex.lab_experiment("matrix", 1.0, "float32", repair="svd", every=500)
    assert ex.check_repair_interval(500).message.count(f"{run.measures.vertex.max():.2e}") == 1


# --------------------------------------------------------------------------- FIGURE 18


def test_ortho_controller_trusts_and_svd_moves_least():
    c = nb.OrthoController(eps=0.3)
    for trust in "xyz":
        c.set(method="book", trust=trust)
        assert c.axis_turns()["xyz".index(trust)] == pytest.approx(0.0, abs=1e-6)
        c.set(method="gram-schmidt")
        assert c.axis_turns()["xyz".index(trust)] == pytest.approx(0.0, abs=1e-6)
        assert c.moved("svd") <= min(c.moved("book"), c.moved("gram-schmidt")) + 1e-12
    assert len(c.report()) == 3 and "‖Q − A‖" in c.report()[0]
    with pytest.raises(ValueError, match="method among"):
        c.set(method="qr")


def test_ortho_view_sweep():
    demo = nb.OrthoView()
    n0 = len(views.ERRORS)
    for name, w in demo.controls.items():
        for v in _options(w):
            w.value = v
            _assert_clean(demo, n0, f"{name} = {v}")
            Q = demo.controller.Q
            np.testing.assert_allclose(Q.T @ Q, np.eye(3), atol=1e-12)
            np.testing.assert_allclose(demo.scene.matrices["repaired"][:3, :3], Q)
            demo.scene.frame()
            for actor in ("drifted", "repaired", "cube_drifted", "cube_repaired"):
                assert _in_image(demo, actor), (name, v, actor)
    demo.controls["method"].value = "svd"
    assert demo.controls["trust"].layout.visibility == "hidden"


# --------------------------------------------------------------------------- figures and reveals


def test_figures():
    import matplotlib.pyplot as plt

    fig = nb.plot_precisions(1, ("float64", "float32", "float16"))
    ax = fig.axes[0]
    assert "n·u" in ax.get_title() and len(ax.get_legend().get_texts()) == 3
    assert any("overflow at" in t.get_text() for t in ax.texts)
    plt.close(fig)
    fig = nb.plot_repairs(1, 100)
    assert len(fig.axes) == 2 and "FIGURE 16" in fig.axes[0].get_title()
    plt.close(fig)
    fig = nb.plot_quaternion_norm(1, 10)
    assert len(fig.axes[0].get_lines()) == 4
    plt.close(fig)


def test_reveals_say_what_the_numbers_say():
    text = nb.float16_story()
    run = nb.lab_run("matrix", 1, "float16")
    assert "rounds to 1 in float16" in text
    assert f"overflows at frame {run.overflow_frame:,}" in text
    assert f"×{1 + run.at(360)['radius']:.3f}" in text
    c = nb.OrthoController(0.2)
    story = nb.figure18_story(c)
    assert "z keeps its direction" in story and "SVD moves A least" in story
    lines = nb.repair_costs(n_stack=64, repeats=1)
    assert len(lines) == 4 and all("µs" in line for line in lines)


# --------------------------------------------------------------------------- checkers


def test_check_ranking():
    assert ex.check_ranking(["FIGURE 17", "FIGURE 16", "FIGURE 15"])
    assert ex.check_ranking([17, "15", "figure 16"])  # 15 and 16: a tie
    fb = ex.check_ranking(["FIGURE 16", "FIGURE 17", "FIGURE 15"])
    assert not fb and "rebuilds R from the total angle" in fb.message
    for bad in (["FIGURE 17", "FIGURE 16"], "FIGURE 17", None, ["17", "17", "16"], [True, 1, 2]):
        fb = ex.check_ranking(bad)
        assert not fb and "expected" in fb.message
    e = ex.ranking_errors()
    assert e["FIGURE 17"][1] < 1e-5 < e["FIGURE 16"][1]


def test_check_growth():
    assert ex.check_growth(100) and ex.check_growth(130.0)
    assert "√100" in ex.check_growth(10).message
    assert "faster than linear" in ex.check_growth(10_000).message
    assert "hardly grows" in ex.check_growth(1).message
    for bad in ("100", None, -5, float("nan"), True):
        fb = ex.check_growth(bad)
        assert not fb and "expected" in fb.message


def _book(A):
    z = A[:, 2] / np.linalg.norm(A[:, 2])
    x = np.cross(A[:, 1], z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def test_check_book_orthonormalize_accepts_the_method():
    assert ex.check_book_orthonormalize(_book)
    assert ex.check_book_orthonormalize(_book, hidden=True)
    assert ex.check_book_orthonormalize(lambda A: gt.orthonormalize(A, "book"))


@pytest.mark.parametrize("func, phrase", [
    (lambda A: _book(A) * [1, -1, 1], "left-handed"),
    (lambda A: _book(A) * [-1, -1, 1], "opposite way"),
    (lambda A: gt.orthonormalize(A, "book", "x"), "keeps the direction of A's x column"),
    (lambda A: gt.orthonormalize(A, "gram-schmidt"), "keeps the direction of A's x column"),
    (lambda A: gt.orthonormalize(A, "book", "y"), "A's y column"),
    (lambda A: gt.orthonormalize(A, "gram-schmidt", "z"), "Gram–Schmidt in the order z, x"),
    (lambda A: np.column_stack([np.cross(A[:, 1], A[:, 2]),
                                np.cross(A[:, 2], np.cross(A[:, 1], A[:, 2])), A[:, 2]]),
     "not unit length"),
    (lambda A: _book(A.T).T, "orthonormalized the rows"),
    (lambda A: np.eye(3), "far from A"),
    (lambda A: gt.orthonormalize(A, "svd"), "far from A"),
    (lambda A: A, "not orthonormal"),
    (lambda A: None, "returned None"),
    (lambda A: 1 / 0, "raised ZeroDivisionError"),
    (lambda A: np.ones(2), "shape (2,)"),
    (lambda A: np.full((3, 3), np.nan), "NaN or infinity"),
    (lambda A: "Q", "3x3 matrix of numbers"),
])
def test_check_book_orthonormalize_names_the_mistake(func, phrase):
    fb = ex.check_book_orthonormalize(func)
    assert not fb and phrase in fb.message, fb.message


def test_check_book_orthonormalize_refuses_non_functions():
    fb = ex.check_book_orthonormalize(np.eye(3))
    assert not fb and "expected a function" in fb.message


def test_check_repair_interval():
    assert ex.check_repair_interval(500)
    assert ex.check_repair_interval(np.int64(800))
    fb = ex.check_repair_interval(100)  # meets the budget, but 1,000 repairs
    assert not fb and "at most 200 repairs" in fb.message
    fb = ex.check_repair_interval(5000)
    assert not fb and "over the budget" in fb.message
    for bad, phrase in ((0, "k >= 1"), (-3, "k >= 1"), (2.5, "whole number"), ("100", "whole number"),
                        (None, "whole number"), (True, "whole number")):
        fb = ex.check_repair_interval(bad)
        assert not fb and phrase in fb.message


# --------------------------------------------------------------------------- the notebook file


def _cells():
    return json.loads(NOTEBOOK.read_text())["cells"]


def _src(cell):
    s = cell["source"]
    return s if isinstance(s, str) else "".join(s)


def test_notebook_exercises_are_nbgrader_cells():
    meta = [c["metadata"].get("nbgrader") for c in _cells()]
    graded = [m for m in meta if m]
    ids = [m["grade_id"] for m in graded]
    assert len(ids) == len(set(ids)) and all(i.startswith("nb03-ex") for i in ids)
    answers = [c for c in _cells() if c["metadata"].get("nbgrader", {}).get("solution")]
    grades = [c for c in _cells() if c["metadata"].get("nbgrader", {}).get("grade")]
    assert len(answers) >= 3 and len(grades) >= 3
    for c in answers:
        assert "### BEGIN SOLUTION" in _src(c) and "### END SOLUTION" in _src(c)
    for c in grades:
        m = c["metadata"]["nbgrader"]
        assert m["locked"] and m["points"] > 0
        assert "assert feedback, feedback.message" in _src(c)
    assert sum(c["metadata"]["nbgrader"]["points"] for c in grades) == 7


def test_notebook_links_boxes_and_reveals():
    text = "\n".join(_src(c) for c in _cells())
    for target in ("02_homogeneous_matrices.ipynb", "00_start_here.ipynb", "04_gimbal_lock.ipynb"):
        assert f"]({target})" in text
    for fig in ("FIGURE 14", "FIGURE 15", "FIGURE 16", "FIGURE 17", "FIGURE 18"):
        assert fig in text
    assert "**⚠ Where the book needs care" in text
    assert text.count("views.reveal(") >= 2
    assert "Learning goals" in text and "What we learned" in text and "References" in text


def test_notebook_is_small_clean_and_reveals_nothing():
    nb_json = json.loads(NOTEBOOK.read_text())
    assert NOTEBOOK.stat().st_size <= 1_500_000
    assert "widgets" not in nb_json["metadata"]
    assert nb_json["metadata"]["kernelspec"]["name"] == "python3"
    for c in nb_json["cells"]:
        if c["cell_type"] != "code" or "views.reveal(" not in _src(c):
            continue
        for o in c.get("outputs", []):  # the committed output is the button only
            plain = o.get("data", {}).get("text/plain", "")
            plain = plain if isinstance(plain, str) else "".join(plain)
            assert plain.startswith("[button"), plain
    assert f"{NOTEBOOK.resolve().parents[2]}/" not in NOTEBOOK.read_text()  # no path of this machine
