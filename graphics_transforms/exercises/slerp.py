"""Checkers of notebook 05 (axis–angle, quaternions and slerp, EQ 20–28): feedback that names the mistake.

Numpy and the core only (a grade cell imports nothing heavy). The ``check_ex*``
functions hold the notebook's own data (the constants below, which the exercise
statements repeat as plain numbers), so a grade cell shows no expected value::

    feedback = ex05.check_ex1(my_quat_multiply)
    assert feedback, feedback.message
    feedback

Exercises 1 and 3 grade a *function*; ``hidden=True`` tries other inputs than the
visible grade cell (nbgrader's hidden tests), so an answer tuned to the visible
cases does not pass. A checker never raises on a student's answer and writes
nothing to stderr (the student's warnings are caught): it says what it expected
and what arrived.
"""

from __future__ import annotations

import warnings

import numpy as np

from .. import quaternions as _q
from .._validate import real_array
from .common import Feedback, check_quaternion

__all__ = [
    "EX1_PAIRS", "EX2", "EX3_KEYS",
    "multiply_mistakes", "rotate_mistakes",
    "check_multiply", "check_rotated_vector", "check_slerp",
    "check_ex1", "check_ex2a", "check_ex2b", "check_ex3",
]

# --------------------------------------------------------------------------- the notebook's data

#: Exercise 1: the pairs ``(p, q)`` the student's EQ 20 product is tried on (visible cell).
EX1_PAIRS = (
    (np.array([1.0, 2.0, 3.0, 4.0]), np.array([5.0, -6.0, 7.0, 0.5])),
    (np.array([0.0, 1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0, 0.0])),  # i·j = k (EQ 21)
    (np.array([0.5, -1.0, 2.0, 0.25]), np.array([-2.0, 0.5, 1.5, -1.0])),
)
_HIDDEN_RNG_SEED = 2026


def _hidden_pairs():
    rng = np.random.default_rng(_HIDDEN_RNG_SEED)
    return tuple((rng.normal(size=4), rng.normal(size=4)) for _ in range(6))


#: Exercise 2: rotate ``v`` by ``angle`` (radians) about ``axis`` (not unit: normalise it).
EX2 = dict(axis=(1.0, 1.0, 1.0), angle=float(np.radians(90.0)), v=(1.0, 0.0, 0.0))

#: Exercise 3: the keys slerp is tried on: ``q1•q2 > 0`` (visible), and hidden ones.
EX3_KEYS = (
    _q.quat_from_axis_angle((1.0, 2.0, 3.0), 0.4),
    _q.quat_from_axis_angle((-2.0, 1.0, 0.5), 1.9),
)
_EX3_HIDDEN = (
    _q.quat_from_axis_angle((0.3, -1.0, 0.2), -0.7),
    _q.quat_from_axis_angle((1.0, 0.0, -1.0), 2.6),
)


def _fmt(a) -> str:
    a = np.round(np.asarray(a, dtype=float), 3) + 0.0
    return "[" + ", ".join(f"{x:g}" for x in np.atleast_1d(a)) + "]"


def _call(func, *args):
    """``func(*args)`` as a float array, or a Feedback saying what went wrong (never raises)."""
    if not callable(func):
        return Feedback(False, f"expected a function, got {type(func).__name__}")
    try:
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")  # nothing on stderr: nbgrader scores stderr as 0
            out = func(*args)
    except NotImplementedError:
        return Feedback(False, "not answered yet: the function still raises NotImplementedError")
    except TypeError as exc:
        return Feedback(False, f"your function could not be called as "
                               f"f({', '.join('…' for _ in args)}): TypeError: {exc}")
    except Exception as exc:  # the student's code: report, don't crash
        return Feedback(False, f"your function raised {type(exc).__name__}: {exc}")
    if out is None:
        return Feedback(False, "your function returned None (missing a return?)")
    try:
        a = np.asarray(out, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"expected 4 numbers [s, x, y, z], got {type(out).__name__}")
    return a


# --------------------------------------------------------------------------- exercise 1: EQ 20


