"""Fixed angles and Euler angles (FIGURE 20-24, EQ 18-19), gimbal lock.

Two ways of describing an orientation by three angles about ``x``, ``y``, ``z``:

- **Fixed angles** ``(x, y, z)``: rotate about the *fixed global* x axis by
  ``x`` first, then about global y by ``y``, then about global z by ``z``
  (FIGURE 20-22)::

      R = Rz(z) · Ry(y) · Rx(x)        # column vectors: the first rotation is rightmost

  This is scipy's *extrinsic* sequence ``Rotation.from_euler('xyz', [x, y, z])``.

- **Euler angles** ``(a, b, c)``: rotate about the *object's own, moving* axes:
  x by ``a``, then the once-rotated y′ by ``b``, then the twice-rotated z″ by
  ``c`` (FIGURE 24, EQ 18-19)::

      R = R_z″(c) · R_y′(b) · R_x(a) = Rx(a) · Ry(b) · Rz(c)

  This is scipy's *intrinsic* sequence ``Rotation.from_euler('XYZ', [a, b, c])``.
  The identity is EQ 19: Euler angles in one order equal fixed angles in the
  reverse order (``Rx(a)·Ry(b)·Rz(c)`` read right to left is "global z by c,
  then global y by b, then global x by a"). :func:`eq19_check` returns every
  side of it numerically.

.. note:: **The excerpt needs care here (GUIDE §2).** EQ 18 and EQ 19 lost their
   primes (the rotated axes y′, z″), and EQ 19's middle term has −α and −β
   swapped: it should read ``Rx(α)Ry(β)Rz(γ)Ry(−β)Rx(−α)·Rx(α)Ry(β)``.
   The identity it proves is true; :func:`eq19_check` shows the printed middle
   term differs while the corrected one agrees.

**Gimbal lock.** When the middle angle is ±90° the first and last rotations
turn about the same world axis, one degree of freedom is lost, and only their
sum (or difference) is determined by the matrix. :func:`fixed_angles_from_matrix`
and :func:`euler_angles_from_matrix` then set the *first* angle to 0 by
convention, put the whole remaining twist in the *last* one, and flag it with a
:class:`GimbalLockWarning` (or a boolean array with ``return_lock=True``).

All matrices here are 3×3 (the rotation block of a 4×4, EQ 12-14), all angles
radians, and every function takes one item or a stack (leading dimensions
broadcast).
"""

from __future__ import annotations

import warnings

import numpy as np

from ._validate import (
    as_angles,
    as_flag,
    as_rotation_matrices,
    as_tolerance,
    as_vectors,
    broadcast_shapes,
    finite_result,
)
from .axis_angle import matrix_from_axis_angle
from .transforms import rotate_x, rotate_y, rotate_z

__all__ = [
    "GimbalLockWarning",
    "GIMBAL_LOCK_ATOL",
    "fixed_angles_matrix",
    "euler_angles_matrix",
    "fixed_angles_from_matrix",
    "euler_angles_from_matrix",
    "eq18_check",
    "eq19_check",
    "interpolate_fixed_angles",
    "nose_direction",
    "gimbal_lock_distance",
]

#: Gimbal lock is declared when ``|cos(middle angle)|`` is below this.
GIMBAL_LOCK_ATOL = 1e-6


class GimbalLockWarning(UserWarning):
    """The middle angle is ±90°: first angle set to 0, the twist put in the last.

    Raised by :func:`fixed_angles_from_matrix` and
    :func:`euler_angles_from_matrix` unless ``return_lock=True``.
    """


# --------------------------------------------------------------------------
# Elementary 3×3 rotations (upper-left blocks of EQ 12-14). Private on purpose:
# the public 4×4 versions are rotate_x/rotate_y/rotate_z in transforms.py.
# --------------------------------------------------------------------------

def _rx(angle) -> np.ndarray:
    """3×3 rotation about x (EQ 12, upper-left block of ``rotate_x``)."""
    return rotate_x(angle)[..., :3, :3]  # EQ 12


def _ry(angle) -> np.ndarray:
    """3×3 rotation about y (EQ 13, upper-left block): ``R[0,2] = +sin``."""
    return rotate_y(angle)[..., :3, :3]  # EQ 13


def _rz(angle) -> np.ndarray:
    """3×3 rotation about z (EQ 14, upper-left block)."""
    return rotate_z(angle)[..., :3, :3]  # EQ 14


#: 3×3 rotation about an axis (Rodrigues); the package has one implementation.
_rodrigues = matrix_from_axis_angle


# --------------------------------------------------------------------------
# Angles -> matrix
# --------------------------------------------------------------------------

