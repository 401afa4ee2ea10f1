"""Input checking shared by every core module (no EQ: plumbing).

Every public function of the core converts its inputs through these helpers, so
bad input fails early with a ``ValueError`` that says what was expected and what
arrived, e.g. ``expected R of shape (..., 3, 3), got (4, 4)``, rather than as a
NaN or a traceback from deep inside numpy.

The rules, in one place:

- **Numbers** (:func:`as_float_array` and everything built on it): real numbers
  only. Refused, with what arrived named: ``None``; strings, even numeric ones
  (``"1.5"``); complex numbers (their imaginary part would be dropped); bools
  and bool arrays; object arrays and ragged lists (the first offending element is
  named: ``None at index (1,)``); Python ints too large for a float
  (``10**400``); dates; NaN and ±inf.
- **Shapes**: trailing dimensions are checked (:func:`as_stack`); leading
  dimensions of several arguments must broadcast, and :func:`broadcast_shapes`
  says which arguments disagree (never numpy's own broadcast text).
- **Scalars, tolerances, flags, stack shapes, choices**: :func:`as_scalar`,
  :func:`as_tolerance` (finite, ``>= 0``, one number), :func:`as_flag` (``True``
  or ``False`` only: ``"False"`` is a string, not a flag), :func:`as_shape`,
  :func:`as_choice`.
- **Norms** never overflow or underflow: :func:`vector_norm` and
  :func:`unit_vectors` scale by the largest component when the plain formula
  would (``|(1e308, 1e308, 0)|`` is ``1.41e308``, not inf).
- **No inf/NaN out of finite input**: where finite input can overflow (products,
  extrapolation), the result goes through :func:`finite_result`, which refuses
  it with the reason instead of returning inf.
- **Singular matrices** are refused by :func:`inverse` with a sentence, not
  numpy's bare ``LinAlgError``.

The checks read each large input at most once and allocate nothing as large
as the input (:func:`all_finite` uses one BLAS dot product).
"""

from __future__ import annotations

import functools
import numbers

import numpy as np

__all__: list[str] = []  # private module

#: Tolerance used to decide whether a matrix is a rotation (``RᵀR = I``, det +1).
ROTATION_ATOL = 1e-6
#: Norms below this count as zero (zero-length axes, zero quaternions).
ZERO_NORM = 1e-12
#: Largest finite float.
FLOAT_MAX = float(np.finfo(float).max)
#: Largest number of float64 entries a function builds from a ``shape`` argument
#: (identity stacks): 2**30 numbers, 8 GiB. Bigger would exhaust the machine.
MAX_BUILT_NUMBERS = 2**30
#: Arrays smaller than this are checked with plain ``np.isfinite``.
_SMALL = 4096


def _shape_str(tail: tuple[int, ...], allow_stack: bool = True) -> str:
    inner = ", ".join(str(n) for n in tail)
    if allow_stack:
        return f"(..., {inner})"
    return f"({inner}{',' if len(tail) == 1 else ''})"


def _short_repr(x, limit: int = 60) -> str:
    try:
        r = repr(x)
    except Exception:  # noqa: BLE001  a repr that fails still deserves a message
        r = f"<{type(x).__name__}>"
    return r if len(r) <= limit else r[: limit - 3] + "..."


def _big_int(x: int) -> str:
    digits = int(abs(x).bit_length() * 0.30103) + 1
    return f"an integer too large for a float (about 10**{digits - 1}; floats stop at 1.8e308)"


