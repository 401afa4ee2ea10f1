#!/usr/bin/env python
"""Look at a notebook as a student sees it: JupyterLab in headless Chromium, screenshots.

Opens a temporary copy of the notebook in a throw-away JupyterLab (loopback, token; the
browser test's harness, ``tests/browser/gt_browser.py``), runs all cells, then for each
``--shot`` runs optional code in the notebook's kernel (e.g. ``frame.value = 1000``: the
live views follow, as if the student had moved the slider) and saves a screenshot of one
cell (input and output) to ``--out``. With no ``--shot`` it saves one picture per code cell
that shows a 3D view or a plot.

Usage::

    python tools/screenshot_notebook.py notebooks/03_incremental_rotation.ipynb \\
        --shot 12 --shot "12::lab.controls['frame'].value = 1000::f1000" --out /tmp/shots

A ``--shot`` is ``CELL[::CODE[::NAME]]``: the 0-based cell index whose element is
captured, the code to run first (in the kernel, after Run All), and the file's name
(default ``cell<CELL>``). Also ``--width`` (default 1280) and ``--click`` (a CSS
selector to click before the shots, e.g. ``.gt-reveal``). Prints every error the page
reports (tracebacks, the views' status-line warnings) and exits 1 if there was one.
Needs Chromium (``/usr/bin/chromium``) and Playwright, like the browser test.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "browser"))

import gt_browser as gb  # noqa: E402

JS_CELL_COUNT = "() => window.__gt.panel.content.widgets.length"
JS_SCROLL_TO = """
(i) => { const c = window.__gt.panel.content.widgets[i]; c.node.scrollIntoView({block: 'start'});
         return c.model.type; }
"""
JS_EXEC = """
async (code) => {
  const k = window.__gt.panel.sessionContext.session.kernel;
  const f = k.requestExecute({code, silent: false, store_history: false});
  let err = null;
  f.onIOPub = (msg) => { if (msg.header.msg_type === 'error')
      err = msg.content.ename + ': ' + msg.content.evalue; };
  await f.done;
  return err;
}
"""
JS_VISUAL_CELLS = """
() => window.__gt.panel.content.widgets.map((c, i) => [i,
   !!c.node.querySelector('img.gt-view3d, .gt-view3d img, .jp-RenderedImage img')])
   .filter(x => x[1]).map(x => x[0])
"""


def parse_shot(text: str):
    """``"12"``, ``"12::code"`` or ``"12::code::name"`` -> ``(12, code, name)``."""
    parts = text.split("::")
    cell, code = int(parts[0]), (parts[1] if len(parts) > 1 else "")
    name = parts[2] if len(parts) > 2 else f"cell{cell}"
    return cell, code, name


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("notebook", type=Path)
    ap.add_argument("--shot", action="append", default=[], help="CELL[::CODE[::NAME]]")
    ap.add_argument("--out", type=Path, default=Path(tempfile.gettempdir()) / "gt-shots")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=900)
    ap.add_argument("--click", action="append", default=[], help="CSS selector to click first")
    args = ap.parse_args(argv)
    from playwright.sync_api import sync_playwright

    args.out.mkdir(parents=True, exist_ok=True)
    nb = args.notebook.resolve()
    problems: list[str] = []
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        root = Path(tmp) / "notebooks"
        root.mkdir()
        (root / nb.name).write_bytes(nb.read_bytes())
        lab = gb.JupyterLab(root=root, state=Path(tmp) / "state").start()
        browser = p.chromium.launch(executable_path=gb.CHROMIUM, headless=True,
                                    args=gb.CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": args.width, "height": args.height})
            page.goto(lab.url("lab", reset="", token=lab.token), wait_until="domcontentloaded")
            page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60_000)
            page.evaluate(gb.JS_OPEN, nb.name)
            page.wait_for_function(gb.JS_KERNEL_IDLE, timeout=60_000, polling=200)
            t0 = time.monotonic()
            page.evaluate(gb.JS_RUN_ALL)
            page.wait_for_function(gb.JS_RUN_FINISHED, timeout=120_000, polling=200)
            print(f"run all: {time.monotonic() - t0:.1f} s")
            for sel in args.click:
                loc = page.locator(sel)
                for i in range(loc.count()):
                    loc.nth(i).scroll_into_view_if_needed()
                    loc.nth(i).click()
                page.wait_for_timeout(1500)
            shots = [parse_shot(s) for s in args.shot] or [
                (i, "", f"cell{i}") for i in page.evaluate(JS_VISUAL_CELLS)]
            for cell, code, name in shots:
                if code:
                    err = page.evaluate(JS_EXEC, code)
                    if err:
                        problems.append(f"--shot {cell}: {code!r} raised {err}")
                    page.wait_for_function(gb.JS_KERNEL_IDLE, timeout=30_000, polling=100)
                    page.wait_for_timeout(800)  # the new frame travels to the page
                page.evaluate(JS_SCROLL_TO, cell)
                page.wait_for_timeout(400)
                el = page.locator(".jp-Notebook .jp-Cell").nth(cell)
                path = args.out / f"{nb.stem}-{name}.png"
                el.screenshot(path=str(path), animations="disabled")
                print(f"wrote {path}")
            report = page.evaluate(gb.JS_PROBLEMS)
            problems += report["problems"]
        finally:
            browser.close()
            lab.stop()
    for line in problems:
        print("PROBLEM:", line)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
