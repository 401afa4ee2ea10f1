"""Checkers of notebook 04 (fixed angles, Euler angles, gimbal lock; FIGURE 19–24, EQ 18–19).

Numpy and the core only (a grade cell imports nothing heavy). The ``check_ex*``
functions hold the notebook's own data (the target poses and angles), so the
student's copy never shows the expected values; each returns a
:class:`~graphics_transforms.exercises.Feedback` that names the mistake and
never raises or warns on a student's answer (nbgrader scores any stderr as 0).

========  ==========================================================  =================
exercise  task                                                        checker
========  ==========================================================  =================
1         two different fixed-angle triples, same orientation at lock :func:`check_ex1`
2a        EQ 18 numerically: x then the moved y′ = a fixed product    :func:`check_ex2a`
2b        EQ 19 numerically: x, y′, z″ = fixed z, y, x (reversed)     :func:`check_ex2b`
3a        a matrix near lock back to angles (any triple that works)   :func:`check_ex3a`
3b        the one combination of x and z that matrix still fixes      :func:`check_ex3b`
4         Euler angles z, y′, x″ of a fixed-angles pose               :func:`check_ex4`
========  ==========================================================  =================
"""

from __future__ import annotations

import warnings

import numpy as np

from .. import angles as _ang
from .. import axis_angle as _aa
from .. import transforms as _t
from .._validate import real_array
from .common import DEG_AS_RAD_MSG, TRANSPOSE_MSG, Feedback, check_array

__all__ = [
    "EX1_POSE_DEG", "EX2_ANGLES_DEG", "EX3_MATRIX", "EX4_FIXED_DEG",
    "check_ex1", "check_ex2a", "check_ex2b", "check_ex3a", "check_ex3b", "check_ex4",
    "ex3_matrix",
]

#: Exercise 1: the locked pose, fixed angles (x, y, z) in degrees.
EX1_POSE_DEG = (20.0, 90.0, 50.0)
#: Exercise 2: (α, β, γ) in degrees for EQ 18 (α, β) and EQ 19 (α, β, γ).
EX2_ANGLES_DEG = (30.0, 40.0, 50.0)
#: Exercise 4: a pose in fixed angles (x, y, z), degrees.
EX4_FIXED_DEG = (10.0, 20.0, 30.0)
# Exercise 3: the hidden angles of the near-lock matrix (y is 2e-5 degrees short of 90,
# so |cos y| = 3.5e-7, inside the package's lock tolerance of 1e-6).
_EX3_DEG = (25.0, 90.0 - 2e-5, 70.0)

_TOL = 1e-6


def _fixed(deg) -> np.ndarray:
    return _ang.fixed_angles_matrix(*np.radians(deg))


def ex3_matrix() -> np.ndarray:
    """Exercise 3's matrix: fixed angles just short of gimbal lock (FIGURE 21), 3×3.

    A copy each call, so a student cannot change the checker's data.
    """
    return _fixed(_EX3_DEG)


#: Exercise 3's matrix (a copy; :func:`ex3_matrix` makes a fresh one).
EX3_MATRIX = ex3_matrix()


def _deg(rad: float) -> str:
    v = float(rad) * (180.0 / np.pi) if abs(float(rad)) < 1e300 else float(rad)
    v = 0.0 if abs(v) < 5e-3 else v
    return f"{v:.2f}°" if abs(float(rad)) < 1e300 else f"{v:.3g} rad"


def _wrap(a):
    return np.angle(np.exp(1j * np.asarray(a, dtype=float)))


def _triple(answer, name: str):
    """Three finite floats, or a Feedback saying what arrived instead."""
    if answer is None:
        return Feedback(False, f"no {name} yet: the cell left it None")
    a, what = real_array(answer)  # refuses complex, text, bools, huge ints (no exception)
    if a is None:
        return Feedback(False, f"expected {name} as three numbers (x, y, z) in radians, got "
                               f"{what}")
    if a.shape != (3,):
        return Feedback(False, f"expected {name} as three numbers (x, y, z) in radians, got "
                               f"shape {a.shape}")
    if not np.all(np.isfinite(a)):
        return Feedback(False, f"{name} contains NaN or infinity")
    return a


