"""Every notebook, run in a real JupyterLab in headless Chromium, its main slider moved by key presses.

For each ``notebooks/*.ipynb`` and each mode (``local``; ``hub`` = base URL
``/user/student/`` with every other port blocked) the test opens the notebook, runs all
cells, waits for the kernel to go idle, and asserts:

- no error output, no traceback (cell outputs, stderr, widget callbacks via iopub) and no
  "Error displaying widget" anywhere;
- at least one widget and one ``.gt-view3d`` image with a loaded, non-empty ``src``;
- pressing ArrowRight on the ``.gt-main-slider`` handle changes the 3D view's pixels and
  the new frame is neither blank nor one colour.

It prints the keypress-to-new-frame latency (target <= 250 ms; printed, not asserted) and
saves ``tests/screenshots/<notebook>-<mode>.png`` (plus ``-view.png``) after the moves.
"""

from __future__ import annotations

import os
import time

import pytest

import gt_browser as gb

NOTEBOOKS = [p.name for p in gb.notebook_paths()]
if not NOTEBOOKS or os.environ.get("GT_BROWSER_DEMO") == "1":
    NOTEBOOKS.append(gb.DEMO_NAME)  # the harness' own demo, until real notebooks exist

RUN_TIMEOUT_MS = 90_000  # a whole notebook, run all cells
KERNEL_TIMEOUT_MS = 60_000  # kernel start
FRAME_TIMEOUT_MS = 10_000  # one key press to a new frame
KEY_PRESSES = 5
MIN_STD, MIN_COLOURS = 3.0, 16  # below this a frame counts as blank / one colour
MIN_OVERLAP = 0.5  # colour-histogram overlap with the first frame (gb.colour_overlap)


def _open_lab(page, lab, notebook: str) -> None:
    page.goto(lab.url("lab", reset="", token=lab.token), wait_until="domcontentloaded",
              timeout=60_000)
    page.wait_for_function("() => window.jupyterapp !== undefined", timeout=60_000)
    page.evaluate(gb.JS_OPEN, notebook)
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


def _view_shots(views) -> list[bytes]:
    return [views.nth(i).screenshot(animations="disabled", timeout=10_000)
            for i in range(views.count())]


def _assert_no_problems(page, when: str) -> dict:
    report = page.evaluate(gb.JS_PROBLEMS)
    assert not report["problems"], f"errors {when}:\n" + "\n".join(report["problems"])
    return report


