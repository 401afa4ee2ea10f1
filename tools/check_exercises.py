#!/usr/bin/env python
"""Check a notebook's nbgrader cells before nbgrader sees them (the format of CONTRIBUTING.md).

For every notebook given (default: ``notebooks/*.ipynb``) it reports, with the cell number:

- what nbgrader's own validator refuses (schema, a missing ``grade_id`` or points,
  duplicate ``grade_id``s);
- solution markers (``### BEGIN SOLUTION`` / ``### END SOLUTION``) in a cell that is not an
  answer cell (``solution: true``) -- nbgrader matches the text anywhere, markdown prose
  included, and then refuses to generate the release -- or markers unbalanced or nested;
  hidden-test markers outside a grade cell;
- an answer cell that is not an autograded code answer (``solution: true``, ``grade:
  false``, unlocked, with the markers) -- a cell graded by hand would keep the complete
  notebook from scoring full marks automatically;
- a grade cell that is not locked, has no points, or does not ``assert`` (or call
  ``require``): nbgrader gives full marks to a grade cell that does not raise, whatever
  it displays; or one that ends with an expression (nbgrader reads its value as a
  partial-credit score and warns when it is not a number): ``display(feedback)``;
- task cells (graded by hand), ``grade_id``s not of the form ``nbNN-…``;
- a notebook with no exercise, an answer cell with no grade cell after it (before the
  next answer cell), a grade cell before any answer cell.

Usage::

    python tools/check_exercises.py [NOTEBOOK ...]

Exit status 1 if any notebook has a problem. ``tests/test_classroom_lint.py`` runs the
same checks on every notebook in ``notebooks/``. Needs nbformat and nbgrader
(``pip install -e '.[classroom]'``).
"""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent

BEGIN_SOLUTION, END_SOLUTION = "### BEGIN SOLUTION", "### END SOLUTION"
BEGIN_HIDDEN, END_HIDDEN = "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"
MARKERS = (BEGIN_SOLUTION, END_SOLUTION, BEGIN_HIDDEN, END_HIDDEN)


def nbgrader_meta(cell) -> dict:
    return dict(cell.get("metadata", {}).get("nbgrader", {}) or {})


def is_answer(cell) -> bool:
    return bool(nbgrader_meta(cell).get("solution"))


def is_grade(cell) -> bool:
    return bool(nbgrader_meta(cell).get("grade"))


