"""Exercise checkers: feedback that names the mistake (numpy and the core only).

Layout (GUIDE §1): :mod:`.common` holds the shared machinery (:class:`Feedback`,
:func:`check_array`, :func:`check_quaternion`, :func:`check_bool`,
:func:`check_rotation`, :func:`common_matrix_mistakes`, the common-mistake
messages); one module per notebook holds that notebook's checkers, named like
its views module:

=======================  =================================================
notebook                 checkers
=======================  =================================================
00_start_here            :mod:`graphics_transforms.exercises.start_here`
01_spaces                :mod:`graphics_transforms.exercises.spaces`
02_homogeneous_matrices  :mod:`graphics_transforms.exercises.homogeneous`
03_incremental_rotation  :mod:`graphics_transforms.exercises.incremental`
04_gimbal_lock           :mod:`graphics_transforms.exercises.gimbal`
05_quaternion_slerp      :mod:`graphics_transforms.exercises.slerp`
=======================  =================================================

Nothing here imports pyvista, ipywidgets or matplotlib; the views import the
exercises, never the other way.

How a grade cell uses a checker (nbgrader scores a grade cell by whether it
raises, never by what it displays, so it must ``assert``)::

    feedback = ex.check_ex1(M1)          # the expected values live in the checker
    assert feedback, feedback.message    # wrong -> AssertionError with the diagnosis
    display(feedback)                    # right -> shows "✓ Correct"

(``display``, not a bare ``feedback``: nbgrader reads the value of a cell's last
expression as a partial-credit score.) :func:`require` raises the same way in one call.
"""

from __future__ import annotations

from .common import *  # noqa: F401,F403
from .common import __all__ as _common_all
from .common import (  # noqa: F401  the common-mistake messages, for checkers to compose
    DEG_AS_RAD_MSG,
    NEGATION_MSG,
    RAD_AS_DEG_MSG,
    REVERSED_MSG,
    ROTATION_SIGN_MSG,
    SIGN_MSG,
    TRANSPOSE_MSG,
    WRONG_AXIS_MSG,
)

__all__ = list(_common_all)
