"""Every notebook, run in headless Chromium in JupyterLab and in Notebook 7, its main slider
moved by key presses.

For each ``notebooks/*.ipynb`` (collected at import), in each mode (``local``: the server at
``/``; ``hub``: under ``/user/student/`` with every request to another host or port aborted)
and in each client (``lab``: JupyterLab; ``notebook7``: Jupyter Notebook 7's
``/notebooks/<path>``) -- each notebook once in each mode and once in each client, two runs
per notebook (``GT_BROWSER_FULL=1``: all four) -- the test opens the notebook, clears
outputs, runs all cells, waits until every code cell ran and the kernel is idle, and asserts:

- no error output and no traceback: cell outputs (model and DOM), stderr and errors on the
  kernel's iopub channel (so widget-callback failures after a slider move count too), the
  views layer's ``.gt-status`` warning line, "Error displaying widget";
- no accessibility violation of impact serious or critical in the notebook's rendered
  outputs (``.jp-OutputArea-output``: the project's views, panels and figures, not the
  client's own chrome), by axe-core (``make test`` installs it from npm into
  ``.venv/axe``; without it the audit is skipped with the reason printed, and under
  ``GT_REQUIRE_BROWSER=1`` that is a failure), run after the slider moves, once per
  notebook (in its JupyterLab run: every output is in the page there);
- at least one widget and one ``.gt-view3d`` image with a loaded, non-empty ``src``;
- 3 real ArrowRight (or ArrowLeft at the top end) presses on the ``.gt-main-slider``
  handle each change the view's pixels (element screenshots), and every new frame is
  neither blank/black/one colour (std, colour count) nor garbage (colour overlap with the
  first frame: the black-view trap of GUIDE section 6 gives black or noise frames);
- the key presses stay with the slider: the notebook's active cell does not change and the
  page does not scroll (in Notebook 7 the notebook takes the arrow keys unless the panel
  holds ``views.keyboard.guard()``; a notebook without it is moved with PageUp/PageDown
  there, the rest is checked, and the test xfails saying so).

Printed, not asserted (target <= 250 ms): keydown -> first animation frame painted with
the new image (page clock), and keydown -> changed element screenshot (wall clock; an
upper bound that includes screenshot time). Screenshots after the moves go to
``tests/screenshots/<notebook>-<mode>-<client>.png`` plus ``-view.png`` / ``-view-before.png``.

Environment: ``GT_REQUIRE_BROWSER=1`` makes a missing Chromium a failure (``.ci/run``);
``GT_CHROMIUM`` overrides ``/usr/bin/chromium``; ``GT_BROWSER_NOTEBOOKS=<dir>`` tests
other notebooks (e.g. the broken variants of ``gt_browser.make_demo_notebook``);
``GT_BROWSER_DEMO=1`` adds the harness' own demo notebook.
"""

from __future__ import annotations

import os
import time
from urllib.parse import urlsplit

import pytest

try:
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
except ImportError:  # the fixtures skip (or fail under GT_REQUIRE_BROWSER=1) with the reason
    PlaywrightTimeout = TimeoutError

import gt_browser as gb

NOTEBOOKS = [p.name for p in gb.notebook_paths()]
if not NOTEBOOKS or os.environ.get("GT_BROWSER_DEMO") == "1":
    NOTEBOOKS.append(gb.DEMO_NAME)  # the harness' own demo, until real notebooks exist


def _cases(mode: str):
    """(notebook, mode, client) of one mode: each notebook once per mode and once per client.

    The ``local`` cases run here, the ``hub`` cases in ``test_notebooks_under_a_hub.py``: two
    modules of about 7 minutes each, so make test's two pytest-xdist workers share them
    (``--dist loadscope`` keeps a module on one worker).

    Alternating keeps the cost of the JupyterLab-only suite (two runs per notebook) while
    every notebook runs in Notebook 7 and under the hub URL: even positions run Notebook 7
    locally and JupyterLab under the hub, odd ones the other way round. (Every student copy
    also runs in JupyterLab locally, in test_release_in_browser.py.)
    """
    full = os.environ.get("GT_BROWSER_FULL") == "1"
    cases = []
    for i, nb in enumerate(NOTEBOOKS):
        if full:
            pairs = [(m, c) for m in ("local", "hub") for c in gb.CLIENTS]
        elif i % 2 == 0:
            pairs = [("local", "notebook7"), ("hub", "lab")]
        else:
            pairs = [("local", "lab"), ("hub", "notebook7")]
        cases += [pytest.param(nb, m, c, id=f"{nb.removesuffix('.ipynb')}-{m}-{c}")
                  for m, c in pairs if m == mode]
    return cases