def _describe_item(x) -> str | None:
    """None if ``x`` is a real number a float can hold, else what it is."""
    if x is None:
        return "None"
    if isinstance(x, (bool, np.bool_)):
        return f"a bool ({bool(x)!r})"
    if isinstance(x, (int, np.integer)):
        try:
            float(x)
        except OverflowError:
            return _big_int(int(x))
        return None
    if isinstance(x, (float, np.floating)):
        if isinstance(x, np.floating) and np.dtype(type(x)).itemsize > 8:
            if np.isfinite(x) and abs(x) > FLOAT_MAX:
                return f"a {type(x).__name__} too large for a float64 ({x!r})"
        return None
    if isinstance(x, (complex, np.complexfloating)):
        return f"a complex number {x!r} (the imaginary part would be lost)"
    if isinstance(x, (str, bytes)):
        return f"a string {_short_repr(x)} (a number in quotes is text, not a number)"
    if isinstance(x, numbers.Real):  # Fraction and friends
        try:
            float(x)
        except (OverflowError, ValueError, TypeError):
            return f"a {type(x).__name__} too large for a float"
        return None
    return f"{type(x).__name__} {_short_repr(x)}"


def real_array(x) -> tuple[np.ndarray | None, str | None]:
    """``(float array, None)`` for real numeric input, else ``(None, what arrived)``.

    The float array may be ``x`` itself (a float64 ndarray is not copied): never
    write into it. No finiteness check here (see :func:`as_float_array`).
    """
    if isinstance(x, np.ndarray):
        a = x
    else:
        t = type(x)
        if t is float:
            return np.asarray(x, dtype=float), None
        if t is int:
            try:
                return np.asarray(float(x)), None
            except OverflowError:
                return None, _big_int(x)
        if x is None or isinstance(x, (str, bytes, bool, complex, np.bool_, np.complexfloating)):
            return None, _describe_item(x)
        try:
            a = np.asarray(x)
        except (ValueError, TypeError, OverflowError, RecursionError):
            return None, (
                f"a {type(x).__name__} that is not a rectangular array of numbers "
                f"(rows of different lengths?)"
            )
    kind = a.dtype.kind
    if kind == "f":
        if a.dtype.itemsize > 8:  # longdouble: may hold values a float64 cannot
            with np.errstate(over="ignore", invalid="ignore"):
                too_big = np.isfinite(a) & (np.abs(a) > FLOAT_MAX)
            if np.any(too_big):
                return None, f"values too large for a float64 ({a[too_big].ravel()[0]!r})"
        return np.asarray(a, dtype=float), None
    if kind in "iu":
        return np.asarray(a, dtype=float), None  # a base-class copy (np.matrix stays out)
    shape = "" if a.ndim == 0 else f" of shape {a.shape}"
    if kind == "b":
        if a.ndim == 0:
            return None, f"a bool ({bool(a)!r})"
        return None, f"an array of bools (True/False){shape}"
    if kind == "c":
        if a.ndim == 0:
            return None, f"a complex number {a.item()!r} (the imaginary part would be lost)"
        return None, f"complex numbers{shape} (the imaginary part would be lost)"
    if kind in "US":
        first = a.item() if a.ndim == 0 else (a.flat[0].item() if a.size else "")
        return None, (
            f"text{shape} ({_short_repr(first)}; a number in quotes is text, not a number)"
        )
    if kind == "O":
        for idx, item in np.ndenumerate(a):
            what = _describe_item(item)
            if what is not None:
                where = f" at index {idx} of a sequence{shape}" if a.ndim else ""
                return None, what + where
        try:
            return np.asarray(a, dtype=float), None
        except (ValueError, TypeError, OverflowError) as exc:  # pragma: no cover - defensive
            return None, f"an object array{shape} that is not numeric ({exc})"
    if kind in "mM":
        return None, f"dates or times (dtype {a.dtype}){shape}"
    return None, f"an array of dtype {a.dtype}{shape}"


def all_finite(a: np.ndarray) -> bool:
    """Whether every entry of the float array ``a`` is finite, cheaply.

    Large contiguous arrays use one BLAS dot product ``a•a``: it is finite only
    if every entry is (NaN and ±inf propagate), reads ``a`` once and allocates
    nothing. When ``a•a`` overflows (entries beyond ~1e154) the exact
    ``np.isfinite`` test decides.
    """
    if a.size < _SMALL or not (a.flags.c_contiguous or a.flags.f_contiguous):
        return bool(np.isfinite(a).all())
    flat = a.ravel(order="K")  # a view: the array is contiguous
    with np.errstate(over="ignore", invalid="ignore"):
        s = np.dot(flat, flat)
    return bool(np.isfinite(s)) or bool(np.isfinite(a).all())