def multiply_mistakes(p, q) -> dict:
    """The classic slips of EQ 20 for one pair, message -> the product they give (EQ 20).

    Swapped order ``q·p`` (the same as writing ``v2 × v1``), the cross-product term
    missing, the output scalar-last, the inputs read scalar-last, ``+ v1•v2`` in the
    scalar part, each scalar times its own vector, the component-wise product.
    """
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    s1, v1, s2, v2 = p[0], p[1:], q[0], q[1:]
    right = _q.quat_multiply(p, q)
    no_cross = np.r_[s1 * s2 - v1 @ v2, s1 * v2 + s2 * v1]
    roll = lambda a, k: np.roll(a, k)  # noqa: E731
    return {
        "this is q·p, the factors swapped (or v2 × v1 instead of v1 × v2): quaternion products "
        "do not commute, EQ 20's p·q has + v1 × v2": _q.quat_multiply(q, p),
        "the cross-product term v1 × v2 is missing from the vector part: without it the product "
        "would commute, and i·j would be 0 instead of k (EQ 20, EQ 21)": no_cross,
        "your result is scalar-last [x, y, z, s] (scipy's order): this package puts the scalar "
        "first, [s, x, y, z]": roll(right, -1),
        "you read the quaternions as [x, y, z, s]: this package's are scalar-first, "
        "[s, x, y, z], so s = p[0] and v = p[1:]": roll(_q.quat_multiply(roll(p, 1), roll(q, 1)), -1),
        "the scalar part has + v1•v2: EQ 20's scalar part is s1·s2 − v1•v2":
            np.r_[s1 * s2 + v1 @ v2, right[1:]],
        "the vector part has s1·v1 + s2·v2: each scalar multiplies the *other* vector, "
        "s1·v2 + s2·v1 (EQ 20)": np.r_[right[0], s1 * v1 + s2 * v2 + np.cross(v1, v2)],
        "that is the component-wise product p*q, not the quaternion product of EQ 20": p * q,
        "the scalar part lacks − v1•v2: EQ 20's scalar part is s1·s2 − v1•v2":
            np.r_[s1 * s2, right[1:]],
    }


def check_multiply(func, pairs, atol: float = 1e-9) -> Feedback:
    """``func(p, q)`` must be EQ 20's product ``p·q`` for every ``(p, q)`` in ``pairs``.

    At the first pair where it is wrong, names the mistake (:func:`multiply_mistakes`)
    if one explains the answer, else shows what came back and what was expected.
    """
    for p, q in pairs:
        got = _call(func, p.copy(), q.copy())
        if isinstance(got, Feedback):
            return got
        right = _q.quat_multiply(p, q)
        where = f"for p = {_fmt(p)}, q = {_fmt(q)}"
        if got.shape != (4,):
            return Feedback(False, f"expected 4 numbers [s, x, y, z], got shape {got.shape} {where}")
        if not np.all(np.isfinite(got)):
            return Feedback(False, f"your product contains NaN or infinity {where}")
        if np.allclose(got, right, rtol=0, atol=atol):
            continue
        for message, wrong in multiply_mistakes(p, q).items():
            if not np.allclose(wrong, right, rtol=0, atol=atol) and np.allclose(got, wrong, rtol=0,
                                                                                 atol=atol):
                return Feedback(False, f"{message} ({where} you returned {_fmt(got)}, "
                                       f"p·q = {_fmt(right)})")
        return Feedback(False, f"not EQ 20's product: {where} you returned {_fmt(got)}, "
                               f"p·q = {_fmt(right)}")
    return Feedback(True, f"Correct on all {len(pairs)} pairs: p·q by EQ 20")


def check_ex1(func, hidden: bool = False) -> Feedback:
    """Exercise 1: ``my_quat_multiply(p, q)`` by EQ 20, on :data:`EX1_PAIRS` (``hidden``: others)."""
    return check_multiply(func, _hidden_pairs() if hidden else EX1_PAIRS)


# --------------------------------------------------------------------------- exercise 2: EQ 24, 27


def _ex2_quaternion():
    return _q.quat_from_axis_angle(EX2["axis"], EX2["angle"])  # EQ 27


