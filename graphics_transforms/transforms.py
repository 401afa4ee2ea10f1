"""4×4 homogeneous transformation matrices (Parent, ch. 2, EQ 2–14, FIGURE 19).

Every matrix here has shape ``(..., 4, 4)`` and acts on **column vectors**:
``P' = M P`` (EQ 6). Scalar arguments (angles, offsets, factors) may be arrays;
they broadcast against each other and their common shape leads the result, so
``rotate_z(np.linspace(0, np.pi, 5))`` is a stack of five matrices of shape
``(5, 4, 4)``.

The row-vector convention of EQ 5 / EQ 7 (``P' = P Mᵀ``) is available through
:func:`row_vector_form` and :func:`transform_points_row`, so a notebook can
show that both conventions give the same points.
"""

from __future__ import annotations

from functools import reduce

import numpy as np

from .axis_angle import matrix_from_axis_angle
from ._validate import (
    FLOAT_MAX,
    as_angles,
    as_float_array,
    as_matrices,
    as_shape,
    as_square_matrices,
    as_vectors,
    finite_result,
)

__all__ = [
    "identity",
    "translate",
    "scale",
    "homogeneous_scale",
    "rotate_x",
    "rotate_y",
    "rotate_z",
    "rotate_axis",
    "compose",
    "row_vector_form",
    "to_homogeneous",
    "from_homogeneous",
    "transform_points",
    "transform_points_row",
    "transform_vectors",
    "interpolate_matrices",
]

_BOTTOM_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def _eye_stack(shape: tuple[int, ...]) -> np.ndarray:
    """``(*shape, 4, 4)`` stack of identity matrices (a fresh, writable array)."""
    M = np.zeros(shape + (4, 4))
    M[..., 0, 0] = M[..., 1, 1] = M[..., 2, 2] = M[..., 3, 3] = 1.0
    return M


def _scalars(*pairs: tuple[object, str]) -> list[np.ndarray]:
    """Validate scalar (or array) arguments and broadcast them together."""
    arrays = [as_angles(value, name) for value, name in pairs]
    try:
        return list(np.broadcast_arrays(*arrays))
    except ValueError:
        shapes = ", ".join(f"{name} {a.shape}" for a, (_, name) in zip(arrays, pairs))
        raise ValueError(
            f"expected arguments whose shapes broadcast together, got {shapes}"
        ) from None


def identity(shape: tuple[int, ...] | int = ()) -> np.ndarray:
    """The 4×4 identity matrix (EQ 4): leaves every point where it is.

    Parameters
    ----------
    shape : int or tuple of int, optional
        Leading shape of a stack of identities; ``()`` (default) gives one matrix.

    Returns
    -------
    I : ndarray, shape (*shape, 4, 4)
    """
    return _eye_stack(as_shape(shape, "shape", 16))


def translate(tx, ty=None, tz=None) -> np.ndarray:
    """Translation matrix (EQ 9): ``(x, y, z) -> (x + tx, y + ty, z + tz)``.

    Parameters
    ----------
    tx, ty, tz : float or array_like
        The three offsets, broadcast together. Alternatively pass a single
        vector (or stack of vectors) of shape ``(..., 3)`` as ``tx`` alone.

    Returns
    -------
    T : ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> translate(1, 2, 3)[:3, 3]
    array([1., 2., 3.])
    >>> translate([1, 2, 3]).shape
    (4, 4)
    """
    if ty is None and tz is None:
        t = as_vectors(tx, "translation vector t")
    elif ty is None or tz is None:
        raise ValueError(
            "expected translate(tx, ty, tz) with three offsets or translate(t) with "
            f"one (..., 3) vector, got ty={ty!r}, tz={tz!r}"
        )
    else:
        t = np.stack(_scalars((tx, "tx"), (ty, "ty"), (tz, "tz")), axis=-1)
    T = _eye_stack(t.shape[:-1])
    T[..., :3, 3] = t  # EQ 9: last column holds (tx, ty, tz)
    return T


def scale(sx, sy=None, sz=None) -> np.ndarray:
    """Scale matrix (EQ 10): ``(x, y, z) -> (sx·x, sy·y, sz·z)``.

    Parameters
    ----------
    sx, sy, sz : float or array_like
        Scale factors along x, y, z, broadcast together. With ``sx`` alone the
        scale is uniform (``sy = sz = sx``). A zero factor is allowed (it
        flattens the object) but gives a singular matrix.

    Returns
    -------
    S : ndarray, shape (..., 4, 4)
    """
    if sy is None and sz is None:
        sx, = _scalars((sx, "s"))
        sy = sz = sx
    elif sy is None or sz is None:
        raise ValueError(
            "expected scale(s) (uniform) or scale(sx, sy, sz), "
            f"got sy={sy!r}, sz={sz!r}"
        )
    else:
        sx, sy, sz = _scalars((sx, "sx"), (sy, "sy"), (sz, "sz"))
    S = _eye_stack(sx.shape)
    S[..., 0, 0], S[..., 1, 1], S[..., 2, 2] = sx, sy, sz  # EQ 10: the diagonal
    return S


