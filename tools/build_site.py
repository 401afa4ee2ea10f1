#!/usr/bin/env python
"""Build the course (notebooks 00-05) as a static website with Jupyter Book 1 (issue 18).

What ``make site`` runs. Every step works offline, from registry packages only::

    1. execute   each notebook in a kernel (nbclient), in site mode: GT_SITE_ASSETS points
                 the views layer at _static/gt-views/<notebook>/, where every displayed live
                 view writes its k3d WebGL page (views/site.py); cached by content;
    2. student   the executed notebook as a student sees it: nbgrader's own ClearSolutions and
                 ClearHiddenTests preprocessors, the outputs of every nbgrader cell dropped and
                 of every later cell that uses a name the solutions define (it would show the
                 answer); no widget state; a link back to the live notebook at the top;
    3. book      a Jupyter Book source folder: _config.yml, _toc.yml, the notebooks, and in
                 _static/ MathJax (from jupyter-server-mathjax), k3d's JavaScript (one copy),
                 the site's script and stylesheet (views/site.py) and the view pages;
    4. build     ``jupyter-book build`` (Sphinx, myst-nb, sphinx-book-theme; no execution), then
                 the pages are checked for remote URLs and copied to OUT/html.

Usage::

    python tools/build_site.py [--out _site] [--live-url PATTERN] [--jobs N] [--force]
                               [--serve [PORT]] [NAME ...]

``PATTERN`` is the URL of a notebook on a hub or Binder with ``{notebook}`` where its file
name goes (``{path}``: ``notebooks/<file>``); default from ``$GT_SITE_LIVE_URL``, else a
Binder URL of the ``origin`` remote on GitHub. ``NAME`` limits the build to some notebooks
(``00`` or ``00_start_here``). ``--serve`` serves OUT/html on 127.0.0.1 afterwards.
The site is a folder of static files: copy OUT/html to any static host.
"""

from __future__ import annotations

import argparse
import ast
import concurrent.futures as futures
import copy
import hashlib
import http.server
import json
import os
import re
import shutil
import subprocess
import sys
import time
from functools import partial
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
TITLE = "Spaces, transformations and orientation"
#: Seconds one cell may take in the site's kernel (the slowest cells take a few seconds).
CELL_TIMEOUT = 300
VIEWS_URL = "gt-views"
#: Issue 18's budget: the whole site, and one page with what it embeds inline.
MAX_SITE_BYTES, MAX_PAGE_BYTES = 60_000_000, 8_000_000
#: Bump when :func:`execute` changes what the kernel sees (the cache key includes it).
EXECUTE_VERSION = 1
#: jupyter-server-mathjax ships MathJax 2 (TeX input, HTML-CSS output with the STIX web fonts,
#: 12 MB); this is its one configuration file.
MATHJAX_CONFIG = "TeX-AMS-MML_HTMLorMML-full"
MATHJAX2_CONFIG = {
    "HTML-CSS": {"availableFonts": ["STIX-Web"], "preferredFont": "STIX-Web",
                 "webFont": "STIX-Web", "imageFont": None,
                 # its blank fallback font is url('about:blank'): a console error in Chromium
                 "styles": {"@font-face": {"font-family": "MathJax_Blank",
                                           "src": "local('MathJax_Blank')"}}},
    "tex2jax": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]],
                "processEscapes": True, "ignoreClass": "tex2jax_ignore|mathjax_ignore",
                "processClass": "tex2jax_process|mathjax_process|math|output_area"},
    "messageStyle": "none",
}


# --------------------------------------------------------------------------- helpers
def log(msg: str) -> None:
    print(f"[site] {msg}", flush=True)


def select(names: list[str]) -> list[Path]:
    every = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
    if not names:
        return every
    out = []
    for n in names:
        hits = [p for p in every if p.stem == n or p.name == n or p.stem.startswith(n + "_")]
        if not hits:
            raise SystemExit(f"no notebook matches {n!r}: expected one of {[p.stem for p in every]}")
        out.extend(hits)
    return sorted(set(out))


def source_digest() -> str:
    """A hash of everything an executed notebook's outputs depend on besides the notebook."""
    h = hashlib.sha256()
    files = sorted((ROOT / "graphics_transforms").rglob("*.py"))
    h.update(f"execute-v{EXECUTE_VERSION}".encode())
    for f in files:
        h.update(str(f.relative_to(ROOT)).encode())
        h.update(f.read_bytes())
    for dist in ("k3d", "pyvista", "vtk", "numpy", "matplotlib", "ipywidgets"):
        try:
            from importlib.metadata import version

            h.update(f"{dist}={version(dist)}".encode())
        except Exception:
            pass
    return h.hexdigest()[:16]


