"""Checkers of notebook 02 (homogeneous matrices, EQ 2–17): feedback that names the mistake.

Numpy and the core only (a grade cell imports nothing heavy). The general
checkers take the exercise's data as arguments; the ``check_ex*`` functions
hold the notebook's own data, so the student's copy never shows the answer.
"""

from __future__ import annotations

import numpy as np

from .. import placement as _pl
from .. import transforms as _t
from .common import REVERSED_MSG, Feedback, check_array, common_matrix_mistakes

__all__ = ["check_composition", "check_pose", "check_rigid_classifier", "RIGID_CASES"]



def check_composition(answer, *, scale_xyz, angle, offset) -> Feedback:
    """Exercise 1: M that scales by ``scale_xyz``, then rotates ``angle`` about y, then translates.

    Right answer ``T(offset) · Ry(angle) · S(scale_xyz)`` (EQ 6: rightmost
    first). Names: the transpose (row vectors, EQ 7), the reversed order
    ``S·Ry·T``, other wrong orders, degrees passed as radians, a wrong sign.
    """

    def build(theta):
        return _t.compose(_t.translate(offset), _t.rotate_y(theta), _t.scale(*scale_xyz))

    S, R, T = _t.scale(*scale_xyz), _t.rotate_y(angle), _t.translate(offset)
    mistakes = common_matrix_mistakes(
        build, angle, reversed_build=lambda th: _t.compose(S, _t.rotate_y(th), T))
    mistakes[REVERSED_MSG + "; you wrote S·R·T"] = mistakes.pop(REVERSED_MSG)
    mistakes[
        "the rotation acts after the translation (R·T·S): the aircraft swings about the "
        "world origin instead of turning in place"] = _t.compose(R, T, S)
    mistakes[
        "the scale acts last (T·S·R or S·T·R): a non-uniform scale after the rotation "
        "stretches along the world axes, not the aircraft's"] = _t.compose(T, S, R)
    mistakes["the translation is scaled too (S·T·R)"] = _t.compose(S, T, R)
    mistakes["the translation is missing"] = _t.compose(R, S)
    return check_array(answer, build(angle), mistakes=mistakes, name="your matrix")


def check_pose(answer, *, nose, up_hint, position) -> Feedback:
    """Exercise 2: the 4×4 that places the aircraft (EQ 16): columns X, Y, Z, position.

    Names: axes written as rows (the transpose), a left-handed X (``Z × up``),
    the raw up hint used as Y (not orthogonal to the nose), a missing or
    rotated translation (``R·T(p)``, the reversed order), the nose pointing
    backwards, axes not normalised.
    """
    right = _pl.frame_from_direction(nose, up_hint, position)
    R = right.copy()
    R[:3, 3] = 0.0
    Z = right[:3, 2]
    up = np.asarray(up_hint, dtype=float)
    X_raw, Y_raw = np.cross(up, Z), np.cross(Z, np.cross(up, Z))
    mistakes = {}
    rows = right.copy()
    rows[:3, :3] = right[:3, :3].T
    mistakes["the axes are written as rows, not columns: EQ 16 puts X, Y, Z in the "
             "columns of M (X = M·x is M's first column)"] = rows
    left = right.copy()
    left[:3, 0] *= -1
    mistakes["X points the wrong way (Z × up instead of up × Z): the frame is left-handed, "
             "a reflection; check X × Y = Z"] = left
    raw = right.copy()
    raw[:3, 1] = up / np.linalg.norm(up)
    mistakes["Y is the raw up hint, which is not perpendicular to the nose: use Y = Z × X"] = raw
    mistakes[REVERSED_MSG + ": R·T(p) rotates the translation too; "
             "the position goes in the last column as it is (T(p)·R)"] = _t.compose(
        R, _t.translate(position))
    mistakes["the position is missing from the last column"] = R
    back = _pl.frame_from_direction(-np.asarray(nose, dtype=float), up_hint, position)
    mistakes["the nose points backwards: Z = unit(target - position), not position - target"] = back
    unnorm = right.copy()
    unnorm[:3, 0], unnorm[:3, 1], unnorm[:3, 2] = X_raw, Y_raw, np.asarray(nose, dtype=float)
    mistakes["the axes are not unit length: normalise X, Y and Z (EQ 16 needs unit axes)"] = unnorm
    fb = check_array(answer, right, mistakes=mistakes, name="your matrix")
    if not fb and fb.message.startswith("not quite"):
        a = np.asarray(answer, dtype=float)
        if a.shape == (4, 4):
            report = _pl.rigid_motion_report(a)
            if not report.rigid:
                return Feedback(False, f"{fb.message}; and it is {report}")
    return fb


