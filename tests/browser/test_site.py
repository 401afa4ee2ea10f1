"""The course website (issue 18, ``make site``): the whole course built, then read as files
and in headless Chromium.

One build per pytest process (``tests/site_build.py``: ``tools/build_site.py`` with every
notebook, executed in a kernel, into a temporary folder). On the built files, per notebook:

- the page exists, carries the "run live" link with the URL pattern given, and no traceback,
  error output, "Error displaying widget" or "kernel connection is required" text;
- every live view is a ``gt-site-view`` whose WebGL page exists on the site, holds a k3d
  snapshot and loads k3d's JavaScript from the site; the notebook's main demo (the view
  beside the main slider) carries its baked sweep; no view page is on the site that no
  output embeds;
- no solution line and no hidden-test line of the source notebook appears anywhere on the
  site (pages, view pages, search index, the page sources the theme offers for download);
- every predict-then-reveal answer is a collapsed ``<details>``, and the course's reveal
  rule (``tests/test_course_rules.py``) holds on the notebook the page is built from;

and on the whole site: no page loads a script, style, image or frame from another host,
every internal link and fragment resolves, and the size budget (60 MB, 8 MB a page) holds.

In Chromium, every page of the site (the notebooks' and the book's own: index, search,
index of terms), served on 127.0.0.1 with every other host blocked: no console error and
no request elsewhere; every 3D figure draws (neither blank nor black) and turns under a
mouse drag; the baked sweep's scrubber changes the picture; axe-core finds no serious or
critical violation in the project's content (the article and every view page; the theme's
header and sidebars are Jupyter Book's); at a phone's width (390 px) nothing in the article
pushes the page sideways. Screenshots: ``tests/screenshots/site-<page>.png``.

Jupyter Book missing skips the module with the reason printed (``pip install -e '.[site]'``;
``make test``'s venv installs that extra, so there it runs).
"""

from __future__ import annotations

import functools
import html
import http.server
import importlib.util
import json
import os
import re
import sys
import threading
import time
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import site_build  # noqa: E402

import gt_browser as gb  # noqa: E402

if site_build.missing():  # pragma: no cover - depends on the venv
    print(f"\nskipping tests/browser/test_site.py: {site_build.missing()}", file=sys.stderr)
    pytest.skip(site_build.missing(), allow_module_level=True)

nbformat = pytest.importorskip("nbformat")

pytestmark = pytest.mark.site

ROOT = site_build.ROOT
NOTEBOOKS = site_build.notebooks()
STEMS = [p.stem for p in NOTEBOOKS]
LIVE_URL = site_build.LIVE_URL
#: The book's own pages besides the notebooks'.
BOOK_PAGES = ["search", "genindex"]
PHONE_WIDTH = 390