def _angle_triple(x, y, z, names):
    x = as_angles(x, names[0])
    y = as_angles(y, names[1])
    z = as_angles(z, names[2])
    try:
        shape = np.broadcast_shapes(x.shape, y.shape, z.shape)
    except ValueError:
        raise ValueError(
            f"expected {', '.join(names)} with broadcastable shapes, got "
            f"{x.shape}, {y.shape}, {z.shape}"
        ) from None
    return x, y, z, shape


def fixed_angles_matrix(x, y, z) -> np.ndarray:
    """Rotation matrix of the fixed angles ``(x, y, z)`` (FIGURE 20).

    Rotate about the fixed global x axis by ``x``, then global y by ``y``, then
    global z by ``z``::

        R = Rz(z) · Ry(y) · Rx(x)          (EQ 12-14, FIGURE 20)

    Equal to scipy's ``Rotation.from_euler('xyz', [x, y, z]).as_matrix()``
    (lowercase = extrinsic). The entries are written in closed form from the
    six cosines and sines, so 10⁶ triples cost one pass.

    Parameters
    ----------
    x, y, z : array_like, shape (...)
        Angles in radians; any broadcastable shapes.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        ``...`` is the broadcast shape of ``x, y, z``.

    Examples
    --------
    FIGURE 21, ``(0, 90°, 0)``: the object's z axis (its "nose") points along +x.

    >>> import numpy as np
    >>> fixed_angles_matrix(0, np.pi / 2, 0).round(6)[:, 2]
    array([1., 0., 0.])
    """
    x, y, z, shape = _angle_triple(x, y, z, ("x", "y", "z"))
    cx, sx = np.cos(x), np.sin(x)
    cy, sy = np.cos(y), np.sin(y)
    cz, sz = np.cos(z), np.sin(z)
    R = np.empty(shape + (3, 3))
    sxsy = sx * sy
    cxsy = cx * sy
    # Rz(z) Ry(y) Rx(x), multiplied out (EQ 14 · EQ 13 · EQ 12)
    np.multiply(cy, cz, out=R[..., 0, 0])
    np.subtract(sxsy * cz, cx * sz, out=R[..., 0, 1])
    np.add(cxsy * cz, sx * sz, out=R[..., 0, 2])
    np.multiply(cy, sz, out=R[..., 1, 0])
    np.add(sxsy * sz, cx * cz, out=R[..., 1, 1])
    np.subtract(cxsy * sz, sx * cz, out=R[..., 1, 2])
    np.negative(sy, out=R[..., 2, 0])
    np.multiply(sx, cy, out=R[..., 2, 1])
    np.multiply(cx, cy, out=R[..., 2, 2])
    return R


def euler_angles_matrix(a, b, c) -> np.ndarray:
    """Rotation matrix of the Euler angles ``(a, b, c)`` about x, y′, z″ (FIGURE 24).

    Rotate about the object's x axis by ``a``, then about its (moved) y′ axis by
    ``b``, then about its (twice moved) z″ axis by ``c``. By EQ 18-19 this is::

        R = R_z″(c) · R_y′(b) · R_x(a) = Rx(a) · Ry(b) · Rz(c)      (EQ 19)

    i.e. **Euler angles in one order equal fixed angles in the reverse order**:
    the same matrix is "global z by ``c``, then global y by ``b``, then global
    x by ``a``". Equal to scipy's ``Rotation.from_euler('XYZ', [a, b, c])``
    (uppercase = intrinsic). The excerpt's printed EQ 19 has a typo in its
    middle term (−α and −β swapped, primes lost); see :func:`eq19_check`.

    Parameters
    ----------
    a, b, c : array_like, shape (...)
        Angles in radians about x, y′, z″; any broadcastable shapes.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
    """
    a, b, c, shape = _angle_triple(a, b, c, ("a", "b", "c"))
    ca, sa = np.cos(a), np.sin(a)
    cb, sb = np.cos(b), np.sin(b)
    cc, sc = np.cos(c), np.sin(c)
    R = np.empty(shape + (3, 3))
    sasb = sa * sb
    casb = ca * sb
    # Rx(a) Ry(b) Rz(c), multiplied out (EQ 12 · EQ 13 · EQ 14; EQ 19)
    np.multiply(cb, cc, out=R[..., 0, 0])
    np.multiply(-cb, sc, out=R[..., 0, 1])
    R[..., 0, 2] = sb
    np.add(sasb * cc, ca * sc, out=R[..., 1, 0])
    np.subtract(ca * cc, sasb * sc, out=R[..., 1, 1])
    np.multiply(-sa, cb, out=R[..., 1, 2])
    np.subtract(sa * sc, casb * cc, out=R[..., 2, 0])
    np.add(casb * sc, sa * cc, out=R[..., 2, 1])
    np.multiply(ca, cb, out=R[..., 2, 2])
    return R


# --------------------------------------------------------------------------
# Matrix -> angles
# --------------------------------------------------------------------------