def _first_non_finite(a: np.ndarray):
    if a.ndim == 0:
        return float(a)
    return float(a[~np.isfinite(a)].ravel()[0])


def quiet_overflow(fn):
    """Decorator: run ``fn`` with numpy's overflow/invalid/divide warnings off.

    For functions that refuse an overflow themselves (with :func:`finite_result`):
    numpy's RuntimeWarning would only repeat it. A fresh ``np.errstate`` per call,
    so nested and concurrent calls are safe on every numpy version.
    """
    @functools.wraps(fn)
    def inner(*args, **kwargs):
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            return fn(*args, **kwargs)
    return inner


def as_float_array(x, name: str) -> np.ndarray:
    """Float array of real, finite numbers, any shape; refuses everything else.

    See the module docstring for what is refused. The result may be ``x``
    itself: never write into it.
    """
    a, what = real_array(x)
    if a is None:
        raise ValueError(
            f"expected {name} to be numeric (a real number or an array of real numbers), "
            f"got {what}"
        )
    if not all_finite(a):
        raise ValueError(
            f"expected finite values in {name}, got {_first_non_finite(a)} (shape {a.shape})"
        )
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


def as_square_matrices(x, name: str, sizes: tuple[int, ...] = (3, 4)) -> np.ndarray:
    """Float array of shape ``(..., n, n)`` with ``n`` one of ``sizes``."""
    a = as_float_array(x, name)
    if a.ndim < 2 or a.shape[-1] != a.shape[-2] or a.shape[-1] not in sizes:
        alts = " or ".join(_shape_str((n, n)) for n in sorted(sizes, reverse=True))
        raise ValueError(f"expected {name} of shape {alts}, got {a.shape}")
    return a


def as_angles(x, name: str = "angle") -> np.ndarray:
    """Float array of angles in radians, any shape (a scalar gives a 0-d array)."""
    return as_float_array(x, name)


def as_scalar(x, name: str) -> float:
    """One real, finite number (a 0-d array is fine, a length-1 array is not)."""
    a = as_float_array(x, name)
    if a.ndim != 0:
        raise ValueError(f"expected {name} to be a single number, got an array of shape {a.shape}")
    return float(a)


def as_tolerance(x, name: str = "atol") -> float:
    """A tolerance: one real, finite number ``>= 0``."""
    if x is None:
        raise ValueError(f"expected {name} to be a tolerance (a number >= 0), got None")
    a, what = real_array(x)
    if a is not None and a.ndim == 0 and not np.isfinite(a):
        raise ValueError(f"expected {name} to be a tolerance (a finite number >= 0), got {float(a)}")
    t = as_scalar(x, name)
    if t < 0:
        raise ValueError(f"expected {name} to be a tolerance (a number >= 0), got {t:g}")
    return t


def as_flag(x, name: str) -> bool:
    """``True`` or ``False`` (a Python or numpy bool); anything else is refused.

    ``"False"`` is a non-empty string, hence truthy: refusing it keeps
    ``shortest="False"`` from silently meaning True.
    """
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    raise ValueError(f"expected {name} to be True or False, got {_short_repr(x)}")


def as_int(x, name: str, minimum: int | None = None) -> int:
    """One whole number (int, numpy integer or a 0-d integer array), not a bool."""
    ok = isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_))
    if not ok and isinstance(x, np.ndarray) and x.ndim == 0 and x.dtype.kind in "iu":
        x, ok = x.item(), True
    if not ok:
        raise ValueError(f"expected {name} to be a whole number (an int), got {_short_repr(x)}")
    x = int(x)
    if minimum is not None and x < minimum:
        raise ValueError(f"expected {name} >= {minimum}, got {x}")
    return x


