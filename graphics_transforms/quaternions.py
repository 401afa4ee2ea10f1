"""Quaternions ``[s, x, y, z]`` (scalar first, as in the book) and their interpolation.

The book's section on quaternions (EQ 20-28) in code:

- algebra: :func:`quat_multiply` (EQ 20, EQ 21), :func:`quat_conjugate`,
  :func:`quat_norm`, :func:`quat_inverse` (EQ 22), :func:`quat_normalize` (EQ 23);
- rotations: :func:`quat_from_axis_angle` (EQ 27), :func:`quat_to_axis_angle`,
  :func:`quat_rotate` (the modern ``q·v·q⁻¹``), :func:`quat_rotate_book` (EQ 24 as
  printed, ``q⁻¹·v·q``), :func:`quat_to_matrix`, :func:`quat_from_matrix`;
- the double cover q ≡ −q (EQ 28): :func:`quat_canonical`, :func:`quat_angle_between`;
- interpolation: :func:`slerp`, and :func:`lerp` / :func:`nlerp` to compare with.

Conventions (the default here is ...)
-------------------------------------
- A quaternion is an array of shape ``(..., 4)`` holding ``[s, x, y, z]``: scalar
  part ``s`` first, vector part ``v = (x, y, z)`` after. scipy's ``Rotation`` uses
  ``[x, y, z, w]`` (scalar last): convert with ``np.roll(q, -1, axis=-1)``.
- ``quat_from_axis_angle(axis, θ)`` is EQ 27, ``[cos(θ/2), sin(θ/2)·axis]``.
- ``quat_rotate(q, v) = q·[0, v]·q⁻¹`` rotates ``v`` by **+θ** about the axis
  (right-hand rule), and composes as ``Rot_q(Rot_p(v)) = Rot_{qp}(v)``: the
  product ``q p`` means "first p, then q", the same order as matrices
  (``quat_to_matrix(q p) = quat_to_matrix(q) @ quat_to_matrix(p)``).
- The book's EQ 24, ``v' = q⁻¹·v·q``, is :func:`quat_rotate_book`. With the
  book's own EQ 27 it rotates by **−θ**, and it composes as EQ 25 says,
  ``Rot_q(Rot_p(v)) = Rot_{pq}(v)``. Both are correct algebra; they differ only in
  which of ``q`` and ``q⁻¹`` stands on the left.
- ``q`` and ``−q`` are the same rotation (EQ 28). Functions that return a
  rotation quaternion from something else (matrix, axis-angle) return the
  canonical form with ``s >= 0``.
- Every function takes one quaternion or a stack; leading dimensions broadcast.
"""

from __future__ import annotations

import numpy as np

from ._validate import (
    ZERO_NORM,
    as_angles,
    as_float_array,
    as_quaternions,
    as_rotation_matrices,
    as_vectors,
    unit_vectors,
)

__all__ = [
    "quat_identity",
    "quat_multiply",
    "quat_conjugate",
    "quat_norm",
    "quat_inverse",
    "quat_normalize",
    "quat_dot",
    "quat_canonical",
    "quat_from_axis_angle",
    "quat_to_axis_angle",
    "quat_rotate",
    "quat_rotate_book",
    "quat_to_matrix",
    "quat_from_matrix",
    "quat_angle_between",
    "slerp",
    "lerp",
    "nlerp",
]


# --------------------------------------------------------------------------- algebra
def quat_identity(shape=()) -> np.ndarray:
    """The identity rotation ``[1, 0, 0, 0]``.

    Parameters
    ----------
    shape : int or tuple of int, optional
        Leading shape of the stack to return (default: a single quaternion).

    Returns
    -------
    q : ndarray, shape ``shape + (4,)``
    """
    shape = (shape,) if np.ndim(shape) == 0 else tuple(shape)
    q = np.zeros(shape + (4,))
    q[..., 0] = 1.0
    return q