def default_live_url() -> str:
    env = os.environ.get("GT_SITE_LIVE_URL", "").strip()
    if env:
        return env
    try:
        origin = subprocess.run(["git", "-C", str(ROOT), "remote", "get-url", "origin"],
                                capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        origin = ""
    m = re.search(r"github\.com[:/]([\w.-]+)/([\w.-]+?)(?:\.git)?$", origin)
    owner, repo = (m.group(1), m.group(2)) if m else ("OWNER", "graphics-transforms")
    return f"https://mybinder.org/v2/gh/{owner}/{repo}/HEAD?labpath={{path}}"


# --------------------------------------------------------------------------- 1. execute
def execute(nb_path: Path, cache: Path, digest: str, force: bool) -> tuple[Path, Path, float]:
    """The executed notebook and its view pages (from the cache when nothing changed)."""
    import nbformat

    key = hashlib.sha256(nb_path.read_bytes()).hexdigest()[:12] + "-" + digest
    done = cache / f"{nb_path.stem}-{key}"
    out_nb, out_views = done / nb_path.name, done / "views"
    if not force and (done / "ok").exists():
        return out_nb, out_views, 0.0
    shutil.rmtree(done, ignore_errors=True)
    out_views.mkdir(parents=True)
    from nbclient import NotebookClient

    nb = nbformat.read(nb_path, as_version=4)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTEST_", "JPY_"))}
    env.update(GT_VIEWS_MODE="static", GT_SITE_ASSETS=str(out_views),
               GT_SITE_ASSETS_URL=f"{VIEWS_URL}/{nb_path.stem}", GT_SITE_K3D_URL="../k3d/",
               VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow", PYVISTA_OFF_SCREEN="true",
               PYTHONHASHSEED="0")
    env.pop("MPLBACKEND", None)
    t0 = time.perf_counter()
    client = NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3",
                            resources={"metadata": {"path": str(nb_path.parent)}},
                            allow_errors=False, record_timing=False)
    from nbclient.exceptions import CellExecutionError

    try:
        client.execute(env=env)
    except CellExecutionError as exc:  # the notebook itself is broken: say where, briefly
        text = re.sub(r"\x1b\[[0-9;]*m", "", str(exc))
        raise SystemExit(f"{nb_path.name} does not run (the site is built from executed "
                         f"notebooks; fix it, or build the others by name):\n{text[-2500:]}")
    nbformat.write(nb, out_nb)
    (done / "ok").write_text("")
    for old in cache.glob(f"{nb_path.stem}-*"):  # older versions of this notebook
        if old != done:
            shutil.rmtree(old, ignore_errors=True)
    return out_nb, out_views, time.perf_counter() - t0


