"""Bring a drifted matrix back to a rotation (FIGURE 16, FIGURE 18).

Updating a rotation matrix incrementally (FIGURE 16: ``R = R·Rdy`` every frame)
lets round-off accumulate: the columns stop being unit length and
perpendicular, and the object slowly shears and grows. :func:`rotation_drift`
measures how far a matrix has drifted; :func:`orthonormalize` replaces it by a
nearby rotation, either the book's cross-product method or the nearest rotation
in the Frobenius norm (SVD / polar decomposition).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ._validate import ZERO_NORM, as_float_array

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
        raise ValueError(
            "expected an invertible matrix to orthonormalize, got a singular one "
            f"(rank {rank} < 3, det = {float(det[i]):.3g}): its columns do not span 3D, "
            "so no rotation is 'nearest' (e.g. FIGURE 19's averaged matrix "
            "[[0,0,0],[0,1,0],[0,0,0]])"
        )


def _book(A: np.ndarray) -> np.ndarray:
    # FIGURE 18, Parent's method: trust the z column (the direction the object
    # faces), rebuild x from y x z, then y from z x x. Columns are the images of
    # the axes (EQ 15/16).
    z = A[..., :, 2]
    z = z / np.linalg.norm(z, axis=-1, keepdims=True)
    x = np.cross(A[..., :, 1], z)
    x = x / np.linalg.norm(x, axis=-1, keepdims=True)
    y = np.cross(z, x)  # already unit: z and x are unit and perpendicular
    return np.stack([x, y, z], axis=-1)


def _svd(A: np.ndarray) -> np.ndarray:
    # Polar decomposition A = (U Vt)(V S Vt); U Vt is the nearest orthogonal
    # matrix. If it is a reflection, flip the last singular direction: that is
    # the nearest *rotation* (Kabsch / orthogonal Procrustes).
    U, _, Vt = np.linalg.svd(A)
    d = np.sign(np.linalg.det(U @ Vt))
    U = U.copy()
    U[..., :, 2] *= d[..., None]
    return U @ Vt


def orthonormalize(R, method: str = "book") -> np.ndarray:
    """A rotation matrix close to ``R`` (FIGURE 18).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3) or (..., 4, 4)
        Nearly-rotation matrices (e.g. after many incremental updates, FIGURE 16).
        For 4×4 input only the upper-left 3×3 block is changed; the translation
        column and the bottom row are kept as they are.
    method : {"book", "svd"}
        ``"book"``: Parent's cross-product method. The **z column is trusted**
        (only normalised); then ``x = unit(y × z)`` and ``y = z × x``. Cheap,
        right-handed by construction, but the error is pushed into x and y.
        ``"svd"``: the polar factor ``U Vᵀ`` of ``R = U S Vᵀ``, with the sign of
        the last column of ``U`` fixed so ``det = +1``: the rotation nearest to
        ``R`` in the Frobenius norm (treats all axes alike).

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
    if method not in ("book", "svd"):
        raise ValueError(f"expected method 'book' or 'svd', got {method!r}")
    A = a[..., :3, :3]
    _check_invertible(A)
    Q = _book(A) if method == "book" else _svd(A)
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
    RtR = np.swapaxes(A, -1, -2) @ A
    ortho = np.abs(RtR - np.eye(3)).max(axis=(-2, -1))
    det = np.abs(np.linalg.det(A) - 1.0)
    if A.ndim == 2:
        return RotationDrift(float(ortho), float(det))
    return RotationDrift(ortho, det)
