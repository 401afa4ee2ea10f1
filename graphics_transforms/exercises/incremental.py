"""Checkers of notebook 03 (incremental vs rebuilt rotation, FIGURE 14–18): feedback that names the mistake.

Numpy and the core only (a grade cell imports nothing heavy). The expected
values are not typed in here: each checker runs the experiment itself with
:mod:`graphics_transforms.drift` (on the same moon as the notebook's lab), so
the student's copy never shows the answer and the checker cannot disagree with
the lab.

- exercise 1: :func:`check_ranking` (rank FIGURE 15–17 by drift) and
  :func:`check_growth` (how the drift grows with the frame number);
- exercise 2: :func:`check_book_orthonormalize` (write FIGURE 18's method);
- exercise 3: :func:`check_repair_interval` (how often to repair in float32).
"""

from __future__ import annotations

import math
import re
from collections import OrderedDict

import numpy as np

from .. import drift as _d
from .._validate import real_array
from ..orthonormal import orthonormalize
from .common import Feedback

__all__ = [
    "RANK_NAMES", "EX3_BUDGET", "EX3_MIN_EVERY", "LAB_N_FRAMES", "RECORD_FRAMES", "lab_points",
    "lab_experiment", "is_cached", "ranking_errors",
    "check_ranking", "check_growth", "check_book_orthonormalize", "check_repair_interval",
]

#: The three methods of exercise 1, as the notebook names them.
RANK_NAMES = ("FIGURE 15", "FIGURE 16", "FIGURE 17")
#: Exercise 3: the largest vertex error allowed over 10⁵ frames (scene units) ...
EX3_BUDGET = 1e-4
#: ... with at most 10⁵ / 500 = 200 repairs.
EX3_MIN_EVERY = 500
#: Frames of every lab experiment.
LAB_N_FRAMES = 100_000
_N = LAB_N_FRAMES
_STEP = math.radians(1.0)
_METHOD = {"FIGURE 15": "points", "FIGURE 16": "matrix", "FIGURE 17": "rebuilt"}
#: The frames a lab experiment records: log-spaced (the lab's frame slider), one
#: revolution at each of the lab's steps, and every 500th frame (so a largest error
#: is not missed between the log-spaced ones).
RECORD_FRAMES = np.unique(np.concatenate([
    _d.log_frames(_N, 24), [36, 72, 180, 360, 720, 1000, 3000, 10_000, 30_000],
    np.arange(0, _N + 1, 500)]))


def lab_points() -> np.ndarray:
    """The moon of notebook 03's lab at its start (FIGURE 14): radius 0.45, 3 units out on x."""
    return _d.moon_at_start(_d.moon_points(0.45, 13, 24), 3.0)


#: The tracked vertex of the lab (the equator point farthest from the planet).
LAB_TRACK = int(np.argmax(lab_points()[:, 0]))

_RUNS: OrderedDict = OrderedDict()
_MAX_RUNS = 16


def _key(method, step_deg, dtype, digits, repair, every):
    if repair is None or method == "rebuilt":  # nothing to repair: one experiment
        repair, every = None, None
    return (method, float(step_deg), np.dtype(dtype).name, digits, repair,
            None if every is None else int(every))


def is_cached(method, step_deg=1.0, dtype="float32", digits=None, repair=None, every=None) -> bool:
    """Whether :func:`lab_experiment` has this experiment already (no EQ: a cache query)."""
    return _key(method, step_deg, dtype, digits, repair, every) in _RUNS


def lab_experiment(method, step_deg=1.0, dtype="float32", digits=None, repair=None, every=None,
                   progress=None) -> _d.DriftRun:
    """One experiment of notebook 03's lab, FIGURE 15–17 (or a cousin), computed once and cached.

    :data:`LAB_N_FRAMES` steps of ``step_deg`` degrees of ``method`` (a key of
    :data:`graphics_transforms.drift.DRIFT_METHODS`) on :func:`lab_points`,
    recorded at :data:`RECORD_FRAMES`, tracking :data:`LAB_TRACK`; ``repair``
    (an orthonormalize method, or None) every ``every`` frames. The lab and the
    checkers share this cache, so the numbers a student reads in the lab are the
    ones the checker uses. The last 16 experiments are kept (about 5 MB each).
    """
    key = _key(method, step_deg, dtype, digits, repair, every)
    if key in _RUNS:
        _RUNS.move_to_end(key)
        return _RUNS[key]
    _, step, dt, k, rep, ev = key
    run = _d.run_drift(method, lab_points(), math.radians(step), _N, dtype=dt, digits=k,
                       frames=RECORD_FRAMES, every=ev, repair=rep or "svd", track=LAB_TRACK,
                       progress=progress)
    _RUNS[key] = run
    while len(_RUNS) > _MAX_RUNS:
        _RUNS.popitem(last=False)
    return run