def check_ex2a(answer) -> Feedback:
    """Exercise 2a: the quaternion of :data:`EX2` (EQ 27); ``−q`` is accepted (EQ 28).

    Names: the axis not normalised, the full angle instead of θ/2, degrees for
    radians, the inverse (−θ), scalar-last, not unit.
    """
    axis = np.asarray(EX2["axis"], dtype=float)
    theta = EX2["angle"]
    u = axis / np.linalg.norm(axis)
    mistakes = {
        "the axis is not unit length: EQ 27 needs a unit axis, divide (1, 1, 1) by its length √3 "
        "first": np.r_[np.cos(theta / 2), np.sin(theta / 2) * axis],
        "that is cos θ, sin θ: EQ 27 uses the half angle, [cos(θ/2), sin(θ/2)·axis]":
            np.r_[np.cos(theta), np.sin(theta) * u],
        "looks like degrees passed as radians: convert with np.radians(90) first":
            np.r_[np.cos(np.degrees(theta) / 2), np.sin(np.degrees(theta) / 2) * u],
    }
    return check_quaternion(answer, _ex2_quaternion(), mistakes=mistakes)


def rotate_mistakes(q, v) -> dict:
    """Wrong rotations of ``v`` by ``q``, message -> the vector they give (EQ 24, EQ 26)."""
    q = _q.quat_normalize(q)
    vq = np.r_[0.0, np.asarray(v, dtype=float)]
    qi = _q.quat_inverse(q)
    return {
        "this is the book's EQ 24, q⁻¹·v·q: with EQ 27's q it turns by −θ (here −90°); the "
        "package's convention is q·v·q⁻¹, which turns by +θ":
            _q.quat_multiply(_q.quat_multiply(qi, vq), q)[1:],
        "the right-hand factor must be q⁻¹, not q (q·v·q is not a rotation of v; EQ 24, EQ 26)":
            _q.quat_multiply(_q.quat_multiply(q, vq), q)[1:],
        "this is v itself, not rotated": np.asarray(v, dtype=float),
    }