# --------------------------------------------------------------------------- 2. student copy
def _bound_names(source: str) -> set[str]:
    """Top-level names a cell binds (assignments, defs, classes, imports, loop targets)."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return set()
    out: set[str] = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            out.add(node.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            out.update((a.asname or a.name).split(".")[0] for a in node.names)
        else:
            for sub in ast.walk(node):
                if isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Store):
                    out.add(sub.id)
    return out


def _used_names(source: str) -> set[str]:
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return set()
    return {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)}


def _is_error_output(out) -> bool:
    if out.get("output_type") == "error":
        return True
    return out.get("output_type") == "stream" and out.get("name") == "stderr"


def student_copy(nb, live_url: str, name: str):
    """The executed notebook as the site shows it (see the module docstring, step 2)."""
    from nbgrader.preprocessors import ClearHiddenTests, ClearSolutions

    nb = copy.deepcopy(nb)
    nb.metadata.pop("widgets", None)
    answer_names: set[str] = set()
    dropped = []
    for i, cell in enumerate(nb.cells):
        meta = cell.get("metadata", {}).get("nbgrader", {})
        if cell.cell_type != "code":
            continue
        if meta.get("solution"):
            answer_names |= _bound_names(cell.source)
        if meta.get("solution") or meta.get("grade"):
            cell.outputs = []
            cell.execution_count = None
            continue
        if answer_names & _used_names(cell.source):  # it would show (a view of) the answer
            cell.outputs = []
            cell.execution_count = None
            dropped.append(i)
            continue
        bad = [o for o in cell.outputs if _is_error_output(o)]
        if bad:
            text = "".join(o.get("text", "") or "\n".join(o.get("traceback", [])) for o in bad)
            raise SystemExit(f"{name}: cell {i} wrote an error or to stderr while executing for "
                             f"the site:\n{text[:2000]}")
    resources = {"nbgrader": {"notebook": name}}
    for pre in (ClearSolutions(), ClearHiddenTests()):
        nb, resources = pre.preprocess(nb, resources)
    for cell in nb.cells:
        cell.get("metadata", {}).pop("nbgrader", None)
        cell.get("metadata", {}).pop("execution", None)
    url = live_url.replace("{notebook}", name + ".ipynb").replace("{path}", f"notebooks/{name}.ipynb")
    import nbformat

    link = nbformat.v4.new_markdown_cell(
        f'<p class="gt-live-link"><a href="{url}">▶ Run this notebook live</a>: '
        "the same page with its sliders, mouse-driven views and exercise checks, in a "
        "Jupyter kernel.</p>")
    link.metadata["tags"] = ["gt-live-link"]
    nb.cells.insert(0, link)
    return nb, dropped


def embedded_views(nb, name: str) -> set[str]:
    """File names of the view pages the outputs of ``nb`` embed (``data-gt-src``)."""
    pat = re.compile(r'data-gt-src="' + re.escape(f"{VIEWS_URL}/{name}/") + r'([^"/]+)"')
    out = set()
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            h = o.get("data", {}).get("text/html", "")
            out.update(pat.findall("".join(h) if isinstance(h, list) else h))
    return out


# --------------------------------------------------------------------------- 3. the book
def copy_mathjax(dest: Path) -> None:
    """MathJax served by the site itself (the theme's default is a CDN)."""
    import jupyter_server_mathjax

    shutil.copytree(Path(jupyter_server_mathjax.__file__).parent / "static", dest,
                    dirs_exist_ok=True)


def write_book(book: Path, pages: list[str], live_url: str) -> None:
    import yaml

    from graphics_transforms.views import site

    config = {
        "title": TITLE,
        "author": "graphics-transforms",
        "copyright": "graphics-transforms contributors",
        "only_build_toc_files": True,
        "exclude_patterns": ["_build", "**.ipynb_checkpoints"],
        "execute": {"execute_notebooks": "off"},
        "html": {"use_repository_button": False, "use_issues_button": False,
                 "use_edit_page_button": False, "use_download_button": False,
                 "use_multitoc_numbering": False, "home_page_in_navbar": True,
                 "favicon": "_static/gt-favicon.svg"},
        "launch_buttons": {"notebook_interface": "jupyterlab", "thebe": False,
                           "binderhub_url": "", "jupyterhub_url": "", "colab_url": ""},
        "sphinx": {
            "config": {
                # Jupyter Book adds every .js/.css of _static/ to every page: only the site's
                # script and stylesheet live there; MathJax and the view pages are copied as
                # they are (html_extra_path) and load only what they ask for.
                "html_extra_path": ["_assets"],
                "mathjax_path": f"../mathjax/MathJax.js?config={MATHJAX_CONFIG}",
                # MathJax 2's own configuration (myst's is MathJax 3's, which 2 ignores): the
                # STIX web fonts are the ones jupyter-server-mathjax ships (TeX fonts: 404),
                # and only Sphinx's math spans are typeset inside the notebooks' sections.
                "myst_update_mathjax": False,
                "mathjax2_config": MATHJAX2_CONFIG,
                "html_show_sourcelink": False,
                "html_copy_source": False,
                "nb_merge_streams": True,
                "language": "en",
                # pydata-sphinx-theme logs "Got invalid theme mode" without a default mode
                "html_context": {"default_mode": "light"},
                "html_theme_options": {"use_download_button": False,
                                       "use_fullscreen_button": False,
                                       "show_toc_level": 2},
            },
        },
    }
    (book / "_config.yml").write_text(
        "# Written by tools/build_site.py (make site): edit the script, not this file.\n"
        + yaml.safe_dump(config, sort_keys=False, allow_unicode=True))
    toc = {"format": "jb-book", "root": pages[0]}
    if len(pages) > 1:
        toc["chapters"] = [{"file": p} for p in pages[1:]]
    (book / "_toc.yml").write_text(yaml.safe_dump(toc, sort_keys=False))
    static = book / "_static"
    static.mkdir(parents=True, exist_ok=True)
    (static / "gt-site.js").write_text(site.LOADER_JS)
    (static / "gt-site.css").write_text(site.SITE_CSS)
    (static / "gt-favicon.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 16 16"><path d="M2 13 8 2l6 11z" '
        'fill="#0072b2"/></svg>')
    copy_mathjax(book / "_assets" / "mathjax")
    site.copy_k3d(book / "_assets" / VIEWS_URL / "k3d")


# --------------------------------------------------------------------------- 4. build + check
REMOTE = re.compile(r"""(?:src|href)\s*=\s*["'](?:https?:)?//""", re.I)


def remote_references(html_dir: Path) -> list[str]:
    """Scripts, styles, images or frames a page would load from another host."""
    bad = []
    for f in html_dir.rglob("*.html"):
        text = f.read_text(encoding="utf-8", errors="replace")
        for m in re.finditer(r"<(script|link|img|iframe)\b[^>]*>", text, re.I):
            tag = m.group(0)
            if m.group(1).lower() == "link" and not re.search(r"rel=[\"']?(stylesheet|preload|icon)",
                                                               tag, re.I):
                continue
            if REMOTE.search(tag):
                bad.append(f"{f.relative_to(html_dir)}: {tag[:160]}")
    return bad


#: Extensions Jupyter Book 1 always loads that a static, offline site must not: sphinx-thebe
#: declares ``THEBE_JS_URL`` (unpkg) twice on every page, a console error.
DROP_EXTENSIONS = ("sphinx_thebe", "sphinx_comments")


def patch_conf(conf: Path) -> None:
    """Drop :data:`DROP_EXTENSIONS` from the conf.py ``jupyter-book config sphinx`` wrote."""
    text = conf.read_text()
    m = re.search(r"^extensions = (\[.*\])$", text, re.M)
    if not m:
        raise SystemExit(f"no extensions list in {conf}")
    exts = [e for e in ast.literal_eval(m.group(1)) if e not in DROP_EXTENSIONS]
    conf.write_text(text[:m.start()] + f"extensions = {exts!r}" + text[m.end():])


def jupyter_book() -> list[str]:
    exe = Path(sys.executable).with_name("jupyter-book")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "jupyter_book"]