RUN_TIMEOUT_MS = 90_000  # a whole notebook, run all cells
KERNEL_TIMEOUT_MS = 60_000  # kernel start
FRAME_TIMEOUT_MS = 10_000  # one key press to a new frame
KEY_PRESSES = 3
MIN_STD, MIN_COLOURS = 3.0, 16  # below this a frame counts as blank / one colour
MIN_OVERLAP = 0.5  # colour-histogram overlap with the first frame (gb.colour_overlap)
MAX_SCROLL_PX = 8  # a key press may move the slider's handle this much on screen, no more


def _open_lab(page, lab, notebook: str, client: str = "lab") -> None:
    """Open ``notebook`` in ``client`` (JupyterLab, or Notebook 7's /notebooks/<path>)."""
    page.goto(lab.client_url(client, "" if client == "lab" else notebook),
              wait_until="domcontentloaded", timeout=60_000)
    page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60_000)
    page.evaluate(gb.JS_OPEN, [notebook, client])
    # Wait for the kernel; accept any dialog on the way (e.g. a kernel picker).
    deadline = time.monotonic() + KERNEL_TIMEOUT_MS / 1000
    while True:
        left = max(1_000, int((deadline - time.monotonic()) * 1000))
        state = page.wait_for_function(
            f"() => ({gb.JS_KERNEL_IDLE})() ? 'idle' : ({gb.JS_DIALOG})() ? 'dialog' : false",
            timeout=left, polling=100).json_value()
        if state == "idle":
            return
        text = page.locator(".jp-Dialog").first.inner_text()
        print(f"dismissing dialog: {text[:200]!r}")
        page.locator(".jp-Dialog .jp-mod-accept").first.click()
        if time.monotonic() > deadline:
            pytest.fail(f"kernel for {notebook} not idle after {KERNEL_TIMEOUT_MS} ms")


def _settle(page, el) -> None:
    """Scroll ``el`` into view and wait until its box stays put for 3 animation frames."""
    el.scroll_into_view_if_needed()
    el.evaluate("e => { e.__gtBox = null; e.__gtSame = 0; }")
    page.wait_for_function(gb.JS_SETTLED, arg=el.element_handle(), polling="raf",
                           timeout=10_000)


def _shot(page, el, settle: bool = True) -> bytes:
    """Element screenshot taken while the element's box stays put (before == after)."""
    for _ in range(5):
        if settle:
            _settle(page, el)
        r0 = el.evaluate(gb.JS_RECT)
        png = el.screenshot(animations="disabled", timeout=10_000)
        if r0["inside"] and el.evaluate(gb.JS_RECT) == r0:
            return png
        settle = True
    pytest.fail(f"the view's position kept moving; cannot take a reliable screenshot: {r0}")


def _view_shots(page, views) -> list[bytes]:
    return [_shot(page, views.nth(i)) for i in range(views.count())]


def _assert_no_problems(page, when: str) -> dict:
    report = page.evaluate(gb.JS_PROBLEMS)
    assert not report["problems"], f"errors {when}:\n" + "\n".join(report["problems"])
    return report


@pytest.mark.browser
@pytest.mark.parametrize("notebook, lab, client", _cases("local"), indirect=["lab"])
def test_notebook_runs_and_view_follows_slider(lab, lab_page, notebook, client):
    check_notebook_run(lab, lab_page, notebook, client)


