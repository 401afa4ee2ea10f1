"""Controllers: the state behind a scene, with the math and no widgets (GUIDE §5).

A controller holds named float parameters, validates every change (a bad value
raises ``ValueError`` and leaves the state as it was), and exposes the
resulting 4x4 :attr:`Controller.matrix`. Widgets only call :meth:`set`, so tests
drive a controller directly or through its sliders and assert on ``.matrix``.

Angles are radians here (sliders convert from degrees). The math is the
core's (``fixed_angles_matrix``, ``rotate_axis``, ``translate``);
``rot_x/rot_y/rot_z`` are the core's ``rotate_x/y/z`` (4x4).
"""

from __future__ import annotations

import numpy as np

import graphics_transforms as _gt
from graphics_transforms import rotate_x as rot_x, rotate_y as rot_y, rotate_z as rot_z

__all__ = ["Controller", "FixedAnglesController", "AxisAngleController", "MatrixController",
           "rot_x", "rot_y", "rot_z", "axis_angle_matrix"]


def axis_angle_matrix(axis, angle: float) -> np.ndarray:
    """4x4 rotation by ``angle`` about ``axis`` (the core's ``rotate_axis``).

    A zero axis raises ``ValueError`` naming the problem (no NaN).
    """
    a = np.asarray(axis, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)) or np.linalg.norm(a) < 1e-12:
        raise ValueError(f"expected a non-zero rotation axis (x, y, z), got {axis!r}: "
                         "an axis of length 0 has no direction")
    return _gt.rotate_axis(a, angle)


class Controller:
    """Base: named float parameters -> a 4x4 matrix.

    Subclasses list their parameters in ``defaults`` and implement
    :meth:`compute`. ``set(**changes)`` validates, recomputes and returns the
    new matrix; on error nothing changes.
    """

    defaults: dict[str, float] = {}

    def __init__(self, **params):
        self.params = {k: float(v) for k, v in self.defaults.items()}
        self._matrix = np.eye(4)
        self.set(**params)

    def set(self, **changes) -> np.ndarray:
        unknown = set(changes) - set(self.params)
        if unknown:
            raise ValueError(f"expected parameters among {sorted(self.params)}, got {sorted(unknown)}")
        new = dict(self.params)
        for k, v in changes.items():
            try:
                f = float(v)
            except (TypeError, ValueError):
                raise ValueError(f"expected a number for {k}, got {v!r}") from None
            if not np.isfinite(f):
                raise ValueError(f"expected a finite number for {k}, got {v!r}")
            new[k] = f
        M = np.asarray(self.compute(**new), dtype=float)
        if M.shape != (4, 4) or not np.all(np.isfinite(M)):
            raise ValueError(f"{type(self).__name__} produced a non-finite or non-4x4 matrix "
                             f"for {new}")
        self.params, self._matrix = new, M
        return M.copy()

    def compute(self, **params) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    @property
    def matrix(self) -> np.ndarray:
        """The current 4x4 matrix (a copy)."""
        return self._matrix.copy()

    @property
    def rotation(self) -> np.ndarray:
        """The upper-left 3x3 block."""
        return self._matrix[:3, :3].copy()

    def __repr__(self) -> str:
        p = ", ".join(f"{k}={v:.4g}" for k, v in self.params.items())
        return f"{type(self).__name__}({p})"


class FixedAnglesController(Controller):
    """Fixed angles (x, y, z) in radians: ``M = T · Rz(z) · Ry(y) · Rx(x)``.

    Rotation about the fixed x axis first, then y, then z (Parent's fixed-angle
    order, FIGURE 23; equal to Euler angles z-y-x, EQ 19). For the aircraft
    (nose +z, up +y): x is pitch, y is yaw, z is roll. ``y = ±90°`` is the
    gimbal-lock configuration (x and z turn about the same world axis).
    Optional translation ``tx, ty, tz``.
    """

    defaults = {"x": 0.0, "y": 0.0, "z": 0.0, "tx": 0.0, "ty": 0.0, "tz": 0.0}

    def compute(self, x, y, z, tx, ty, tz):
        M = _gt.translate(tx, ty, tz)
        M[:3, :3] = _gt.fixed_angles_matrix(x, y, z)  # EQ 12-14: Rz(z) Ry(y) Rx(x)
        return M


class AxisAngleController(Controller):
    """Rotation by ``angle`` (radians) about the axis ``(ax, ay, az)`` (any length > 0)."""

    defaults = {"ax": 0.0, "ay": 1.0, "az": 0.0, "angle": 0.0}

    def compute(self, ax, ay, az, angle):
        return axis_angle_matrix((ax, ay, az), angle)

    @property
    def axis(self) -> np.ndarray:
        a = np.array([self.params[k] for k in ("ax", "ay", "az")])
        return a / np.linalg.norm(a)


class MatrixController(Controller):
    """Any matrix function of named parameters: ``MatrixController(fn, a=0, b=1)``.

    ``fn(**params)`` must return a 4x4 (or 3x3, embedded) array; typically a
    product of core functions, e.g. ``lambda t: translate(...) @ rotate_y(t)``.
    """

    def __init__(self, fn, **params):
        if not callable(fn):
            raise ValueError(f"expected a callable returning a 4x4 matrix, got {fn!r}")
        self._fn = fn
        self.defaults = {k: float(v) for k, v in params.items()}
        super().__init__()

    def compute(self, **params):
        M = np.asarray(self._fn(**params), dtype=float)
        if M.shape == (3, 3):
            b = np.eye(4)
            b[:3, :3] = M
            M = b
        return M
