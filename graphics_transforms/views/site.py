"""Site mode (issue 18): each displayed live view also becomes a WebGL page of the static website.

When ``GT_SITE_ASSETS=<dir>`` is set (``tools/build_site.py`` sets it in the kernel that
executes a notebook for the site; :func:`~graphics_transforms.views._env.site_assets`), a
:class:`~graphics_transforms.views.widgets.Panel`, when displayed,

1. attaches the k3d back end to its scene (``scene.attach("k3d")`` replays every part), writes
   a page ``<dir>/view-NN.html`` holding the plot's k3d snapshot (``Plot.get_binary_snapshot``)
   and the panel's layout with the canvas in the picture's place, then detaches k3d again;
   the page loads k3d's JavaScript from **one** copy (``GT_SITE_K3D_URL``, default ``k3d/`` in
   ``dir``; :func:`copy_k3d`), not inlined per view and not from a CDN;
2. if the panel holds the notebook's main slider (CSS class ``gt-main-slider``), steps that
   slider through its range first, recording every k3d object's matrix, visibility, points
   and texts where they change (k3d time series ``{time: value}``), the view's description
   and the panel's controls at each step, then puts the slider back. The page's own range
   input scrubs that sweep (``K3DInstance.setTime``) without a kernel;
3. returns, as the output's ``text/html``, the static panel (PNG with its alt text, the
   controls' state) wrapped in ``<div class="gt-site-view" data-gt-src=...>``: the site's
   script (:data:`LOADER_JS`, ``_static/gt-site.js``) puts an ``<iframe>`` of the page in its
   place when the browser has WebGL; without JavaScript or WebGL the static panel stays.

A :class:`~graphics_transforms.views.widgets.Reveal` shows its answer in a collapsed
``<details>`` (the reader opens it): :func:`reveal_html` runs the action, records what it
shows and puts every control it moved back, so later cells see what *Run All* leaves.

Nothing here runs outside a site build; the live and static modes are unchanged.
"""

from __future__ import annotations

import base64
import html
import json
import shutil
from pathlib import Path

import numpy as np

from ._env import environment

__all__ = ["panel_html", "reveal_html", "copy_k3d", "LOADER_JS", "SITE_CSS", "K3D_FILES",
           "MAX_STEPS", "main_slider_of"]

#: The files of k3d's wheel (``k3d/static``) a view page needs: require.js, the standalone
#: bundle and its BVH worker (which k3d would otherwise fetch from unpkg).
K3D_FILES = ("require.js", "standalone.js", "k3d-bvh-worker.js")
#: At most this many keyframes in a baked sweep (a finer slider is subsampled evenly).
MAX_STEPS = 73
#: Above this many bytes of per-step controls HTML the sweep keeps only the descriptions.
MAX_STEP_HTML = 1_500_000
#: k3d traits recorded during a sweep (those the object has).
SWEEP_TRAITS = ("model_matrix", "visible", "vertices", "indices", "normals", "positions",
                "colors", "color", "text", "position", "opacity")
SLOT_ID = "gt-slot"

_COUNTER = {"n": 0}


def _site() -> dict:
    site = environment()["site"]
    if site is None:
        raise RuntimeError("site mode is off: set GT_SITE_ASSETS=<dir> (tools/build_site.py does)")
    return site


def copy_k3d(dest) -> Path:
    """Copy k3d's JavaScript (:data:`K3D_FILES`) from the installed wheel into ``dest`` (once)."""
    import k3d

    src = Path(k3d.__file__).parent / "static"
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    for name in K3D_FILES:
        target = dest / name
        if not target.exists() or target.stat().st_size != (src / name).stat().st_size:
            shutil.copyfile(src / name, target)
    return dest


# --------------------------------------------------------------------------- sweep
def main_slider_of(panel):
    """The widget with CSS class ``gt-main-slider`` inside ``panel`` (its controls), or None."""
    import ipywidgets as W

    from .widgets import MAIN_SLIDER_CLASS

    seen, todo = set(), [panel, *getattr(panel, "_gt_controls", ())]
    while todo:
        w = todo.pop(0)
        if id(w) in seen or not isinstance(w, W.Widget):
            continue
        seen.add(id(w))
        if MAIN_SLIDER_CLASS in getattr(w, "_dom_classes", ()):
            return w
        todo.extend(getattr(w, "children", ()) or ())
    return None