def quat_multiply(p, q) -> np.ndarray:
    """Quaternion product ``p·q`` (EQ 20).

    ``[s1, v1]·[s2, v2] = [s1 s2 − v1•v2, s1 v2 + s2 v1 + v1 × v2]``.
    Not commutative: ``p·q`` rotates by ``q`` first, then by ``p`` (with
    :func:`quat_rotate`). For pure quaternions with ``v1 • v2 = 0`` it reduces to
    ``[0, v1 × v2]`` (EQ 21).

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        ``[s, x, y, z]``; leading dimensions broadcast.

    Returns
    -------
    pq : ndarray, shape broadcast(p, q)
    """
    p = as_vectors(p, "p", 4)
    q = as_vectors(q, "q", 4)
    ps, px, py, pz = (p[..., i] for i in range(4))
    qs, qx, qy, qz = (q[..., i] for i in range(4))
    out = np.empty(np.broadcast_shapes(p.shape, q.shape))
    # Two scratch buffers, reused for all 16 products (few temporaries, 10^6 pairs fast).
    acc = np.empty(out.shape[:-1])
    tmp = np.empty(out.shape[:-1])
    mul = np.multiply
    # EQ 20, scalar part: s1 s2 − v1•v2
    mul(ps, qs, out=acc); mul(px, qx, out=tmp); acc -= tmp
    mul(py, qy, out=tmp); acc -= tmp
    mul(pz, qz, out=tmp); np.subtract(acc, tmp, out=out[..., 0])
    # EQ 20, vector part: s1 v2 + s2 v1 + v1 × v2, component x
    mul(ps, qx, out=acc); mul(px, qs, out=tmp); acc += tmp
    mul(py, qz, out=tmp); acc += tmp
    mul(pz, qy, out=tmp); np.subtract(acc, tmp, out=out[..., 1])
    # component y
    mul(ps, qy, out=acc); mul(py, qs, out=tmp); acc += tmp
    mul(pz, qx, out=tmp); acc += tmp
    mul(px, qz, out=tmp); np.subtract(acc, tmp, out=out[..., 2])
    # component z
    mul(ps, qz, out=acc); mul(pz, qs, out=tmp); acc += tmp
    mul(px, qy, out=tmp); acc += tmp
    mul(py, qx, out=tmp); np.subtract(acc, tmp, out=out[..., 3])
    return out


def quat_conjugate(q) -> np.ndarray:
    """Conjugate ``[s, −v]``.

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    q_conj : ndarray, shape (..., 4)
    """
    q = as_vectors(q, "q", 4)
    out = -q
    out[..., 0] = q[..., 0]
    return out


def quat_norm(q) -> np.ndarray:
    """Norm ``‖q‖ = sqrt(s² + x² + y² + z²)`` (below EQ 22).

    Parameters
    ----------
    q : array_like, shape (..., 4)

    Returns
    -------
    norm : ndarray, shape (...)
    """
    q = as_vectors(q, "q", 4)
    return np.sqrt(np.einsum("...i,...i->...", q, q))


def quat_inverse(q) -> np.ndarray:
    """Inverse ``q⁻¹ = (1/‖q‖)²·[s, −v]`` (EQ 22), so that ``q·q⁻¹ = [1, 0, 0, 0]``.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Must be non-zero.

    Returns
    -------
    q_inv : ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        For a zero quaternion (it has no inverse) or bad shape / non-finite input.
    """
    q = as_quaternions(q, "q")
    n2 = np.einsum("...i,...i->...", q, q)[..., None]
    return quat_conjugate(q) / n2  # EQ 22


def quat_normalize(q) -> np.ndarray:
    """Unit quaternion ``q / ‖q‖`` (EQ 23).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Must be non-zero.

    Returns
    -------
    q_unit : ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        For a zero quaternion.
    """
    return as_quaternions(q, "q", normalize=True)  # EQ 23


def quat_dot(p, q) -> np.ndarray:
    """4-D dot product ``p•q = s1 s2 + x1 x2 + y1 y2 + z1 z2``.

    For unit quaternions it is the cosine of half the rotation angle between
    the two orientations, up to sign (``q`` and ``−q`` give opposite signs).

    Parameters
    ----------
    p, q : array_like, shape (..., 4)

    Returns
    -------
    dot : ndarray, shape broadcast(p, q)[:-1]
    """
    p = as_vectors(p, "p", 4)
    q = as_vectors(q, "q", 4)
    return np.einsum("...i,...i->...", p, q)


def quat_canonical(q) -> np.ndarray:
    """Pick the sign of ``q`` so that ``s >= 0`` (EQ 28: ``q`` and ``−q`` are one rotation).

    When ``s == 0`` the first non-zero vector component is made positive, so the
    result is unique. The norm is left as it is.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Must be non-zero.

    Returns
    -------
    q_canonical : ndarray, shape (..., 4)
    """
    q = as_quaternions(q, "q")
    # The first non-zero component (s first) decides the sign.
    nz = q != 0
    first = np.take_along_axis(q, np.argmax(nz, axis=-1)[..., None], axis=-1)
    return np.where(first < 0, -q, q)


