"""The camera's frame from an eye point and a centre of interest (EQ 1, FIGURE 7).

.. warning:: EQ 1 as printed has a sign mistake.

   The excerpt prints ``v = w × u`` as the up vector. For a camera looking
   down −z (``w = (0, 0, −1)``, ``u = (1, 0, 0)``) that gives
   ``v = (0, −1, 0)``: it points **down**. The up vector is ``u × w``. The
   printed equation also leaves ``u, v, w`` unnormalised, and ``u`` is zero
   when the view direction is parallel to the y axis. :func:`camera_frame`
   fixes all three; :func:`camera_frame_book` keeps EQ 1 exactly as printed so
   a notebook can show the difference.
"""

from __future__ import annotations

import numpy as np

from ._validate import (
    ZERO_NORM,
    all_finite,
    as_vectors,
    finite_result,
    normalize_rows,
    unit_vectors,
    vector_norm,
)

__all__ = ["camera_frame", "camera_frame_book"]

#: ``|w × up|`` below this (``sin`` of the angle between them) counts as parallel.
PARALLEL_TOL = 1e-9


def _view_direction(eye, coi, exact: str = "") -> tuple[np.ndarray, np.ndarray]:
    """``(COI − EYE, its length)``; with coordinates near ±1.8e308 the difference
    overflows, and it is then halved (same direction) unless ``exact`` names the
    caller that needs the difference itself (it is refused then)."""
    eye = as_vectors(eye, "eye")
    coi = as_vectors(coi, "coi")
    try:
        with np.errstate(over="ignore", invalid="ignore"):
            d = coi - eye  # EQ 1: w = COI - EYE
    except ValueError:
        raise ValueError(
            f"expected eye and coi of shape (..., 3) whose stacks broadcast, "
            f"got eye {eye.shape} and coi {coi.shape}"
        ) from None
    if not all_finite(d):
        if exact:
            finite_result(d, exact, eye, coi)
        d = coi / 2.0 - eye / 2.0  # the same direction, and it cannot overflow
    n = vector_norm(d, keepdims=True)
    if np.any(n < ZERO_NORM):
        raise ValueError(
            "expected the eye and the centre of interest (coi) to be different points, "
            "got eye == coi: the view direction COI - EYE is zero, so there is no frame"
        )
    return d, n


def camera_frame(eye, coi, up=(0.0, 1.0, 0.0)) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit camera axes ``(u, v, w)`` from EYE, COI and an up hint (EQ 1, corrected).

    - ``w = unit(COI − EYE)``: the view direction (EQ 1, normalised);
    - ``u = unit(w × up)``: the camera's right (EQ 1 uses ``up = (0, 1, 0)``);
    - ``v = u × w``: the camera's **up**. EQ 1 as printed says ``v = w × u``,
      which is the *down* vector (for ``w = (0, 0, −1)``, ``u = (1, 0, 0)`` it
      gives ``(0, −1, 0)``); see GUIDE §2 and :func:`camera_frame_book`.

    ``(u, v, −w)`` is a right-handed orthonormal basis (camera looks down its
    own −z, as in OpenGL).

    Parameters
    ----------
    eye, coi : array_like, shape (..., 3)
        Eye position and centre of interest; stacks broadcast.
    up : array_like, shape (..., 3), optional
        World "up" hint; default the y axis as in EQ 1. Need not be unit or
        perpendicular to the view direction, only not parallel to it.

    Returns
    -------
    u, v, w : ndarray, each shape (..., 3)
        Unit right, up and view-direction vectors.

    Raises
    ------
    ValueError
        If ``eye == coi``, if ``up`` is zero, or if the view direction is
        parallel to ``up`` (``w × up = 0``: the frame is undefined).
    """
    d, n = _view_direction(eye, coi)
    w = normalize_rows(d, n[..., 0])
    up = unit_vectors(up, "up")
    try:
        u = np.cross(w, up)  # EQ 1: u = w x (0, 1, 0)
    except ValueError:
        raise ValueError(
            f"expected up of shape (..., 3) broadcasting with the view direction, "
            f"got up {up.shape} and view direction {w.shape}"
        ) from None
    un = np.linalg.norm(u, axis=-1, keepdims=True)
    if np.any(un < PARALLEL_TOL):
        raise ValueError(
            "expected a view direction not parallel to up, got COI - EYE parallel to up: "
            "the camera frame is undefined (w x up = 0, so 'right' is undefined); "
            "pass a different up vector, e.g. up=(0, 0, 1) when looking straight "
            "up or down the y axis"
        )
    u = u / un
    v = np.cross(u, w)  # corrected EQ 1: v = u x w is UP (the printed w x u points down)
    # + 0.0 turns -0.0 into 0.0 so printed frames read cleanly
    return u + 0.0, v + 0.0, np.broadcast_to(w, u.shape) + 0.0


def camera_frame_book(eye, coi) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """EQ 1 exactly as printed: ``w = COI − EYE``, ``u = w × (0,1,0)``, ``v = w × u``.

    Kept so a notebook can show the excerpt's problems: the vectors are **not
    normalised**, ``v`` points **down** (compare :func:`camera_frame`, whose
    ``v`` is ``u × w``), and ``u`` (hence ``v``) is the zero vector when the view
    direction is parallel to the y axis — returned as zeros here, not refused.

    Parameters
    ----------
    eye, coi : array_like, shape (..., 3)

    Returns
    -------
    u, v, w : ndarray, each shape (..., 3)
        Unnormalised, as EQ 1 prints them.

    Raises
    ------
    ValueError
        If ``eye == coi`` (no view direction at all).
    """
    w, _ = _view_direction(eye, coi, exact="camera_frame_book")  # EQ 1: w = COI - EYE
    u = np.cross(w, [0.0, 1.0, 0.0])  # EQ 1: u = w x (0, 1, 0)
    with np.errstate(over="ignore", invalid="ignore"):  # |v| = |w|²: refused if it overflows
        v = np.cross(w, u)  # EQ 1 as printed: v = w x u (points DOWN)
    finite_result(v, "camera_frame_book (v = w x u is |COI - EYE|² long)", w)
    return u + 0.0, v + 0.0, w + 0.0
