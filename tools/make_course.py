#!/usr/bin/env python
"""Set up an nbgrader course folder from ``notebooks/``: one assignment per notebook.

Writes, in ``COURSE``::

    nbgrader_config.py                    course id, autograde timeout (kept if it exists)
    source/<name>/<name>.ipynb            the complete notebook ``notebooks/<name>.ipynb``

which is the layout every nbgrader command expects (run them from ``COURSE``). A source
notebook that already exists and differs from ``notebooks/`` (you edited it, or the
repository moved on) is kept unless ``--update`` is given; the script says which.

With ``--release`` it then runs ``nbgrader generate_assignment --force`` for every
assignment of the course (or for the ``NAME``s given): the student versions land in
``COURSE/release/<name>/<name>.ipynb``
(solutions replaced by ``raise NotImplementedError()``, hidden tests and every output
removed). That is what ``make student`` does.

Usage::

    python tools/make_course.py COURSE [--course-id ID] [--update] [--release]
                                [--notebooks DIR] [NAME ...]

``NAME`` limits it to some notebooks (``02_homogeneous_matrices`` or its file name).
nbgrader must be installed (``pip install -e '.[classroom]'``); it runs from the same
environment as this script, with that environment's ``bin`` first on ``PATH`` (nbgrader
starts ``alembic`` from ``PATH`` to create its gradebook).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
COURSE_ID = "graphics-transforms"
#: Seconds one cell may take when nbgrader executes a notebook (autograde, validate).
#: Every cell of the course's notebooks takes a few seconds at most on a 2-core machine;
#: tests/test_classroom.py measures the slowest one and keeps it well below this.
CELL_TIMEOUT = 60

CONFIG = '''\
"""nbgrader configuration of the graphics-transforms course (written by tools/make_course.py).

Run every nbgrader command from this folder. The layout: source/<assignment>/ holds the
complete notebooks (one assignment per notebook), release/ the student versions,
submitted/<student>/<assignment>/ the students' work, autograded/ and feedback/ what
nbgrader makes of it, gradebook.db the scores.
"""

import os

c = get_config()  # noqa: F821  (defined by the config loader)

# The course folder is wherever this file is (so formgrader finds it too).
c.CourseDirectory.root = os.path.dirname(os.path.abspath(__file__))
c.CourseDirectory.course_id = {course_id!r}

# Seconds one cell may run when nbgrader executes a notebook (autograde). The slowest cell
# of these notebooks (the set-up cell: it imports pyvista) takes a few seconds; a student's
# endless loop costs at most this long per cell.
c.Execute.timeout = {timeout}
# Start-up of the notebook's kernel, in seconds.
c.Execute.startup_timeout = 120

# The release gets no saved widget state either: JupyterLab can save it in the notebook's
# metadata, where it would keep what a reveal showed (nbgrader clears only the outputs).
from nbgrader.preprocessors import NbGraderPreprocessor  # noqa: E402


class ClearWidgetState(NbGraderPreprocessor):
    """Drop ``metadata.widgets`` from the student version."""

    def preprocess(self, nb, resources):
        nb.metadata.pop("widgets", None)
        return nb, resources


c.GenerateAssignment.preprocessors.append(ClearWidgetState)

# Where release_assignment / fetch_assignment / submit / collect exchange files on a
# shared machine or JupyterHub (nbgrader's default; uncomment to choose another place).
# c.Exchange.root = "/srv/nbgrader/exchange"
'''


def exercise_problems(path: Path) -> list[str]:
    """What ``tools/check_exercises.py`` finds wrong with the notebook's nbgrader cells."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    try:
        import check_exercises
    finally:
        sys.path.pop(0)
    import nbformat

    return check_exercises.problems(nbformat.read(path, as_version=4), path)


def write_config(course: Path, course_id: str, timeout: int) -> str:
    config = course / "nbgrader_config.py"
    if config.exists():
        return f"{config}: kept (it exists)"
    config.write_text(CONFIG.format(course_id=course_id, timeout=timeout), encoding="utf-8")
    return f"{config}: written (course id {course_id!r}, cell timeout {timeout} s)"


def copy_sources(course: Path, notebooks: list[Path], update: bool) -> list[str]:
    lines = []
    for nb in notebooks:
        name = nb.stem
        target = course / "source" / name / nb.name
        if target.exists() and target.read_bytes() == nb.read_bytes():
            lines.append(f"{target}: up to date")
            continue
        if target.exists() and not update:
            lines.append(f"{target}: differs from {nb}, kept yours (--update replaces it)")
            continue
        verb = "updated" if target.exists() else "copied"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(nb, target)
        lines.append(f"{target}: {verb}")
        found = exercise_problems(nb)
        if found:
            lines.append(f"  warning: {len(found)} problem(s) with its nbgrader cells "
                         f"(python tools/check_exercises.py {nb}), e.g.: {found[0]}")
    return lines


def nbgrader_env() -> dict:
    """The environment to run nbgrader in: this Python's ``bin`` first on PATH (alembic)."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    return env


def nbgrader(course: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Run ``nbgrader ARGS`` in ``course`` (with the interpreter running this script)."""
    return subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=course,
                          env=nbgrader_env(), check=check)


def select(notebooks_dir: Path, names: list[str]) -> list[Path]:
    found = sorted(p for p in notebooks_dir.glob("*.ipynb"))
    if not names:
        return found
    wanted = {Path(n).stem for n in names}
    chosen = [p for p in found if p.stem in wanted]
    missing = wanted - {p.stem for p in chosen}
    if missing:
        raise SystemExit(f"no such notebook in {notebooks_dir}: {', '.join(sorted(missing))}")
    return chosen


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("course", type=Path, help="the course folder (created if missing)")
    parser.add_argument("names", nargs="*", help="only these notebooks (default: all)")
    parser.add_argument("--course-id", default=COURSE_ID,
                        help=f"nbgrader course id (default {COURSE_ID!r})")
    parser.add_argument("--timeout", type=int, default=CELL_TIMEOUT,
                        help=f"seconds per cell when autograding (default {CELL_TIMEOUT})")
    parser.add_argument("--notebooks", type=Path, default=NOTEBOOKS,
                        help="where the complete notebooks are (default: the repository's)")
    parser.add_argument("--update", action="store_true",
                        help="replace source notebooks that differ from --notebooks")
    parser.add_argument("--release", action="store_true",
                        help="then run nbgrader generate_assignment for every assignment")
    args = parser.parse_intermixed_args(argv)

    notebooks = select(args.notebooks, args.names)
    if not notebooks:
        print(f"no notebooks in {args.notebooks}", file=sys.stderr)
        return 1
    course = args.course.expanduser().resolve()
    course.mkdir(parents=True, exist_ok=True)
    print(write_config(course, args.course_id, args.timeout))
    for line in copy_sources(course, notebooks, args.update):
        print(line)
    sys.stdout.flush()  # before nbgrader's own output
    if args.release:
        # one nbgrader call for the whole course (an assignment id may be a glob)
        for assignment in [nb.stem for nb in notebooks] if args.names else ["*"]:
            result = nbgrader(course, "generate_assignment", "--force", assignment, check=False)
            if result.returncode:
                print(f"nbgrader generate_assignment {assignment} failed (exit "
                      f"{result.returncode}): see its messages above", file=sys.stderr)
                return result.returncode
        print(f"student versions: {course / 'release'}/<assignment>/<notebook>.ipynb")
    else:
        print(f"next: cd {course} && nbgrader generate_assignment --force <assignment>")
    return 0


if __name__ == "__main__":
    sys.exit(main())
