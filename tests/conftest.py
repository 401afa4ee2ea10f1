"""Shared pytest configuration.

Hypothesis profiles: ``default`` (what ``make test`` and CI run) keeps the
property tests quick on a 2-core machine; ``thorough`` is for hunting bugs by
hand: ``HYPOTHESIS_PROFILE=thorough make test-fast``.
"""

import os

# Views tests render off screen; set this before anything imports pyvista.
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")
os.environ.setdefault("MPLBACKEND", "Agg")

from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile(
    "default", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.register_profile("thorough", max_examples=2000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))


def pytest_collection_modifyitems(config, items):
    """Run the browser tests last.

    They are the slowest, and Playwright's sync API keeps an asyncio loop
    running on the main thread for the rest of the session, which would break
    unit tests that start their own loop (the views' cross-thread test).
    """
    items.sort(key=lambda item: item.get_closest_marker("browser") is not None)


import numpy as _np  # noqa: E402
import pytest as _pytest  # noqa: E402


#: numpy's print options before any test module is imported (as a fresh kernel has them).
_FRESH_PRINTOPTIONS = _np.get_printoptions()


def pytest_collection_finish(session):
    """Importing the test modules must not change how numpy prints: colour-science (imported
    by test_palette.py) sets ``legacy="1.13"`` at import, which padded every later printed
    vector ("[ 1.  0.  0.]") on that worker."""
    _np.set_printoptions(**_FRESH_PRINTOPTIONS)


@_pytest.fixture(autouse=True)
def _fresh_numpy_printoptions():
    """Each test starts with numpy's print options as a fresh kernel has them: notebooks that
    tests run in-process (tests/nbexec.py) call np.set_printoptions, which would otherwise
    leak into every later test's printed text."""
    saved = _np.get_printoptions()
    yield
    _np.set_printoptions(**saved)


@_pytest.fixture
def webgl(monkeypatch):
    """Build views as a live notebook in a browser would (k3d back end), restored afterwards."""
    from graphics_transforms.views import _env

    monkeypatch.setitem(_env._STATE, "mode", "live")
    monkeypatch.setitem(_env._STATE, "backend", "webgl")
    yield