def _is_selection(slider) -> bool:
    return hasattr(slider, "options") and hasattr(slider, "index") and not hasattr(slider, "min")


def _positions(slider) -> list:
    """What a sweep visits, in order: indices of a selection slider's options, or a numeric
    slider's values over its whole range; at most :data:`MAX_STEPS`, and the current one."""
    if _is_selection(slider):
        values = list(range(len(slider.options)))
        cur = slider.index
    else:
        lo, hi, step = float(slider.min), float(slider.max), float(slider.step or 1)
        n = int(round((hi - lo) / step)) + 1
        values = [min(lo + i * step, hi) for i in range(n)]
        if isinstance(slider.value, int):
            values = [int(round(v)) for v in values]
        cur = slider.value
    if len(values) > MAX_STEPS:
        idx = np.unique(np.round(np.linspace(0, len(values) - 1, MAX_STEPS)).astype(int))
        values = [values[i] for i in idx]
    if not any(_same(cur, v) for v in values):  # the pose shown is a keyframe too
        values = sorted([*values, cur])
    return values


def _current(slider):
    return slider.index if _is_selection(slider) else slider.value


def _move(slider, position) -> None:
    if _is_selection(slider):
        slider.index = position
    else:
        slider.value = position


def _same(a, b) -> bool:
    try:
        return abs(float(a) - float(b)) < 1e-9
    except (TypeError, ValueError):
        return a == b


def _value_text(slider) -> str:
    """The slider's readout as the notebook shows it (``30°``, ``0.25``, an option's label)."""
    if _is_selection(slider):
        return str(slider.label)
    value = slider.value
    fmt = getattr(slider, "readout_format", None) or (".0f" if isinstance(value, int) else ".2f")
    try:
        s = format(value, fmt)
    except (TypeError, ValueError):
        s = str(value)
    try:
        if float(s) == 0:
            s = s.lstrip("-")
    except ValueError:
        pass
    return s + ("°" if "°" in (slider.description or "") else "")


def _trait_value(o, name):
    v = getattr(o, name)
    if isinstance(v, np.ndarray):
        return v.copy()
    if isinstance(v, list):
        return list(v)
    return v


def _equal(a, b) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        return a.shape == b.shape and bool(np.array_equal(a, b))
    return a == b


def _record(backend) -> dict:
    out = {}
    for name, objs in backend.objects.items():
        for j, o in enumerate(objs):
            traits = set(o.trait_names())
            out[(name, j)] = {t: _trait_value(o, t) for t in SWEEP_TRAITS if t in traits}
    return out


def _bake(backend, frames: list[dict], start: int) -> int:
    """Set every changing trait of every k3d object to a time series over ``frames``.

    Keyframe ``i`` is time ``i``; k3d holds a value until the next key when
    ``time_interpolation`` is off, so only the keys where a value changes are kept.
    Returns the number of time series set.
    """
    n = 0
    for key, first in frames[start].items():
        name, j = key
        objs = backend.objects.get(name, ())
        if j >= len(objs):
            continue
        o = objs[j]
        for trait in first:
            series, last = {}, None
            for i, fr in enumerate(frames):
                if key not in fr or trait not in fr[key]:
                    break
                v = fr[key][trait]
                if i == 0 or not _equal(v, last):
                    series[str(float(i))] = v
                last = v
            else:
                if len(series) > 1:
                    setattr(o, trait, series)
                    n += 1
    backend.plot.time_interpolation = False
    backend.plot.time = float(start)
    return n


