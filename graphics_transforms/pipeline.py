"""The display pipeline: world → eye → clip → NDC → pixels, and back by ray casting.

FIGURE 8 of the book chains the spaces a vertex passes through on its way to
the screen; FIGURE 9 runs the chain backwards: a ray through a pixel is built in
eye space and carried with *inverse* matrices into world and object space,
where it is intersected with the model. This module holds both directions.

Conventions (the default here is ...)
-------------------------------------
- **Eye space** (camera space): the eye at the origin, ``x`` to the right
  (``u``), ``y`` up (``v``) and the camera looking along **−z** (``z = −w``),
  as in OpenGL. A point in front of the camera has ``z_eye < 0``.
- **Clip space / NDC**: OpenGL conventions. :func:`perspective_matrix` maps the
  view frustum to the cube ``[-1, 1]³`` after the perspective divide; the near
  plane goes to ``z_ndc = −1`` and the far plane to ``z_ndc = +1``.
- **Pixels** (image/screen space): ``x`` to the right, **y down**, origin at the
  top-left *corner* of the image, like an image array (row 0 at the top),
  matplotlib's ``imshow`` and a pyvista screenshot. Coordinates are continuous:
  the pixel in column ``i`` and row ``j`` covers ``[i, i+1) × [j, j+1)`` and
  its centre is ``(i + 0.5, j + 0.5)``. Depth is ``z_ndc`` mapped to ``[0, 1]``
  (0 on the near plane, 1 on the far plane).
- Points are column vectors, ``P' = M P`` (EQ 6); points carry ``w = 1`` and
  directions ``w = 0``, so **directions transform without the translation**.

Every function takes one item or a stack (leading dimensions broadcast).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import camera as _camera
from . import transforms as _tf
from ._validate import (
    ZERO_NORM,
    as_flag,
    as_float_array,
    as_int,
    as_matrices,
    as_scalar,
    as_vectors,
    broadcast_shapes,
    finite_result,
    inverse,
    normalize_rows,
    quiet_overflow as _quiet,
    real_array,
    unit_vectors,
    vector_norm,
)


def _stacks(**named):
    """Broadcast the stacks of named arrays (a (..., 3) vector's stack is shape[:-1])."""
    pairs, tails = [], {}
    for name, (a, tail) in named.items():
        pairs.append((name, a.shape[: a.ndim - tail]))
        tails[name] = a.shape[a.ndim - tail:]
    return broadcast_shapes(*pairs, tails=tails)

__all__ = [
    "view_matrix",
    "perspective_matrix",
    "viewport_matrix",
    "Projection",
    "project_points",
    "frustum_corners",
    "ray_from_pixel",
    "ray_to_space",
    "RayHit",
    "ray_sphere_intersect",
    "ray_mesh_intersect",
]


# --------------------------------------------------------------------------- helpers
def _positive(x, name: str, integer: bool = False) -> np.ndarray:
    a = as_float_array(x, name)
    if np.any(a <= 0):
        raise ValueError(f"expected {name} > 0, got {float(a[a <= 0].ravel()[0]) if a.ndim else float(a)}")
    if integer and np.any(a != np.round(a)):
        raise ValueError(f"expected {name} to be a whole number of pixels, got {a}")
    return a


def _hom(M: np.ndarray, X: np.ndarray) -> np.ndarray:
    """``M X`` for stacks of 4×4 matrices and homogeneous 4-vectors (column vectors)."""
    return np.einsum("...ij,...j->...i", M, X)


def _with_w(points: np.ndarray, w: float) -> np.ndarray:
    return np.concatenate([points, np.full(points.shape[:-1] + (1,), w)], axis=-1)


def _affine(M, name: str) -> np.ndarray:
    """A stack of 4×4 matrices whose bottom row is ``[0, 0, 0, 1]``."""
    M = as_matrices(M, name, 4)
    bottom = M[..., 3, :]
    if not np.allclose(bottom, [0.0, 0.0, 0.0, 1.0], atol=1e-9):
        bad = bottom.reshape(-1, 4)[np.argmax(np.abs(bottom - [0, 0, 0, 1]).reshape(-1, 4).max(-1))]
        raise ValueError(
            f"expected {name} to be an affine 4x4 matrix with bottom row [0, 0, 0, 1], got "
            f"bottom row {np.round(bad, 6).tolist()}: a projective matrix does not carry "
            f"rays (directions) between spaces"
        )
    return M


# --------------------------------------------------------------------------- matrices
def view_matrix(eye, coi, up=(0.0, 1.0, 0.0)) -> np.ndarray:
    """World → eye space: the 4x4 matrix built from the camera frame (EQ 1, FIGURE 8).

    The camera frame ``(u, v, w)`` comes from
    :func:`graphics_transforms.camera_frame` (EQ 1 with the sign fixed: ``w`` the
    unit view direction ``COI − EYE``, ``u = unit(w × up)`` to the right,
    ``v = u × w`` up). The view matrix moves the eye to the origin and turns the
    frame onto the axes so that ``u → +x``, ``v → +y`` and ``w → −z``: the camera
    looks along **−z** in eye space (OpenGL's ``gluLookAt``)::

        V = [ u  −u·EYE ]      rows u, v, −w of the rotation part
            [ v  −v·EYE ]
            [−w   w·EYE ]
            [ 0     1   ]

    Parameters
    ----------
    eye, coi : array_like, shape (..., 3)
        Eye position and centre of interest in world space (must differ).
    up : array_like, shape (..., 3), default (0, 1, 0)
        Up hint; must not be parallel to the view direction (looking straight up
        or down with the default hint raises ``ValueError``: pass another hint).

    Returns
    -------
    V : ndarray, shape (..., 4, 4)
        Rigid transform with ``V @ [EYE, 1] = [0, 0, 0, 1]`` and
        ``V @ [COI, 1] = [0, 0, −|COI − EYE|, 1]``.
    """
    eye = as_vectors(eye, "eye")
    coi = as_vectors(coi, "coi")
    up = as_vectors(up, "up")
    _stacks(eye=(eye, 1), coi=(coi, 1), up=(up, 1))
    eye, coi, up = np.broadcast_arrays(eye, coi, up)
    u, v, w = _camera.camera_frame(eye, coi, up)  # EQ 1 (corrected: v = u × w)
    R = np.stack([u, v, -w], axis=-2)  # rows: eye-space axes in world coordinates
    V = np.zeros(eye.shape[:-1] + (4, 4))
    V[..., :3, :3] = R
    with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused just below
        V[..., :3, 3] = -np.einsum("...ij,...j->...i", R, eye)  # move the eye to the origin
    V[..., 3, 3] = 1.0
    finite_result(V, "view_matrix (-R·EYE)", eye)
    return V + 0.0  # + 0.0 turns -0.0 into 0.0 for clean printing


@_quiet
def perspective_matrix(fov_y, aspect, near, far) -> np.ndarray:
    """Eye → clip space: OpenGL's perspective projection (``gluPerspective``), FIGURE 8.

    With ``f = 1 / tan(fov_y / 2)``::

        P = [ f/aspect  0       0                 0          ]
            [ 0         f       0                 0          ]
            [ 0         0   (far+near)/(near−far)  2·far·near/(near−far) ]
            [ 0         0      −1                 0          ]

    The clip coordinate ``w_clip = −z_eye`` is the distance in front of the eye;
    dividing by it (the perspective divide) maps the view frustum (FIGURE 7) to
    the NDC cube ``[-1, 1]³``, near plane to ``z_ndc = −1``, far plane to ``+1``.

    Parameters
    ----------
    fov_y : float or array_like
        Vertical field of view in **radians**, ``0 < fov_y < π``.
    aspect : float or array_like
        Width / height of the image, ``> 0``.
    near, far : float or array_like
        Distances of the clipping planes in front of the eye, ``0 < near < far``.

    Returns
    -------
    P : ndarray, shape (..., 4, 4)
        The leading shape is the broadcast shape of the four arguments.
    """
    fov_y = as_float_array(fov_y, "fov_y")
    if np.any((fov_y <= 0) | (fov_y >= np.pi)):
        bad = fov_y[(fov_y <= 0) | (fov_y >= np.pi)].ravel()[0] if fov_y.ndim else fov_y
        hint = " (looks like degrees passed as radians)" if float(bad) >= np.pi else ""
        raise ValueError(
            f"expected fov_y in radians with 0 < fov_y < pi, got {float(bad):.6g}{hint}"
        )
    aspect = _positive(aspect, "aspect")
    near = _positive(near, "near")
    far = as_float_array(far, "far")
    _stacks(fov_y=(fov_y, 0), aspect=(aspect, 0), near=(near, 0), far=(far, 0))
    if np.any(near >= far):
        n, f = np.broadcast_arrays(near, far)
        i = np.argmax((n >= f).ravel())
        raise ValueError(
            f"expected 0 < near < far, got near = {n.ravel()[i]:.6g}, far = {f.ravel()[i]:.6g}"
        )
    fov_y, aspect, near, far = np.broadcast_arrays(fov_y, aspect, near, far)
    f = 1.0 / np.tan(fov_y / 2.0)
    P = np.zeros(fov_y.shape + (4, 4))
    P[..., 0, 0] = f / aspect
    P[..., 1, 1] = f
    # (far+near)/(near-far) and 2·far·near/(near-far), written so that a far
    # plane near 1.8e308 does not overflow (far - near > 0 is finite).
    depth = far - near
    P[..., 2, 2] = -(far / depth + near / depth)
    P[..., 2, 3] = -2.0 * near * (far / depth)
    P[..., 3, 2] = -1.0  # w_clip = -z_eye: what the perspective divide divides by
    return finite_result(P, "perspective_matrix (f = 1/tan(fov_y/2), f/aspect, 2·far·near/(far-near))",
                         fov_y, aspect, near, far)


def viewport_matrix(width, height) -> np.ndarray:
    """NDC → pixels (image space, **y down**), FIGURE 8.

    ::

        x_px  = (x_ndc + 1) / 2 · width
        y_px  = (1 − y_ndc) / 2 · height      (y flipped: row 0 at the top)
        depth = (z_ndc + 1) / 2               (0 at near, 1 at far)

    so NDC ``(−1, +1)`` (top left) goes to pixel ``(0, 0)``, the top-left corner of
    the image, and ``(+1, −1)`` to ``(width, height)``.

    Parameters
    ----------
    width, height : float or array_like
        Image size in pixels, ``> 0``.

    Returns
    -------
    W : ndarray, shape (..., 4, 4)
    """
    width = _positive(width, "width")
    height = _positive(height, "height")
    _stacks(width=(width, 0), height=(height, 0))
    width, height = np.broadcast_arrays(width, height)
    W = np.zeros(width.shape + (4, 4))
    W[..., 0, 0] = W[..., 0, 3] = width / 2.0
    W[..., 1, 1] = -height / 2.0
    W[..., 1, 3] = height / 2.0
    W[..., 2, 2] = W[..., 2, 3] = 0.5
    W[..., 3, 3] = 1.0
    return W


# --------------------------------------------------------------------------- forward
class Projection(NamedTuple):
    """What :func:`project_points` returns: a point at every stage of FIGURE 8.

    Attributes
    ----------
    eye : ndarray, shape (..., 3)
        Eye-space coordinates (``z < 0`` in front of the camera).
    clip : ndarray, shape (..., 4)
        Clip coordinates ``P @ [eye, 1]``, before the divide.
    ndc : ndarray, shape (..., 3)
        ``clip[:3] / clip[3]``; **NaN where** ``in_front`` is False.
    pixels : ndarray, shape (..., 2)
        Pixel coordinates (x right, y down); **NaN where** ``in_front`` is False.
    depth : ndarray, shape (...)
        Window depth in ``[0, 1]`` inside the frustum; NaN where not ``in_front``.
    in_front : ndarray of bool, shape (...)
        ``w_clip > 0``: the point is in front of the eye. Points behind it have
        no meaningful image (the divide would mirror them) and are NaN above.
    in_frustum : ndarray of bool, shape (...)
        In front and inside the view frustum (``|ndc| ≤ 1`` in x, y and z).
    """

    eye: np.ndarray
    clip: np.ndarray
    ndc: np.ndarray
    pixels: np.ndarray
    depth: np.ndarray
    in_front: np.ndarray
    in_frustum: np.ndarray


def project_points(points_world, view, proj, viewport) -> Projection:
    """World points → pixels through the display pipeline of FIGURE 8.

    ``eye = V P``, ``clip = Proj eye``, ``ndc = clip / w_clip`` (the perspective
    divide), ``pixel = Viewport ndc``.

    Parameters
    ----------
    points_world : array_like, shape (..., 3)
        Points in world space (an object's points: first apply its object → world
        matrix, FIGURE 7).
    view : array_like, shape (..., 4, 4)
        World → eye, e.g. :func:`view_matrix`.
    proj : array_like, shape (..., 4, 4)
        Eye → clip, e.g. :func:`perspective_matrix`.
    viewport : array_like, shape (..., 4, 4)
        NDC → pixels, e.g. :func:`viewport_matrix`.

    Returns
    -------
    Projection
        Named tuple ``(eye, clip, ndc, pixels, depth, in_front, in_frustum)``.
        Points behind the eye are **flagged** (``in_front`` False) and get NaN
        ``ndc``, ``pixels`` and ``depth``; nothing else is NaN.
    """
    P = as_vectors(points_world, "points_world")
    V = _affine(view, "view")
    Pr = as_matrices(proj, "proj", 4)
    W = as_matrices(viewport, "viewport", 4)
    _stacks(points_world=(P, 1), view=(V, 2), proj=(Pr, 2), viewport=(W, 2))
    eye = _tf.transform_points(V, P)  # world -> eye (affine, w stays 1)
    with np.errstate(over="ignore", invalid="ignore"):  # overflow: refused below
        clip = finite_result(_hom(Pr, _with_w(eye, 1.0)), "project_points (clip = proj·eye)", P)
        w = clip[..., 3]
        in_front = w > ZERO_NORM
        w_safe = np.where(in_front, w, 1.0)
        ndc = clip[..., :3] / w_safe[..., None]  # the perspective divide
        finite_result(ndc, "project_points (the perspective divide)", P)
        ndc = np.where(in_front[..., None], ndc, np.nan)
        win = finite_result(_hom(W, _with_w(np.nan_to_num(ndc), 1.0)),
                            "project_points (viewport·ndc)", P)
    pixels = np.where(in_front[..., None], win[..., :2], np.nan)
    depth = np.where(in_front, win[..., 2], np.nan)
    in_frustum = in_front & np.all(np.abs(np.nan_to_num(ndc, nan=2.0)) <= 1.0 + 1e-12, axis=-1)
    return Projection(eye, clip, ndc, pixels, depth, in_front, in_frustum)


def frustum_corners(proj, view=None) -> np.ndarray:
    """The 8 corners of the view frustum (FIGURE 7), from the inverse projection.

    Parameters
    ----------
    proj : array_like, shape (..., 4, 4)
        Eye → clip matrix (:func:`perspective_matrix`).
    view : array_like, shape (..., 4, 4), optional
        World → eye matrix; if given the corners are returned in **world**
        space (``V⁻¹`` applied), otherwise in eye space.

    Returns
    -------
    corners : ndarray, shape (..., 8, 3)
        Near plane first, then far plane; each as bottom-left, bottom-right,
        top-right, top-left (as seen by the camera).
    """
    Pr = as_matrices(proj, "proj", 4)
    if view is not None:
        V = _affine(view, "view")
        _stacks(proj=(Pr, 2), view=(V, 2))
    sq = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float)
    ndc = np.array([[x, y, z, 1.0] for z in (-1.0, 1.0) for x, y in sq])  # (8, 4)
    inv = inverse(Pr, "proj")[..., None, :, :]
    h = _hom(inv, ndc)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        corners = h[..., :3] / h[..., 3:4]
    finite_result(corners, "frustum_corners (a corner at w = 0: proj is not a frustum)", Pr)
    if view is not None:
        corners = _tf.transform_points(inverse(V, "view")[..., None, :, :], corners)
    return corners