def _fixed_from_matrix(R: np.ndarray, atol: float):
    """(angles, locked) for R = Rz(z) Ry(y) Rx(x); R already validated."""
    R00, R01, R02 = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    R10, R11, R12 = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    R20, R21, R22 = R[..., 2, 0], R[..., 2, 1], R[..., 2, 2]
    # |cos y| two ways (column 0 and row 2); the larger is the safer estimate
    cy = np.maximum(np.hypot(R00, R10), np.hypot(R21, R22))
    locked = cy < atol
    # Row 2 = (-sin y, sin x cos y, cos x cos y): x from its last two entries;
    # at lock they vanish and x is set to 0 by convention.
    x = np.where(locked, 0.0, np.arctan2(R21, R22))
    # Middle angle in [-pi/2, pi/2] (cos y >= 0).
    y = np.arctan2(-R20, cy)
    # Undo Rx(x): M = R Rx(-x) = Rz(z) Ry(y), whose (0,1), (1,1) entries are
    # (-sin z, cos z). This puts all of the remaining twist in z, so the angles
    # reproduce R even when x is poorly determined (near lock) or forced to 0.
    c, s = np.cos(x), np.sin(x)
    z = np.arctan2(R02 * s - R01 * c, R11 * c - R12 * s)
    return np.stack([x, y, z], axis=-1), locked


def _finish(angles, locked, return_lock: bool, what: str):
    if as_flag(return_lock, "return_lock"):
        return angles, locked
    n = int(np.count_nonzero(locked))
    if n:
        total = locked.size
        warnings.warn(
            f"gimbal lock in {n} of {total} matri{'x' if total == 1 else 'ces'}: "
            f"the middle {what} angle is ±90° (|cos| < {GIMBAL_LOCK_ATOL:g}), so only "
            f"the sum/difference of the first and last angles is defined; the first "
            f"angle was set to 0 and the whole twist put in the last. "
            f"Pass return_lock=True to get a boolean mask instead of this warning.",
            GimbalLockWarning,
            stacklevel=3,
        )
    return angles


def fixed_angles_from_matrix(R, *, return_lock: bool = False, atol: float = GIMBAL_LOCK_ATOL):
    """Fixed angles ``(x, y, z)`` with ``R = Rz(z)·Ry(y)·Rx(x)`` (FIGURE 20-22).

    The way back from a rotation matrix, the inverse of
    :func:`fixed_angles_matrix`. The middle angle ``y`` is in [−π/2, π/2],
    ``x`` and ``z`` in [−π, π].

    **Gimbal lock** (FIGURE 22): when ``|cos y| < atol`` (``y = ±90°``), x and z
    turn about the same world axis and only ``z − x`` (``y = +90°``) or
    ``z + x`` (``y = −90°``) is fixed by ``R``. Then ``x`` is set to 0 by
    convention and the whole twist is put in ``z``, so the returned angles
    still reproduce ``R`` (to rounding when ``y`` is exactly ±90°; to about
    ``atol`` just inside the tolerance band), and the lock is flagged.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (orthonormal, det +1). Pass ``M[..., :3, :3]`` for a
        4×4.
    return_lock : bool, optional
        If True, return ``(angles, locked)`` and do not warn.
    atol : float, optional
        Gimbal lock is declared when ``|cos y| < atol`` (default
        ``GIMBAL_LOCK_ATOL = 1e-6``).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        ``[x, y, z]`` in radians.
    locked : ndarray of bool, shape (...)
        Only with ``return_lock=True``: True where the matrix is in gimbal lock.

    Warns
    -----
    GimbalLockWarning
        If any matrix is in gimbal lock and ``return_lock`` is False.

    Raises
    ------
    ValueError
        If ``R`` is not a stack of 3×3 rotation matrices.
    """
    R = as_rotation_matrices(R, "R")
    angles, locked = _fixed_from_matrix(R, as_tolerance(atol, "atol"))
    return _finish(angles, locked, return_lock, "fixed")


