"""Keypress-to-new-frame latency in a real JupyterLab in headless Chromium (by hand, not a test).

For each notebook (default: every ``notebooks/*.ipynb``) it starts JupyterLab on a
temporary copy of ``notebooks/`` (the same harness as ``tests/browser``), runs all cells,
then presses ArrowRight/ArrowLeft on the ``.gt-main-slider`` handle ``--presses`` times,
one at a time, and records for each press, in the page's own clock:

- ``src``:   keydown -> the view's ``<img src>`` changed (the kernel's frame arrived);
- ``paint``: keydown -> first animation frame painted after the new image loaded.

Prints median and p95 per notebook (target: keypress to changed pixels <= 250 ms) and
writes ``benchmarks/results/browser.json``. Usage::

    .venv/bin/python benchmarks/bench_browser.py [--presses 30] [--hub] [NOTEBOOK ...]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "browser"))

import gt_browser as gb  # noqa: E402


def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def settle(page, el):
    el.scroll_into_view_if_needed()
    el.evaluate("e => { e.__gtBox = null; e.__gtSame = 0; }")
    page.wait_for_function(gb.JS_SETTLED, arg=el.element_handle(), polling="raf", timeout=10_000)


def bench_notebook(browser, lab, name: str, presses: int) -> dict:
    context = browser.new_context(viewport={"width": 1280, "height": 960})
    context.set_default_timeout(30_000)
    page = context.new_page()
    try:
        page.goto(lab.url("lab", reset="", token=lab.token), wait_until="domcontentloaded",
                  timeout=60_000)
        page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60_000)
        page.evaluate(gb.JS_OPEN, name)
        page.wait_for_function(gb.JS_KERNEL_IDLE, timeout=60_000, polling=100)
        t0 = time.monotonic()
        page.evaluate(gb.JS_RUN_ALL)
        page.wait_for_function(gb.JS_RUN_FINISHED, timeout=90_000, polling=100)
        run_s = time.monotonic() - t0
        problems = page.evaluate(gb.JS_PROBLEMS)["problems"]
        if problems:
            return {"notebook": name, "error": problems[:3]}
        page.wait_for_function(gb.JS_VIEWS_READY, timeout=20_000, polling=100)
        handle = page.locator(gb.HANDLE_SELECTOR).first
        settle(page, handle)
        src, paint = [], []
        for _ in range(presses):
            probe = page.evaluate(gb.JS_ARM_PROBE)
            value, lo, hi = (float(probe[k]) for k in ("value", "min", "max"))
            key = "ArrowRight" if hi - value >= value - lo else "ArrowLeft"
            handle.press(key)
            page.wait_for_function(gb.JS_PROBE_DONE, timeout=10_000, polling="raf")
            p = page.evaluate(gb.JS_PROBE_RESULT)
            if p["paint"] is None:
                return {"notebook": name, "error": [f"no frame: {p}"]}
            src.append(p["src"] - p["key"])
            paint.append(p["paint"] - p["key"])
        return {
            "notebook": name, "run_all_s": round(run_s, 2), "presses": presses,
            "src_median_ms": round(statistics.median(src), 1),
            "src_p95_ms": round(pct(src, 0.95), 1),
            "paint_median_ms": round(statistics.median(paint), 1),
            "paint_p95_ms": round(pct(paint, 0.95), 1),
            "paint_max_ms": round(max(paint), 1),
        }
    finally:
        try:
            page.evaluate(gb.JS_SHUTDOWN)
        except Exception:
            pass
        context.close()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="*", help="notebook file names (default: all)")
    ap.add_argument("--presses", type=int, default=30)
    ap.add_argument("--hub", action="store_true", help="serve under /user/student/")
    args = ap.parse_args(argv)
    names = args.notebooks or [p.name for p in gb.notebook_paths()]
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix="gt-bench-browser-") as tmp, sync_playwright() as pw:
        root = gb.copy_notebooks(Path(tmp) / "notebooks")
        if not names:
            names = [gb.make_demo_notebook(root / gb.DEMO_NAME).name]
        lab = gb.JupyterLab(root, Path(tmp) / "state",
                            base_url="/user/student/" if args.hub else "/").start()
        browser = pw.chromium.launch(executable_path=gb.CHROMIUM, headless=True,
                                     args=gb.CHROMIUM_ARGS)
        results = []
        try:
            for name in names:
                r = bench_notebook(browser, lab, name, args.presses)
                results.append(r)
                if "error" in r:
                    print(f"{name}: FAILED {r['error']}")
                else:
                    print(f"{name}: keypress->painted median {r['paint_median_ms']:.0f} ms, "
                          f"p95 {r['paint_p95_ms']:.0f} ms, max {r['paint_max_ms']:.0f} ms; "
                          f"->src changed median {r['src_median_ms']:.0f} ms "
                          f"(n={r['presses']}, target <= 250 ms)")
        finally:
            browser.close()
            lab.stop()
    out = REPO / "benchmarks" / "results"
    out.mkdir(parents=True, exist_ok=True)
    (out / "browser.json").write_text(json.dumps(results, indent=1))
    return 1 if any("error" in r for r in results) else 0


if __name__ == "__main__":
    raise SystemExit(main())