def _sweep(panel, view, slider, backend) -> dict | None:
    """Step ``slider`` through its range and bake the scene's changes into ``backend``'s plot."""
    positions = _positions(slider)
    original = _current(slider)
    frames, descs, htmls, labels = [], [], [], []
    view._gt_picture_slot = f'<div id="{SLOT_ID}"></div>'
    try:
        for pos in positions:
            _move(slider, pos)
            if view.on_render_thread():
                view.flush()
            frames.append(_record(backend))
            descs.append(view.description)
            htmls.append(panel.static_html(""))
            labels.append(_value_text(slider))
    finally:
        _move(slider, original)
        view._gt_picture_slot = None
    start = next(i for i, v in enumerate(positions) if _same(v, original))
    frames[start] = _record(backend)  # the restored pose, exactly as shown
    # the matrices the bake writes must not be overwritten by later scene changes
    n_series = _bake(backend, frames, start)
    uniq_d = list(dict.fromkeys(descs))
    uniq_h = list(dict.fromkeys(htmls))
    keep_html = sum(len(h) for h in uniq_h) <= MAX_STEP_HTML
    return {
        "label": (slider.description or "slider").strip(),
        "values": labels,
        "start": start,
        "descs": uniq_d,
        "desc": [uniq_d.index(d) for d in descs],
        "htmls": uniq_h if keep_html else [],
        "html": [uniq_h.index(h) for h in htmls] if keep_html else [],
        "series": n_series,
    }


# --------------------------------------------------------------------------- pages
_PAGE = """<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>{css}</style>
<script src="{k3d}require.js"></script>
<script src="{k3d}standalone.js"></script>
</head>
<body>
<main class="gt-view-page">
<div id="gt-panel">{panel}</div>
</main>
<script type="application/json" id="gt-data">{data}</script>
<script>{js}</script>
</body>
</html>
"""

#: Styles of a view page (the static panel's own styles are inline).
PAGE_CSS = """
html, body { margin: 0; padding: 0; background: #ffffff; color: #222;
  font-family: -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif; }
.gt-view-page { padding: 4px; }
.gt-static-panel { flex-wrap: wrap; gap: 8px 0; }
.gt-canvas { position: relative; max-width: 100%; outline: none; }
.gt-canvas:focus-visible { outline: 3px solid #0072b2; outline-offset: 2px; }
.gt-canvas img { display: block; max-width: 100%; height: auto; }
.gt-canvas.gt-ready img { display: none; }
.gt-bar { display: flex; align-items: center; gap: 8px; font-size: 12px; color: #444;
  min-height: 24px; margin-top: 2px; flex-wrap: wrap; }
.gt-bar button { font-size: 12px; padding: 0 8px; height: 24px; cursor: pointer;
  border: 1px solid #767676; border-radius: 3px; background: #f7f7f7; color: #222; }
.gt-bar button:focus-visible, .gt-scrub input:focus-visible { outline: 3px solid #0072b2;
  outline-offset: 1px; }
.gt-scrub { display: flex; align-items: center; gap: 8px; font-size: 13px; margin-top: 4px; }
.gt-scrub input { width: 300px; max-width: 60vw; }
.gt-scrub output { font-weight: bold; min-width: 4em; }
.gt-desc { font-size: 12px; color: #444; margin: 2px 0 0 0; max-width: 480px; }
.gt-nogl .gt-bar, .gt-nogl .gt-scrub { display: none; }
"""