def euler_angles_from_matrix(R, *, return_lock: bool = False, atol: float = GIMBAL_LOCK_ATOL):
    """Euler angles ``(a, b, c)`` with ``R = Rx(a)·Ry(b)·Rz(c)`` (FIGURE 24, EQ 19).

    The inverse of :func:`euler_angles_matrix`. Since
    ``Rx(a)Ry(b)Rz(c) = (Rz(−c)Ry(−b)Rx(−a))ᵀ``, these are minus the fixed
    angles of ``Rᵀ``. The middle angle ``b`` is in [−π/2, π/2], ``a`` and ``c``
    in [−π, π].

    **Gimbal lock**: when ``|cos b| < atol`` (``b = ±90°``) the first rotation
    (about x) and the last (about z″) turn about the same axis. Then ``a`` is
    set to 0 by convention and the whole twist is put in ``c``, so the angles
    still reproduce ``R``, and the lock is flagged.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    return_lock : bool, optional
        If True, return ``(angles, locked)`` and do not warn.
    atol : float, optional
        Gimbal-lock tolerance on ``|cos b|`` (default 1e-6).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        ``[a, b, c]`` in radians.
    locked : ndarray of bool, shape (...)
        Only with ``return_lock=True``.

    Warns
    -----
    GimbalLockWarning
        If any matrix is in gimbal lock and ``return_lock`` is False.

    Raises
    ------
    ValueError
        If ``R`` is not a stack of 3×3 rotation matrices.
    """
    R = as_rotation_matrices(R, "R")
    angles, locked = _fixed_from_matrix(np.swapaxes(R, -1, -2), as_tolerance(atol, "atol"))
    angles = -angles
    angles[..., 0] += 0.0  # turn -0.0 (the lock convention) into 0.0
    return _finish(angles, locked, return_lock, "Euler")


# --------------------------------------------------------------------------
# EQ 18 / EQ 19, numerically
# --------------------------------------------------------------------------

def eq18_check(alpha, beta) -> dict:
    """Both sides of EQ 18 with the primes restored.

    ``R_y′(β) · R_x(α) = Rx(α) · Ry(β)``: rotating about the object's moved y′
    axis after the x rotation equals the fixed-axis product in the opposite
    order. ``R_y′(β)`` is built as a genuine rotation about the moved axis
    ``y′ = Rx(α) ŷ`` (Rodrigues), and also by conjugation
    ``Rx(α) Ry(β) Rx(−α)``.

    Parameters
    ----------
    alpha, beta : array_like, shape (...)
        Radians.

    Returns
    -------
    dict of ndarray, each shape (..., 3, 3)
        ``"lhs"``: ``R_y′(β) R_x(α)`` about the moved axis;
        ``"middle"``: ``Rx(α) Ry(β) Rx(−α) · Rx(α)``;
        ``"rhs"``: ``Rx(α) Ry(β)``.
    """
    alpha = as_angles(alpha, "alpha")
    beta = as_angles(beta, "beta")
    broadcast_shapes(("alpha", alpha.shape), ("beta", beta.shape))
    Rx = _rx(alpha)
    y1 = Rx[..., :, 1]  # y' = Rx(alpha) y
    lhs = _rodrigues(y1, beta) @ Rx
    middle = Rx @ _ry(beta) @ _rx(-alpha) @ Rx
    rhs = Rx @ _ry(beta)
    return {"lhs": lhs, "middle": middle, "rhs": rhs}


def eq19_check(alpha, beta, gamma) -> dict:
    """Every side of EQ 19 (Euler x, y′, z″ = fixed z, y, x), numerically.

    EQ 19 with the primes restored reads::

        R_z″(γ) R_y′(β) R_x(α)
          = Rx(α)Ry(β)Rz(γ)Ry(−β)Rx(−α) · Rx(α)Ry(β)      (corrected middle)
          = Rx(α) Ry(β) Rz(γ)

    The excerpt prints the middle term as ``Rx(α)Ry(β)Rz(γ)Ry(−α)Rx(−β)Ry(β)Rx(α)``
    (−α and −β swapped): that product is *not* equal to the others in
    general; it is returned too so a notebook can show the difference.

    Parameters
    ----------
    alpha, beta, gamma : array_like, shape (...)
        Radians.

    Returns
    -------
    dict of ndarray, each shape (..., 3, 3)
        ``"lhs"``: rotations about the object's moving axes, each a genuine
        rotation about the moved axis (``y′ = Rx(α)ŷ``, ``z″ = R_y′(β)R_x(α)ẑ``),
        composed ``R_z″(γ) R_y′(β) R_x(α)``;
        ``"middle"``: the corrected middle term;
        ``"middle_as_printed"``: the excerpt's middle term, typo included;
        ``"rhs"``: ``Rx(α) Ry(β) Rz(γ)``, i.e. fixed angles in the reverse
        order: global z by γ first, then global y by β, then global x by α;
        ``"euler"``: :func:`euler_angles_matrix` ``(α, β, γ)`` (closed form).
    """
    alpha = as_angles(alpha, "alpha")
    beta = as_angles(beta, "beta")
    gamma = as_angles(gamma, "gamma")
    broadcast_shapes(("alpha", alpha.shape), ("beta", beta.shape), ("gamma", gamma.shape))
    Rx, Ry, Rz = _rx(alpha), _ry(beta), _rz(gamma)
    Rxm, Rym = _rx(-alpha), _ry(-beta)
    # Moving axes: x, then y' = Rx y, then z'' = (R_y' Rx) z
    R1 = Rx
    R2 = _rodrigues(R1[..., :, 1], beta) @ R1
    lhs = _rodrigues(R2[..., :, 2], gamma) @ R2
    middle = Rx @ Ry @ Rz @ Rym @ Rxm @ Rx @ Ry
    printed = Rx @ Ry @ Rz @ _ry(-alpha) @ _rx(-beta) @ Ry @ Rx
    # Fixed angles in the reverse order: apply Rz, then Ry, then Rx (all global)
    rhs = Rx @ (Ry @ Rz)
    return {
        "lhs": lhs,
        "middle": middle,
        "middle_as_printed": printed,
        "rhs": rhs,
        "euler": euler_angles_matrix(alpha, beta, gamma),
    }