def ranking_errors() -> dict:
    """Exercise 1's experiment: the vertex error of FIGURE 15–17 after 10³ and 10⁵ one-degree steps.

    float32, the lab's moon; ``{"FIGURE 15": (error at 10³, error at 10⁵), ...}``
    (about a second the first time: :func:`lab_experiment`).
    """
    out = {}
    for name, method in _METHOD.items():
        run = lab_experiment(method, 1.0, "float32")
        out[name] = tuple(float(run.measures.vertex[run.index(f)]) for f in (1000, _N))
    return out


def _name(item) -> str | None:
    """``"FIGURE 16"`` from "FIGURE 16", "figure 16", "16", 16, "Fig. 16"; else None."""
    if isinstance(item, (bool, np.bool_)):
        return None
    if isinstance(item, (int, np.integer)):
        item = str(int(item))
    if not isinstance(item, str):
        return None
    m = re.fullmatch(r"\s*(?:fig(?:ure)?\.?\s*)?(1[567])\s*", item, flags=re.IGNORECASE)
    return f"FIGURE {m.group(1)}" if m else None


def check_ranking(ranking) -> Feedback:
    """Exercise 1a: FIGURE 15, 16, 17 ranked from **least** to **most** drift (FIGURE 15–17).

    The drift is the largest vertex error after 10⁵ steps of 1° in float32
    (:func:`ranking_errors`). FIGURE 17 rebuilds from the total angle and drifts
    least by far; FIGURE 15 and FIGURE 16 both round every frame and end
    within a few per cent of each other, so either order of those two is right.
    Wrong rankings get the reason.
    """
    if not isinstance(ranking, (list, tuple)):
        return Feedback(False, f"expected a list of the three names, e.g. {list(RANK_NAMES)}, "
                               f"in your order; got {type(ranking).__name__}: {ranking!r}")
    names = [_name(r) for r in ranking]
    if len(ranking) != 3 or None in names or sorted(names) != sorted(RANK_NAMES):
        return Feedback(False, f"expected the three names {', '.join(RANK_NAMES)} once each, "
                               f"least drift first; got {list(ranking)!r}")
    err = {k: v[1] for k, v in ranking_errors().items()}
    e = {k: f"{v:.1e}" for k, v in err.items()}
    tie = max(err["FIGURE 15"], err["FIGURE 16"]) <= 1.5 * min(err["FIGURE 15"], err["FIGURE 16"])
    if names[0] != "FIGURE 17":
        return Feedback(False, f"{names[0]} does not drift least: FIGURE 17 rebuilds R from the "
                               "total angle every frame, so each frame has one fresh rounding and "
                               "nothing accumulates (its vertex error after 100,000 frames is "
                               f"{e['FIGURE 17']}, against {e['FIGURE 15']} for FIGURE 15 and "
                               f"{e['FIGURE 16']} for FIGURE 16)")
    if not tie and err[names[1]] > err[names[2]]:
        return Feedback(False, f"{names[2]} drifts less than {names[1]} here ({e[names[2]]} "
                               f"against {e[names[1]]})")
    how = ("a tie: both round every frame and accumulate about equally, so either order of "
           "those two is right" if tie else "")
    return Feedback(True, f"Correct: FIGURE 17 {e['FIGURE 17']} ≪ FIGURE 15 {e['FIGURE 15']} "
                          f"≈ FIGURE 16 {e['FIGURE 16']} (largest vertex error after 100,000 "
                          f"one-degree steps in float32); 15 and 16 are {how}")


def check_growth(factor) -> Feedback:
    """Exercise 1b: how many times larger FIGURE 16's drift is after 10⁵ frames than after 10³.

    The experiment (:func:`ranking_errors`) gives about ×130: linear growth,
    because every frame adds the rounding of the same ``Rdy`` (``n·u``). A
    factor near 10 is √n growth (what independent random roundings would give),
    one near 10⁴ is n²; accepted: 50 to 300.
    """
    if isinstance(factor, (bool, np.bool_)) or not isinstance(factor, (int, float, np.number)):
        return Feedback(False, f"expected one number (how many times larger), got "
                               f"{type(factor).__name__}: {factor!r}")
    a, what = real_array(factor)  # a huge int is refused here, not an OverflowError
    if a is None:
        return Feedback(False, f"expected one number (how many times larger), got {what}")
    f = float(a)
    if not np.isfinite(f) or f <= 0:
        return Feedback(False, f"expected a positive number of times, got {factor!r}")
    e3, e5 = ranking_errors()["FIGURE 16"]
    measured = e5 / e3
    fact = (f"measured: {e3:.1e} at frame 1,000 and {e5:.1e} at frame 100,000, "
            f"×{measured:.0f}")
    if 50 <= f <= 300:
        return Feedback(True, f"Correct ({fact}): 100 times the frames, about 100 times the error. "
                              "Every frame rounds R·Rdy and the same Rdy makes the same small "
                              "error each time, so the errors add up: linear growth, about n·u")
    if 3 <= f < 50:
        return Feedback(False, f"×{f:g} is about √100 = 10: the growth of independent, random "
                               "rounding errors, which partly cancel. Here each frame repeats the "
                               "same rounding of the same Rdy, so they add up")
    if f < 3:
        return Feedback(False, f"×{f:g} means the drift hardly grows; it does: every frame adds "
                               "one more rounding")
    return Feedback(False, f"×{f:g} is faster than linear (×10⁴ would be n²): each frame adds "
                           "about the same small error, so 100 times the frames give about 100 "
                           "times the error")