#: The view page's script: load the snapshot, keyboard orbit, Home, the sweep's scrubber.
PAGE_JS = r"""
(function () {
  var D = JSON.parse(document.getElementById('gt-data').textContent);
  var box = document.getElementById('gt-canvas');
  var slot = document.getElementById('gt-slot-live');
  function bytes(b64) {
    var s = atob(b64), u = new Uint8Array(s.length);
    for (var i = 0; i < s.length; i++) u[i] = s.charCodeAt(i);
    return u;
  }
  function tellHeight() {
    try {
      // the content's own height (the document's scrollHeight is never below the frame's,
      // so it would only ever grow)
      var h = Math.ceil(document.querySelector('.gt-view-page').getBoundingClientRect().height);
      parent.postMessage({gtViewHeight: h,
                          gtViewSrc: location.pathname.split('/').pop()}, '*');
    } catch (e) { /* no parent */ }
  }
  function noGL() { document.body.classList.add('gt-nogl'); tellHeight(); }
  var gl = null;
  try { var c = document.createElement('canvas'); gl = c.getContext('webgl2') || c.getContext('webgl'); }
  catch (e) { gl = null; }
  if (!gl || typeof require === 'undefined') { noGL(); return; }
  window.addEventListener('resize', tellHeight);

  function orbit(K, dAz, dEl, zoom) {
    var w = K.getWorld(), p = w.camera.position, t = w.controls.target;
    var off = [p.x - t.x, p.y - t.y, p.z - t.z], d = Math.hypot(off[0], off[1], off[2]);
    var el = Math.asin(Math.max(-1, Math.min(1, off[1] / d))), az = Math.atan2(off[0], off[2]);
    az += dAz; el = Math.max(-1.55, Math.min(1.55, el + dEl)); d = Math.max(0.2, d / zoom);
    K.setCamera([t.x + d * Math.sin(az) * Math.cos(el), t.y + d * Math.sin(el),
                 t.z + d * Math.cos(az) * Math.cos(el), t.x, t.y, t.z, 0, 1, 0]);
  }

  function showStep(K, i) {
    var S = D.sweep;
    K.setTime(i);
    document.getElementById('gt-scrub-out').textContent = S.values[i];
    var desc = S.descs[S.desc[i]];
    document.getElementById('gt-desc').textContent = desc;
    box.setAttribute('aria-label', D.label + ': ' + desc);
    if (S.htmls.length) {
      var panel = document.getElementById('gt-panel');
      var tmp = document.createElement('div');
      tmp.innerHTML = S.htmls[S.html[i]];
      var hole = tmp.querySelector('#gt-slot');
      if (hole) {
        hole.replaceWith(slot);
        panel.replaceChildren.apply(panel, Array.prototype.slice.call(tmp.childNodes));
      }
    }
    document.body.dataset.gtStep = String(i);
    tellHeight();
  }

  require(['k3d'], function (lib) {
    try {
      lib.CreateK3DAndLoadBinarySnapshot(bytes(D.snapshot), box).then(function (K) {
        window.K3DInstance = K;
        box.classList.add('gt-ready');
        box.addEventListener('keydown', function (ev) {
          var s = 5 * Math.PI / 180, done = true;
          if (ev.key === 'ArrowLeft') orbit(K, -s, 0, 1);
          else if (ev.key === 'ArrowRight') orbit(K, s, 0, 1);
          else if (ev.key === 'ArrowUp') orbit(K, 0, s, 1);
          else if (ev.key === 'ArrowDown') orbit(K, 0, -s, 1);
          else if (ev.key === '+' || ev.key === '=') orbit(K, 0, 0, 1.15);
          else if (ev.key === '-' || ev.key === '_') orbit(K, 0, 0, 1 / 1.15);
          else if (ev.key === 'Home') K.setCamera(D.home.slice());
          else done = false;
          if (done) ev.preventDefault();
        });
        box.addEventListener('dblclick', function () { K.setCamera(D.home.slice()); });
        document.getElementById('gt-home').addEventListener('click', function () {
          K.setCamera(D.home.slice());
        });
        if (D.sweep) {
          var r = document.getElementById('gt-scrub-in');
          r.addEventListener('input', function () { showStep(K, parseInt(r.value, 10)); });
          showStep(K, D.sweep.start);
        }
        document.body.dataset.gtReady = '1';
        tellHeight();
      }, function (e) { console.warn('k3d could not load the view', e); noGL(); });
    } catch (e) { console.warn('k3d could not load the view', e); noGL(); }
  });
})();
"""

#: The site's script (``_static/gt-site.js``): swap each static view for its WebGL page.
LOADER_JS = r"""
(function () {
  function webgl() {
    try { var c = document.createElement('canvas');
          return !!(c.getContext('webgl2') || c.getContext('webgl')); }
    catch (e) { return false; }
  }
  function init() {
    if (!webgl()) return;  // the still picture, its alt text and the controls' values stay
    document.querySelectorAll('.gt-site-view[data-gt-src]').forEach(function (el) {
      var f = document.createElement('iframe');
      f.src = el.getAttribute('data-gt-src');
      f.title = el.getAttribute('data-gt-title');
      f.className = 'gt-site-frame';
      f.setAttribute('loading', 'lazy');
      f.style.height = el.getAttribute('data-gt-height') + 'px';
      f.style.width = '100%';
      f.style.maxWidth = el.getAttribute('data-gt-width') + 'px';
      el.replaceChildren(f);
      el.classList.add('gt-site-live');
    });
  }
  window.addEventListener('message', function (ev) {
    var d = ev.data;
    if (!d || typeof d.gtViewHeight !== 'number') return;
    document.querySelectorAll('iframe.gt-site-frame').forEach(function (f) {
      if (f.contentWindow === ev.source) f.style.height = (d.gtViewHeight + 4) + 'px';
    });
  });
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', init);
  else init();
})();
"""

