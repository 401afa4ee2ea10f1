#!/usr/bin/env python3
"""Generate student copies of the notebooks: solutions out, stubs in.

Reads every ``notebooks/*.ipynb`` (the complete notebooks, solutions included)
and writes ``student/<name>.ipynb`` where, in each cell, the lines from a
``### BEGIN SOLUTION`` marker to its ``### END SOLUTION`` marker are replaced by

    # YOUR CODE HERE
    raise NotImplementedError()

(markdown cells get ``YOUR ANSWER HERE``), indented like the BEGIN marker. Code
outside the markers is kept; the outputs of the changed cells are cleared. The
student folder is generated: never edit it by hand (``make student``).

Usage: ``python tools/make_student_copies.py [--src notebooks] [--out student] [NOTEBOOK ...]``
Standard library only.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
CODE_STUB = ("# YOUR CODE HERE", "raise NotImplementedError()")
MARKDOWN_STUB = ("YOUR ANSWER HERE",)

ROOT = Path(__file__).resolve().parent.parent


class MarkerError(ValueError):
    """Unbalanced or nested solution markers."""


def _lines(source) -> list[str]:
    """A cell's source as a list of lines, each keeping its newline."""
    text = "".join(source) if isinstance(source, list) else str(source)
    return text.splitlines(keepends=True)


def strip_solutions(source, stub: tuple[str, ...] = CODE_STUB, where: str = "cell") -> tuple[str, bool]:
    """Replace each BEGIN..END SOLUTION block of ``source`` by ``stub``.

    Parameters
    ----------
    source : str or list of str
        A cell's source (nbformat stores either).
    stub : tuple of str
        The replacement lines (indented like the BEGIN marker).
    where : str
        Used in error messages, e.g. ``"01_spaces.ipynb cell 7"``.

    Returns
    -------
    (new_source, changed) : (str, bool)
    """
    out: list[str] = []
    inside = False
    changed = False
    begin_line = 0
    lines = _lines(source)
    for n, line in enumerate(lines, 1):
        marker = line.strip()
        if marker.startswith(BEGIN):
            if inside:
                raise MarkerError(f"{where}: nested {BEGIN!r} at line {n} (previous at line {begin_line})")
            inside, changed, begin_line = True, True, n
            indent = line[: len(line) - len(line.lstrip())]
            out.extend(f"{indent}{s}\n" for s in stub)
        elif marker.startswith(END):
            if not inside:
                raise MarkerError(f"{where}: {END!r} at line {n} without a {BEGIN!r}")
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise MarkerError(f"{where}: {BEGIN!r} at line {begin_line} has no {END!r}")
    text = "".join(out)
    if changed and lines and not lines[-1].endswith("\n") and text.endswith("\n"):
        text = text[:-1]  # nbformat convention: no trailing newline on the last line
    return text, changed


def _as_nb_source(text: str) -> list[str]:
    return text.splitlines(keepends=True)


def make_student_copy(nb: dict, name: str = "notebook") -> tuple[dict, int]:
    """Return ``(student_nb, n_cells_changed)`` for a notebook dict (nbformat 4 JSON)."""
    student = json.loads(json.dumps(nb))  # deep copy
    changed_cells = 0
    for i, cell in enumerate(student.get("cells", [])):
        kind = cell.get("cell_type")
        if kind not in ("code", "markdown"):
            continue
        stub = CODE_STUB if kind == "code" else MARKDOWN_STUB
        text, changed = strip_solutions(cell.get("source", ""), stub, where=f"{name} cell {i}")
        if not changed:
            continue
        changed_cells += 1
        cell["source"] = _as_nb_source(text)
        if kind == "code":
            cell["outputs"] = []
            cell["execution_count"] = None
    return student, changed_cells


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path, help="notebooks (default: SRC/*.ipynb)")
    parser.add_argument("--src", type=Path, default=ROOT / "notebooks")
    parser.add_argument("--out", type=Path, default=ROOT / "student")
    args = parser.parse_args(argv)
    paths = args.notebooks or sorted(args.src.glob("*.ipynb"))
    if not paths:
        print(f"no notebooks found in {args.src}", file=sys.stderr)
        return 1
    args.out.mkdir(parents=True, exist_ok=True)
    for path in paths:
        nb = json.loads(path.read_text(encoding="utf-8"))
        try:
            student, n = make_student_copy(nb, path.name)
        except MarkerError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        target = args.out / path.name
        target.write_text(json.dumps(student, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        print(f"{target}: {n} solution cell(s) stubbed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