def source(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else str(src)


def _region_problems(text: str, begin: str, end: str) -> list[str]:
    """Unbalanced or nested ``begin``/``end`` lines, as nbgrader reads them (substring match)."""
    out, inside = [], False
    for n, line in enumerate(text.split("\n"), 1):
        if begin in line:
            if inside:
                out.append(f"nested {begin!r} at line {n}")
            inside = True
        elif end in line:
            if not inside:
                out.append(f"{end!r} at line {n} without a {begin!r}")
            inside = False
    if inside:
        out.append(f"{begin!r} without an {end!r}")
    return out


def _raises_on_failure(text: str) -> bool | None:
    """Whether the code has an ``assert`` statement or calls ``require``; None if unparsable."""
    try:
        tree = ast.parse(text)
    except SyntaxError:
        return None
    for node in ast.walk(tree):
        if isinstance(node, ast.Assert):
            return True
        if isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name == "require":
                return True
    return False


def _ends_with_a_value(text: str) -> bool:
    """Whether the cell's last statement is an expression whose value Jupyter shows.

    nbgrader reads such a value (an ``execute_result``) as a partial-credit score: a
    number is the points, anything else gets a warning and, today, full marks. A grade
    cell shows its feedback with ``display(feedback)`` (a ``display_data``) instead.
    """
    try:
        body = ast.parse(text).body
    except SyntaxError:
        return False
    if not body or not isinstance(body[-1], ast.Expr):
        return False
    value = body[-1].value
    return not (isinstance(value, ast.Call) and getattr(value.func, "id", "") in {"display", "print"})


def notebook_prefix(path: Path) -> str | None:
    """``nb02-`` for ``02_homogeneous_matrices.ipynb`` (None without a leading number)."""
    m = re.match(r"(\d+)_", path.name)
    return f"nb{m.group(1)}-" if m else None


def problems(nb, path: Path) -> list[str]:
    """Everything wrong with the notebook's nbgrader cells (empty list: fine)."""
    from nbgrader.nbgraderformat import MetadataValidator, ValidationError

    out: list[str] = []
    try:
        MetadataValidator().validate_nb(nbformat.from_dict(nb))
    except ValidationError as exc:
        out.append(f"nbgrader's validator: {exc}")

    prefix = notebook_prefix(path)
    answers = grades = 0
    waiting: tuple[int, str] | None = None  # an answer cell not yet followed by a grade cell
    for i, cell in enumerate(nb.get("cells", [])):
        text, meta = source(cell), nbgrader_meta(cell)
        where = f"cell {i}"
        gid = meta.get("grade_id", "")
        if gid:
            where += f" ({gid})"
        has_solution_marks = BEGIN_SOLUTION in text or END_SOLUTION in text
        has_hidden_marks = BEGIN_HIDDEN in text or END_HIDDEN in text

        if has_solution_marks and not meta.get("solution"):
            out.append(f"{where}: contains solution-marker text but is not an answer cell "
                       f"(nbgrader metadata solution: true); nbgrader matches "
                       f"{BEGIN_SOLUTION!r} anywhere, prose too, and refuses to generate the "
                       f"release: reword it or make the cell an answer cell")
        for p in _region_problems(text, BEGIN_SOLUTION, END_SOLUTION):
            out.append(f"{where}: {p}")
        if has_hidden_marks and not meta.get("grade"):
            out.append(f"{where}: hidden-test markers outside a grade cell")
        for p in _region_problems(text, BEGIN_HIDDEN, END_HIDDEN):
            out.append(f"{where}: {p}")
        if meta.get("task"):
            out.append(f"{where}: a task cell is graded by hand; every exercise here is "
                       f"autograded (an answer cell and grade cells)")
        if (meta.get("grade") or meta.get("solution")) and prefix and not gid.startswith(prefix):
            out.append(f"{where}: grade_id should start with {prefix!r} (CONTRIBUTING.md)")

        if meta.get("solution"):
            answers += 1
            if waiting is not None:
                out.append(f"cell {waiting[0]} ({waiting[1]}): answer cell with no grade cell "
                           f"after it (before the next answer cell)")
            waiting = (i, gid)
            if cell.get("cell_type") != "code":
                out.append(f"{where}: answer cells are code cells (a markdown answer is graded "
                           f"by hand)")
            if meta.get("grade"):
                out.append(f"{where}: an answer cell with grade: true is graded by hand; put "
                           f"the points on a locked grade cell after it")
            if meta.get("locked"):
                out.append(f"{where}: an answer cell must not be locked")
            if BEGIN_SOLUTION not in text:
                out.append(f"{where}: answer cell without {BEGIN_SOLUTION!r}: nbgrader would "
                           f"replace the whole cell, the exercise's comment too")
        elif meta.get("grade"):
            grades += 1
            if waiting is None and answers == 0:
                out.append(f"{where}: grade cell before any answer cell")
            waiting = None
            if cell.get("cell_type") != "code":
                out.append(f"{where}: grade cells are code cells")
            if not meta.get("locked"):
                out.append(f"{where}: grade cell is not locked (locked: true)")
            try:
                points = float(meta.get("points", 0))
            except (TypeError, ValueError):
                points = 0.0
            if not points > 0:
                out.append(f"{where}: grade cell has no points (points: {meta.get('points')!r})")
            raises = _raises_on_failure(text)
            if raises is None:
                out.append(f"{where}: grade cell is not valid Python")
            elif not raises:
                out.append(f"{where}: grade cell does not assert: nbgrader gives full marks to "
                           f"a grade cell that does not raise, whatever it shows; use "
                           f"`assert feedback, feedback.message` (or ex.require(...))")
            if _ends_with_a_value(text):
                out.append(f"{where}: grade cell ends with an expression, which nbgrader reads "
                           f"as a partial-credit score; show the feedback with display(feedback)")
    if waiting is not None:
        out.append(f"cell {waiting[0]} ({waiting[1]}): answer cell with no grade cell after it")
    if answers == 0 or grades == 0:
        out.append(f"no exercise in nbgrader's format ({answers} answer cells, {grades} grade "
                   f"cells): convert the exercises as CONTRIBUTING.md, 'Exercises (nbgrader)' says")
    return out


def main(argv: list[str] | None = None) -> int:
    paths = [Path(p) for p in (argv if argv is not None else sys.argv[1:])]
    paths = paths or sorted((ROOT / "notebooks").glob("*.ipynb"))
    bad = 0
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        found = problems(nb, path)
        print(f"{path}: {'ok' if not found else f'{len(found)} problem(s)'}")
        for p in found:
            print(f"  {p}")
        bad += bool(found)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