# --------------------------------------------------------------------------- exercise 2


def _ex2_matrices(hidden: bool = False) -> list:
    """The drifted matrices exercise 2 tries: ``(description, A)``."""
    cases = [(f"drifted_matrix({e}, seed={s})", _d.drifted_matrix(e, seed=s))
             for e, s in ((0.05, 3), (0.2, 7))]
    run = _d.update_matrix_each_frame(lab_points(), _STEP, 360, dtype="float16", frames=[360])
    cases.append(("FIGURE 16 in float16 after one revolution of 1° steps", run.matrices[0]))
    if hidden:
        cases += [(f"drifted_matrix({e}, seed={s})", _d.drifted_matrix(e, seed=s))
                  for e, s in ((0.35, 11), (0.01, 5), (0.3, 2))]
        cases.append(("a rotation (must come back unchanged)", _d.drifted_matrix(0.0)))
    return cases


def _unit_cols(M):
    return M / np.linalg.norm(M, axis=0, keepdims=True)


def _same(a, b, atol=1e-7) -> bool:
    return bool(np.allclose(a, b, rtol=0, atol=atol))


def _diagnose_ortho(Q, A, desc) -> Feedback:
    """Name the mistake of one wrong result ``Q`` for the drifted matrix ``A``."""
    book = orthonormalize(A, "book")
    ok_dirs = np.sum(_unit_cols(Q) * book, axis=0)
    QtQ = Q.T @ Q
    orthonormal = _same(QtQ, np.eye(3), 1e-6)
    det = float(np.linalg.det(Q))
    if orthonormal and _same(Q, book * np.array([-1.0, -1.0, 1.0])):
        return Feedback(False, f"on {desc}: z is right but x and y point the opposite way: a "
                               "cross product is in the wrong order (x = z × y instead of "
                               "y × z); with x reversed, y = z × x reverses too")
    if orthonormal and det < 0:
        flipped = [a for a, c in zip("xyz", np.sum(Q * book, axis=0)) if c < -0.999]
        which = f" ({', '.join(flipped)} points the wrong way)" if flipped else ""
        return Feedback(False, f"on {desc}: your result is left-handed (det = {det:.3f}), a "
                               f"mirror{which}: check the order of each cross product, "
                               "x = y × z (not z × y) and y = z × x")
    for trust in ("x", "y"):
        if _same(Q, orthonormalize(A, "book", trust)) or \
                _same(Q, orthonormalize(A, "gram-schmidt", trust)):
            return Feedback(False, f"on {desc}: your result keeps the direction of A's {trust} "
                                   "column, not z: the book trusts the z column (the direction "
                                   "the object faces) and rebuilds x and y from it")
    if _same(Q, orthonormalize(A, "gram-schmidt", "z")):
        return Feedback(False, f"on {desc}: z is right, but x and y are off: this is "
                               "Gram–Schmidt in the order z, x (then y). The book uses y to "
                               "build x = unit(y × z), then y = z × x")
    if np.all(ok_dirs > 1 - 1e-9) and not orthonormal:
        lengths = ", ".join(f"|{a}| = {v:.4f}" for a, v in zip("xyz", np.linalg.norm(Q, axis=0)))
        return Feedback(False, f"on {desc}: the columns point the right way but are not unit "
                               f"length ({lengths}): normalise z before the cross products, and "
                               "x after its cross product")
    if orthonormal and det > 0:
        if _same(Q, orthonormalize(A.T, "book").T):
            return Feedback(False, f"on {desc}: you orthonormalized the rows; the axes are the "
                                   "columns of the matrix (EQ 15–16): work with A[:, 0], "
                                   "A[:, 1], A[:, 2]")
        moved, should = float(np.linalg.norm(Q - A)), float(np.linalg.norm(book - A))
        return Feedback(False, f"on {desc}: your result is a rotation, but far from A: it moves "
                               f"A by ‖Q − A‖ = {moved:.3g}, the book's by {should:.3g}. "
                               "Repairing must keep the orientation A (nearly) has, not "
                               "replace it")
    if not orthonormal:
        err = float(np.abs(QtQ - np.eye(3)).max())
        return Feedback(False, f"on {desc}: your result is not orthonormal (max |QᵀQ − I| = "
                               f"{err:.2g}): each column must be unit length and perpendicular "
                               "to the others")
    return Feedback(False, f"on {desc}: not quite, your result differs from the book's method "
                           f"by up to {float(np.abs(Q - book).max()):.3g}")