# --------------------------------------------------------------------------- rotations
def quat_from_axis_angle(axis, angle) -> np.ndarray:
    """Rotation quaternion ``[cos(θ/2), sin(θ/2)·axis]`` (EQ 27).

    With :func:`quat_rotate` it rotates by ``+θ`` about ``axis`` (right-hand
    rule); with the book's EQ 24 (:func:`quat_rotate_book`) by ``−θ``.
    The result is a unit quaternion; it is *not* made canonical, so that
    EQ 28 (``−q`` is the rotation by ``−θ`` about ``−axis``) can be shown.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axis; normalised here, must be non-zero.
    angle : array_like, shape (...)
        Angle in radians; broadcasts with ``axis[..., 0]``.

    Returns
    -------
    q : ndarray, shape broadcast(axis[..., 0], angle) + (4,)

    Raises
    ------
    ValueError
        For a zero-length axis, bad shapes or non-finite values.
    """
    u = unit_vectors(axis, "axis")
    half = 0.5 * as_angles(angle, "angle")
    shape = np.broadcast_shapes(u.shape[:-1], half.shape)
    out = np.empty(shape + (4,))
    out[..., 0] = np.cos(half)  # EQ 27
    out[..., 1:] = np.sin(half)[..., None] * u  # EQ 27
    return out


def quat_to_axis_angle(q) -> tuple[np.ndarray, np.ndarray]:
    """Axis and angle of the rotation ``q`` (inverse of EQ 27).

    ``q`` is normalised and put in the canonical form ``s >= 0`` first, so the
    angle is in ``[0, π]`` and the axis is the one that rotates by that
    (non-negative) angle with :func:`quat_rotate`. For the identity (angle 0)
    the axis is arbitrary and ``(1, 0, 0)`` is returned.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Must be non-zero.

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Unit vector.
    angle : ndarray, shape (...)
        Radians, in ``[0, π]``.
    """
    q = as_quaternions(q, "q", normalize=True)
    q = np.where(q[..., :1] < 0, -q, q)
    v = q[..., 1:]
    vn = np.linalg.norm(v, axis=-1)
    angle = 2.0 * np.arctan2(vn, q[..., 0])  # accurate near 0 and π, unlike arccos
    small = vn < ZERO_NORM
    axis = np.where(small[..., None], np.array([1.0, 0.0, 0.0]),
                    v / np.where(small, 1.0, vn)[..., None])
    return axis, angle


def quat_to_matrix(q) -> np.ndarray:
    """3×3 rotation matrix of ``q`` (normalised first), for column vectors.

    ``quat_to_matrix(q) @ v == quat_rotate(q, v)``, and products map to products:
    ``quat_to_matrix(quat_multiply(q, p)) == quat_to_matrix(q) @ quat_to_matrix(p)``.
    ``q`` and ``−q`` give the same matrix (EQ 28).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Must be non-zero.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
    """
    q = as_quaternions(q, "q", normalize=True)
    s, x, y, z = (q[..., i] for i in range(4))
    xx, yy, zz = x * x, y * y, z * z
    xy, xz, yz = x * y, x * z, y * z
    sx, sy, sz = s * x, s * y, s * z
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1.0 - 2.0 * (yy + zz)
    R[..., 0, 1] = 2.0 * (xy - sz)
    R[..., 0, 2] = 2.0 * (xz + sy)
    R[..., 1, 0] = 2.0 * (xy + sz)
    R[..., 1, 1] = 1.0 - 2.0 * (xx + zz)
    R[..., 1, 2] = 2.0 * (yz - sx)
    R[..., 2, 0] = 2.0 * (xz - sy)
    R[..., 2, 1] = 2.0 * (yz + sx)
    R[..., 2, 2] = 1.0 - 2.0 * (xx + yy)
    return R