def homogeneous_scale(s) -> np.ndarray:
    """Uniform scale by ``s`` written through the homogeneous coordinate (EQ 11).

    The matrix is ``diag(1, 1, 1, 1/s)``: it leaves x, y, z alone and sets
    ``w = 1/s``; the divide by ``w`` in :func:`from_homogeneous` /
    :func:`transform_points` then scales the point by ``s``.

    Parameters
    ----------
    s : float or array_like
        Non-zero scale factor(s).

    Returns
    -------
    H : ndarray, shape (..., 4, 4)
    """
    s, = _scalars((s, "s"))
    if np.any(s == 0):
        raise ValueError(
            "expected a non-zero scale s for homogeneous_scale (EQ 11 stores 1/s), got s = 0"
        )
    tiny = np.abs(s) < 1.0 / FLOAT_MAX
    if np.any(tiny):
        raise ValueError(
            "expected a scale s whose reciprocal 1/s (EQ 11 stores it) is a float, "
            f"got s = {float(s[tiny].ravel()[0]) if s.ndim else float(s):.3g}: 1/s overflows"
        )
    H = _eye_stack(s.shape)
    H[..., 3, 3] = 1.0 / s  # EQ 11
    return H


def rotate_x(angle) -> np.ndarray:
    """Rotation by ``angle`` radians about the x axis (EQ 12), right-hand rule.

    Parameters
    ----------
    angle : float or array_like
        Angle(s) in radians; positive turns y towards z.

    Returns
    -------
    R : ndarray, shape (*angle.shape, 4, 4)
    """
    a, = _scalars((angle, "angle"))
    c, s = np.cos(a), np.sin(a)
    R = _eye_stack(a.shape)
    R[..., 1, 1], R[..., 1, 2] = c, -s  # EQ 12
    R[..., 2, 1], R[..., 2, 2] = s, c
    return R


def rotate_y(angle) -> np.ndarray:
    """Rotation by ``angle`` radians about the y axis (EQ 13), right-hand rule.

    Parameters
    ----------
    angle : float or array_like
        Angle(s) in radians; positive turns z towards x.

    Returns
    -------
    R : ndarray, shape (*angle.shape, 4, 4)
    """
    a, = _scalars((angle, "angle"))
    c, s = np.cos(a), np.sin(a)
    R = _eye_stack(a.shape)
    R[..., 0, 0], R[..., 0, 2] = c, s  # EQ 13
    R[..., 2, 0], R[..., 2, 2] = -s, c
    return R


def rotate_z(angle) -> np.ndarray:
    """Rotation by ``angle`` radians about the z axis (EQ 14), right-hand rule.

    Parameters
    ----------
    angle : float or array_like
        Angle(s) in radians; positive turns x towards y.

    Returns
    -------
    R : ndarray, shape (*angle.shape, 4, 4)
    """
    a, = _scalars((angle, "angle"))
    c, s = np.cos(a), np.sin(a)
    R = _eye_stack(a.shape)
    R[..., 0, 0], R[..., 0, 1] = c, -s  # EQ 14
    R[..., 1, 0], R[..., 1, 1] = s, c
    return R


def rotate_axis(axis, angle) -> np.ndarray:
    """Rotation by ``angle`` about an arbitrary ``axis`` (Rodrigues' formula).

    The single rotation of Euler's theorem (FIGURE 25); right-hand rule: with
    the axis pointing at you, a positive angle turns counter-clockwise.
    ``R = cos θ I + sin θ [k]ₓ + (1 − cos θ) k kᵀ`` with ``k`` the unit axis.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axis; need not be unit length, must not be zero.
    angle : float or array_like, shape (...)
        Angle(s) in radians; broadcasts against the axis' leading shape.

    Returns
    -------
    R : ndarray, shape (..., 4, 4)
    """
    R3 = matrix_from_axis_angle(axis, angle)  # Rodrigues, one implementation
    R = _eye_stack(R3.shape[:-2])
    R[..., :3, :3] = R3
    return R