# --------------------------------------------------------------------------
# FIGURE 23: interpolating fixed angles, and where the nose points
# --------------------------------------------------------------------------

def interpolate_fixed_angles(angles1, angles2, t) -> np.ndarray:
    """Linear interpolation of fixed angles, component by component (FIGURE 23).

    ``angles(t) = (1 − t)·angles1 + t·angles2``. This is what FIGURE 23 warns
    about: fixed angles ``(0, 90°, 0)`` and ``(90°, 45°, 90°)`` both point the
    nose (object +z) along world +x, yet the interpolated orientations swing
    the nose away from +x (about 16° at ``t = 0.5``); a single rotation about
    one axis (axis-angle, slerp) keeps it fixed. Convert with
    :func:`fixed_angles_matrix` and look with :func:`nose_direction`.

    Parameters
    ----------
    angles1, angles2 : array_like, shape (..., 3)
        Fixed angles ``[x, y, z]`` in radians (broadcast together).
    t : array_like, shape (T...)
        Interpolation parameters (0 gives ``angles1``, 1 gives ``angles2``);
        values outside [0, 1] extrapolate along the same path (no clamping); a
        value so large that the result overflows is refused.

    Returns
    -------
    angles : ndarray, shape (T..., ..., 3)
        ``t``'s shape leading, then the broadcast shape of the angles.
    """
    a1 = as_vectors(angles1, "angles1")
    a2 = as_vectors(angles2, "angles2")
    t = as_angles(t, "t")
    try:
        shape = np.broadcast_shapes(a1.shape, a2.shape)
    except ValueError:
        raise ValueError(
            f"expected angles1 and angles2 with broadcastable shapes (..., 3), got "
            f"{a1.shape} and {a2.shape}"
        ) from None
    tt = t.reshape(t.shape + (1,) * len(shape))
    with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused just below
        out = (1.0 - tt) * a1 + tt * a2  # FIGURE 23: linear in each angle
    return finite_result(out, "interpolate_fixed_angles", a1, a2, t)


def nose_direction(R) -> np.ndarray:
    """Where the object's nose (its local +z axis) points: ``R @ (0, 0, 1)``.

    That is the third column of ``R`` (FIGURE 21-23 draw the object with its
    nose along +z).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.

    Returns
    -------
    nose : ndarray, shape (..., 3)
        Unit vectors in world coordinates.
    """
    R = as_rotation_matrices(R, "R")
    return R[..., :, 2].copy()


def gimbal_lock_distance(angles) -> np.ndarray:
    """How far the middle angle is from gimbal lock (±90°), in radians.

    For fixed angles ``[x, y, z]`` or Euler angles ``[a, b, c]`` alike, gimbal
    lock happens when the middle angle is ±90° (modulo 180°). Returns the
    distance from the middle angle to the nearest of those, in [0, π/2]:
    0 means locked, π/2 means as far from lock as possible.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Radians.

    Returns
    -------
    distance : ndarray, shape (...)
        Radians (``np.degrees`` for a widget label).
    """
    a = as_vectors(angles, "angles")
    u = np.mod(a[..., 1] - np.pi / 2, np.pi)
    return np.minimum(u, np.pi - u)


# --------------------------------------------------------------------------
# All 12 axis orders, fixed (extrinsic) and Euler (intrinsic); angle rates
# (notebook 04: FIGURE 20-24, EQ 18-19 generalised)
# --------------------------------------------------------------------------

#: The 12 axis orders: six Tait–Bryan (three different axes; lock at middle ±90°)
#: and six proper Euler (first axis = last; lock at middle 0° and 180°).
#: Lowercase = fixed angles (extrinsic), uppercase = Euler angles (intrinsic),
#: as in scipy's ``Rotation.from_euler``.
AXIS_SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                  "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")

_AXIS_INDEX = {"x": 0, "y": 1, "z": 2}
_ELEMENTARY = (_rx, _ry, _rz)