def sizes(html_dir: Path) -> dict:
    total = sum(f.stat().st_size for f in html_dir.rglob("*") if f.is_file())
    pages = {}
    for f in sorted(html_dir.glob("*.html")):
        pages[f.name] = f.stat().st_size
    return {"total": total, "pages": pages}


def build(names: list[str], out: Path, live_url: str, jobs: int, force: bool) -> dict:
    t0 = time.perf_counter()
    notebooks = select(names)
    out.mkdir(parents=True, exist_ok=True)
    cache, book = out / "cache", out / "book"
    digest = source_digest()
    log(f"executing {len(notebooks)} notebook(s) in site mode ({jobs} at a time; cache {cache})")
    timings = {}
    with futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        jobs_ = {pool.submit(execute, p, cache, digest, force): p for p in notebooks}
        results = {}
        for fut in futures.as_completed(jobs_):
            p = jobs_[fut]
            results[p] = fut.result()
            timings[p.stem] = round(results[p][2], 1)
            log(f"  {p.stem}: " + (f"executed in {results[p][2]:.0f} s" if results[p][2]
                                   else "from the cache"))
    t_exec = time.perf_counter() - t0
    import nbformat

    if book.exists():  # the notebooks and views of the last build go; Sphinx's cache stays
        for f in book.glob("*.ipynb"):
            f.unlink()
        shutil.rmtree(book / "_static", ignore_errors=True)
        shutil.rmtree(book / "_assets", ignore_errors=True)
    book.mkdir(parents=True, exist_ok=True)
    write_book(book, [p.stem for p in notebooks], live_url)
    dropped = {}
    for p in notebooks:
        nb_file, views, _ = results[p]
        nb = nbformat.read(nb_file, as_version=4)
        student, dropped[p.stem] = student_copy(nb, live_url, p.stem)
        nbformat.write(student, book / p.name)
        # only the view pages an output of the page embeds: a dropped output's view (it
        # showed an answer) must not stay reachable by its URL
        dest = book / "_assets" / VIEWS_URL / p.stem
        dest.mkdir(parents=True, exist_ok=True)
        for name in sorted(embedded_views(student, p.stem)):
            shutil.copyfile(views / name, dest / name)
    log("building the pages (Jupyter Book 1: jupyter-book config sphinx, then sphinx-build)")
    t1 = time.perf_counter()
    site_dir = out / "html"
    shutil.rmtree(site_dir / VIEWS_URL, ignore_errors=True)  # Sphinx leaves old extra files
    for old in site_dir.glob("[0-9][0-9]_*.html"):  # and pages of notebooks not built now
        if old.stem not in {p.stem for p in notebooks}:
            old.unlink()
    logs = []
    for cmd in ([*jupyter_book(), "config", "sphinx", str(book)],
                [sys.executable, "-m", "sphinx", "-b", "html", "-d", str(out / "doctrees"),
                 "--keep-going", str(book), str(site_dir)]):
        if cmd[-1] == str(site_dir):
            patch_conf(book / "conf.py")
        proc = subprocess.run(cmd, capture_output=True, text=True)
        logs.append(proc.stdout + proc.stderr)
        (out / "build.log").write_text("\n".join(logs))
        if proc.returncode != 0:
            sys.stdout.write(proc.stdout[-4000:] + proc.stderr[-4000:])
            raise SystemExit(f"{' '.join(cmd[:3])} failed (log: {out / 'build.log'})")
    t_book = time.perf_counter() - t1
    warnings = [re.sub(r"\x1b\[[0-9;]*m", "", ln) for ln in "\n".join(logs).splitlines()
                if "WARNING" in ln or "ERROR" in ln]
    # the themes' Jinja macro files (webpack-macros.html) land in _static as they are: not
    # pages, and their {{ pathto(...) }} links point nowhere
    for f in (site_dir / "_static").glob("*.html"):
        if "{{ pathto(" in f.read_text(encoding="utf-8", errors="replace"):
            f.unlink()
    bad = remote_references(site_dir)
    if bad:
        raise SystemExit("pages would load from another host:\n  " + "\n  ".join(bad[:20]))
    size = sizes(site_dir)
    heavy = {k: v for k, v in size["pages"].items() if v > MAX_PAGE_BYTES}
    if size["total"] > MAX_SITE_BYTES or heavy:
        raise SystemExit(f"the site is {size['total'] / 1e6:.1f} MB (at most "
                         f"{MAX_SITE_BYTES / 1e6:.0f} MB) and pages over "
                         f"{MAX_PAGE_BYTES / 1e6:.0f} MB are {heavy or 'none'}")
    info = {
        "notebooks": [p.stem for p in notebooks],
        "executed_s": timings,
        "execute_s": round(t_exec, 1),
        "book_s": round(t_book, 1),
        "total_s": round(time.perf_counter() - t0, 1),
        "outputs_dropped_for_using_answers": dropped,
        "sphinx_warnings": warnings,
        "live_url": live_url,
        **sizes(site_dir),
    }
    (out / "build.json").write_text(json.dumps(info, indent=1))
    return info