def _rigid_cases():
    Rt = _t.compose(_t.translate(1.0, 2.0, 3.0), _t.rotate_axis([1.0, 1.0, 0.0], 0.7))
    shear = np.eye(4)
    shear[0, 1] = 0.5
    noisy = _t.rotate_z(0.4)
    noisy[:3, :3] += 1e-9
    persp = np.eye(4)
    persp[3, 2] = -1.0
    persp[3, 3] = 0.0
    return [
        ("a rotation and a translation", Rt, True),
        ("the same matrix in row-vector form (transposed, EQ 7)", Rt.T, False),
        ("a rotation with rounding noise of 1e-9", noisy, True),
        ("the identity (EQ 4)", _t.identity(), True),
        ("a uniform scale by 2 (EQ 10)", _t.scale(2.0), False),
        ("a uniform scale through w (EQ 11)", _t.homogeneous_scale(2.0), False),
        ("a mirror: scale(1, 1, -1)", _t.scale(1.0, 1.0, -1.0), False),
        ("a shear", shear, False),
        ("rotate_z(90), an angle meant in degrees but taken as radians (a wrong angle, "
         "yet still a rotation, so rigid)", _t.rotate_z(90.0), True),
        ("a perspective matrix (bottom row 0 0 -1 0)", persp, False),
    ]


#: The matrices :func:`check_rigid_classifier` tries: ``(description, M, rigid?)``.
RIGID_CASES = _rigid_cases()


def check_rigid_classifier(func) -> Feedback:
    """Exercise 3: ``func(M) -> bool`` must decide whether a 4×4 is a rigid motion.

    Runs ``func`` on :data:`RIGID_CASES` (rigid motions, the transposed one,
    scales, the EQ 11 scale through w, a mirror, a shear, rounding noise, a
    perspective matrix) and names the first case it gets wrong, with the
    reason from :func:`~graphics_transforms.placement.rigid_motion_report`.
    """
    for desc, M, expected in RIGID_CASES:
        try:
            got = func(M.copy())
        except Exception as exc:  # the student's code: report, don't crash
            return Feedback(False, f"your function raised {type(exc).__name__}: {exc} on {desc}")
        if not isinstance(got, (bool, np.bool_)):
            return Feedback(False, f"expected True or False, got {got!r} on {desc}")
        if bool(got) != expected:
            if expected:
                A = M[:3, :3]
                err = float(np.abs(A.T @ A - np.eye(3)).max())
                hint = (f"it is rigid up to rounding (max |RᵀR - I| = {err:.1e}): compare with "
                        "a tolerance (np.allclose), not with ==" if err > 0 else
                        "it is rigid: RᵀR = I, det R = +1, bottom row 0 0 0 1")
            else:
                hint = str(_pl.rigid_motion_report(M))
                if "transposed" in desc:
                    hint = ("the transpose of a rigid motion puts the translation in the bottom "
                            "row, which must be 0 0 0 1 for column vectors; " + hint)
                if "w (EQ 11)" in desc:
                    hint = "check the bottom-right entry too; " + hint
            return Feedback(False, f"wrong on {desc}: you said {bool(got)}; {hint}")
    return Feedback(True, f"Correct on all {len(RIGID_CASES)} test matrices")