def check_notebook_run(lab, lab_page, notebook: str, client: str) -> None:
    """One case of this module's docstring (also run by test_notebooks_under_a_hub.py)."""
    page, mode = lab_page, lab.mode
    stem = notebook.removesuffix(".ipynb")
    result = {"mode": mode, "client": client, "notebook": notebook, "status": "failed",
              "log": page.gt_log}
    gb.RESULTS.append(result)

    _open_lab(page, lab, notebook, client)

    # Run all cells (outputs cleared first so execution counts prove a fresh run).
    t0 = time.monotonic()
    page.evaluate(gb.JS_RUN_ALL)
    page.wait_for_function(gb.JS_RUN_FINISHED, timeout=RUN_TIMEOUT_MS, polling=100)
    result["run_s"] = time.monotonic() - t0
    assert not page.evaluate(gb.JS_DIALOG), (
        "a dialog opened while running: " + page.locator(".jp-Dialog").first.inner_text())
    report = _assert_no_problems(page, "after run-all")
    assert report["cellsRun"] > 0, "no code cell was executed"

    # Widgets and the 3D view rendered (in a windowed notebook, once the slider's cell is shown).
    page.evaluate(gb.JS_FIND_HANDLE)
    # (a view drawn later, e.g. a canvas Notebook 7 re-attaches as it scrolls, counts once ready)
    for _ in range(3):
        page.wait_for_function(gb.JS_VIEWS_READY, timeout=20_000, polling=100)
        seen = page.evaluate(gb.JS_WIDGETS)
        if seen["viewsReady"] == seen["views"]:
            break
        page.wait_for_timeout(1000)
    assert seen["widgets"] >= 1, f"no widget rendered: {seen}"
    assert seen["views"] >= 1 and seen["viewsReady"] == seen["views"], f"3D view missing: {seen}"
    assert seen["handles"] >= 1, f"no {gb.HANDLE_SELECTOR} found: {seen}"

    views = page.locator(gb.VIEW_IMG_SELECTOR)
    handle = page.locator(gb.HANDLE_SELECTOR).first
    before = _view_shots(page, views)
    draws = page.evaluate(gb.JS_DRAW_COUNTS)
    for i, shot in enumerate(before):
        st = gb.frame_stats(shot)
        assert st["std"] > MIN_STD and st["colours"] >= MIN_COLOURS, (
            f"view {i} is blank/one colour before the slider moved: {st}")

    # Move the main slider with real key presses on its handle.
    _settle(page, handle)
    probe = page.evaluate(gb.JS_ARM_PROBE)
    room_right = float(probe["max"]) - float(probe["value"])
    room_left = float(probe["value"]) - float(probe["min"])
    key = "ArrowRight" if room_right >= room_left else "ArrowLeft"
    # Notebook 7 gives the arrow keys to the notebook unless the panel has keyboard.guard()
    # (graphics_transforms/views/keyboard.py): then move it with PageUp/PageDown (five
    # steps; not bound in the notebook, so they reach it), check the rest, xfail at the end.
    # (Not Home/End: on a -180..180 angle slider both ends are the same pose.)
    unguarded = client == "notebook7" and not page.evaluate(gb.JS_HAS_KEYGUARD)
    keys = ((["PageUp", "PageDown"] if key == "ArrowRight" else ["PageDown", "PageUp"])
            if unguarded else [key])
    # focusing the handle makes its cell the active one: measure from there
    handle.focus()
    _settle(page, handle)
    where = page.evaluate(gb.JS_KEY_STATE)
    latency, pixel_ms, overlap, last = [], [], [], list(before)
    for n in range(KEY_PRESSES):
        page.evaluate(gb.JS_ARM_PROBE)
        key = keys[n % len(keys)]
        # measured just before the press (the element screenshots below scroll the page)
        before_press = page.evaluate(gb.JS_KEY_STATE)
        t_press = time.perf_counter()
        handle.press(key)
        # the kernel pushes a new frame: some view's src changes and the image loads ...
        try:
            page.wait_for_function(gb.JS_PROBE_DONE, timeout=FRAME_TIMEOUT_MS, polling="raf")
        except PlaywrightTimeout:
            pass
        p = page.evaluate(gb.JS_PROBE_RESULT)
        errors = page.evaluate("() => window.__gt.errors")
        if errors or p["paint"] is None:
            pytest.fail(
                f"press {n + 1} of {key}: " + ("the kernel reported an error" if errors else
                f"no 3D view got a new frame within {FRAME_TIMEOUT_MS} ms") +
                f"; slider/frame probe {p}; kernel errors:\n" + "\n".join(errors), pytrace=False)
        assert p["before"] != p["after"], f"{key} did not move the slider: {p}"
        now = page.evaluate(gb.JS_KEY_STATE)
        assert now["active"] == where["active"], (
            f"press {n + 1} of {key} moved the notebook's active cell from {where['active']} "
            f"to {now['active']}: the notebook took the key, not the slider")
        assert abs(now["y"] - before_press["y"]) <= MAX_SCROLL_PX, (
            f"press {n + 1} of {key} scrolled the page (the handle moved from "
            f"y={before_press['y']} to y={now['y']}): the notebook took the key, not the slider")
        latency.append(p["paint"] - p["key"])  # keydown -> first frame painted with the new image
        # ... and its pixels change on screen (wall clock, screenshots polled)
        i, deadline = p["view"], t_press + FRAME_TIMEOUT_MS / 1000
        while True:
            shot = _shot(page, views.nth(i), settle=False)  # in place already: no waits
            if gb.frame_diff(last[i], shot)["changed"] > 0:
                pixel_ms.append((time.perf_counter() - t_press) * 1000)
                break
            assert time.perf_counter() < deadline, (
                f"press {n + 1}: view {i} got a new frame but its pixels did not change "
                f"within {FRAME_TIMEOUT_MS} ms: {gb.frame_stats(shot)}")
        st, ov = gb.frame_stats(shot), gb.colour_overlap(before[i], shot)
        overlap.append(ov)
        assert st["std"] > MIN_STD and st["colours"] >= MIN_COLOURS, (
            f"press {n + 1}: view {i} went blank/black/one colour: {st}")
        assert ov >= MIN_OVERLAP, (
            f"press {n + 1}: view {i} no longer looks like the scene (colour overlap with "
            f"the first frame {ov:.3f} < {MIN_OVERLAP}): black or garbage frame? {st}")
        last[i] = shot
    page.wait_for_function(gb.JS_VIEWS_READY, timeout=FRAME_TIMEOUT_MS, polling=100)
    page.wait_for_function(gb.JS_KERNEL_IDLE, timeout=FRAME_TIMEOUT_MS, polling=100)
    result.update(latency_ms=latency, pixel_ms=pixel_ms, overlap=min(overlap))

    # Every view after the moves: those that changed must still show the scene. A WebGL view
    # that made no draw call since its first screenshot shows the same pixels: not shot again.
    redrew = [d is None or d != d0 for d0, d in zip(draws, page.evaluate(gb.JS_DRAW_COUNTS))]
    after = [_shot(page, views.nth(i)) if redrew[i] else before[i] for i in range(len(before))]
    changed = [i for i, (a, b) in enumerate(zip(before, after))
               if gb.frame_diff(a, b)["changed"] > 0.001]
    assert changed, "moving the main slider did not change any 3D view"
    for i in changed:
        st = gb.frame_stats(after[i])
        assert st["std"] > MIN_STD and st["colours"] >= MIN_COLOURS, (
            f"view {i} after the slider moved is blank/black/one colour: {st}")
        assert gb.colour_overlap(before[i], after[i]) >= MIN_OVERLAP, (
            f"view {i} after the slider moved no longer looks like the scene: {st}")
    result["views"] = f"{len(changed)}/{len(after)} views changed ({sum(redrew)} redrew)"

    # Screenshots: the page with the slider and the view it moved, and that view alone.
    gb.SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    _settle(page, views.nth(changed[0]))
    _settle(page, handle)
    page.screenshot(path=str(gb.SCREENSHOTS / f"{stem}-{mode}-{client}.png"))
    (gb.SCREENSHOTS / f"{stem}-{mode}-{client}-view.png").write_bytes(after[changed[0]])
    (gb.SCREENSHOTS / f"{stem}-{mode}-{client}-view-before.png").write_bytes(before[changed[0]])

    _assert_no_problems(page, "after moving the slider")

    # Accessibility audit: axe-core on the notebook's rendered outputs (the project's HTML),
    # once per notebook: in its JupyterLab run (which holds every cell in the page; Notebook
    # 7 attaches cells as they scroll into view).
    audit = gb.axe_outputs(page) if client == "lab" else {}
    result["axe"] = audit
    if audit and "skipped" not in audit:
        assert audit["outputs"] >= audit["expected"] > 0, (
            f"the accessibility audit saw {audit['outputs']} of the notebook's "
            f"{audit['expected']} outputs")
        assert not audit["violations"], (
            f"axe-core {audit['version']}: serious/critical accessibility violations in "
            f"{notebook}'s outputs ({client}):\n" + gb.axe_message(audit))
    loopback = [u for u in page.gt_log["blocked"]
                if urlsplit(u).hostname in ("127.0.0.1", "localhost", "::1", "0.0.0.0")]
    assert not loopback, f"the page needed a port other than Jupyter's: {loopback[:5]}"
    result["status"] = "ok"
    print(f"{mode} {client} {notebook}: run-all {result['run_s']:.1f} s; keypress->frame painted "
          f"{[round(x) for x in latency]} ms; ->changed pixels {[round(x) for x in pixel_ms]} ms")
    if unguarded:
        result["status"] = "ok with PageUp/PageDown; arrow keys not tested (no keyboard guard)"
        pytest.xfail("in Notebook 7 the arrow keys go to the notebook: this notebook's panels "
                     "have no graphics_transforms.views.keyboard.guard() yet (PageUp/PageDown "
                     "moved the slider and the view followed; everything else passed)")