def _same(A, B, atol=_TOL) -> bool:
    return bool(np.allclose(A, B, rtol=0, atol=atol))


def _quiet(fn, *args):
    """Run ``fn`` with every warning silenced (a grade cell must not write to stderr)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fn(*args)


def _matrix3(answer, name: str):
    """A 3×3 float array from a 3×3 or a rotation-only 4×4, or a Feedback."""
    if answer is None:
        return Feedback(False, f"no {name} yet: the cell left it None")
    a, what = real_array(answer)  # refuses complex, text, bools, huge ints (no exception)
    if a is None:
        return Feedback(False, f"expected {name} as a 3x3 matrix, got {what}")
    if a.shape == (4, 4):
        if _same(a[3], [0, 0, 0, 1]) and _same(a[:3, 3], [0, 0, 0]):
            a = a[:3, :3]
        else:
            return Feedback(False, f"{name} is a 4x4 with a translation or a non-affine bottom "
                                   "row: expected a rotation (3x3, or a 4x4 without translation)")
    if a.shape != (3, 3):
        return Feedback(False, f"expected {name} as a 3x3 matrix, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        return Feedback(False, f"{name} contains NaN or infinity: look for a division by zero")
    return a


# ----------------------------------------------------------------------------- exercise 1


def _diagnose_lock_triple(a, name: str, target_deg) -> str:
    """Why the fixed angles ``a`` (radians) do not give the locked target pose."""
    tx, ty, tz = np.radians(target_deg)
    x, y, z = a
    if abs(np.cos(y)) > 1e-6:
        return (f"{name} has the middle angle y = {_deg(y)}: that is not gimbal lock, where "
                "there is exactly one way (two, with x+180°, 180°−y, z+180°) to write an "
                "orientation; at lock y is ±90°")
    if np.sin(y) * np.sin(ty) < 0:
        return (f"{name} has y = {_deg(y)}: also a lock, but another orientation (the nose "
                f"points the other way); this pose has y = {_deg(ty)}")
    want, got = _wrap(tz - tx), _wrap(z - x)
    if abs(_wrap(z + x - want)) < 1e-6:
        return (f"{name} keeps z + x = {_deg(want)}; at y = +90° the matrix fixes z − x "
                "(x and z turn about the same axis in opposite senses); z + x is what y = −90° "
                "fixes")
    return (f"{name} has y at lock, but z − x = {_deg(got)}; at y = 90° only z − x matters, and "
            f"this orientation needs z − x = {_deg(want)}")


def check_ex1(triple_a, triple_b) -> Feedback:
    """Exercise 1: two different fixed-angle triples with the same orientation at lock (FIGURE 21–22).

    Both must reproduce the pose :data:`EX1_POSE_DEG` (y = 90°) and differ
    (not only by whole turns). Names: degrees passed as radians, a triple not
    at lock (y ≠ ±90°), the other lock (y = −90°), z + x kept instead of
    z − x, a wrong z − x, the same triple twice.
    """
    target = _fixed(EX1_POSE_DEG)
    got = []
    for answer, name in ((triple_a, "triple_a"), (triple_b, "triple_b")):
        a = _triple(answer, name)
        if isinstance(a, Feedback):
            return a
        if np.abs(a).max() > 2 * np.pi + 0.1 and _same(_fixed(a), target):
            return Feedback(False, f"{name}: {DEG_AS_RAD_MSG}")
        if not _same(_ang.fixed_angles_matrix(*a), target):
            return Feedback(False, _diagnose_lock_triple(a, name, EX1_POSE_DEG))
        got.append(a)
    a, b = got
    if np.all(np.abs(_wrap(a - b)) < 1e-6):
        same = "the same triple" if _same(a, b, 1e-9) else "the same triple up to whole turns (360°)"
        return Feedback(False, f"triple_a and triple_b are {same}: change x and z together, "
                               "keeping z − x, to get a genuinely different one")
    return Feedback(True, "Correct: both have y = 90° and the same z − x = "
                          f"{_deg(_wrap(a[2] - a[0]))}; x and z turn about the same axis, so "
                          "only their difference is fixed by the matrix")


# ----------------------------------------------------------------------------- exercise 2


def _ex2_angles():
    return np.radians(EX2_ANGLES_DEG)


def _rot3(axis: str, angle: float) -> np.ndarray:
    """3×3 rotation about a world axis (EQ 12–14)."""
    return {"x": _t.rotate_x, "y": _t.rotate_y, "z": _t.rotate_z}[axis](angle)[:3, :3]


def check_ex2a(R_moving, R_product) -> Feedback:
    """Exercise 2a: EQ 18 with the primes restored, ``R_y′(β) R_x(α) = Rx(α) Ry(β)``.

    ``R_moving``: x by α, then β about the *moved* axis ``y′ = Rx(α)·ŷ`` (built
    with an axis–angle rotation); ``R_product``: the same as a product of
    rotations about the fixed axes. Names: the world y used instead of y′,
    EQ 18 as printed (``Ry(β)Rx(α)`` on the right, the fixed-angle order),
    the transpose, degrees passed as radians.
    """
    al, be, _ = _ex2_angles()
    right = _rot3("x", al) @ _rot3("y", be)
    printed = _rot3("y", be) @ _rot3("x", al)
    a = _matrix3(R_moving, "R_moving")
    if isinstance(a, Feedback):
        return a
    if not _same(a, right):
        mistakes = {
            "R_moving turns about the world y axis, not the moved one: y′ = Rx(α)·(0, 1, 0), "
            "then R_y′(β) = matrix_from_axis_angle(y′, β), applied after Rx(α)": printed,
            "R_moving applies the turn about y′ first: the x rotation acts first, so it is the "
            "rightmost factor, R_moving = R_y′(β) · Rx(α)": _rot3("x", al)
                @ _aa.matrix_from_axis_angle(_rot3("x", al)[:, 1], be),
            DEG_AS_RAD_MSG: _rot3("x", np.degrees(al)) @ _rot3("y", np.degrees(be)),
        }
        fb = check_array(a, right, mistakes=mistakes, name="R_moving")
        return fb
    p = _matrix3(R_product, "R_product")
    if isinstance(p, Feedback):
        return p
    mistakes = {
        "R_product is Ry(β)·Rx(α): that is EQ 18 as printed, whose right-hand side lost its "
        "primes; that product turns about the world y after x, which is not R_moving. The "
        "product equal to it is Rx(α)·Ry(β), the fixed axes in the reverse order": printed,
        DEG_AS_RAD_MSG: _rot3("x", np.degrees(al)) @ _rot3("y", np.degrees(be)),
        TRANSPOSE_MSG: right.T,
    }
    fb = check_array(p, right, mistakes=mistakes, name="R_product")
    if fb:
        return Feedback(True, "Correct: rotating about the moved y′ after x equals Rx(α)·Ry(β), "
                              "the fixed axes in the reverse order (EQ 18, primes restored)")
    return fb


def check_ex2b(R_moving, R_product) -> Feedback:
    """Exercise 2b: EQ 19, Euler angles x, y′, z″ equal fixed angles z, y, x (reversed).

    ``R_moving``: x by α, then β about ``y′``, then γ about ``z″`` (the z axis
    after both rotations), each an axis–angle rotation about the moved axis;
    ``R_product``: the product of fixed-axis rotations equal to it,
    ``Rx(α)Ry(β)Rz(γ)``. Names: the fixed-angle order ``Rz(γ)Ry(β)Rx(α)`` (EQ
    19's left side as printed, primes lost), EQ 19's printed middle term
    (−α and −β swapped), z′ = Rx(α)ẑ used for z″, the transpose, degrees.
    """
    al, be, ga = _ex2_angles()
    Rx, Ry, Rz = _rot3("x", al), _rot3("y", be), _rot3("z", ga)
    right = Rx @ Ry @ Rz
    fixed_order = Rz @ Ry @ Rx
    printed_middle = Rx @ Ry @ Rz @ _rot3("y", -al) @ _rot3("x", -be) @ Ry @ Rx
    a = _matrix3(R_moving, "R_moving")
    if isinstance(a, Feedback):
        return a
    if not _same(a, right):
        R2 = _aa.matrix_from_axis_angle(Rx[:, 1], be) @ Rx
        mistakes = {
            "R_moving turns about the world axes (that is fixed angles x, y, z, Rz·Ry·Rx): "
            "Euler angles turn about the moved axes y′ = Rx(α)·ŷ and z″": fixed_order,
            "the last turn is about z′ = Rx(α)·ẑ, the z axis after the first rotation only; "
            "z″ is the z axis after both: z″ = (R_y′(β) Rx(α))·(0, 0, 1)":
                _aa.matrix_from_axis_angle(Rx[:, 2], ga) @ R2,
            DEG_AS_RAD_MSG: _rot3("x", np.degrees(al)) @ _rot3("y", np.degrees(be))
                            @ _rot3("z", np.degrees(ga)),
        }
        return check_array(a, right, mistakes=mistakes, name="R_moving")
    p = _matrix3(R_product, "R_product")
    if isinstance(p, Feedback):
        return p
    mistakes = {
        "R_product is Rz(γ)·Ry(β)·Rx(α), the fixed angles in the *same* order: EQ 19's left "
        "side as printed lost its primes; Euler x, y′, z″ equal fixed angles in the reverse "
        "order, Rx(α)·Ry(β)·Rz(γ)": fixed_order,
        "R_product is EQ 19's middle term as printed, Rx(α)Ry(β)Rz(γ)Ry(−α)Rx(−β)Ry(β)Rx(α): "
        "the excerpt swapped −α and −β there (it should read …Rz(γ)Ry(−β)Rx(−α)·Rx(α)Ry(β)); "
        "as printed it is not equal": printed_middle,
        DEG_AS_RAD_MSG: _rot3("x", np.degrees(al)) @ _rot3("y", np.degrees(be))
                        @ _rot3("z", np.degrees(ga)),
        TRANSPOSE_MSG: right.T,
    }
    fb = check_array(p, right, mistakes=mistakes, name="R_product")
    if fb:
        return Feedback(True, "Correct: Euler x, y′, z″ = Rx(α)·Ry(β)·Rz(γ), fixed angles in the "
                              "reverse order (EQ 19)")
    return fb


# ----------------------------------------------------------------------------- exercise 3


def check_ex3a(angles3) -> Feedback:
    """Exercise 3a: fixed angles (x, y, z) that reproduce :data:`EX3_MATRIX` (near lock, FIGURE 22).

    Any triple whose ``fixed_angles_matrix`` matches the matrix to 1e-6 per
    entry is right: near lock many do. For one that does not it says why:
    degrees, the Euler order (Rx·Ry·Rz), x and z swapped, the middle angle's
    sign, z + x kept instead of z − x, or which of y and z − x is off.
    """
    M = ex3_matrix()
    a = _triple(angles3, "angles3")
    if isinstance(a, Feedback):
        return a
    if _same(_ang.fixed_angles_matrix(*a), M):
        x, y, z = a
        return Feedback(True, f"Correct: y = {_deg(y)}, z − x = {_deg(_wrap(z - x))} reproduce "
                              f"the matrix (your x = {_deg(x)}, z = {_deg(z)}; near lock other "
                              "x and z with the same difference do too)")
    if np.abs(a).max() > 2 * np.pi + 0.1 and _same(_fixed(a), M):
        return Feedback(False, DEG_AS_RAD_MSG)
    if _same(_ang.euler_angles_matrix(*a), M):
        return Feedback(False, "your angles reproduce the matrix as Rx(x)·Ry(y)·Rz(z) (Euler "
                               "angles x, y′, z″), not as fixed angles Rz(z)·Ry(y)·Rx(x): read "
                               "them off the fixed-angle matrix of FIGURE 20")
    if _same(_ang.fixed_angles_matrix(a[2], a[1], a[0]), M):
        return Feedback(False, "x and z are swapped: x is the first rotation (rightmost in "
                               "Rz·Ry·Rx), z the last")
    if _same(_ang.fixed_angles_matrix(a[0], -a[1], a[2]), M):
        return Feedback(False, "the middle angle has the wrong sign: M[2, 0] = −sin y")
    x, y, z = a
    want = _wrap(np.radians(_EX3_DEG[2] - _EX3_DEG[0]))
    if abs(np.sin(y) - np.sin(np.radians(_EX3_DEG[1]))) > 1e-5 or np.cos(y) < -1e-6:
        return Feedback(False, f"your y = {_deg(y)}, but this matrix has y just short of 90° "
                               "(M[2, 0] = −sin y ≈ −1)")
    if abs(_wrap(z + x - want)) < 1e-4:
        return Feedback(False, "you kept z + x; at y ≈ +90° the matrix fixes z − x (x and z turn "
                               "about the same axis in opposite senses)")
    return Feedback(False, f"y is right, but your z − x = {_deg(_wrap(z - x))} does not match "
                           "the matrix: at y ≈ 90°, M[1, 1] = cos(z − x) and M[1, 2] = sin(z − x)")


def check_ex3b(phi) -> Feedback:
    """Exercise 3b: the combination of x and z that :data:`EX3_MATRIX` still fixes: ``z − x`` (FIGURE 22).

    In radians, any whole number of turns accepted. Names: ``z + x``,
    ``x − z`` (the sign), degrees, a single angle (x or z alone).
    """
    if phi is None:
        return Feedback(False, "no phi yet: the cell left it None")
    a, what = real_array(phi)  # refuses complex, text, bools, huge ints (no exception)
    if a is None or a.size != 1:
        got = what if a is None else f"shape {a.shape}"
        return Feedback(False, f"expected phi as one number in radians, got {got}")
    v = float(a.reshape(()))
    if not np.isfinite(v):
        return Feedback(False, "phi is NaN or infinity")
    x, _, z = np.radians(_EX3_DEG)
    want = _wrap(z - x)

    def close(u, w):
        return abs(_wrap(u - w)) < 1e-4

    if close(v, want):
        return Feedback(True, f"Correct: z − x = {_deg(want)}; x and z by themselves are lost "
                              "(any pair with this difference gives the same matrix, to 1e-6)")
    if abs(v) > 2 * np.pi + 0.1 and close(np.radians(v), want):
        return Feedback(False, DEG_AS_RAD_MSG)
    if close(v, -want):
        return Feedback(False, "the sign is flipped: that is x − z; the matrix fixes z − x")
    if close(v, z + x):
        return Feedback(False, "that is z + x; at y ≈ +90° x and z turn about the same axis in "
                               "opposite senses, so the matrix fixes z − x")
    if close(v, x) or close(v, z):
        return Feedback(False, "that is a single angle; near lock x and z alone are not "
                               "determined, only one combination of the two is")
    return Feedback(False, f"phi = {_deg(v)} is not the combination this matrix fixes; at "
                           "y ≈ 90°, M[1, 1] and M[1, 2] depend on one combination of x and z only")


# ----------------------------------------------------------------------------- exercise 4


def check_ex4(euler_zyx) -> Feedback:
    """Exercise 4: Euler angles (z, y′, x″), order ``'ZYX'``, of the fixed angles :data:`EX4_FIXED_DEG`.

    EQ 19: Euler angles in one order equal fixed angles in the reverse order,
    so ``(z, y, x)`` of the fixed triple. Any triple giving the same matrix is
    accepted. Names: the fixed angles kept in their own order, degrees.
    """
    target = _fixed(EX4_FIXED_DEG)
    a = _triple(euler_zyx, "euler_zyx")
    if isinstance(a, Feedback):
        return a
    if _same(_ang.matrix_from_angles(a, "ZYX"), target):
        return Feedback(True, "Correct: Euler z, y′, x″ are the fixed x, y, z angles read in the "
                              "reverse order (EQ 19)")
    if np.abs(a).max() > 2 * np.pi + 0.1 and _same(_ang.matrix_from_angles(np.radians(a), "ZYX"),
                                                    target):
        return Feedback(False, DEG_AS_RAD_MSG)
    if _same(_ang.matrix_from_angles(a[::-1], "ZYX"), target):
        return Feedback(False, "these are the fixed angles in their own order (x, y, z); Euler "
                               "angles about z, y′, x″ take them in the reverse order (EQ 19)")
    err = float(np.abs(_ang.matrix_from_angles(a, "ZYX") - target).max())
    return Feedback(False, f"not quite: Euler 'ZYX' with your angles differs from the pose by up "
                           f"to {err:.3g} per matrix entry")
