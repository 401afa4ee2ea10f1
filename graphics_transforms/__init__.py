"""graphics_transforms: the support package of the graphics-transforms notebooks.

It teaches chapter 2 of Parent, *Computer Animation: Algorithms and Techniques*
(spaces, transformations, orientation); docstrings cite the book's ``EQ n`` and
``FIGURE n`` numbers.

Conventions (the default here is ...)
-------------------------------------
- **Column vectors**: points transform as ``P' = M P`` (EQ 6). Row vectors
  (EQ 7, ``P' = P Mᵀ``) only where a function says so.
- **Right-handed** world, rotations are **active** (they move the object, not
  the axes) and follow the right-hand rule: a positive angle about an axis
  turns counter-clockwise when the axis points at you.
- **Radians** in the API; degrees only in widgets and printed text.
- **Quaternions** are arrays ``[s, x, y, z]``, scalar first as in the book.
  ``quat_rotate(q, v)`` computes ``q·v·q⁻¹`` and rotates by **+θ**; the book's
  EQ 24 form ``q⁻¹·v·q`` (which rotates by −θ) is ``quat_rotate_book``.
- **Stacks**: every function takes one item or a stack (leading dimensions
  broadcast) and returns the same leading shape.
- **Bad input** raises ``ValueError`` saying what was expected and what arrived.

The core (this package minus :mod:`graphics_transforms.views`) imports only
numpy. The views layer (pyvista, ipywidgets, matplotlib) is imported lazily:
``from graphics_transforms import views``.
"""

from __future__ import annotations

from importlib import import_module as _import_module

from .transforms import *  # noqa: F401,F403
from .camera import *  # noqa: F401,F403
from .orthonormal import *  # noqa: F401,F403
from .angles import *  # noqa: F401,F403
from .axis_angle import *  # noqa: F401,F403
from .quaternions import *  # noqa: F401,F403
from .pipeline import *  # noqa: F401,F403
from .placement import *  # noqa: F401,F403
from .drift import *  # noqa: F401,F403

from . import transforms as _t, camera as _c, orthonormal as _o, angles as _a
from . import axis_angle as _aa, quaternions as _q, pipeline as _p, placement as _pl
from . import drift as _dr

__version__ = "0.1.0"
__all__ = sorted(
    set(_t.__all__) | set(_c.__all__) | set(_o.__all__) | set(_a.__all__)
    | set(_aa.__all__) | set(_q.__all__) | set(_p.__all__) | set(_pl.__all__)
    | set(_dr.__all__)
)


def __getattr__(name: str):
    # Lazy submodules: the views layer pulls in pyvista/ipywidgets/matplotlib,
    # so it is imported only when a notebook asks for it.
    if name in {"views", "exercises"}:
        return _import_module(f".{name}", __name__)
    raise AttributeError(f"module 'graphics_transforms' has no attribute {name!r}")