def as_shape(shape, name: str = "shape", item_numbers: int = 1) -> tuple[int, ...]:
    """A stack shape: an int or a sequence of ints, each ``>= 0``.

    ``item_numbers`` is how many floats each item of the stack holds (16 for a
    4×4); a shape whose result would exceed :data:`MAX_BUILT_NUMBERS` is refused
    rather than exhausting the machine.
    """
    if isinstance(shape, np.ndarray) and shape.ndim == 0:
        dims = (as_int(shape, name, 0),)
    elif isinstance(shape, (int, np.integer, bool, np.bool_)):
        dims = (as_int(shape, name, 0),)
    elif isinstance(shape, (tuple, list, np.ndarray)):
        dims = tuple(as_int(n, f"every entry of {name}", 0) for n in shape)
    else:
        raise ValueError(
            f"expected {name} to be an int or a tuple of ints, got {_short_repr(shape)}"
        )
    total = item_numbers
    for n in dims:
        total *= n
    if total > MAX_BUILT_NUMBERS:
        raise ValueError(
            f"expected a {name} whose result fits in memory (at most {MAX_BUILT_NUMBERS:.3g} "
            f"numbers), got {dims}, which needs {total:.3g}"
        )
    return dims


def as_choice(x, name: str, choices: tuple[str, ...]) -> str:
    """One of the strings ``choices``."""
    if isinstance(x, str) and x in choices:
        return x
    alts = " or ".join(repr(c) for c in choices)
    raise ValueError(f"expected {name} to be {alts}, got {_short_repr(x)}")


def broadcast_shapes(*named: tuple[str, tuple[int, ...]], tails: dict | None = None) -> tuple:
    """Broadcast the leading (stack) shapes of named arguments, or say which disagree.

    ``named`` is ``(name, stack_shape)`` pairs; ``tails`` optionally maps a name
    to the item shape it carries, only for the message (``q (..., 4)``).
    """
    try:
        return np.broadcast_shapes(*(shape for _, shape in named))
    except ValueError:
        tails = tails or {}
        parts = []
        for name, shape in named:
            tail = tails.get(name, ())
            parts.append(f"{name} {tuple(shape) + tuple(tail)}")
        names = ", ".join(n for n, _ in named[:-1]) + " and " + named[-1][0]
        raise ValueError(
            f"expected {names} whose stacks (leading dimensions) broadcast together, "
            f"got {', '.join(parts)}"
        ) from None


def vector_norm(v: np.ndarray, keepdims: bool = False) -> np.ndarray:
    """Euclidean norm over the last axis that neither overflows nor underflows.

    The plain ``sqrt(v•v)`` is used where it is exact enough; vectors whose
    squares would overflow (entries beyond ~1e154) or underflow are scaled by
    their largest component first. The result is inf only when the norm itself
    is beyond the largest float.
    """
    n = np.sqrt(np.einsum("...i,...i->...", v, v))  # einsum raises no FP warnings
    if _plain_ok(n):
        return n[..., None] if keepdims else n
    redo = ~((n < 1e150) & (n > 1e-150))
    if np.any(redo):  # rare: scale by the largest component, then take the norm
        m = np.abs(v).max(axis=-1)
        vs = v / np.where(m > 0, m, 1.0)[..., None]
        with np.errstate(over="ignore"):
            scaled = m * np.sqrt(np.einsum("...i,...i->...", vs, vs))
        n = np.where(redo, scaled, n)
    return n[..., None] if keepdims else n


def _plain_ok(n: np.ndarray) -> bool:
    """Whether every norm in ``n`` is one the plain formula gets right (1e-150 .. 1e150)."""
    if n.ndim == 0:
        return 1e-150 < float(n) < 1e150
    return bool(n.size == 0 or ((n > 1e-150) & (n < 1e150)).all())