# --------------------------------------------------------------------------- backward
def ray_from_pixel(px, py, proj, viewport) -> tuple[np.ndarray, np.ndarray]:
    """The eye-space ray through a pixel (FIGURE 9), from the inverse matrices.

    The pixel is taken back to NDC (``Viewport⁻¹``), then the points where its
    line of sight crosses the near and far planes back to eye space
    (``Proj⁻¹`` and the divide by ``w``). Their difference is the direction.

    Parameters
    ----------
    px, py : float or array_like
        Continuous pixel coordinates (x right, y down, see the module
        docstring): the centre of the pixel in column ``i``, row ``j`` is
        ``(i + 0.5, j + 0.5)``. The same coordinates :func:`project_points`
        returns, so the ray through ``project_points(P).pixels`` passes through P.
    proj : array_like, shape (..., 4, 4)
        Eye → clip matrix (perspective or orthographic).
    viewport : array_like, shape (..., 4, 4)
        NDC → pixel matrix.

    Returns
    -------
    origin : ndarray, shape (..., 3)
        ``(0, 0, 0)``, the eye, for a perspective projection (the point on the
        near plane for an orthographic one).
    direction : ndarray, shape (..., 3)
        Unit vector into the scene (``z < 0``).
    """
    px = as_float_array(px, "px")
    py = as_float_array(py, "py")
    Pr = as_matrices(proj, "proj", 4)
    W = as_matrices(viewport, "viewport", 4)
    _stacks(px=(px, 0), py=(py, 0), proj=(Pr, 2), viewport=(W, 2))
    px, py = np.broadcast_arrays(px, py)
    win = np.stack([px, py, np.zeros_like(px), np.ones_like(px)], axis=-1)
    inv_w, inv_p = inverse(W, "viewport"), inverse(Pr, "proj")
    ends = []
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):  # refused below
        ndc = _hom(inv_w, win)
        for z in (-1.0, 1.0):  # near and far plane
            h = _hom(inv_p, np.concatenate([ndc[..., :2], np.full(ndc.shape[:-1] + (1,), z),
                                            np.ones(ndc.shape[:-1] + (1,))], axis=-1))
            ends.append(h[..., :3] / h[..., 3:4])
        near_pt, far_pt = np.broadcast_arrays(*ends)
        span = far_pt - near_pt
    finite_result(span, "ray_from_pixel (a near or far point at w = 0, or beyond floats)", px, py)
    direction = unit_vectors(span, "ray direction")
    perspective = np.abs(Pr[..., 3, 3]) < ZERO_NORM  # last row (0, 0, -1, 0)
    origin = np.where(perspective[..., None], 0.0, near_pt)
    return origin, direction