def _parse_sequence(seq):
    """``(axes, intrinsic)`` of an axis order such as ``'xyz'`` or ``'ZXZ'``."""
    if not isinstance(seq, str) or len(seq) != 3 or not (seq.islower() or seq.isupper()) \
            or any(ch not in "xyz" for ch in seq.lower()) \
            or seq[0].lower() == seq[1].lower() or seq[1].lower() == seq[2].lower():
        raise ValueError(
            "expected an axis order of three letters from x, y, z with no two neighbours "
            "equal, all lowercase (fixed angles, extrinsic) or all uppercase (Euler angles, "
            f"intrinsic), e.g. 'xyz', 'ZYX' or 'zxz'; got {seq!r}"
        )
    return tuple(_AXIS_INDEX[ch] for ch in seq.lower()), seq.isupper()


def is_proper_euler(seq) -> bool:
    """True for the six orders whose first and last axes agree (``'zxz'``, ``'XYX'``, ...).

    Those lock when the middle angle is 0° or 180°; the six Tait–Bryan orders
    (three different axes, like the book's fixed x, y, z of FIGURE 20) lock at
    a middle angle of ±90° (FIGURE 21).
    """
    axes, _ = _parse_sequence(seq)
    return axes[0] == axes[2]


def lock_middle_angles(seq) -> tuple:
    """The middle angles (radians) at which the order ``seq`` is in gimbal lock (FIGURE 21-22).

    ``(-π/2, π/2)`` for the Tait–Bryan orders (three different axes, e.g. the
    book's fixed angles x, y, z: FIGURE 21's ``(0, 90°, 0)``), ``(0, π)`` for
    the proper Euler orders (first axis = last, e.g. ``'zxz'``): there the
    first and last rotations turn about the same axis.
    """
    return (0.0, np.pi) if is_proper_euler(seq) else (-np.pi / 2, np.pi / 2)


def reversed_sequence(seq) -> str:
    """The order that gives the same matrix with the angles reversed (EQ 19, generalised).

    Euler angles in one order equal fixed angles in the reverse order:
    ``'XYZ'`` (Euler x, y′, z″) ↔ ``'zyx'`` (fixed z, then y, then x), so
    ``matrix_from_angles(a, seq) == matrix_from_angles(a[..., ::-1],
    reversed_sequence(seq))``.
    """
    _parse_sequence(seq)
    flipped = seq[::-1]
    return flipped.lower() if seq.isupper() else flipped.upper()


def matrix_from_angles(angles, seq="xyz") -> np.ndarray:
    """Rotation matrix of three angles about the axes of ``seq`` (FIGURE 20, FIGURE 24).

    ``seq`` lowercase, e.g. ``'xyz'``: **fixed angles** (extrinsic), rotate
    about the fixed world axes in that order, so the first rotation is the
    rightmost factor (column vectors, EQ 6)::

        'ijk', (a, b, c):   R = R_k(c) · R_j(b) · R_i(a)        'xyz': FIGURE 20

    ``seq`` uppercase, e.g. ``'XYZ'``: **Euler angles** (intrinsic), rotate
    about the object's own, moving axes i, then j′, then k″; by EQ 18-19 this
    is the product in the written order::

        'IJK', (a, b, c):   R = R_i(a) · R_j(b) · R_k(c)        'XYZ': FIGURE 24

    Equal to scipy's ``Rotation.from_euler(seq, angles).as_matrix()`` for all
    24 conventions; ``'xyz'`` is :func:`fixed_angles_matrix`, ``'XYZ'``
    :func:`euler_angles_matrix`.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        ``[a, b, c]`` in radians, in the order of ``seq``.
    seq : str
        One of :data:`AXIS_SEQUENCES`, lowercase or uppercase.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        For an unknown order or angles not of shape (..., 3).
    """
    axes, intrinsic = _parse_sequence(seq)
    a = as_vectors(angles, "angles")
    Ra, Rb, Rc = (_ELEMENTARY[ax](a[..., n]) for n, ax in enumerate(axes))
    if intrinsic:
        return Ra @ Rb @ Rc  # EQ 19: moving axes = the product in the written order
    return Rc @ Rb @ Ra  # FIGURE 20: fixed axes, the first rotation rightmost (EQ 6)


def _permutation_to_xyz(axes):
    """Rotation P (det +1) sending axis i to +x and j to +y; ``s`` = sign P gives axis 3.

    For a Tait–Bryan order the third axis k goes to ``s·z``; for a proper Euler
    order the third row is the unused axis (times ``s``) and only x, y appear.
    """
    i, j = axes[0], axes[1]
    r = axes[2] if axes[2] != i else 3 - i - j
    P = np.zeros((3, 3))
    P[0, i], P[1, j], P[2, r] = 1.0, 1.0, 1.0
    s = float(np.sign(np.linalg.det(P)))
    P[2, r] = s
    return P, s