def quat_from_matrix(R) -> np.ndarray:
    """Unit quaternion (canonical, ``s >= 0``) of a rotation matrix.

    Shepperd's method: of the four equivalent formulas (built on the trace or on
    one diagonal entry) it uses the one with the largest divisor, so it is
    accurate for every rotation, including 180° turns where the trace formula
    divides by ~0.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (orthonormal, det +1, tolerance 1e-6).

    Returns
    -------
    q : ndarray, shape (..., 4)

    Raises
    ------
    ValueError
        If ``R`` is not a stack of 3×3 rotation matrices (wrong shape, a 4×4,
        a reflection, a scaled or sheared matrix, non-finite values).
    """
    R = as_rotation_matrices(R, "R")
    m00, m11, m22 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    tr = m00 + m11 + m22
    # Candidates 4·s², 4·x², 4·y², 4·z² (scaled): pick the largest per matrix.
    key = np.stack([tr, m00, m11, m22], axis=-1)
    choice = np.argmax(key, axis=-1)
    d21 = R[..., 2, 1] - R[..., 1, 2]
    d02 = R[..., 0, 2] - R[..., 2, 0]
    d10 = R[..., 1, 0] - R[..., 0, 1]
    a01 = R[..., 0, 1] + R[..., 1, 0]
    a02 = R[..., 0, 2] + R[..., 2, 0]
    a12 = R[..., 1, 2] + R[..., 2, 1]
    cand = np.stack([
        np.stack([1.0 + tr, d21, d02, d10], axis=-1),                # from s
        np.stack([d21, 1.0 + 2 * m00 - tr, a01, a02], axis=-1),      # from x
        np.stack([d02, a01, 1.0 + 2 * m11 - tr, a12], axis=-1),      # from y
        np.stack([d10, a02, a12, 1.0 + 2 * m22 - tr], axis=-1),      # from z
    ], axis=-2)
    q = np.take_along_axis(cand, choice[..., None, None], axis=-2)[..., 0, :]
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0, -q, q)


def quat_rotate(q, v, *, check_finite=True) -> np.ndarray:
    """Rotate vectors: ``v' = q·[0, v]·q⁻¹`` (the modern convention), by **+θ**.

    With ``q = quat_from_axis_angle(axis, θ)`` (EQ 27) this turns ``v`` by ``+θ``
    about ``axis`` (right-hand rule), like ``rotate_axis(axis, θ)``. It composes
    as ``quat_rotate(q, quat_rotate(p, v)) == quat_rotate(quat_multiply(q, p), v)``:
    ``Rot_q(Rot_p(v)) = Rot_{qp}(v)``. The book's EQ 24 (``q⁻¹·v·q``, which
    rotates by −θ) is :func:`quat_rotate_book`. ``q`` need not be unit: it is
    normalised (``q·v·q⁻¹`` does not depend on the norm).

    A single quaternion (shape ``(4,)``) is turned into a 3×3 matrix once and
    applied to all vectors with one matrix product, ``(R @ Vᵀ)ᵀ``; the result is
    then a transposed (Fortran-ordered) view, which numpy treats like any array.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero.
    v : array_like, shape (..., 3)
        Leading dimensions broadcast with those of ``q``.
    check_finite : bool, keyword-only
        If True (default), NaN or inf in ``v`` raises ``ValueError``. The test
        reads ``v`` once more, which adds about half the time of rotating 10^6
        vectors with one quaternion; pass False (as ``scipy.linalg`` allows) when
        ``v`` is known to be finite and speed matters. Only that fast path uses
        it: small inputs (< 4096 numbers), stacks of quaternions and ``q`` itself
        are always checked.

    Returns
    -------
    v_rot : ndarray, shape broadcast(q[..., 0], v[..., 0]) + (3,)
    """
    q = as_quaternions(q, "q")
    R = quat_to_matrix(q)
    if q.ndim == 1:
        # One rotation, many vectors: convert once, then (R @ Vᵀ)ᵀ is one BLAS call.
        v = _large_vectors(v, "v", check_finite)
        flat = v.reshape(-1, 3)
        return (R @ flat.T).T.reshape(v.shape)
    v = as_vectors(v, "v")
    return np.einsum("...ij,...j->...i", R, v)


def _large_vectors(x, name, check_finite=True):
    """``as_vectors`` with a one-pass finiteness test for big arrays.

    ``np.isfinite(a).all()`` costs as much as the rotation itself at 10^6
    vectors; the plain sum reads the array once, writes nothing, and is
    non-finite whenever an entry is (or on overflow, when the full check decides).
    """
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        a = None
    if a is None or a.size < 4096 or a.ndim < 1 or a.shape[-1] != 3:
        return as_vectors(x, name)
    if not check_finite:
        return a
    with np.errstate(over="ignore", invalid="ignore"):
        total = np.add.reduce(a.reshape(-1))  # one SIMD pass, no temporaries
    if not np.isfinite(total):
        return as_vectors(a, name)  # raises on NaN / inf; passes on mere overflow
    return a