#: The site's stylesheet (``_static/gt-site.css``): panels wrap on narrow screens.
SITE_CSS = """
.gt-site-view { margin: 0.5em 0; max-width: 100%; overflow-x: auto; }
.gt-site-view .gt-static-panel { flex-wrap: wrap; gap: 8px 0; }
.gt-site-view img { max-width: 100%; height: auto; }
iframe.gt-site-frame { border: 0; display: block; }
/* long words ("orthonormalization") wrap instead of pushing a phone's page sideways */
.bd-article h1, .bd-article h2, .bd-article h3 { overflow-wrap: anywhere; hyphens: auto; }
/* a wide formula scrolls in its own box on a phone instead of being cut at the edge */
.bd-article div.math { overflow-x: auto; overflow-y: hidden; max-width: 100%; }
@media (max-width: 540px) {
  .bd-article h1 { font-size: 1.9rem; } .bd-article h2 { font-size: 1.45rem; }
  /* an inline formula wider than the line scrolls in its own box, not cut at the edge */
  .bd-article span.math { display: inline-block; max-width: 100%; overflow-x: auto;
    overflow-y: hidden; vertical-align: middle; }
}
details.gt-site-reveal { margin: 0.4em 0; border: 1px solid #c8c8cc; border-radius: 4px;
  padding: 0.3em 0.6em; }
details.gt-site-reveal > summary { cursor: pointer; font-weight: 600; }
"""


def _canvas_slot(view, png_b64: str, sweep: dict | None) -> str:
    w, h = view.scene.size
    alt = view.label + (f": {view.description}" if view.description else "")
    img = (f'<img src="data:image/png;base64,{png_b64}" width="{w}" height="{h}" '
           f'alt="{html.escape(alt)} (still picture)">' if png_b64 else
           f'<div style="width:{w}px;height:{h}px">{html.escape(alt)}</div>')
    scrub = ""
    if sweep is not None:
        n = len(sweep["values"]) - 1
        scrub = (f'<div class="gt-scrub"><label for="gt-scrub-in">{html.escape(sweep["label"])}'
                 f'</label><input id="gt-scrub-in" type="range" min="0" max="{n}" step="1" '
                 f'value="{sweep["start"]}"><output id="gt-scrub-out" for="gt-scrub-in">'
                 f'{html.escape(sweep["values"][sweep["start"]])}</output></div>')
    desc = html.escape(view.description)
    return (f'<div id="gt-slot-live" style="flex:0 0 auto;max-width:100%">'
            f'<div id="gt-canvas" class="gt-canvas" tabindex="0" role="application" '
            f'aria-roledescription="3D view" aria-label="{html.escape(alt)}" '
            f'aria-describedby="gt-desc" style="width:{w}px;height:{h}px">{img}</div>'
            '<div class="gt-bar"><button type="button" id="gt-home" '
            'title="Back to the home camera (Home key)">⌂ Home</button>'
            '<span>drag: orbit · wheel: zoom · Tab here, then arrows/+/−/Home</span></div>'
            f'{scrub}<p id="gt-desc" class="gt-desc" aria-live="polite">{desc}</p></div>')