def check_rotated_vector(answer, q, v) -> Feedback:
    """``answer`` must be ``quat_rotate(q, v)`` = the vector part of ``q·[0, v]·q⁻¹`` (EQ 24, modern form).

    Names the book's ``q⁻¹·v·q`` (−θ), ``q·v·q``, ``v`` unrotated, the whole
    quaternion ``[0, v′]`` returned, a length scaled by ``|q|²`` (a non-unit ``q``
    with the conjugate for the inverse).
    """
    expected = _q.quat_rotate(q, v)
    if answer is None:
        return Feedback(False, "no v_rot yet: the cell left it None")
    a, what = real_array(answer)  # refuses complex, text, bools, huge ints (no exception)
    if a is None:
        return Feedback(False, f"expected a 3-vector, got {what}")
    if a.shape == (4,) and np.allclose(a[1:], expected, atol=1e-6) and abs(a[0]) < 1e-6:
        return Feedback(False, "you returned the whole quaternion [0, v′]: the rotated vector is "
                               "its vector part, v_rot = (q·[0, v]·q⁻¹)[1:]")
    if a.shape != (3,):
        return Feedback(False, f"expected a 3-vector (x, y, z), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        return Feedback(False, "your vector contains NaN or infinity: is q zero somewhere?")
    if np.allclose(a, expected, atol=1e-6):
        return Feedback(True, "Correct: q·v·q⁻¹ turns v by +θ about the axis (and −q gives the "
                              "same vector, EQ 28)")
    for message, wrong in rotate_mistakes(q, v).items():
        if not np.allclose(wrong, expected, atol=1e-6) and np.allclose(a, wrong, atol=1e-6):
            return Feedback(False, message)
    with np.errstate(over="ignore"):  # a huge answer: its norm is inf, and the test below fails
        n, ne = float(np.linalg.norm(a)), float(np.linalg.norm(expected))
    if n > 1e-9 and np.allclose(a / n, expected / ne, atol=1e-6):
        return Feedback(False, f"right direction, but |v_rot| = {n:.4g} instead of {ne:.4g}: with a "
                               "quaternion that is not unit, q·v·q̄ (conjugate) scales by |q|²; "
                               "normalise q (EQ 23) or use q⁻¹ (EQ 22)")
    err = float(np.abs(a - expected).max())
    return Feedback(False, f"not quite: v_rot differs from the expected vector by up to {err:.3g}")


def check_ex2b(answer) -> Feedback:
    """Exercise 2b: :data:`EX2`'s ``v`` rotated with ``q·v·q⁻¹`` (EQ 24's modern form)."""
    return check_rotated_vector(answer, _ex2_quaternion(), EX2["v"])


# --------------------------------------------------------------------------- exercise 3: slerp


def _unit_result(func, q1, q2, t, what):
    got = _call(func, q1.copy(), q2.copy(), float(t))
    if isinstance(got, Feedback):
        return got
    if got.shape != (4,):
        return Feedback(False, f"expected 4 numbers [s, x, y, z] from {what}, got shape {got.shape}")
    if not np.all(np.isfinite(got)):
        return Feedback(False, f"{what} gave NaN or infinity ({_fmt(got)})")
    return got


def _angle(p, q) -> float:
    return float(_q.quat_angle_between(p, q))


PARTS = ("endpoints", "speed", "shortest", "identical")


def check_slerp(func, q1, q2, part=None) -> Feedback:
    """``func(q1, q2, t)`` must be slerp from ``q1`` to ``q2`` (``q1•q2 > 0``), the short way.

    ``part`` is one of :data:`PARTS`, a tuple of them, or None (all, in order; the
    first failure is reported):

    - ``"endpoints"``: ``t = 0`` gives ``q1``, ``t = 1`` gives ``q2`` (or ``−q2``: the
      same rotation, EQ 28), and the result is unit length (EQ 23);
    - ``"speed"``: equal steps of ``t`` turn equal angles (names nlerp, and lerp);
    - ``"shortest"``: with ``−q2`` for a key (``q1•q2 < 0``) the path still goes the
      short way, and ``q2`` or ``−q2`` give the same rotations at every ``t``;
    - ``"identical"``: identical keys, keys ``1e-9`` apart and ``q2 = −q1`` give no
      NaN and stay at ``q1``.
    """
    parts = PARTS if part is None else ((part,) if isinstance(part, str) else tuple(part))
    bad = [p for p in parts if p not in PARTS]
    if bad:
        raise ValueError(f"expected parts among {PARTS}, got {bad}")
    q1 = _q.quat_normalize(q1)
    q2 = _q.quat_normalize(q2)
    if np.dot(q1, q2) < 0:
        q2 = -q2
    theta = _angle(q1, q2)
    done = []
    for p in parts:
        fb = _PART[p](func, q1, q2, theta)
        if not fb:
            return fb
        done.append(fb.message)
    return Feedback(True, "Correct: " + "; ".join(done))


def _part_endpoints(func, q1, q2, theta):
    for t, key, name in ((0.0, q1, "q1"), (1.0, q2, "q2")):
        got = _unit_result(func, q1, q2, t, f"t = {t:g}")
        if isinstance(got, Feedback):
            return got
        n = float(np.linalg.norm(got))
        if n < 1e-12 or _angle(got, key) > 1e-6:
            return Feedback(False, f"at t = {t:g} slerp must give {name} = {_fmt(key)} "
                                   f"(or −{name}), you returned {_fmt(got)}")
    mid = _unit_result(func, q1, q2, 0.5, "t = 0.5")
    if isinstance(mid, Feedback):
        return mid
    n = float(np.linalg.norm(mid))
    if abs(n - 1.0) > 1e-6:
        lerp_n = float(np.linalg.norm(_q.lerp(q1, q2, 0.5)))
        hint = (" That is plain lerp, (1 − t)·q1 + t·q2, whose norm dips below 1 in the middle."
                if abs(n - lerp_n) < 1e-6 else "")
        return Feedback(False, f"at t = 0.5 your quaternion has |q| = {n:.6g}: a rotation "
                               f"quaternion must be unit length (EQ 23).{hint}")
    return Feedback(True, "the endpoints are q1 and q2, unit length in between")


def _part_speed(func, q1, q2, theta):
    ts = np.linspace(0.0, 1.0, 11)
    qs = []
    for t in ts:
        got = _unit_result(func, q1, q2, t, f"t = {t:g}")
        if isinstance(got, Feedback):
            return got
        qs.append(got)
    qs = np.array(qs)
    steps = np.degrees(_q.quat_angle_between(qs[1:], qs[:-1]))
    want = np.degrees(theta) / 10
    if np.allclose(steps, want, atol=1e-5):
        total = _angle(qs[0], qs[-1])
        if abs(total - theta) < 1e-6:
            return Feedback(True, f"equal steps of t turn equal angles ({want:.3f}° each)")
    nl = _q.nlerp(q1, q2, ts)
    if np.all(_q.quat_angle_between(qs, nl) < 1e-6):
        return Feedback(False, "this is nlerp (normalised lerp): the right path, but not at constant "
                               f"speed: steps of 0.1 in t turn {steps.min():.3f}° to "
                               f"{steps.max():.3f}° (slow at the keys, fast in the middle); slerp "
                               f"turns {want:.3f}° every step")
    return Feedback(False, f"equal steps of t should turn equal angles, {want:.3f}° each; yours turn "
                           f"{steps.min():.3f}° to {steps.max():.3f}°")


def _part_shortest(func, q1, q2, theta):
    minus = -q2  # the same rotation, on the far side: q1•(−q2) < 0
    mid = _unit_result(func, q1, minus, 0.5, "keys q1 and −q2 at t = 0.5")
    if isinstance(mid, Feedback):
        return mid
    turned = _angle(q1, mid)
    if abs(turned - theta / 2) > 1e-6:
        if abs(turned - (np.pi - theta / 2)) < 1e-6:
            return Feedback(False, "with q1•q2 < 0 your slerp goes the long way round (at t = 0.5 it "
                                   f"has turned {np.degrees(turned):.2f}°, not "
                                   f"{np.degrees(theta / 2):.2f}°): when q1•q2 < 0 use −q2 instead "
                                   "(q and −q are the same rotation, EQ 28)")
        return Feedback(False, f"with the keys q1 and −q2 (q1•q2 < 0), at t = 0.5 the orientation "
                               f"should have turned {np.degrees(theta / 2):.2f}° from q1 (the short "
                               f"way), yours turned {np.degrees(turned):.2f}°")
    for t in np.linspace(0.0, 1.0, 6):
        a = _unit_result(func, q1, q2, t, f"t = {t:g}")
        b = _unit_result(func, q1, minus, t, f"keys q1 and −q2 at t = {t:g}")
        for r in (a, b):
            if isinstance(r, Feedback):
                return r
        if _angle(a, b) > 1e-6:
            return Feedback(False, f"q2 and −q2 are the same rotation (EQ 28), so slerp(q1, q2, t) and "
                                   f"slerp(q1, −q2, t) must be too; at t = {t:g} yours differ by "
                                   f"{np.degrees(_angle(a, b)):.2f}°")
    return Feedback(True, "the short way, whether the key is q2 or −q2")


def _part_identical(func, q1, q2, theta):
    rng = np.random.default_rng(5)
    near = _q.quat_normalize(q1 + 1e-9 * rng.normal(size=4))
    for key, what in ((q1.copy(), "identical keys"), (near, "keys 1e-9 apart"),
                      (-q1, "q2 = −q1 (the same rotation)")):
        for t in (0.0, 0.3, 0.5, 1.0):
            got = _unit_result(func, q1, key, t, f"{what} at t = {t:g}")
            if isinstance(got, Feedback):
                return Feedback(False, got.message + ": sin Ω = 0 there, so the formula divides 0 by "
                                "0; when Ω is tiny, fall back to nlerp (or return q1)"
                                if "NaN" in got.message else got.message)
            if abs(float(np.linalg.norm(got)) - 1.0) > 1e-6 or _angle(got, q1) > 1e-6:
                return Feedback(False, f"with {what}, slerp must stay at q1 = {_fmt(q1)} for every "
                                       f"t; at t = {t:g} you returned {_fmt(got)}")
    return Feedback(True, "no NaN for identical or nearly identical keys")


_PART = {"endpoints": _part_endpoints, "speed": _part_speed, "shortest": _part_shortest,
         "identical": _part_identical}


def check_ex3(func, part=None, hidden: bool = False) -> Feedback:
    """Exercise 3: ``my_slerp(q1, q2, t)`` on :data:`EX3_KEYS` (``hidden``: other keys); see :func:`check_slerp`.

    No EQ: slerp is not in the excerpt (Shoemake 1985); its keys are EQ 27 quaternions.
    """
    q1, q2 = _EX3_HIDDEN if hidden else EX3_KEYS
    return check_slerp(func, q1, q2, part)