def check_book_orthonormalize(func, hidden: bool = False) -> Feedback:
    """Exercise 2: ``func(A) -> Q``, the book's orthonormalization of a drifted 3×3 (FIGURE 18).

    Runs ``func`` on drifted matrices (:func:`graphics_transforms.drift.drifted_matrix`
    and a real FIGURE 16 drift in float16; ``hidden=True`` adds more, and a
    rotation that must come back unchanged) and compares with
    ``orthonormalize(A, "book")``: trust z, ``x = unit(y × z)``, ``y = z × x``.
    Names: a left-handed result, the wrong trusted axis (x or y kept, or
    Gram–Schmidt's order), a missing normalisation, the rows instead of the
    columns, and a rotation far from the input. Never raises on the student's
    function: errors, None, wrong shapes and NaN are reported.
    """
    if not callable(func):
        return Feedback(False, f"expected a function A -> Q, got {type(func).__name__}: {func!r}")
    cases = _ex2_matrices(hidden)
    for desc, A in cases:
        try:
            with np.errstate(all="ignore"):
                got = func(A.copy())
        except Exception as exc:  # the student's code: report, don't crash
            return Feedback(False, f"your function raised {type(exc).__name__}: {exc} on {desc}")
        if got is None:
            return Feedback(False, f"your function returned None on {desc} (missing a return?)")
        Q, what = real_array(got)  # refuses complex, text, bools, huge ints (no exception)
        if Q is None:
            return Feedback(False, f"expected a 3x3 matrix of numbers, got {what} on {desc}")
        if Q.shape != (3, 3):
            return Feedback(False, f"expected a 3x3 matrix, got shape {Q.shape} on {desc}")
        if not np.all(np.isfinite(Q)):
            return Feedback(False, f"your result contains NaN or infinity on {desc}: a division by "
                                   "a zero length?")
        if not _same(Q, orthonormalize(A, "book")):
            return _diagnose_ortho(Q, A, desc)
    return Feedback(True, f"Correct on all {len(cases)} drifted matrices: z kept, x = unit(y × z), "
                          "y = z × x")


# --------------------------------------------------------------------------- exercise 3


def check_repair_interval(every) -> Feedback:
    """Exercise 3: repair FIGURE 16 every ``every`` frames in float32 to stay within the budget (FIGURE 18).

    Runs the experiment on the student's ``every``: 10⁵ steps of 1° in float32
    on the lab's moon, ``orthonormalize(R, "svd")`` every ``every`` frames, the
    vertex error at the lab's recorded frames (every 500th and the log-spaced
    ones: what the lab shows; :func:`lab_experiment`). Correct when its largest value
    stays at or under :data:`EX3_BUDGET` (10⁻⁴ scene units) **and** the repair
    runs at most 200 times (``every >= 500``). About half a second.
    """
    if isinstance(every, (bool, np.bool_)) or not isinstance(every, (int, np.integer)):
        if isinstance(every, float) and float(every).is_integer():
            every = int(every)
        else:
            return Feedback(False, f"expected a whole number of frames k, got "
                                   f"{type(every).__name__}: {every!r}")
    k = int(every)
    if k < 1:
        return Feedback(False, f"expected k >= 1 frames between repairs, got {k} (k = 0 would "
                               "mean 'repair after every 0 frames')")
    run = lab_experiment("matrix", 1.0, "float32", repair="svd", every=min(k, _N + 1))
    v = run.measures.vertex
    worst = float(np.max(v))
    at = int(run.frames[int(np.argmax(v))])
    repairs = _N // k
    if worst > EX3_BUDGET:
        return Feedback(False, f"with k = {k:,} the vertex error reaches {worst:.2e} at frame "
                               f"{at:,}, over the budget of {EX3_BUDGET:.0e}: repair more often "
                               "(a smaller k)")
    if k < EX3_MIN_EVERY:
        return Feedback(False, f"k = {k:,} keeps the vertex error at {worst:.2e} (within the "
                               f"budget) but repairs {repairs:,} times; the task allows at most "
                               f"{_N // EX3_MIN_EVERY:,} repairs (k >= {EX3_MIN_EVERY}): "
                               "find a larger k that still meets the budget")
    return Feedback(True, f"Correct: with k = {k:,} the largest vertex error over 100,000 frames "
                          f"is {worst:.2e} (budget {EX3_BUDGET:.0e}), with {repairs:,} repairs")