def _tait_bryan_xyz(M, atol, zero_last):
    """(a, b, c, locked) with M = Rz(c) Ry(b) Rx(a); one angle set to 0 at lock."""
    M00, M01, M02 = M[..., 0, 0], M[..., 0, 1], M[..., 0, 2]
    M10, M11, M12 = M[..., 1, 0], M[..., 1, 1], M[..., 1, 2]
    M20, M21, M22 = M[..., 2, 0], M[..., 2, 1], M[..., 2, 2]
    cb = np.maximum(np.hypot(M00, M10), np.hypot(M21, M22))
    locked = cb < atol
    b = np.arctan2(-M20, cb)
    if not zero_last:
        a = np.where(locked, 0.0, np.arctan2(M21, M22))
        ca, sa = np.cos(a), np.sin(a)  # undo Rx(a): M Rx(-a) = Rz(c) Ry(b)
        c = np.arctan2(M02 * sa - M01 * ca, M11 * ca - M12 * sa)
    else:
        c = np.where(locked, 0.0, np.arctan2(M10, M00))
        cc, sc = np.cos(c), np.sin(c)  # undo Rz(c): Rz(-c) M = Ry(b) Rx(a)
        a = np.arctan2(sc * M02 - cc * M12, cc * M11 - sc * M01)
    return a, b, c, locked


def _proper_euler_xyx(M, atol, zero_last):
    """(a, b, c, locked) with M = Rx(c) Ry(b) Rx(a), b in [0, π]; one angle 0 at lock."""
    M00, M01, M02 = M[..., 0, 0], M[..., 0, 1], M[..., 0, 2]
    M10, M20 = M[..., 1, 0], M[..., 2, 0]
    sb = np.maximum(np.hypot(M01, M02), np.hypot(M10, M20))
    locked = sb < atol
    b = np.arctan2(sb, M00)
    if not zero_last:
        a = np.where(locked, 0.0, np.arctan2(M01, M02))
        ca, sa = np.cos(a), np.sin(a)  # undo Rx(a): M Rx(-a) = Rx(c) Ry(b)
        N11 = M[..., 1, 1] * ca - M[..., 1, 2] * sa
        N21 = M[..., 2, 1] * ca - M[..., 2, 2] * sa
        c = np.arctan2(N21, N11)
    else:
        c = np.where(locked, 0.0, np.arctan2(M10, -M20))
        cc, sc = np.cos(c), np.sin(c)  # undo Rx(c): Rx(-c) M = Ry(b) Rx(a)
        N11 = cc * M[..., 1, 1] + sc * M[..., 2, 1]
        N12 = cc * M[..., 1, 2] + sc * M[..., 2, 2]
        a = np.arctan2(-N12, N11)
    return a, b, c, locked


def _extrinsic_from_matrix(R, axes, atol, zero_last):
    P, s = _permutation_to_xyz(axes)
    # M = P R Pᵀ; P is a signed permutation, so index instead of two stacked products
    perm = np.argmax(np.abs(P), axis=1)
    signs = P[np.arange(3), perm]
    M = R[..., perm[:, None], perm[None, :]]
    if s < 0:
        M = M * np.outer(signs, signs)
    if axes[0] == axes[2]:
        a, b, c, locked = _proper_euler_xyx(M, atol, zero_last)
    else:
        a, b, c, locked = _tait_bryan_xyz(M, atol, zero_last)
        c = s * c
    return np.stack([a, b, c], axis=-1) + 0.0, locked


def angles_from_matrix(R, seq="xyz", *, return_lock: bool = False,
                       atol: float = GIMBAL_LOCK_ATOL):
    """The angles of ``R`` in any of the 24 conventions, the inverse of :func:`matrix_from_angles`.

    Ranges as in scipy: the middle angle in [−π/2, π/2] for Tait–Bryan orders
    (FIGURE 20-22) and in [0, π] for proper Euler orders; the first and last in
    [−π, π]. Euler (uppercase) orders are computed as the fixed angles of the
    reverse order, reversed (EQ 19: Euler angles in one order are fixed angles
    in the reverse order).

    **Gimbal lock** (FIGURE 21-22): when the middle angle is at a lock
    (``|cos| < atol`` for Tait–Bryan, ``|sin| < atol`` for proper Euler), the
    first and last rotations turn about the same axis and only their sum or
    difference is fixed by ``R``. The *first* angle is then set to 0 by
    convention and the whole twist is put in the last (as
    :func:`fixed_angles_from_matrix` does), so the angles still reproduce
    ``R``, and the lock is flagged.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices.
    seq : str
        One of :data:`AXIS_SEQUENCES`, lowercase (fixed) or uppercase (Euler).
    return_lock : bool
        If True, return ``(angles, locked)`` and do not warn.
    atol : float
        Lock tolerance (default ``GIMBAL_LOCK_ATOL``).

    Returns
    -------
    angles : ndarray, shape (..., 3)
    locked : ndarray of bool, shape (...)
        Only with ``return_lock=True``.

    Warns
    -----
    GimbalLockWarning
        If any matrix is locked and ``return_lock`` is False.
    """
    axes, intrinsic = _parse_sequence(seq)
    R = as_rotation_matrices(R, "R")
    atol = as_tolerance(atol, "atol")
    if intrinsic:  # 'IJK' (a, b, c) = 'kji' (c, b, a): zero the extrinsic's last = our first
        angles, locked = _extrinsic_from_matrix(R, axes[::-1], atol, zero_last=True)
        angles = angles[..., ::-1].copy()
    else:
        angles, locked = _extrinsic_from_matrix(R, axes, atol, zero_last=False)
    return _finish(angles, locked, return_lock, "Euler" if intrinsic else "fixed")