def serve(site_dir: Path, port: int) -> None:
    handler = partial(http.server.SimpleHTTPRequestHandler, directory=str(site_dir))
    with http.server.ThreadingHTTPServer(("127.0.0.1", port), handler) as httpd:
        log(f"serving {site_dir} at http://127.0.0.1:{httpd.server_address[1]}/ (Ctrl-C stops)")
        try:
            httpd.serve_forever()
        except KeyboardInterrupt:
            pass


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("names", nargs="*", help="notebooks to build (default: all)")
    ap.add_argument("--out", type=Path, default=ROOT / "_site")
    ap.add_argument("--live-url", default=None, help="URL pattern of a live notebook ({notebook}, {path})")
    ap.add_argument("--jobs", type=int, default=2, help="notebooks executed at the same time")
    ap.add_argument("--force", action="store_true", help="execute again even if cached")
    ap.add_argument("--serve", nargs="?", type=int, const=8000, default=None, metavar="PORT",
                    help="serve the site on 127.0.0.1 afterwards (default port 8000)")
    ap.add_argument("--serve-only", action="store_true", help="serve OUT/html, build nothing")
    args = ap.parse_args(argv)
    out = args.out.resolve()
    if not args.serve_only:
        info = build(args.names, out, args.live_url or default_live_url(), args.jobs, args.force)
        mb = info["total"] / 1e6
        big = max(info["pages"].items(), key=lambda kv: kv[1]) if info["pages"] else ("-", 0)
        log(f"done in {info['total_s']:.0f} s (execute {info['execute_s']:.0f} s, pages "
            f"{info['book_s']:.0f} s): {out / 'html'}, {mb:.1f} MB, largest page {big[0]} "
            f"{big[1] / 1e6:.2f} MB")
        if "/OWNER/" in info["live_url"]:
            log("note: the pages' 'Run this notebook live' links are a Binder URL with an OWNER "
                "placeholder (no GitHub 'origin' remote here); before publishing, build with "
                "make site LIVE_URL='https://<hub>/hub/user-redirect/lab/tree/<course>/{path}'")
    if args.serve is not None or args.serve_only:
        serve(out / "html", args.serve if args.serve is not None else 8000)
    return 0


if __name__ == "__main__":
    sys.exit(main())