def quat_rotate_book(q, v) -> np.ndarray:
    """Rotate vectors with EQ 24 as printed: ``v' = q⁻¹·[0, v]·q``.

    **This rotates by −θ** when ``q = quat_from_axis_angle(axis, θ)`` (EQ 27):
    it is :func:`quat_rotate` with ``q⁻¹`` in place of ``q``. It composes as
    EQ 25 says: ``Rot_q(Rot_p(v)) = Rot_{pq}(v)``, i.e.
    ``quat_rotate_book(q, quat_rotate_book(p, v)) ==
    quat_rotate_book(quat_multiply(p, q), v)``, and EQ 26 undoes it with
    ``q·v'·q⁻¹``. Kept so the notebooks can show the book's convention next to
    the package's; use :func:`quat_rotate` otherwise.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Non-zero.
    v : array_like, shape (..., 3)

    Returns
    -------
    v_rot : ndarray, shape broadcast(q[..., 0], v[..., 0]) + (3,)
    """
    q = as_quaternions(q, "q")
    v = as_vectors(v, "v")
    vq = np.concatenate([np.zeros(v.shape[:-1] + (1,)), v], axis=-1)  # [0, v]
    out = quat_multiply(quat_multiply(quat_inverse(q), vq), q)  # EQ 24
    return out[..., 1:]


def quat_angle_between(p, q) -> np.ndarray:
    """Angle of the rotation that takes orientation ``p`` to orientation ``q``.

    It is the angle of ``q·p⁻¹``, in ``[0, π]``; ``q`` and ``−q`` count as the
    same orientation (EQ 28), so ``quat_angle_between(p, -p) == 0``. Computed as
    ``4·atan2(|q' − p|, |q' + p|)`` with ``q' = ±q`` on ``p``'s side, which
    stays accurate for tiny angles (``2·arccos|p•q|`` does not).

    Parameters
    ----------
    p, q : array_like, shape (..., 4)
        Non-zero; normalised here.

    Returns
    -------
    angle : ndarray, shape broadcast(p, q)[:-1]
        Radians.
    """
    p = as_quaternions(p, "p", normalize=True)
    q = as_quaternions(q, "q", normalize=True)
    d = np.einsum("...i,...i->...", p, q)
    q = np.where(d[..., None] < 0, -q, q)
    a = np.linalg.norm(q - p, axis=-1)
    b = np.linalg.norm(q + p, axis=-1)
    return 4.0 * np.arctan2(a, b)


# --------------------------------------------------------------------------- interpolation
def _interp_inputs(q1, q2, t, normalize):
    q1 = as_quaternions(q1, "q1", normalize=normalize)
    q2 = as_quaternions(q2, "q2", normalize=normalize)
    t = as_float_array(t, "t")
    return q1, q2, t


def _perpendicular(q):
    """A unit quaternion perpendicular (in 4-D) to unit ``q``: ``[-x, s, -z, y]``."""
    return q[..., [1, 0, 3, 2]] * np.array([-1.0, 1.0, -1.0, 1.0])