def compose(*matrices) -> np.ndarray:
    """Product ``M1 @ M2 @ ... @ Mn`` (EQ 6): the **rightmost acts first**.

    ``transform_points(compose(A, B), P)`` equals
    ``transform_points(A, transform_points(B, P))``.

    Parameters
    ----------
    *matrices : array_like, each (..., 4, 4) (or all (..., 3, 3))
        Stacks broadcast against each other.

    Returns
    -------
    M : ndarray, shape (..., n, n)
    """
    if not matrices:
        raise ValueError("expected at least one matrix to compose, got none")
    first = as_float_array(matrices[0], "M1")
    n = first.shape[-1] if first.ndim >= 2 else 4
    n = n if n in (3, 4) else 4
    arrays = [as_matrices(m, f"M{i + 1}", n) for i, m in enumerate(matrices)]
    try:
        with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused just below
            M = reduce(np.matmul, arrays)  # EQ 6: M = M1 M2 ... Mn
    except ValueError:
        shapes = ", ".join(str(a.shape) for a in arrays)
        raise ValueError(
            f"expected matrix stacks whose leading shapes broadcast, got {shapes}"
        ) from None
    return finite_result(M, "compose", *arrays)


def row_vector_form(M) -> np.ndarray:
    """The matrix for the row-vector convention (EQ 5, EQ 7): ``Mᵀ``.

    With row vectors a point is transformed as ``P' = P Mᵀ`` and a product
    ``M1 M2 ... Mn`` becomes ``Mnᵀ ... M2ᵀ M1ᵀ`` (EQ 7), read left to right.

    Parameters
    ----------
    M : array_like, shape (..., 4, 4) or (..., 3, 3)

    Returns
    -------
    M_row : ndarray, same shape (the transpose of each matrix)
    """
    a = as_square_matrices(M, "M", (3, 4))
    return np.swapaxes(a, -1, -2)


def to_homogeneous(points) -> np.ndarray:
    """``(x, y, z) -> [x, y, z, 1]`` (EQ 3).

    Parameters
    ----------
    points : array_like, shape (..., 3)

    Returns
    -------
    h : ndarray, shape (..., 4)
    """
    p = as_vectors(points, "points")
    h = np.empty(p.shape[:-1] + (4,))
    h[..., :3] = p
    h[..., 3] = 1.0  # EQ 3: w = 1
    return h


def from_homogeneous(h) -> np.ndarray:
    """``[x, y, z, w] -> (x/w, y/w, z/w)`` (EQ 2, the divide of EQ 11).

    Parameters
    ----------
    h : array_like, shape (..., 4)

    Returns
    -------
    points : ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If some ``w`` is 0: that is a point at infinity (a direction), not a point.
    """
    h = as_vectors(h, "homogeneous points h", 4)
    w = h[..., 3:]
    if np.any(w == 0):
        raise ValueError(
            "expected homogeneous points with w != 0, got w = 0: that is a point at "
            "infinity (a direction), which has no (x, y, z) position"
        )
    with np.errstate(over="ignore"):  # a tiny w overflows: reported just below
        out = h[..., :3] / w
    if not np.all(np.isfinite(out)):
        raise ValueError(
            "expected homogeneous points with w far enough from 0, got a w so small that "
            "x/w overflows: effectively a point at infinity"
        )
    return out


def _is_affine(M: np.ndarray) -> bool:
    return bool(np.all(M[..., 3, :] == _BOTTOM_ROW))


def _points_and_matrix(M, points, what: str) -> tuple[np.ndarray, np.ndarray]:
    M = as_matrices(M, "M", 4)
    p = as_vectors(points, what)
    try:
        np.broadcast_shapes(M.shape[:-2], p.shape[:-1])
    except ValueError:
        raise ValueError(
            f"expected M (..., 4, 4) and {what} (..., 3) whose leading shapes broadcast, "
            f"got M {M.shape} and {what} {p.shape}"
        ) from None
    return M, p