def ray_to_space(M, origin, direction, normalize: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Carry a ray into another space with a 4x4 matrix (FIGURE 9).

    The origin is a point (``w = 1``): ``origin' = M [origin, 1]``. The direction
    is a vector (``w = 0``), so the translation drops out: ``direction' =
    M[:3, :3] direction``. To go *back* along the pipeline use the inverse
    matrices: eye → world with ``inv(view)``, world → object with ``inv(model)``.

    Parameters
    ----------
    M : array_like, shape (..., 4, 4)
        Affine matrix (bottom row ``[0, 0, 0, 1]``) from the ray's space to the
        target space.
    origin, direction : array_like, shape (..., 3)
    normalize : bool, default True
        Re-normalise the direction (needed only if ``M`` scales). Then ray
        parameters ``t`` measure distance in the new space; pass False to keep
        the same ``t`` for the same point in both spaces.

    Returns
    -------
    origin, direction : ndarray, shape (..., 3)
    """
    M = _affine(M, "M")
    o = as_vectors(origin, "origin")
    d = as_vectors(direction, "direction")
    normalize = as_flag(normalize, "normalize")
    _stacks(M=(M, 2), origin=(o, 1), direction=(d, 1))
    o2 = _tf.transform_points(M, o)  # a point: w = 1, translation applies
    d2 = _tf.transform_vectors(M, d)  # a direction: w = 0, no translation
    if normalize:
        d2 = unit_vectors(d2, "transformed direction")
    return o2, d2


# --------------------------------------------------------------------------- intersections
@dataclass(frozen=True, repr=False, eq=False)
class RayHit:
    """Result of a ray intersection.

    Attributes
    ----------
    hit : ndarray of bool, shape (...)
        Whether the ray hits.
    t : ndarray, shape (...)
        Ray parameter of the nearest hit (``point = origin + t · direction``);
        ``inf`` where there is no hit.
    point : ndarray, shape (..., 3)
        The hit point; NaN where there is no hit (check ``hit``).
    triangle : ndarray of int, shape (...), or None
        Index of the triangle hit (``-1`` for no hit); None for spheres.
    barycentric : ndarray, shape (..., 2), or None
        ``(b1, b2)`` of the hit in its triangle (``point = (1−b1−b2)·A + b1·B + b2·C``).

    For a single ray ``bool(result)`` tells whether it hit, and the ``repr``
    reads ``RayHit(no hit)`` or ``RayHit(hit: t=…, point=…, triangle=…)``.
    """

    hit: np.ndarray
    t: np.ndarray
    point: np.ndarray
    triangle: np.ndarray | None = None
    barycentric: np.ndarray | None = None

    def __bool__(self) -> bool:
        if np.ndim(self.hit) != 0:
            raise ValueError(
                f"expected a single ray for bool(RayHit), got {np.size(self.hit)} rays: "
                f"use result.hit (an array) or result.hit.any()"
            )
        return bool(self.hit)

    def __repr__(self) -> str:
        if np.ndim(self.hit) != 0:
            return f"RayHit({int(np.sum(self.hit))} of {np.size(self.hit)} rays hit)"
        if not self.hit:
            return "RayHit(no hit)"
        pt = np.round(self.point, 4) + 0.0
        s = f"RayHit(hit: t={float(self.t):.4f}, point={pt.tolist()}"
        if self.triangle is not None:
            s += f", triangle={int(self.triangle)}"
        return s + ")"


def _ray_inputs(origin, direction, **more):
    o = as_vectors(origin, "origin")
    d = as_vectors(direction, "direction")
    unit_vectors(d, "ray direction")  # refuses a zero direction
    _stacks(origin=(o, 1), direction=(d, 1), **more)
    return np.broadcast_arrays(o, d)


#: Ray-sphere works with distances squared: positions beyond this are refused.
SPHERE_LIMIT = 1e150


def ray_sphere_intersect(origin, direction, center, radius, t_min: float = 0.0) -> RayHit:
    """Nearest intersection of rays with spheres (the simplest object for FIGURE 9).

    Solves ``|origin + t·direction − center|² = radius²`` for the smallest
    ``t ≥ t_min`` (so a ray starting inside the sphere hits its far side).

    Parameters
    ----------
    origin, direction : array_like, shape (..., 3)
        Ray; the direction need not be unit length (``t`` is in its units) but
        must be non-zero.
    center : array_like, shape (..., 3)
    radius : float or array_like, ``> 0``
    t_min : float, default 0

    Returns
    -------
    RayHit
        ``triangle`` and ``barycentric`` are None.
    """
    c = as_vectors(center, "center")
    r = _positive(radius, "radius")
    o, d = _ray_inputs(origin, direction, center=(c, 1), radius=(r, 0))
    t_min = as_scalar(t_min, "t_min")
    for name, a in (("origin", o), ("center", c), ("radius", r)):
        if a.size and np.abs(a).max() > SPHERE_LIMIT:
            raise ValueError(
                f"expected {name} within ±{SPHERE_LIMIT:g} (the ray-sphere test squares "
                f"distances, which would overflow), got {float(np.abs(a).max()):.3g}: "
                f"rescale the scene"
            )
    # With the unit direction the quadratic is t'² + 2 b t' + |oc|² - r² = 0 in
    # distances t' = t |d| (no |d|² to overflow); t is given back in d's units.
    dn = vector_norm(d)
    dh = normalize_rows(d, dn)
    oc = o - c
    b = np.sum(oc * dh, axis=-1)
    cc = np.sum(oc * oc, axis=-1) - r**2
    disc = b * b - cc
    sq = np.sqrt(np.maximum(disc, 0.0))
    with np.errstate(over="ignore"):  # t' / |d| beyond floats: no hit there
        t1 = (-b - sq) / dn
        t2 = (-b + sq) / dn
    t = np.where(t1 >= t_min, t1, np.where(t2 >= t_min, t2, np.inf))
    hit = (disc >= 0) & np.isfinite(t)
    t = np.where(hit, t, np.inf)
    tp = np.where(hit, t * dn, 0.0)  # the distance along dh
    point = np.where(hit[..., None], o + tp[..., None] * dh, np.nan)
    return RayHit(hit, t, point)


def _as_faces(faces, n_vertices: int) -> np.ndarray:
    if not (isinstance(faces, np.ndarray) and faces.dtype.kind in "iu"):
        f, what = real_array(faces)
        if f is None:
            raise ValueError(f"expected faces to be an (F, 3) array of vertex indices, got {what}")
    else:
        f = faces
    if f.ndim == 1 and f.size % 4 == 0 and f.size and np.all(f[::4] == 3):
        raise ValueError(
            f"expected faces of shape (F, 3), got {f.shape}: this looks like pyvista's flat "
            f"[3, a, b, c, ...] array; pass mesh.regular_faces (or faces.reshape(-1, 4)[:, 1:])"
        )
    if f.ndim != 2 or f.shape[-1] != 3:
        raise ValueError(f"expected faces of shape (F, 3) (triangles), got {f.shape}")
    if not np.issubdtype(f.dtype, np.integer):
        ff = as_float_array(f, "faces")
        if np.any(ff != np.round(ff)) or np.any(np.abs(ff) > 2**62):
            raise ValueError("expected integer vertex indices in faces, got non-integers")
        f = ff.astype(np.int64)
    if f.size and (f.min() < 0 or f.max() >= n_vertices):
        raise ValueError(
            f"expected face indices in [0, {n_vertices - 1}] (there are {n_vertices} "
            f"vertices), got indices from {f.min()} to {f.max()}"
        )
    return f


def ray_mesh_intersect(origin, direction, vertices, faces, t_min: float = 0.0,
                       chunk: int = 2_000_000) -> RayHit:
    """Nearest intersection of rays with a triangle mesh (Möller–Trumbore), FIGURE 9.

    For each triangle ``(A, B, C)`` solve ``origin + t·d = (1−b1−b2)·A + b1·B + b2·C``
    by Cramer's rule (Möller & Trumbore 1997), vectorised over all triangles;
    keep ``t ≥ t_min``, ``b1, b2 ≥ 0``, ``b1 + b2 ≤ 1`` and return the nearest.
    Triangles are two-sided; rays parallel to a triangle's plane miss it. Rays
    that miss the mesh's bounding sphere are culled before the triangle tests.

    Parameters
    ----------
    origin, direction : array_like, shape (..., 3)
        Rays, in the same space as ``vertices`` (for a model: object space, use
        :func:`ray_to_space`). The direction need not be unit (``t`` in its units).
    vertices : array_like, shape (V, 3)
    faces : array_like of int, shape (F, 3)
        Vertex indices of each triangle (pyvista: ``mesh.regular_faces`` of a
        triangulated mesh).
    t_min : float, default 0
    chunk : int
        Rays × triangles handled per numpy pass (bounds memory use).

    Returns
    -------
    RayHit
        ``hit``, ``t`` (inf for no hit), ``point`` (NaN for no hit),
        ``triangle`` (-1 for no hit) and ``barycentric`` (NaN for no hit).
    """
    o, d = _ray_inputs(origin, direction)
    verts = as_vectors(vertices, "vertices")
    if verts.ndim != 2:
        raise ValueError(f"expected vertices of shape (V, 3), got {verts.shape}")
    f = _as_faces(faces, len(verts))
    t_min = as_scalar(t_min, "t_min")
    chunk = as_int(chunk, "chunk", 1)
    lead = o.shape[:-1]
    O, D = o.reshape(-1, 3), d.reshape(-1, 3)
    # Scale-free: work in the frame of the mesh's bounding sphere (centre at the
    # origin, radius 1) with unit directions, so neither huge nor tiny scenes
    # overflow or underflow; t and the points are carried back at the end.
    centre, size = np.zeros(3), 1.0
    if len(f):
        used = verts[np.unique(f)]
        centre = used.min(axis=0) / 2.0 + used.max(axis=0) / 2.0
        size = float(vector_norm(used - centre).max()) or 1.0
    with np.errstate(over="ignore", invalid="ignore"):
        O = (O - centre) / size
        verts = (verts - centre) / size  # the vertices used are within the unit sphere
    if O.size and not np.abs(O).max() <= 1e300:  # products of two such would overflow
        raise ValueError(
            "expected ray origins within 1e300 mesh sizes of the mesh, got one "
            f"{float(np.abs(O).max()):.3g} mesh sizes away: rescale the scene")
    dn = vector_norm(D)
    D = normalize_rows(D, dn)
    with np.errstate(over="ignore", invalid="ignore"):
        t_min_s = t_min * dn / size  # t_min in the scaled units, per ray
    A, B, C = verts[f[:, 0]], verts[f[:, 1]], verts[f[:, 2]]
    e1, e2 = B - A, C - A
    n = len(O)
    t_out = np.full(n, np.inf)
    tri_out = np.full(n, -1, dtype=np.int64)
    bary_out = np.full((n, 2), np.nan)
    # Cull first: only rays that meet the mesh's bounding sphere are tested against
    # every triangle (a whole image of rays mostly misses a small model).
    cand = np.zeros(n, dtype=bool)
    if len(f):
        radius = 1.0 + 1e-9
        b = np.sum(O * D, axis=1)  # the sphere's centre is the origin now
        perp = vector_norm(O - b[:, None] * D)  # distance from the centre to the ray's line
        half = np.sqrt(np.maximum(radius**2 - np.minimum(perp, 2.0) ** 2, 0.0))
        cand = (perp <= radius) & (-b + half >= t_min_s)
    idx_all = np.nonzero(cand)[0]
    step = max(1, int(chunk) // max(1, len(f)))
    tol = 1e-12
    for s0 in range(0, len(idx_all), step):
        s = idx_all[s0:s0 + step]  # indices of this chunk's rays
        Oc, Dc = O[s, None, :], D[s, None, :]  # (R, 1, 3)
        p = np.cross(Dc, e2)  # (R, F, 3)
        det = np.sum(e1 * p, axis=-1)  # (R, F)
        scale = np.linalg.norm(e1, axis=-1) * np.linalg.norm(e2, axis=-1) * np.linalg.norm(Dc, axis=-1)
        ok = np.abs(det) > 1e-12 * np.maximum(scale, ZERO_NORM)
        inv = 1.0 / np.where(ok, det, 1.0)
        sv = Oc - A  # (R, F, 3)
        b1 = np.sum(sv * p, axis=-1) * inv
        q = np.cross(sv, e1)
        b2 = np.sum(Dc * q, axis=-1) * inv
        t = np.sum(e2 * q, axis=-1) * inv
        ok &= (b1 >= -tol) & (b2 >= -tol) & (b1 + b2 <= 1.0 + tol) & (t >= t_min_s[s, None])
        t = np.where(ok, t, np.inf)
        k = np.argmin(t, axis=-1)  # nearest triangle per ray
        r = np.arange(len(k))
        tk = t[r, k]
        hit = np.isfinite(tk)
        t_out[s] = tk
        tri_out[s] = np.where(hit, k, -1)
        bary_out[s] = np.where(hit[:, None], np.stack([b1[r, k], b2[r, k]], -1), np.nan)
    hit = np.isfinite(t_out)
    tp = np.where(hit, t_out, 0.0)
    point = np.where(hit[:, None], centre + size * (O + tp[:, None] * D), np.nan)
    with np.errstate(over="ignore"):
        t_out = np.where(hit, t_out * size / dn, np.inf)  # back to the units of direction
    finite_result(t_out[hit], "ray_mesh_intersect (t in the units of a tiny direction)", dn)
    return RayHit(
        hit.reshape(lead), t_out.reshape(lead), point.reshape(lead + (3,)),
        tri_out.reshape(lead), bary_out.reshape(lead + (2,)),
    )
