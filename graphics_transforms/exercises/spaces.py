"""Checkers of notebook 01 (spaces, EQ 1, FIGURE 7–9): feedback that names the mistake.

Numpy and the core only (a grade cell imports nothing heavy). The general
checkers take the exercise's data as arguments; the ``check_ex*`` functions
hold the notebook's own data, so the student's copy never shows the answer.
"""

from __future__ import annotations

import numpy as np

from .. import camera as _cam
from .. import pipeline as _pl
from .common import NEGATION_MSG, Feedback, check_array

__all__ = ["check_camera_frame", "check_pixel", "check_object_direction"]


def _unit(v):
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v)
    return v / n if n > 1e-12 else v


def check_camera_frame(answer, eye, coi, up=(0.0, 1.0, 0.0)) -> Feedback:
    """Exercise: the camera frame ``(u, v, w)`` for EYE, COI (EQ 1, corrected).

    Names the classic mistakes: EQ 1 as printed (``v = w × u`` points down),
    no normalisation, ``w = EYE − COI``, ``u = up × w`` (points left), u and v
    swapped.
    """
    if answer is None:
        return Feedback(False, "no answer yet: return (u, v, w)")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"expected three 3-vectors (u, v, w), got {type(answer).__name__}")
    if a.shape != (3, 3):
        return Feedback(False, f"expected three 3-vectors (u, v, w), got shape {a.shape}")
    u, v, w = _cam.camera_frame(eye, coi, up)
    expected = np.stack([u, v, w])
    bu, bv, bw = _cam.camera_frame_book(eye, coi)
    if np.all(np.isfinite(a)) and not np.allclose(a, expected, atol=1e-6):
        norms = np.linalg.norm(a, axis=1)
        dirs_ok = np.allclose(a / np.where(norms > 1e-12, norms, 1)[:, None], expected, atol=1e-6)
        if dirs_ok and not np.allclose(norms, 1, atol=1e-6):
            return Feedback(False, "the directions are right but the vectors are not unit length: "
                                   "normalise each one (EQ 1 as printed forgets to)")
    mistakes = {
        "v points down: that is EQ 1 as printed (v = w × u); the up vector is u × w":
            np.stack([u, -v, w]),
        "this is EQ 1 exactly as printed: v = w × u points down, and nothing is normalised":
            np.stack([bu, bv, bw]),
        "EQ 1 as printed, normalised: v = w × u still points down; use v = u × w":
            np.stack([_unit(bu), _unit(bv), _unit(bw)]),
        "w points from COI to EYE: the view direction is COI − EYE":
            np.stack([-u, v, -w]),
        "w is reversed (it points from COI to EYE); u and v are right: w = COI − EYE, normalised":
            np.stack([u, v, -w]),
        "w = EYE − COI points backwards, and u, v built from it are reversed too: w = COI − EYE":
            np.stack([-u, -v, -w]),
        "u points left: the order of the cross product matters, u = w × up":
            np.stack([-u, v, w]),
        "u and v are swapped: u is the camera's right, v its up":
            np.stack([v, u, w]),
    }
    return check_array(a, expected, mistakes=mistakes, name="the frame (u, v, w)")


def check_pixel(answer, point, eye, coi, fov, near, far, size, up=(0.0, 1.0, 0.0)) -> Feedback:
    """Exercise: pixel coordinates ``(x, y)`` of a world point (FIGURE 8, y down).

    Names: y measured upwards (no flip), no perspective divide, NDC instead of
    pixels, ``tan(fov)`` instead of ``tan(fov/2)``, aspect multiplied instead of
    divided, x and y swapped, degrees for the field of view.
    """
    w, h = size
    V = _pl.view_matrix(eye, coi, up)
    P = _pl.perspective_matrix(fov, w / h, near, far)
    Wv = _pl.viewport_matrix(w, h)
    pr = _pl.project_points(point, V, P, Wv)
    if not pr.in_front:
        raise ValueError("the exercise's point must be in front of the camera")
    expected = pr.pixels
    mistakes = {}
    mistakes["y is measured upwards: pixel rows grow downwards, y_px = (1 − y_ndc)/2 · height"] = \
        np.array([expected[0], h - expected[1]])
    clip = pr.clip
    nodiv = (Wv @ np.array([clip[0], clip[1], clip[2], 1.0]))[:2]
    mistakes["no perspective divide: divide x, y, z of the clip coordinates by w"] = nodiv
    mistakes["that is NDC (−1..1), not pixels: apply the viewport"] = pr.ndc[:2]
    if fov < np.pi / 2:
        P2 = _pl.perspective_matrix(2 * fov, w / h, near, far)
        mistakes["the focal factor is 1/tan(fov/2), not 1/tan(fov)"] = \
            _pl.project_points(point, V, P2, Wv).pixels
    ndc_x = pr.ndc[0] * (w / h) ** 2
    mistakes["x is multiplied by the aspect instead of divided by it"] = \
        np.array([(ndc_x + 1) / 2 * w, expected[1]])
    mistakes["x and y are swapped"] = expected[::-1]
    mistakes["off by half a pixel: coordinates here are continuous, pixel (i, j) spans [i, i+1)"] = \
        expected - 0.5
    return check_array(answer, expected, mistakes=mistakes, atol=0.01, name="the pixel (x, y)")


def check_object_direction(answer, model, direction_world) -> Feedback:
    """Exercise: a world-space ray direction carried into object space (FIGURE 9).

    Expected: ``unit(M⁻¹[:3, :3] d)``. Names: ``M`` instead of ``M⁻¹``, the
    translation applied to a direction, not normalised, the transpose used as
    the inverse (right only without scale), the inverse transpose (that is for
    normals).
    """
    M = np.asarray(model, dtype=float)
    d = np.asarray(direction_world, dtype=float)
    Minv = np.linalg.inv(M)
    raw = Minv[:3, :3] @ d
    expected = _unit(raw)
    mistakes = {
        "you used M, not its inverse: to go back from world to object space use M⁻¹":
            _unit(M[:3, :3] @ d),
        "you used M, not its inverse, and did not normalise: world → object needs M⁻¹":
            M[:3, :3] @ d,
        "the translation moved the direction: a direction has w = 0, use only M⁻¹[:3, :3]":
            _unit(Minv[:3, :3] @ d + Minv[:3, 3]),
        "right direction, but not unit length: M⁻¹ contains a scale, normalise the result":
            raw,
        "the transpose is the inverse only for a pure rotation; this M also scales: use inv(M)":
            _unit(M[:3, :3].T @ d),
        "that is the inverse transpose, the rule for surface normals; a direction uses M⁻¹ itself":
            _unit(np.linalg.inv(M[:3, :3]).T @ d),
        "that is the world-space direction unchanged: carry it into object space with M⁻¹[:3, :3] "
        "(then normalise)": _unit(d),
        NEGATION_MSG: -expected,
    }
    return check_array(answer, expected, mistakes=mistakes, name="the object-space direction")
