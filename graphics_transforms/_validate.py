"""Input checking shared by every core module.

Every public function of the core converts its inputs through these helpers, so
bad input fails early with a ``ValueError`` that says what was expected and what
arrived, e.g. ``expected R of shape (..., 3, 3), got (4, 4)``, rather than as a
NaN or a traceback from deep inside numpy.
"""

from __future__ import annotations

import numpy as np

__all__: list[str] = []  # private module

#: Tolerance used to decide whether a matrix is a rotation (``RᵀR = I``, det +1).
ROTATION_ATOL = 1e-6
#: Norms below this count as zero (zero-length axes, zero quaternions).
ZERO_NORM = 1e-12


def _shape_str(tail: tuple[int, ...], allow_stack: bool = True) -> str:
    inner = ", ".join(str(n) for n in tail)
    if allow_stack:
        return f"(..., {inner})"
    return f"({inner}{',' if len(tail) == 1 else ''})"


def as_float_array(x, name: str) -> np.ndarray:
    """``np.asarray(x, float)`` that refuses non-numeric and non-finite input."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(
            f"expected {name} to be numeric (a number or an array of numbers), "
            f"got {type(x).__name__}: {x!r}"
        ) from exc
    if not np.all(np.isfinite(a)):
        bad = a[~np.isfinite(a)].ravel()[0] if a.ndim else a
        raise ValueError(f"expected finite values in {name}, got {bad} (shape {a.shape})")
    return a


def as_stack(x, tail: tuple[int, ...], name: str) -> np.ndarray:
    """Float array whose trailing dimensions are exactly ``tail``.

    Leading dimensions (a stack) are allowed and kept.
    """
    a = as_float_array(x, name)
    if a.ndim < len(tail) or a.shape[a.ndim - len(tail):] != tuple(tail):
        raise ValueError(
            f"expected {name} of shape {_shape_str(tail)}, got {a.shape}"
        )
    return a


def as_vectors(x, name: str, n: int = 3) -> np.ndarray:
    """Float array of shape ``(..., n)``."""
    return as_stack(x, (n,), name)


def as_matrices(x, name: str, n: int = 3) -> np.ndarray:
    """Float array of shape ``(..., n, n)``."""
    return as_stack(x, (n, n), name)


def as_angles(x, name: str = "angle") -> np.ndarray:
    """Float array of angles in radians, any shape (a scalar gives a 0-d array)."""
    return as_float_array(x, name)


def unit_vectors(x, name: str, n: int = 3) -> np.ndarray:
    """Normalise vectors of shape ``(..., n)``; a zero-length one is an error."""
    v = as_vectors(x, name, n)
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(norm < ZERO_NORM):
        raise ValueError(
            f"expected a non-zero {name}, got length {float(norm.min()):.3g}: "
            f"a direction needs a non-zero vector"
        )
    return v / norm


def rotation_error(R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``max |RᵀR − I|`` and ``det R`` for a stack of 3×3 matrices."""
    eye = np.eye(3)
    RtR = np.swapaxes(R, -1, -2) @ R
    ortho = np.abs(RtR - eye).max(axis=(-2, -1))
    return ortho, np.linalg.det(R)


def check_rotation(R: np.ndarray, name: str = "R", atol: float = ROTATION_ATOL) -> None:
    """Raise unless every matrix of the stack is a rotation (orthonormal, det +1)."""
    ortho, det = rotation_error(R)
    bad = (ortho > atol) | (np.abs(det - 1.0) > atol)
    if np.any(bad):
        i = np.unravel_index(np.argmax(bad), bad.shape) if bad.ndim else ()
        o, d = float(np.asarray(ortho)[i]), float(np.asarray(det)[i])
        what = "a reflection (det -1)" if d < 0 else "not orthonormal"
        raise ValueError(
            f"expected {name} to be a rotation matrix (RᵀR = I, det = +1), got one "
            f"that is {what}: max |RᵀR - I| = {o:.3g}, det = {d:.6g}"
        )


def as_rotation_matrices(x, name: str = "R", atol: float = ROTATION_ATOL) -> np.ndarray:
    """Float array of shape ``(..., 3, 3)``, each a rotation matrix.

    A 4×4 homogeneous matrix is *not* accepted here: pass ``M[..., :3, :3]``.
    """
    R = as_matrices(x, name, 3)
    check_rotation(R, name, atol)
    return R


def as_quaternions(x, name: str = "q", normalize: bool = False) -> np.ndarray:
    """Float array of shape ``(..., 4)`` ``[s, x, y, z]``; zero quaternions refused."""
    q = as_vectors(x, name, 4)
    norm = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(norm < ZERO_NORM):
        raise ValueError(
            f"expected a non-zero quaternion {name} = [s, x, y, z], got norm "
            f"{float(norm.min()):.3g}"
        )
    return q / norm if normalize else q