def transform_points(M, points) -> np.ndarray:
    """Apply ``P' = M P`` to points (EQ 6, EQ 8), with the homogeneous divide (EQ 11).

    Points are given as 3-vectors; the ``w = 1`` of EQ 3 is implicit. When every
    bottom row is ``(0, 0, 0, 1)`` (an affine matrix, EQ 17) the fast path
    ``P @ A.T + t`` is used with no homogeneous padding; otherwise each point is
    extended to ``[x, y, z, 1]``, multiplied, and divided by its new ``w``.

    Parameters
    ----------
    M : array_like, shape (4, 4) or (..., 4, 4)
        One matrix, or a stack broadcasting against the points' leading shape.
    points : array_like, shape (3,) or (..., 3)

    Returns
    -------
    ndarray, shape (broadcast leading shape, 3)
        ``(3,)`` in gives ``(3,)`` out; ``(N, 3)`` in gives ``(N, 3)`` out.

    Raises
    ------
    ValueError
        Wrong shapes, non-finite input, or a point mapped to ``w = 0``
        (a point at infinity).
    """
    M, p = _points_and_matrix(M, points, "points")
    with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused below
        if _is_affine(M):
            if M.ndim == 2:
                out = p @ M[:3, :3].T  # EQ 8: rows (a b c), (e f g), (i j k) ...
                out += M[:3, 3]  # ... plus the last column (d, h, m)
            else:
                out = (M[..., :3, :3] @ p[..., None])[..., 0]
                out += M[..., :3, 3]
            return finite_result(out, "transform_points", M, p)
        h = (M[..., :3] @ p[..., None])[..., 0] + M[..., 3]  # M [x y z 1]^T
    finite_result(h, "transform_points", M, p)
    return from_homogeneous(h)  # EQ 11: divide by w


def transform_points_row(points, M_row) -> np.ndarray:
    """Apply the row-vector convention ``P' = P M_row`` (EQ 5, EQ 7).

    ``transform_points_row(P, row_vector_form(M))`` equals
    ``transform_points(M, P)``: the two conventions describe the same motion.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points as row vectors ``[x y z]`` (``w = 1`` implicit).
    M_row : array_like, shape (..., 4, 4)
        A matrix in row-vector form (translation in the bottom row).

    Returns
    -------
    ndarray, shape (..., 3)
    """
    M_row = as_matrices(M_row, "M_row", 4)
    h = to_homogeneous(points)
    try:
        with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused below
            out = (h[..., None, :] @ M_row)[..., 0, :]  # EQ 7: [x y z 1] M^T
    except ValueError:
        raise ValueError(
            f"expected points (..., 3) and M_row (..., 4, 4) whose leading shapes "
            f"broadcast, got points {h.shape[:-1] + (3,)} and M_row {M_row.shape}"
        ) from None
    finite_result(out, "transform_points_row", M_row, h)
    return from_homogeneous(out)


def transform_vectors(M, vectors) -> np.ndarray:
    """Apply only the linear part of ``M`` to directions (EQ 8 with w = 0).

    Directions are homogeneous ``[x, y, z, 0]``: translation does not move
    them. (Normals need the inverse transpose; this is for tangent vectors and
    axes, as in EQ 15.)

    Parameters
    ----------
    M : array_like, shape (..., 4, 4)
    vectors : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3)
    """
    M, v = _points_and_matrix(M, vectors, "vectors")
    with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused below
        out = v @ M[:3, :3].T if M.ndim == 2 else (M[..., :3, :3] @ v[..., None])[..., 0]
    return finite_result(out, "transform_vectors", M, v)


def interpolate_matrices(M1, M2, t) -> np.ndarray:
    """Entry-by-entry linear interpolation ``(1 − t) M1 + t M2`` (FIGURE 19).

    This is here to show **why it fails**: halfway between ``Ry(+90°)`` and
    ``Ry(−90°)`` it gives ``[[0, 0, 0], [0, 1, 0], [0, 0, 0]]``, which flattens
    the object onto the y axis and is not a rotation at all. Interpolate
    orientations with quaternions (``slerp``) or axis-angle (FIGURE 26) instead.

    Parameters
    ----------
    M1, M2 : array_like, shape (..., n, n)
        Matrices of the same size (3×3 or 4×4); stacks broadcast.
    t : float or array_like
        Interpolation parameter(s); ``t = 0`` gives ``M1``, ``t = 1`` gives ``M2``;
        values outside [0, 1] extrapolate along the same path (no clamping); a value so
        large that the result overflows is refused. The shape of ``t`` leads the result.

    Returns
    -------
    ndarray, shape (*t.shape, ..., n, n)
    """
    A = as_square_matrices(M1, "M1", (3, 4))
    B = as_matrices(M2, "M2", A.shape[-1])
    t = as_angles(t, "t")
    try:
        mats = np.broadcast_shapes(A.shape, B.shape)
    except ValueError:
        raise ValueError(
            f"expected M1 and M2 whose stacks broadcast, got {A.shape} and {B.shape}"
        ) from None
    tt = t.reshape(t.shape + (1,) * len(mats))
    with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused just below
        out = (1.0 - tt) * A + tt * B  # FIGURE 19
    return finite_result(out, "interpolate_matrices", A, B, t)