@functools.lru_cache(maxsize=1)
def _rules():
    """tests/test_course_rules.py as a module (loaded once: its reveal rule is reused here)."""
    spec = importlib.util.spec_from_file_location("gt_course_rules",
                                                  ROOT / "tests" / "test_course_rules.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["gt_course_rules"] = module
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def built():
    return site_build.build()


@pytest.fixture(scope="module")
def site(built):
    return built[0]


def _page(site: Path, stem: str) -> str:
    return (site / f"{stem}.html").read_text(encoding="utf-8")


def _text(page: str) -> str:
    """The page as a reader sees it: tags dropped (code is split into Pygments spans)."""
    body = re.sub(r"<(script|style)\b.*?</\1>", " ", page, flags=re.S | re.I)
    return html.unescape(re.sub(r"<[^>]+>", "", body))


def _squash(s: str) -> str:
    return re.sub(r"\s+", "", s)


def _views(page: str) -> list[str]:
    return [html.unescape(v) for v in
            re.findall(r'<div class="gt-site-view" data-gt-src="([^"]+)"', page)]


def _view_data(path: Path) -> dict:
    m = re.search(r'<script type="application/json" id="gt-data">(.*?)</script>',
                  path.read_text(encoding="utf-8"), re.S)
    assert m, f"{path.name} holds no view data (script#gt-data)"
    return json.loads(m.group(1))


def _regions(nb, begin: str, end: str) -> list[str]:
    """The code lines between nbgrader's markers (comments and blank lines left out)."""
    out = []
    for cell in nb.cells:
        inside = False
        for line in cell.source.splitlines():
            if begin in line:
                inside = True
            elif end in line:
                inside = False
            elif inside and line.strip() and not line.strip().startswith("#"):
                out.append(line.strip())
    return out


def _outside_regions(nb) -> str:
    """Everything of the notebook's sources but its solution and hidden-test regions."""
    keep = []
    for cell in nb.cells:
        inside = False
        for line in cell.source.splitlines():
            if "BEGIN SOLUTION" in line or "BEGIN HIDDEN TESTS" in line:
                inside = True
            elif "END SOLUTION" in line or "END HIDDEN TESTS" in line:
                inside = False
            elif not inside:
                keep.append(line)
    return _squash("\n".join(keep))


# ------------------------------------------------------------------------------ the files
@pytest.mark.parametrize("stem", STEMS)
def test_page_reads_without_a_kernel(site, stem):
    page = _page(site, stem)
    title = nbformat.read(ROOT / "notebooks" / f"{stem}.ipynb", as_version=4).cells[0].source
    h1 = re.search(r"^# (.+)$", title, re.M).group(1).strip()
    assert re.search(r"<h1>" + re.escape(html.escape(h1, quote=False)[:12]), page), \
        f"{stem}.html has not the notebook's title {h1!r}"
    for bad in ("Traceback", "Error displaying widget", "a kernel connection is required",
                "kernel connection is required", 'class="output stderr"', "output_error",
                "gt-static-reveal"):
        assert bad not in page, f"{stem}.html shows {bad!r}"
    link = LIVE_URL.replace("{path}", f"notebooks/{stem}.ipynb")
    assert f'href="{html.escape(link)}"' in page or f'href="{link}"' in page, \
        f"{stem}.html has no link to the live notebook at the configured URL"


@pytest.mark.parametrize("stem", STEMS)
def test_every_live_view_is_a_k3d_page_on_the_site(site, stem):
    page = _page(site, stem)
    views = _views(page)
    assert views, f"{stem}: no live view became a WebGL view (no div.gt-site-view)"
    sweeps = 0
    for src in views:
        view = site / src
        assert view.is_file(), f"{stem}: the view page {src} is missing"
        text = view.read_text(encoding="utf-8")
        scripts = re.findall(r'<script src="([^"]+)"', text)
        assert any(s.endswith("standalone.js") for s in scripts), f"{src} does not load k3d"
        for s in scripts:
            assert not re.match(r"(https?:)?//", s), f"{src} loads {s} from another host"
            assert (view.parent / s).resolve().is_file(), f"{src}: {s} is not on the site"
        data = _view_data(view)
        assert len(data["snapshot"]) > 10_000, f"{src}: the k3d snapshot is empty"
        assert len(data["home"]) == 9, f"{src}: no home camera"
        if data.get("sweep"):
            sw = data["sweep"]
            assert sw["series"] > 0 and len(sw["values"]) > 2, f"{src}: an empty sweep {sw}"
            assert len(sw["desc"]) == len(sw["values"]), f"{src}: a description per step"
            sweeps += 1
    # views/site.py bakes a sweep only for the panel that holds the notebook's main slider
    # (CSS class gt-main-slider), so a sweep on the page is the main demo's
    assert sweeps >= 1, f"{stem}: no view carries a baked sweep (the main demo's slider)"
    on_site = {f.name for f in (site / "gt-views" / stem).glob("*.html")}
    assert on_site == {Path(v).name for v in views}, \
        f"{stem}: view pages on the site that no output embeds (a dropped output's view " \
        f"stays reachable): {sorted(on_site - {Path(v).name for v in views})}"


@pytest.mark.parametrize("stem", STEMS)
def test_no_solution_or_hidden_test_anywhere_on_the_site(site, stem):
    nb = nbformat.read(ROOT / "notebooks" / f"{stem}.ipynb", as_version=4)
    solution = _regions(nb, "BEGIN SOLUTION", "END SOLUTION")
    hidden = _regions(nb, "BEGIN HIDDEN TESTS", "END HIDDEN TESTS")
    assert solution, f"{stem} has no solution region: this test checks nothing"
    # a line the notebook also has outside those regions (an import, `return R`) tells nothing
    outside = _outside_regions(nb)
    telling = [ln for ln in solution + hidden if _squash(ln) not in outside]
    assert telling, f"{stem}: every solution line is also outside the solutions"
    texts = {f"{stem}.html": _squash(_text(_page(site, stem)))}
    for f in sorted((site / "gt-views" / stem).glob("*.html")):
        texts[str(f.relative_to(site))] = _squash(_text(f.read_text(encoding="utf-8")))
    for f in [site / "searchindex.js", *sorted((site / "_sources").glob(f"{stem}*"))]:
        if f.is_file():
            texts[str(f.relative_to(site))] = _squash(f.read_text(encoding="utf-8", errors="replace"))
    assert len(texts) > 2, f"{stem}: expected the page, its view pages and the search index"
    leaks = [f"{where}: {ln}" for where, t in texts.items() for ln in telling if _squash(ln) in t]
    assert not leaks, f"solution / hidden-test lines on the site:\n" + "\n".join(leaks[:20])
    for where, t in texts.items():
        for marker in ("BEGINSOLUTION", "BEGINHIDDENTESTS", "###BEGIN"):
            assert marker not in t, f"{where} shows nbgrader's marker {marker}"


@pytest.mark.parametrize("stem", STEMS)
def test_reveals_are_collapsed_and_nothing_is_told_above_them(site, built, stem):
    page = _page(site, stem)
    reveals = re.findall(r"<details\b[^>]*>", page)
    source = json.loads((ROOT / "notebooks" / f"{stem}.ipynb").read_text(encoding="utf-8"))
    rules = _rules()
    asked = sum(1 for c in source["cells"] if rules.question(c))
    if asked:
        assert reveals, f"{stem} asks {asked} question(s) and the page has no <details>"
    assert all(not re.search(r"\bopen\b", r) for r in reveals), \
        f"{stem}: a reveal's answer is open on load: {[r for r in reveals if 'open' in r]}"
    # the rule of the course on the notebook the page was built from (site outputs included)
    book = site.parent / "book" / f"{stem}.ipynb"
    found, n = rules.reveal_violations(json.loads(book.read_text(encoding="utf-8")), stem)
    assert n == asked, f"{stem}: the site's copy has {n} of the notebook's {asked} questions"
    assert not found, "\n".join(found)


class _Links(HTMLParser):
    """Every id of a page, and every reference it makes (tag, attribute, value)."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.refs: list[tuple[str, str, str]] = []

    def handle_starttag(self, tag, attrs):
        for k, v in attrs:
            if v is None:
                continue
            if k in ("id", "name") and (k == "id" or tag == "a"):
                self.ids.add(v)
            if k in ("href", "src", "data-gt-src") and tag != "base":
                self.refs.append((tag, k, v))


@functools.lru_cache(maxsize=None)
def _parse(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8", errors="replace"))
    return p


def test_every_internal_link_resolves(site):
    pages = sorted(site.rglob("*.html"))
    assert len(pages) >= len(STEMS) + 3
    broken, checked = [], 0
    for page in pages:
        for tag, attr, ref in _parse(page).refs:
            parts = urlsplit(ref)
            if parts.scheme or ref.startswith("//") or ref.startswith(("data:", "mailto:")):
                continue  # another host (only <a> may point there: see the next test)
            target = (page.parent / unquote(parts.path)).resolve() if parts.path else page
            checked += 1
            where = f"{page.relative_to(site)} <{tag} {attr}={ref!r}>"
            if site.resolve() not in (target, *target.parents):
                broken.append(f"{where}: outside the site")
            elif target.is_dir():
                if not (target / "index.html").is_file():
                    broken.append(f"{where}: a folder without index.html")
            elif not target.is_file():
                broken.append(f"{where}: no such file")
            elif parts.fragment and target.suffix == ".html" and \
                    unquote(parts.fragment) not in _parse(target).ids:
                broken.append(f"{where}: no id {parts.fragment!r} in {target.name}")
    assert checked > 200, f"only {checked} internal references: the parser missed the pages"
    assert not broken, f"{len(broken)} internal links do not resolve:\n" + "\n".join(broken[:30])


def test_no_page_loads_from_another_host(site):
    tag = re.compile(r"<(script|link|img|iframe|source|video|audio)\b[^>]*>", re.I)
    remote = re.compile(r"""\b(?:src|href)\s*=\s*["']?(?:https?:)?//""", re.I)
    bad = []
    for f in site.rglob("*.html"):
        for m in tag.finditer(f.read_text(encoding="utf-8", errors="replace")):
            t = m.group(0)
            if m.group(1).lower() == "link" and re.search(r"rel=[\"']?(canonical|alternate)", t):
                continue
            if remote.search(t):
                bad.append(f"{f.relative_to(site)}: {t[:120]}")
    assert not bad, "pages load from another host:\n" + "\n".join(bad[:10])
    assert (site / "mathjax" / "MathJax.js").is_file(), "the site carries no MathJax"
    with_math = 0
    for f in site.glob("*.html"):
        for src in re.findall(r'<script[^>]+src="([^"]*MathJax[^"]*)"', f.read_text(), re.I):
            with_math += 1
            assert (f.parent / src.split("?")[0]).resolve().is_file(), f"{f.name}: {src} missing"
    assert with_math >= len(STEMS) - 1, "pages with formulas load no MathJax"


def test_size_budget(site, built):
    info = built[1]
    total = sum(f.stat().st_size for f in site.rglob("*") if f.is_file())
    assert total <= 60_000_000, f"the site is {total / 1e6:.1f} MB (at most 60 MB)"
    for f in site.rglob("*.html"):  # a page with what it embeds inline
        assert f.stat().st_size <= 8_000_000, f"{f.name} is {f.stat().st_size / 1e6:.1f} MB"
    assert info["notebooks"] == STEMS, f"the build left out notebooks: {info['notebooks']}"
    print(f"\nsite: {total / 1e6:.1f} MB, largest page "
          f"{max(f.stat().st_size for f in site.glob('*.html')) / 1e6:.2f} MB", file=sys.stderr)


# ------------------------------------------------------------------------------ in Chromium
@pytest.fixture(scope="module")
def served(site):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(site)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


JS_AXE = """
async ([include, impacts]) => {
  const r = await axe.run({include: [[include]]},
                          {resultTypes: ['violations'], iframes: false, preload: false});
  return r.violations.filter(v => impacts.includes(v.impact)).map(v => ({
    id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.map(n => ({
      target: n.target.join(' '), html: n.html.slice(0, 200),
      summary: (n.failureSummary || '').slice(0, 300)}))}));
}
"""


def _axe_available() -> bool:
    """Whether axe-core is here (missing: a failure under GT_REQUIRE_BROWSER=1, else said)."""
    reason = gb.axe_unavailable()
    if reason is None:
        return True
    if os.environ.get("GT_REQUIRE_BROWSER") == "1":
        pytest.fail(f"accessibility audit required (GT_REQUIRE_BROWSER=1) but {reason}",
                    pytrace=False)
    print(f"\nskipping the site's accessibility audit: {reason}", file=sys.stderr)
    return False


def _axe(frame, include: str, where: str) -> list[str]:
    """axe-core's serious/critical violations inside ``include`` of a page or frame."""
    if not frame.evaluate("() => typeof window.axe !== 'undefined'"):
        frame.add_script_tag(path=str(gb.AXE_JS))
    out = []
    for v in frame.evaluate(JS_AXE, [include, list(gb.AXE_FAIL_IMPACTS)]):
        for n in v["nodes"]:
            out.append(f"{where}: {v['id']} ({v['impact']}: {v['help']}) at {n['target']}: "
                       f"{n['html']}\n    {n['summary']}")
    return out


# How wide the page is at a phone's width, and which elements of the article pass its edge
# with nothing around them that scrolls sideways (code, tables, formulas and views scroll in
# their own box: there the reader swipes; elsewhere the content is cut off or the page moves).
JS_WIDE = """() => {
  const w = document.documentElement.clientWidth;
  const scrolls = e => {
    for (let a = e.parentElement; a && a !== document.body; a = a.parentElement) {
      const o = getComputedStyle(a).overflowX;
      if ((o === 'auto' || o === 'scroll') && a.getBoundingClientRect().right <= w + 1) return true;
    }
    return false;
  };
  const over = [];
  for (const e of document.querySelectorAll('article.bd-article *')) {
    const r = e.getBoundingClientRect();
    if (r.width > 0 && r.right > w + 1 && !scrolls(e))
      over.push(e.tagName.toLowerCase() + '.' + String(e.className).slice(0, 40) +
                ' (right ' + Math.round(r.right) + ' px)');
  }
  return {doc: document.documentElement.scrollWidth, w, over: over.slice(0, 6)};
}"""
# MathJax 2 has typeset every formula (its queue is empty), or there is no MathJax.
JS_MATH_DONE = """() => !window.MathJax || !MathJax.Hub ||
  (MathJax.Hub.queue && MathJax.Hub.queue.pending === 0 && !MathJax.Hub.queue.running)"""


def _open(chromium, served, width=1300, height=900):
    errors, blocked = [], []
    context = chromium.new_context(viewport={"width": width, "height": height})

    def route(r):
        if r.request.url.startswith(served):
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    page.on("pageerror", lambda e: errors.append(str(e)))
    return context, page, errors, blocked


def _drag(page, canvas):
    box = canvas.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for k in range(1, 11):
        page.mouse.move(x + 12 * k, y + 3 * k)
    page.mouse.up()


def _check_view(page, frame_el, src: str, shots: Path) -> dict:
    """One 3D figure: it draws, turns under a drag and (with a sweep) scrubs."""
    frame_el.scroll_into_view_if_needed()
    frame = frame_el.content_frame()
    assert frame is not None, f"{src}: the iframe has no document"
    frame.wait_for_selector("body[data-gt-ready='1']", timeout=60_000)
    page.wait_for_timeout(150)
    canvas = frame.locator("#gt-canvas canvas").first
    before = canvas.screenshot()
    stats = gb.frame_stats(before)
    assert stats["std"] > 10 and stats["colours"] > 50, f"{src}: blank or black view {stats}"
    _drag(page, canvas)
    page.wait_for_timeout(250)
    dragged = canvas.screenshot()
    turned = gb.frame_diff(before, dragged)
    assert turned["changed"] > 0.02, f"{src}: a mouse drag did not turn the view: {turned}"
    out = {"src": src, "turned": round(turned["changed"], 3)}
    scrub = frame.locator("#gt-scrub-in")
    if scrub.count():
        lo, hi, now = (int(scrub.get_attribute(a) or 0) for a in ("min", "max", "value"))
        to = lo if now - lo > hi - now else hi  # the far end from where it starts
        scrub.fill(str(to))
        scrub.dispatch_event("input")
        page.wait_for_timeout(250)
        after = canvas.screenshot()
        scrubbed = gb.frame_diff(dragged, after)
        assert scrubbed["changed"] > 0.01, \
            f"{src}: scrubbing the sweep from {now} to {to} changed nothing: {scrubbed}"
        assert frame.evaluate("() => document.body.dataset.gtStep") == str(to)
        out["scrubbed"] = round(scrubbed["changed"], 3)
        (shots / f"{Path(src).parent.name}-{Path(src).stem}-scrubbed.png").write_bytes(after)
    return out


@pytest.mark.browser
@pytest.mark.parametrize("name", STEMS + BOOK_PAGES)
def test_page_in_chromium(chromium, served, site, name):
    """The page loads clean; every 3D figure draws, turns and scrubs; axe finds nothing."""
    gb.SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    context, page, errors, blocked = _open(chromium, served)
    t0 = time.monotonic()
    report, a11y = [], []
    audit = _axe_available()
    try:
        page.goto(served + f"{name}.html")
        page.wait_for_load_state("networkidle")
        views = _views(_page(site, name)) if name in STEMS else []
        frames = page.locator("iframe.gt-site-frame")
        assert frames.count() == len(views), \
            f"{name}: {len(views)} views on the page, {frames.count()} became WebGL frames"
        for k in range(frames.count()):
            el = frames.nth(k).element_handle()
            src = el.get_attribute("src")
            assert src == views[k], f"{name}: frame {k} shows {src}, expected {views[k]}"
            report.append(_check_view(page, el, src, gb.SCREENSHOTS))
            if audit:
                a11y += _axe(el.content_frame(), "body", src)
        if audit and name in STEMS:  # search and the index of terms are Jupyter Book's own
            a11y += _axe(page, "article.bd-article", f"{name}.html")
        if frames.count():  # the screenshot shows the page's first 3D figure in its text
            page.evaluate("e => e.scrollIntoView({block: 'center'})", frames.first.element_handle())
        page.wait_for_timeout(300)
        page.screenshot(path=str(gb.SCREENSHOTS / f"site-{name}.png"))
        if name in STEMS:  # the same page on a phone: nothing pushes it sideways
            page.set_viewport_size({"width": PHONE_WIDTH, "height": 800})
            page.wait_for_timeout(400)
            page.wait_for_function(JS_MATH_DONE, timeout=30_000)
            wide = page.evaluate(JS_WIDE)
            page.screenshot(path=str(gb.SCREENSHOTS / f"site-{name}-phone.png"))
    finally:
        context.close()
    print(f"\nsite page {name}: {len(report)} views {report} in {time.monotonic() - t0:.1f} s",
          file=sys.stderr)
    assert not errors, f"{name}: console errors: {errors}"
    assert not blocked, f"{name}: the page asked other hosts: {blocked[:5]}"
    assert not a11y, f"{name}: axe-core found serious/critical violations:\n" + "\n".join(a11y)
    if name in STEMS:
        assert wide["doc"] <= wide["w"] + 1 and not wide["over"], \
            f"{name} at {PHONE_WIDTH} px scrolls sideways (page {wide['doc']} px wide, " \
            f"elements past the edge: {wide['over']})"


@pytest.mark.browser
def test_the_site_opens_on_the_first_notebook(chromium, served):
    context, page, errors, blocked = _open(chromium, served)
    try:
        page.goto(served)
        page.wait_for_load_state("networkidle")
        landed = urlsplit(page.url).path.rsplit("/", 1)[-1]
        heading = page.locator("article h1").first.inner_text()
    finally:
        context.close()
    assert landed == f"{STEMS[0]}.html", f"the site's front page leads to {landed!r}"
    assert heading.startswith(STEMS[0][:2]), f"the first page's heading is {heading!r}"
    assert not errors and not blocked, f"console errors {errors}, other hosts {blocked[:5]}"