def angle_rate_jacobian(angles, seq="xyz", *, frame: str = "world") -> np.ndarray:
    """The matrix ``J`` with ``ω = J · (ȧ, ḃ, ċ)``: angle rates to angular velocity (FIGURE 22).

    Column n is the angular velocity (rad/s) that a unit rate of angle n alone
    produces, i.e. the axis that angle turns about *at this pose*, in world
    coordinates (``frame="world"``) or the object's (``frame="body"``,
    ``Rᵀ J``). For fixed angles ``'ijk'`` (R = R_k(c) R_j(b) R_i(a))::

        J = [ R_k(c) R_j(b) e_i ,  R_k(c) e_j ,  e_k ]

    and for Euler angles ``'IJK'`` (R = R_i(a) R_j(b) R_k(c))::

        J = [ e_i ,  R_i(a) e_j ,  R_i(a) R_j(b) e_k ]

    The columns are unit vectors and the middle one is perpendicular to the
    other two; at gimbal lock the first and last are parallel (FIGURE 22: a
    small change of x and of z turn the object about the same axis), ``J`` is
    singular and one direction of ω cannot be produced by any angle rates.
    For the book's fixed angles, ``det J = cos y``.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Radians, in the order of ``seq``.
    seq : str
        One of :data:`AXIS_SEQUENCES`, lowercase or uppercase.
    frame : {"world", "body"}

    Returns
    -------
    J : ndarray, shape (..., 3, 3)
    """
    axes, intrinsic = _parse_sequence(seq)
    if frame not in ("world", "body"):
        raise ValueError(f"expected frame 'world' or 'body', got {frame!r}")
    a = as_vectors(angles, "angles")
    e = np.eye(3)
    Ra, Rb, Rc = (_ELEMENTARY[ax](a[..., n]) for n, ax in enumerate(axes))
    ei, ej, ek = (np.broadcast_to(e[ax], a.shape) for ax in axes)
    if intrinsic:
        cols = (ei, (Ra @ ej[..., None])[..., 0], (Ra @ Rb @ ek[..., None])[..., 0])
        R = Ra @ Rb @ Rc
    else:
        cols = ((Rc @ Rb @ ei[..., None])[..., 0], (Rc @ ej[..., None])[..., 0], ek)
        R = Rc @ Rb @ Ra
    J = np.stack(cols, axis=-1)
    if frame == "body":
        J = np.swapaxes(R, -1, -2) @ J
    return J


def gimbal_lock_gauge(angles, seq="xyz") -> np.ndarray:
    """How far from gimbal lock: the smallest singular value of :func:`angle_rate_jacobian`.

    1 when the three angle axes are mutually perpendicular, 0 at lock (FIGURE
    21-22), where a direction of angular velocity is out of reach. The
    columns of ``J`` are unit and the middle one is perpendicular to the other
    two, so with ``g`` = the cosine between the first and last axes the
    singular values are ``√(1 − |g|), 1, √(1 + |g|)``: for the book's fixed
    angles ``g = −sin y`` and the gauge is ``√(1 − |sin y|)`` (while
    ``det J = cos y``).

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Radians, in the order of ``seq``.
    seq : str
        One of :data:`AXIS_SEQUENCES`.

    Returns
    -------
    gauge : ndarray, shape (...)
        In [0, 1].
    """
    J = angle_rate_jacobian(angles, seq)
    g = np.sum(J[..., :, 0] * J[..., :, 2], axis=-1)
    return np.sqrt(np.clip(1.0 - np.abs(g), 0.0, 1.0))


__all__ += [
    "AXIS_SEQUENCES",
    "is_proper_euler",
    "lock_middle_angles",
    "reversed_sequence",
    "matrix_from_angles",
    "angles_from_matrix",
    "angle_rate_jacobian",
    "gimbal_lock_gauge",
]
