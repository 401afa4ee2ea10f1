#!/usr/bin/env python
"""Make executed notebooks small and readable without a kernel, before committing.

For every notebook given (default: ``notebooks/*.ipynb``):

- drop the saved widget state (``metadata.widgets``) and every
  ``application/vnd.jupyter.widget-view+json`` / ``widget-state+json`` output
  mime. The live views also emit an ``image/png`` and a ``text/plain``, so what
  remains is a picture of the default pose: GitHub, nbconvert and JupyterLab
  (opening the notebook unexecuted) show it instead of "model not found" or
  "Loading widget...". Outputs left with no data at all are removed;
- drop per-cell execution timing metadata (``metadata.execution``) and
  ``collapsed``/``scrolled`` view state, so re-running gives small diffs;
- make sure the notebook has a ``python3`` kernelspec (JupyterLab otherwise
  stops at a kernel picker).

Usage::

    python tools/clean_notebooks.py [--check] [NOTEBOOK ...]

``--check`` changes nothing and exits 1 if any notebook would change (for CI).
Only the standard library and ``nbformat`` are needed.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import nbformat

WIDGET_MIMES = (
    "application/vnd.jupyter.widget-view+json",
    "application/vnd.jupyter.widget-state+json",
)
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
CELL_META_DROP = ("execution", "collapsed", "scrolled", "jupyter")


def clean(nb) -> bool:
    """Clean ``nb`` in place; return True if anything changed."""
    changed = False
    meta = nb.setdefault("metadata", {})
    if "widgets" in meta:
        del meta["widgets"]
        changed = True
    if meta.get("kernelspec", {}).get("name") != "python3":
        meta["kernelspec"] = dict(KERNELSPEC)
        changed = True
    for cell in nb.get("cells", []):
        cmeta = cell.get("metadata", {})
        for key in CELL_META_DROP:
            if key == "jupyter" and not (isinstance(cmeta.get(key), dict)
                                         and set(cmeta[key]) <= {"outputs_hidden"}):
                continue
            if key in cmeta:
                del cmeta[key]
                changed = True
        if cell.get("cell_type") != "code":
            continue
        kept = []
        for out in cell.get("outputs", []):
            data = out.get("data")
            if isinstance(data, dict):
                for mime in WIDGET_MIMES:
                    if mime in data:
                        del data[mime]
                        changed = True
                if not data:
                    changed = True
                    continue
            kept.append(out)
        cell["outputs"] = kept
    return changed


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="only report; exit 1 if a file would change")
    ap.add_argument("paths", nargs="*", type=pathlib.Path)
    args = ap.parse_args(argv)
    root = pathlib.Path(__file__).resolve().parent.parent
    paths = args.paths or sorted((root / "notebooks").glob("*.ipynb"))
    dirty = []
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        if clean(nb):
            dirty.append(path)
            if not args.check:
                nbformat.write(nb, path)
    for path in dirty:
        print(f"{'would clean' if args.check else 'cleaned'}: {path}")
    return 1 if (args.check and dirty) else 0


if __name__ == "__main__":
    sys.exit(main())
