"""One build of the whole course website (00-05), shared by the site's tests in one process.

``tests/browser/test_site.py`` checks it both as files and in headless Chromium (the browser
session's one Playwright); it is built once per pytest process (``tools/build_site.py`` with
every notebook, about 80-120 s on this machine) into a temporary folder, executed in a kernel
from the notebooks as they are (no cache: the folder is new).
"""

from __future__ import annotations

import atexit
import functools
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
LIVE_URL = "https://hub.example.org/hub/user-redirect/lab/tree/{path}"


def notebooks() -> list[Path]:
    """The course's notebooks, as the site builds them (``NN_*.ipynb``)."""
    return sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))


def missing() -> str | None:
    """Why the site cannot be built here (None: it can)."""
    try:
        import jupyter_book  # noqa: F401
        import jupyter_server_mathjax  # noqa: F401
    except ImportError as exc:  # pragma: no cover - depends on the venv
        return f"the site build needs the 'site' extra ({exc}); pip install -e '.[site]'"
    return None


@functools.lru_cache(maxsize=1)
def build() -> tuple[Path, dict]:
    """``(OUT/html, build.json)`` of a fresh build of the whole site (AssertionError if it fails).

    ``GT_SITE_DIR=_site`` reads a site built already (``make site``) instead: the tests of a
    change to the tests themselves in seconds. Its live link must then be :data:`LIVE_URL`
    (``make site LIVE_URL=...``).
    """
    given = os.environ.get("GT_SITE_DIR")
    if given:
        out = Path(given).resolve()
        print(f"\nsite tests read the site built in {out} (GT_SITE_DIR), not a new build",
              file=sys.stderr)
        return out / "html", json.loads((out / "build.json").read_text())
    out = Path(tempfile.mkdtemp(prefix="gt-site-"))
    atexit.register(shutil.rmtree, out, ignore_errors=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTEST_")}
    jobs = os.environ.get("GT_SITE_JOBS", "1")  # make test's other worker has the other core
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "build_site.py"), "--out", str(out),
         "--jobs", jobs, "--live-url", LIVE_URL],
        capture_output=True, text=True, env=env, cwd=ROOT, timeout=900)
    assert proc.returncode == 0, \
        f"the site build failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    info = json.loads((out / "build.json").read_text())
    print(f"\nsite build of {len(info['notebooks'])} notebooks: {info['total_s']} s "
          f"(execute {info['execute_s']} s, pages {info['book_s']} s), "
          f"{info['total'] / 1e6:.1f} MB", file=sys.stderr)
    return out / "html", info