@pytest.mark.browser
@pytest.mark.parametrize("notebook", NOTEBOOKS)
def test_notebook_runs_and_view_follows_slider(lab, lab_page, notebook):
    page, mode = lab_page, lab.mode
    stem = notebook.removesuffix(".ipynb")
    result = {"mode": mode, "notebook": notebook, "status": "failed"}
    gb.RESULTS.append(result)

    _open_lab(page, lab, notebook)

    # Run all cells (outputs cleared first so execution counts prove a fresh run).
    t0 = time.monotonic()
    page.evaluate(gb.JS_RUN_ALL)
    page.wait_for_function(gb.JS_RUN_FINISHED, timeout=RUN_TIMEOUT_MS, polling=100)
    result["run_s"] = time.monotonic() - t0
    assert not page.evaluate(gb.JS_DIALOG), (
        "a dialog opened while running: " + page.locator(".jp-Dialog").first.inner_text())
    report = _assert_no_problems(page, "after run-all")
    assert report["cellsRun"] > 0, "no code cell was executed"

    # Widgets and the 3D view rendered.
    page.wait_for_function(gb.JS_VIEWS_READY, timeout=20_000, polling=100)
    seen = page.evaluate(gb.JS_WIDGETS)
    assert seen["widgets"] >= 1, f"no widget rendered: {seen}"
    assert seen["views"] >= 1 and seen["viewsReady"] == seen["views"], f"3D view missing: {seen}"
    assert seen["handles"] >= 1, f"no {gb.HANDLE_SELECTOR} found: {seen}"

    views = page.locator(f"img{gb.VIEW_SELECTOR}, {gb.VIEW_SELECTOR} img")
    handle = page.locator(gb.HANDLE_SELECTOR).first
    handle.scroll_into_view_if_needed()
    views.first.scroll_into_view_if_needed()
    before = _view_shots(views)
    for i, shot in enumerate(before):
        st = gb.frame_stats(shot)
        assert st["std"] > MIN_STD and st["colours"] >= MIN_COLOURS, (
            f"view {i} is blank/one colour before the slider moved: {st}")

    # Move the main slider with real key presses on its handle.
    probe = page.evaluate(gb.JS_ARM_PROBE)
    room_right = float(probe["max"]) - float(probe["value"])
    room_left = float(probe["value"]) - float(probe["min"])
    key = "ArrowRight" if room_right >= room_left else "ArrowLeft"
    latency, pixel_ms, overlap, last = [], [], [], before
    for n in range(KEY_PRESSES):
        page.evaluate(gb.JS_ARM_PROBE)
        t_press = time.perf_counter()
        handle.press(key)
        # wall clock: poll element screenshots until one differs from the previous frame
        deadline = t_press + FRAME_TIMEOUT_MS / 1000
        while True:
            shots = _view_shots(views)
            moved = [i for i, (a, b) in enumerate(zip(last, shots))
                     if gb.frame_diff(a, b)["changed"] > 0]
            if moved:
                pixel_ms.append((time.perf_counter() - t_press) * 1000)
                break
            if time.perf_counter() > deadline or page.evaluate("() => window.__gt.errors.length"):
                errors = page.evaluate("() => window.__gt.errors")
                pytest.fail(
                    f"press {n + 1} of {key}: " + ("the kernel reported an error" if errors else
                    f"no 3D view changed within {FRAME_TIMEOUT_MS} ms") + "; "
                    f"slider/frame probe {page.evaluate(gb.JS_PROBE_RESULT)}; "
                    f"current frames {[gb.frame_stats(x) for x in shots]}; kernel errors:\n"
                    + "\n".join(errors), pytrace=False)
        for i in moved:  # every new frame: not blank, and a render of the same scene
            st, ov = gb.frame_stats(shots[i]), gb.colour_overlap(before[i], shots[i])
            overlap.append(ov)
            assert st["std"] > MIN_STD and st["colours"] >= MIN_COLOURS, (
                f"press {n + 1}: view {i} went blank/black/one colour: {st}")
            assert ov >= MIN_OVERLAP, (
                f"press {n + 1}: view {i} no longer looks like the scene (colour overlap with "
                f"the first frame {ov:.3f} < {MIN_OVERLAP}): black or garbage frame? {st}")
        page.wait_for_function(gb.JS_PROBE_DONE, timeout=FRAME_TIMEOUT_MS, polling="raf")
        p = page.evaluate(gb.JS_PROBE_RESULT)
        assert p["before"] != p["after"], f"{key} did not move the slider: {p}"
        latency.append(p["load"] - p["key"])
        last = shots
    page.wait_for_function(gb.JS_VIEWS_READY, timeout=FRAME_TIMEOUT_MS, polling=100)
    page.wait_for_function(gb.JS_KERNEL_IDLE, timeout=FRAME_TIMEOUT_MS, polling=100)
    result.update(latency_ms=latency, pixel_ms=pixel_ms, overlap=min(overlap))

    after = _view_shots(views)
    gb.SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(gb.SCREENSHOTS / f"{stem}-{mode}.png"))
    changed = [i for i, (a, b) in enumerate(zip(before, after))
               if gb.frame_diff(a, b)["changed"] > 0.001]
    assert changed, "moving the main slider did not change any 3D view"
    (gb.SCREENSHOTS / f"{stem}-{mode}-view.png").write_bytes(after[changed[0]])
    for i in changed:
        st = gb.frame_stats(after[i])
        assert st["std"] > MIN_STD and st["colours"] >= MIN_COLOURS, (
            f"view {i} after the slider moved is blank/black/one colour: {st}")
        assert gb.colour_overlap(before[i], after[i]) >= MIN_OVERLAP, (
            f"view {i} after the slider moved no longer looks like the scene: {st}")

    _assert_no_problems(page, "after moving the slider")
    log = page.gt_log
    result.update({k: v for k, v in log.items() if v})
    loopback = [u for u in log["blocked"] if "127.0.0.1" in u or "localhost" in u]
    assert not loopback, f"the page needed a port other than Jupyter's: {loopback[:5]}"
    result["status"] = "ok"
    print(f"{mode} {notebook}: run-all {result['run_s']:.1f} s; keypress->frame loaded "
          f"{[round(x) for x in latency]} ms; ->changed pixels {[round(x) for x in pixel_ms]} ms")
