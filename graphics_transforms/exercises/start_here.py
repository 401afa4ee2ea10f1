"""Checkers of notebook 00 (start here): reading a rotation matrix's columns (EQ 12–14).

Numpy and the core only (a grade cell imports nothing heavy). The ``check_ex*``
functions hold the exercise's expected values, so the cell a student sees shows
the question, never the answer:

>>> import numpy as np
>>> from graphics_transforms import rotate_y
>>> check_ex1_matrix(rotate_y(np.radians(90)))
✗ this turns the wrong way: flip the angle's sign (a positive angle turns counter-clockwise seen from the + end of the axis)
"""

from __future__ import annotations

import numpy as np

from .. import transforms as _t
from .._validate import real_array
from .common import Feedback, check_array, check_rotation

__all__ = ["check_ex1_matrix", "check_ex1_wing", "check_rotation"]

#: Exercise 1's yaw (about world y) that turns the nose (+z) to world -x, radians.
_EX1_ANGLE = float(np.radians(-90.0))

_LEFT_WING = "the left wing is the object's +x axis: its image is the first column of M_ex"


def check_ex1_matrix(M_ex) -> Feedback:
    """Exercise 1a: the yaw about world y (EQ 13) that points the nose (+z) along world −x.

    Names: turning the wrong way (+90°), degrees passed as radians, the right
    angle about another axis, a 3×3 instead of a 4×4 (via
    :func:`~graphics_transforms.exercises.check_rotation`).
    """
    return check_rotation(M_ex, _t.rotate_y, _EX1_ANGLE, name="M_ex")


def check_ex1_wing(wing_ex) -> Feedback:
    """Exercise 1b: the world direction of the left wing (+x) after exercise 1a's turn (EQ 13).

    Expected: the first column of ``rotate_y(-90°)``, ``(0, 0, 1)``. Names: the
    nose's column (the third) or the fin's (the second), the first *row*
    instead of the first column (the transpose, EQ 7; the same vector as the
    wing after a turn the wrong way), a 4-vector.
    """
    R = _t.rotate_y(_EX1_ANGLE)
    expected = R[:3, 0]
    a, _ = real_array(wing_ex)
    if a is not None and a.shape == (4,):
        return Feedback(False, "expected the 3 world coordinates (x, y, z) of a direction; "
                               "drop the fourth entry (w = 0 for a direction)")
    # rotate_y(-90°)'s first row (0, 0, -1) is also the wing after a +90° turn and the
    # right wing: one vector, one message that covers the three readings
    mistakes = {
        "that is the first row of M_ex (or the wing after turning the wrong way): "
        + _LEFT_WING: R[0, :3],
        "that is where the nose (+z) goes, the third column; " + _LEFT_WING: R[:3, 2],
        "that is where the fin (+y) goes, the second column; " + _LEFT_WING: R[:3, 1],
    }
    return check_array(wing_ex, expected, mistakes=mistakes, name="wing_ex")
