"""Package-level tests: light import, documented public names."""

import importlib
import inspect
import re
import subprocess
import sys

import pytest

import graphics_transforms as gt

HEAVY = ["pyvista", "vtk", "matplotlib", "ipywidgets"]
CITES = re.compile(r"\b(EQ|FIGURE) \d+|\bno EQ\b")
# Modules whose every public name must cite the book (or say "no EQ" and why).
CITING_MODULES = {
    "graphics_transforms.transforms",
    "graphics_transforms.camera",
    "graphics_transforms.orthonormal",
    "graphics_transforms.exercises",
    "graphics_transforms.exercises.start_here",
    "graphics_transforms.exercises.spaces",
    "graphics_transforms.exercises.homogeneous",
    "graphics_transforms.drift",
    "graphics_transforms.exercises.incremental",
    "graphics_transforms.exercises.gimbal",
    "graphics_transforms.exercises.slerp",
}


def test_import_does_not_pull_in_the_views_stack():
    code = (
        "import sys, graphics_transforms\n"
        f"heavy = [m for m in {HEAVY!r} if m in sys.modules]\n"
        "print(','.join(heavy))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"import graphics_transforms imported {out.stdout.strip()}"


def test_exercises_module_is_numpy_only():
    code = (
        "import sys, graphics_transforms.exercises\n"
        f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_all_names_exist():
    missing = [name for name in gt.__all__ if not hasattr(gt, name)]
    assert not missing
    assert len(gt.__all__) == len(set(gt.__all__))


def test_core_names_are_at_top_level():
    for name in ["translate", "scale", "rotate_x", "rotate_y", "rotate_z", "rotate_axis",
                 "transform_points", "camera_frame", "orthonormalize", "compose"]:
        assert name in gt.__all__, name


PUBLIC_CALLABLES = [n for n in gt.__all__ if callable(getattr(gt, n))]


@pytest.mark.parametrize("name", PUBLIC_CALLABLES)
def test_public_name_has_a_docstring(name):
    obj = getattr(gt, name)
    doc = inspect.getdoc(obj) or ""
    assert len(doc) >= 20, f"{name} needs a docstring"


def _citing_objects():
    for mod_name in sorted(CITING_MODULES):
        mod = importlib.import_module(mod_name)
        for name in mod.__all__:
            obj = getattr(mod, name)
            if callable(obj):  # data (RIGID_CASES) has no docstring of its own
                yield f"{mod_name}.{name}", obj


@pytest.mark.parametrize("qualname, obj", list(_citing_objects()), ids=lambda x: x if isinstance(x, str) else "")
def test_docstring_cites_the_book(qualname, obj):
    doc = inspect.getdoc(obj) or ""
    assert CITES.search(doc), f"{qualname}: cite an EQ/FIGURE or say 'no EQ' and why"


def test_exercises_is_lazy_attribute():
    import graphics_transforms.exercises as ex

    assert gt.exercises is ex
    with pytest.raises(AttributeError):
        gt.no_such_thing  # noqa: B018
