"""What both the live view and the widgets need: main-loop lookup and callback error reporting.

A leaf module (it imports nothing of the views layer), so :mod:`.live` and
:mod:`.widgets` both import it and never each other in a cycle.
"""

from __future__ import annotations

import asyncio
import logging

__all__ = ["ERRORS", "report_error", "log"]

log = logging.getLogger("graphics_transforms.views")
# No "last resort" printing to stderr in a notebook: the status line shows the
# message; tests read ERRORS or attach their own handler (pytest's caplog).
log.addHandler(logging.NullHandler())

#: Every exception caught in a widget callback, newest last (tests read it).
ERRORS: list[BaseException] = []
_MAX_ERRORS = 200


def report_error(exc: BaseException, status=None, where: str = "update") -> str:
    """Log ``exc``, keep it in :data:`ERRORS`, show a one-line message in ``status``."""
    ERRORS.append(exc)
    del ERRORS[:-_MAX_ERRORS]
    log.warning("%s failed: %s: %s", where, type(exc).__name__, exc)
    msg = f"{type(exc).__name__}: {exc}"
    if len(msg) > 160:
        msg = msg[:157] + "..."
    if status is not None:
        try:
            status.error(msg)
        except Exception:  # pragma: no cover - never let the status line raise
            pass
    return msg


def _main_loop(loop=None):
    if loop is not None:
        return loop
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None