def normalize_rows(v: np.ndarray, n: np.ndarray | None = None) -> np.ndarray:
    """``v / |v|`` over the last axis, scaled so huge or tiny vectors stay exact.

    ``n`` is :func:`vector_norm` ``(v)`` if already known. Zero vectors give zeros.
    """
    if n is None:
        n = vector_norm(v)
    n = np.asarray(n)
    if _plain_ok(n):
        return v / n[..., None]
    m = np.abs(v).max(axis=-1, keepdims=True)
    vs = v / np.where(m > 0, m, 1.0)
    ns = np.sqrt(np.einsum("...i,...i->...", vs, vs))[..., None]
    return vs / np.where(ns > 0, ns, 1.0)


def unit_vectors(x, name: str, n: int = 3) -> np.ndarray:
    """Normalise vectors of shape ``(..., n)``; a zero-length one is an error."""
    v = as_vectors(x, name, n)
    norm = vector_norm(v)
    if np.any(norm < ZERO_NORM):
        raise ValueError(
            f"expected a non-zero {name}, got length {float(norm.min()):.3g}: "
            f"a direction needs a non-zero vector"
        )
    return normalize_rows(v, norm)


def finite_result(out: np.ndarray, what: str, *inputs: np.ndarray) -> np.ndarray:
    """Return ``out`` if it is finite, else refuse: finite input overflowed.

    ``what`` names the computation ("compose(M1, M2)"); ``inputs`` are the
    (finite) arrays it came from, for the size quoted in the message.
    """
    if all_finite(out):
        return out
    big = max((float(np.abs(a).max()) for a in inputs if np.size(a)), default=float("nan"))
    size = f" (inputs up to {big:.3g} in magnitude)" if np.isfinite(big) else ""
    raise ValueError(
        f"expected inputs whose result fits in a float, got an overflow in {what}{size}: "
        f"the result would be beyond ±1.8e308; rescale the inputs"
    )


def inverse(M: np.ndarray, name: str) -> np.ndarray:
    """``np.linalg.inv`` of a stack, refusing singular matrices with a sentence."""
    with np.errstate(all="ignore"):
        try:
            inv = np.linalg.inv(M)
        except np.linalg.LinAlgError:
            inv = None
    if inv is None or not all_finite(inv):
        raise ValueError(
            f"expected {name} to be an invertible matrix, got a singular one "
            f"(det = 0 or numerically so): it has no inverse, so this cannot be undone"
        )
    return inv


def rotation_error(R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``max |RᵀR − I|`` and ``det R`` for a stack of 3×3 matrices."""
    eye = np.eye(3)
    with np.errstate(over="ignore", invalid="ignore"):
        RtR = np.swapaxes(R, -1, -2) @ R
        ortho = np.abs(RtR - eye).max(axis=(-2, -1))
        det = np.linalg.det(R)
    return ortho, det


def check_rotation(R: np.ndarray, name: str = "R", atol: float = ROTATION_ATOL) -> None:
    """Raise unless every matrix of the stack is a rotation (orthonormal, det +1)."""
    ortho, det = rotation_error(R)
    bad = ~((ortho <= atol) & (np.abs(det - 1.0) <= atol))
    if np.any(bad):
        i = np.unravel_index(np.argmax(bad), bad.shape) if bad.ndim else ()
        o, d = float(np.asarray(ortho)[i]), float(np.asarray(det)[i])
        if not (np.isfinite(o) and np.isfinite(d)):
            big = float(np.abs(R[i]).max())
            raise ValueError(
                f"expected {name} to be a rotation matrix (RᵀR = I, det = +1), got one "
                f"that is not orthonormal: entries up to {big:.3g} (a rotation's are at most 1)"
            )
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
    norm = vector_norm(q)
    if np.any(norm < ZERO_NORM):
        raise ValueError(
            f"expected a non-zero quaternion {name} = [s, x, y, z], got norm "
            f"{float(norm.min()):.3g}"
        )
    return normalize_rows(q, norm) if normalize else q


#: The one rule for interpolation parameters outside [0, 1], quoted by every
#: interpolating function's docstring.
EXTRAPOLATION_RULE = (
    "values outside [0, 1] extrapolate along the same path (no clamping); a value so "
    "large that the result overflows is refused"
)

