"""Bring a drifted matrix back to a rotation (FIGURE 16, FIGURE 18).

Updating a rotation matrix incrementally (FIGURE 16: ``R = R·Rdy`` every frame)
lets round-off accumulate: the columns stop being unit length and
perpendicular, and the object slowly shears and grows. :func:`rotation_drift`
measures how far a matrix has drifted; :func:`orthonormalize` replaces it by a
nearby rotation: the book's cross-product method, Gram–Schmidt (each keeps the
direction of one trusted column, ``trust=``), or the nearest rotation in the
Frobenius norm (SVD / polar decomposition). The drift experiments themselves are
in :mod:`graphics_transforms.drift`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ._validate import ZERO_NORM, as_float_array, finite_result

__all__ = ["orthonormalize", "rotation_drift", "RotationDrift"]

#: ``|det R| / (|c1| |c2| |c3|)`` below this counts as singular (rank < 3).
SINGULAR_TOL = 1e-9


def _as_3_or_4(R, name: str = "R") -> np.ndarray:
    a = as_float_array(R, name)
    if a.ndim < 2 or a.shape[-2:] not in ((3, 3), (4, 4)):
        raise ValueError(
            f"expected {name} of shape (..., 3, 3) or (..., 4, 4), got {a.shape}"
        )
    return a


def _check_invertible(A: np.ndarray) -> None:
    """Refuse singular 3×3 blocks, scale-free: Hadamard ratio |det| / Π|columns|."""
    norms = np.linalg.norm(A, axis=-2)  # column lengths, shape (..., 3)
    prod = np.prod(norms, axis=-1)
    det = np.linalg.det(A)
    zero_col = np.any(norms < ZERO_NORM, axis=-1)
    ratio = np.abs(det) / np.where(zero_col, 1.0, prod)
    bad = zero_col | (ratio < SINGULAR_TOL)
    if np.any(bad):
        i = np.unravel_index(np.argmax(bad), bad.shape) if bad.ndim else ()
        rank = int(np.linalg.matrix_rank(A[i]))
        if rank == 3:  # numerically rank 3, but too close to singular to trust
            raise ValueError(
                "expected an invertible matrix to orthonormalize, got a nearly singular one: "
                f"|det| / (product of column lengths) = {float(np.asarray(ratio)[i]):.3g} < "
                f"{SINGULAR_TOL:g} (det = {float(det[i]):.3g}): its columns nearly lie in a "
                "plane, so the nearest rotation is decided by round-off"
            )
        raise ValueError(
            "expected an invertible matrix to orthonormalize, got a singular one "
            f"(rank {rank} < 3, det = {float(det[i]):.3g}): its columns do not span 3D, "
            "so no rotation is 'nearest' (e.g. FIGURE 19's averaged matrix "
            "[[0,0,0],[0,1,0],[0,0,0]])"
        )


#: Column order of each trusted axis: (trusted, second, third), cyclic x → y → z.
_ORDER = {"x": (0, 1, 2), "y": (1, 2, 0), "z": (2, 0, 1)}


def _book(A: np.ndarray, trust: str = "z") -> np.ndarray:
    # FIGURE 18, Parent's method: trust the z column (the direction the object
    # faces), rebuild x from y x z, then y from z x x. Columns are the images of
    # the axes (EQ 15/16). trust="x" / "y" is the same with the axes renamed
    # cyclically (x trusted: y = unit(z × x), z = x × y).
    t, a, b = _ORDER[trust]  # for z: t = z, a = x, b = y
    z = A[..., :, t]
    z = z / np.linalg.norm(z, axis=-1, keepdims=True)
    x = np.cross(A[..., :, b], z)
    x = x / np.linalg.norm(x, axis=-1, keepdims=True)
    y = np.cross(z, x)  # already unit: z and x are unit and perpendicular
    out = np.empty_like(A)
    out[..., :, t], out[..., :, a], out[..., :, b] = z, x, y
    return out


def _gram_schmidt(A: np.ndarray, trust: str = "x") -> np.ndarray:
    # Gram–Schmidt (FIGURE 18's other classic): keep the trusted column's direction,
    # take the next column (cyclic order) minus its part along the first, then the
    # last minus its parts along both; normalise each. For a nearly-rotation the
    # result is right-handed; a left-handed input gets its last column flipped.
    t, a, b = _ORDER[trust]
    e1 = A[..., :, t] / np.linalg.norm(A[..., :, t], axis=-1, keepdims=True)
    v = A[..., :, a]
    e2 = v - np.sum(v * e1, axis=-1, keepdims=True) * e1
    e2 = e2 / np.linalg.norm(e2, axis=-1, keepdims=True)
    w = A[..., :, b]
    e3 = w - np.sum(w * e1, axis=-1, keepdims=True) * e1 - np.sum(w * e2, axis=-1, keepdims=True) * e2
    e3 = e3 / np.linalg.norm(e3, axis=-1, keepdims=True)
    e3 = e3 * np.sign(np.sum(np.cross(e1, e2) * e3, axis=-1, keepdims=True))
    out = np.empty_like(A)
    out[..., :, t], out[..., :, a], out[..., :, b] = e1, e2, e3
    return out


def _svd(A: np.ndarray) -> np.ndarray:
    # Polar decomposition A = (U Vt)(V S Vt); U Vt is the nearest orthogonal
    # matrix. If it is a reflection, flip the last singular direction: that is
    # the nearest *rotation* (Kabsch / orthogonal Procrustes).
    U, _, Vt = np.linalg.svd(A)
    d = np.sign(np.linalg.det(U @ Vt))
    U = U.copy()
    U[..., :, 2] *= d[..., None]
    return U @ Vt


def orthonormalize(R, method: str = "book", trust: str | None = None) -> np.ndarray:
    """A rotation matrix close to ``R`` (FIGURE 18).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3) or (..., 4, 4)
        Nearly-rotation matrices (e.g. after many incremental updates, FIGURE 16).
        For 4×4 input only the upper-left 3×3 block is changed; the translation
        column and the bottom row are kept as they are.
    method : {"book", "gram-schmidt", "svd"}
        ``"book"``: Parent's cross-product method. The **z column is trusted**
        (only normalised); then ``x = unit(y × z)`` and ``y = z × x``. Cheap,
        right-handed by construction, but the error is pushed into x and y.
        ``"gram-schmidt"``: keep the trusted column's direction (default x),
        subtract from the next column (cyclic order) its part along the first,
        from the last its parts along both, normalise each. The book's method is
        Gram–Schmidt in the order z, y (then x by a cross product): the two
        differ in which axis they trust.
        ``"svd"``: the polar factor ``U Vᵀ`` of ``R = U S Vᵀ``, with the sign of
        the last column of ``U`` fixed so ``det = +1``: the rotation nearest to
        ``R`` in the Frobenius norm (treats all axes alike).
    trust : {"x", "y", "z"}, optional
        The column whose direction is kept: default ``"z"`` for ``"book"``,
        ``"x"`` for ``"gram-schmidt"`` (the classic order x, y, z). Not used by
        ``"svd"``, which trusts no axis.

    Returns
    -------
    ndarray, same shape as ``R``
        Orthonormal with determinant +1. Idempotent: a rotation comes back
        unchanged (to round-off).

    Raises
    ------
    ValueError
        Wrong shape, non-finite entries, an unknown ``method``, or a singular
        (rank-deficient) matrix.
    """
    a = _as_3_or_4(R)
    if not isinstance(method, str) or method not in ("book", "gram-schmidt", "svd"):
        raise ValueError(f"expected method 'book', 'gram-schmidt' or 'svd', got {method!r}")
    if trust is None:
        trust = "x" if method == "gram-schmidt" else "z"
    if not isinstance(trust, str) or trust not in _ORDER:
        raise ValueError(f"expected trust 'x', 'y' or 'z' (the column kept), got {trust!r}")
    A = a[..., :3, :3]
    # The result does not depend on a positive scale: scale each matrix to entries
    # of at most 1, so column lengths, cross products and det neither overflow nor underflow.
    m = np.abs(A).max(axis=(-2, -1), keepdims=True)
    if np.any((m > 1e100) | (m < 1e-100)):
        A = A / np.where(m > 0, m, 1.0)
    _check_invertible(A)
    if method == "svd":
        Q = _svd(A)
    else:
        Q = (_book if method == "book" else _gram_schmidt)(A, trust)
    if a.shape[-1] == 3:
        return Q
    out = a.copy()
    out[..., :3, :3] = Q
    return out


class RotationDrift(NamedTuple):
    """How far a matrix is from a rotation (no EQ: a diagnostic for FIGURE 16).

    Attributes
    ----------
    orthogonality : float or ndarray
        ``max |RᵀR − I|`` over the entries (0 for a rotation).
    determinant : float or ndarray
        ``|det R − 1|`` (0 for a rotation; about 2 for a reflection).
    """

    orthogonality: float | np.ndarray
    determinant: float | np.ndarray


def rotation_drift(R) -> RotationDrift:
    """Drift diagnostics ``(max |RᵀR − I|, |det R − 1|)`` (FIGURE 16, FIGURE 18).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3) or (..., 4, 4)
        For 4×4 input the upper-left 3×3 block is measured.

    Returns
    -------
    RotationDrift
        Named tuple ``(orthogonality, determinant)``; plain floats for one
        matrix, arrays of the leading shape for a stack.
    """
    A = _as_3_or_4(R)[..., :3, :3]
    with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused just below
        RtR = np.swapaxes(A, -1, -2) @ A
        ortho = np.abs(RtR - np.eye(3)).max(axis=(-2, -1))
        det = np.abs(np.linalg.det(A) - 1.0)
    finite_result(ortho, "rotation_drift (RᵀR)", A)
    finite_result(det, "rotation_drift (det R)", A)
    if A.ndim == 2:
        return RotationDrift(float(ortho), float(det))
    return RotationDrift(ortho, det)