def slerp(q1, q2, t, *, shortest=True) -> np.ndarray:
    """Spherical linear interpolation between orientations ``q1`` (t=0) and ``q2`` (t=1).

    ``slerp(q1, q2, t) = sin((1−t)Ω)/sin Ω · q1 + sin(tΩ)/sin Ω · q2`` with
    ``cos Ω = q1•q2``: the great arc on the unit 4-sphere, so the rotation
    angle grows at constant speed with ``t`` (equal steps of ``t`` give equal
    angles). It is computed in the equivalent, everywhere-stable form
    ``cos(tΩ)·q1 + sin(tΩ)·p̂`` with ``p̂`` the unit part of ``q2`` perpendicular
    to ``q1``, which needs no special case for tiny ``Ω`` (the classic formula
    divides 0 by 0 for identical inputs, where others fall back to nlerp).

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Non-zero; normalised here.
    t : float or array_like
        Interpolation parameter (0 gives ``q1``, 1 gives ``q2``; values outside
        ``[0, 1]`` extrapolate along the same arc).
    shortest : bool, keyword-only
        If True (default), flip ``q2`` to ``−q2`` when ``q1•q2 < 0`` (the same
        orientation, EQ 28) so the path is the short way round (at most 180° of
        rotation). If False, keep ``q2`` as given: the path may be the long way
        (up to 360°), and it ends exactly at ``q2``.

    Returns
    -------
    q : ndarray, shape broadcast(t, q1[..., 0], q2[..., 0]) + (4,)
        Unit quaternions. Shapes broadcast the numpy way: for single ``q1``,
        ``q2`` and ``t`` of shape ``(T,)`` the result is ``(T, 4)``; for stacks
        of ``N`` key pairs and ``T`` times use ``t[:, None]`` to get
        ``(T, N, 4)``.

    Notes
    -----
    Degenerate inputs stay finite: for ``q2 = q1`` (or ``−q1`` with
    ``shortest=True``, the same orientation) the result is ``q1`` for every
    ``t``; for ``q2 = −q1`` with ``shortest=False`` the arc of length π in 4-D
    (a full 360° turn) runs through an arbitrary perpendicular quaternion.
    """
    q1, q2, t = _interp_inputs(q1, q2, t, normalize=True)
    d = np.einsum("...i,...i->...", q1, q2)
    if shortest:
        flip = d < 0
        if np.any(flip):
            q2 = np.where(flip[..., None], -q2, q2)
            d = np.abs(d)
    p = q2 - d[..., None] * q1  # part of q2 perpendicular to q1, |p| = sin Ω
    pn = np.linalg.norm(p, axis=-1)
    omega = np.arctan2(pn, d)  # Ω in [0, π], accurate at both ends
    degenerate = pn < ZERO_NORM
    if np.any(degenerate):
        safe = np.where(degenerate, 1.0, pn)[..., None]
        p_hat = np.where(degenerate[..., None], _perpendicular(q1), p / safe)
    else:
        p_hat = p / pn[..., None]
    theta = t * omega
    c, s = np.cos(theta), np.sin(theta)
    if q1.ndim == 1 and p_hat.ndim == 1:
        # Two keys, many times: one (T, 2) @ (2, 4) product.
        w = np.stack([c, s], axis=-1)
        return w @ np.stack([q1, p_hat])
    return c[..., None] * q1 + s[..., None] * p_hat


def lerp(q1, q2, t) -> np.ndarray:
    """Plain linear interpolation ``(1−t)·q1 + t·q2``, **not** normalised.

    For comparison with :func:`slerp`: the result leaves the unit sphere (its
    norm dips below 1 in the middle, to ``cos(Ω/2)`` for unit inputs at
    ``t = 0.5``) and the angle does not grow at constant speed. No sign flip is
    applied, so ``lerp(q, -q, 0.5)`` is the zero quaternion.

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Used as given (not normalised).
    t : float or array_like

    Returns
    -------
    q : ndarray, shape broadcast(t, q1[..., 0], q2[..., 0]) + (4,)
    """
    q1, q2, t = _interp_inputs(q1, q2, t, normalize=False)
    t = t[..., None]
    return (1.0 - t) * q1 + t * q2


def nlerp(q1, q2, t, *, shortest=True) -> np.ndarray:
    """Normalised linear interpolation: :func:`lerp` projected back to the unit sphere.

    Cheap and on the same great arc as :func:`slerp`, but the angle does not grow
    at constant speed (it is fastest in the middle).

    Parameters
    ----------
    q1, q2 : array_like, shape (..., 4)
        Non-zero; normalised here.
    t : float or array_like
    shortest : bool, keyword-only
        Flip ``q2`` to ``−q2`` when ``q1•q2 < 0`` (default True), as in :func:`slerp`.

    Returns
    -------
    q : ndarray, shape broadcast(t, q1[..., 0], q2[..., 0]) + (4,)
        Unit quaternions.

    Raises
    ------
    ValueError
        If the straight line passes through the zero quaternion (``q2 = −q1``
        with ``shortest=False`` at ``t = 0.5``), where no direction exists; use
        :func:`slerp` there.
    """
    q1, q2, _ = _interp_inputs(q1, q2, t, normalize=True)
    if shortest:
        d = np.einsum("...i,...i->...", q1, q2)
        q2 = np.where(d[..., None] < 0, -q2, q2)
    q = lerp(q1, q2, t)
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(n < ZERO_NORM):
        raise ValueError(
            "expected nlerp's straight line to miss the zero quaternion, got |q| = "
            f"{float(n.min()):.3g}: q2 = -q1 with shortest=False at t = 0.5 has no "
            "direction; use slerp"
        )
    return q / n