def panel_html(panel, static_html: str) -> str:
    """The site's HTML for a displayed panel: its static HTML wrapped with its WebGL page.

    Writes the page (see the module docstring) and returns ``static_html`` inside a
    ``div.gt-site-view`` that the site's script turns into an ``<iframe>`` of it.
    """
    site = _site()
    view = panel._gt_view
    scene = view.scene
    out_dir = Path(site["dir"])
    out_dir.mkdir(parents=True, exist_ok=True)
    if site["k3d_url"] == "k3d/":
        copy_k3d(out_dir / "k3d")
    _COUNTER["n"] += 1
    name = f"view-{_COUNTER['n']:02d}.html"
    png = view.png_base64()
    had_k3d = scene.k3d is not None
    scene._resolve_camera()
    backend = scene.attach("k3d")
    try:
        backend.camera()
        home = backend.home_camera()
        slider = main_slider_of(panel)
        sweep = _sweep(panel, view, slider, backend) if slider is not None else None
        if sweep is not None and not sweep["series"]:
            # nothing in the 3D scene followed the slider (its update did not reach k3d's
            # objects): a scrubber would move the readout and not the picture, so none
            sweep = None
        data = base64.b64encode(backend.plot.get_binary_snapshot(9)).decode("ascii")
    finally:
        if not had_k3d:
            scene.detach("k3d")
    view._gt_picture_slot = _canvas_slot(view, png, sweep)
    try:
        layout_html = panel.static_html(png)
    finally:
        view._gt_picture_slot = None
    w, h = scene.size
    payload = {"label": view.label, "home": home, "snapshot": data, "sweep": sweep}
    page = _PAGE.format(title=html.escape(view.label), css=PAGE_CSS, k3d=site["k3d_url"],
                        panel=layout_html, js=PAGE_JS,
                        data=json.dumps(payload).replace("</", "<\\/"))
    (out_dir / name).write_text(page, encoding="utf-8")
    src = site["url"] + name
    width = w + 12 + (360 if getattr(panel, "_gt_side", "right") == "right" and
                      getattr(panel, "_gt_controls", None) else 0)
    height = h + 40 + (40 if sweep else 0)
    return (f'<div class="gt-site-view" data-gt-src="{html.escape(src)}" '
            f'data-gt-title="{html.escape(view.label)}" data-gt-width="{width}" '
            f'data-gt-height="{height}">{static_html}</div>')


# --------------------------------------------------------------------------- reveals
def _control_values() -> dict:
    """``{widget: value}`` of every live control (sliders, selections, toggles, numbers)."""
    import ipywidgets as W
    from ipywidgets.widgets.widget import _instances

    skip = (W.HTML, W.HTMLMath, W.Label, W.Text, W.Textarea, W.Image, W.Output)
    out = {}
    for w in list(_instances.values()):
        if isinstance(w, W.ValueWidget) and not isinstance(w, skip):
            try:
                out[w] = w.value
            except Exception:  # pragma: no cover - a widget without a readable value
                pass
    return out


def _item_html(item) -> str:
    from IPython.core.formatters import format_display_data

    if isinstance(item, str):
        return f'<div style="margin:4px 0">{html.escape(item)}</div>'
    data, _ = format_display_data(item)
    if "text/html" in data:
        return data["text/html"]
    if "image/png" in data:
        return f'<img src="data:image/png;base64,{data["image/png"]}" alt="">'
    return f'<pre>{html.escape(str(data.get("text/plain", "")))}</pre>'


def reveal_html(reveal) -> str:
    """A collapsed ``<details>`` whose summary is the reveal's button and whose body its answer.

    Runs the action as a click would, records what it shows, then puts back every control
    it moved (so the cells below see the notebook as *Run All* leaves it). If the action
    fails, the unrevealed static HTML stays.
    """
    from ._runtime import report_error

    label = html.escape(reveal.button.description)
    before = _control_values()
    try:
        result = reveal._action()
        items = result if isinstance(result, (list, tuple)) else [result]
        body = "".join(_item_html(i) for i in items if i is not None)
    except Exception as exc:
        report_error(exc, None, "site reveal")
        body = None
    finally:
        for w, v in before.items():
            try:
                if not _equal(w.value, v):
                    w.value = v
            except Exception as exc:  # pragma: no cover
                report_error(exc, None, "site reveal: restoring a control")
    if body is None:
        return (f'<div class="gt-static-reveal"><b>{label}</b> '
                '(run the notebook and click the button to reveal)</div>')
    return (f'<details class="gt-site-reveal"><summary>{label}</summary>'
            f'<div class="gt-site-reveal-body">{body}</div></details>')


def _reset_counter() -> None:  # for tests
    _COUNTER["n"] = 0
