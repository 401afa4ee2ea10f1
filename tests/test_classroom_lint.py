"""Every notebook's nbgrader cells are in CONTRIBUTING.md's format (``tools/check_exercises.py``),
and the course tool (``tools/make_course.py``) lays a course out as nbgrader expects.

Fast: no notebook is executed here (``tests/test_classroom.py`` runs the nbgrader cycle);
one tiny notebook goes through ``nbgrader generate_assignment``. The first tests feed the
checker small broken notebooks, so a rule that stopped working would show here, not only
as a green run over good notebooks.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import nbformat
import pytest

pytest.importorskip("nbgrader", reason="nbgrader is in the classroom extra: "
                    "pip install -e '.[classroom]' (make test installs it)")

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ce = _load("check_exercises")
mc = _load("make_course")


# -- the rules, on small notebooks --------------------------------------------------------
def _meta(**kw):
    meta = {"grade": False, "locked": False, "schema_version": 3, "solution": False,
            "task": False}
    meta.update(kw)
    return {"nbgrader": meta}


def answer(gid="nb07-ex1-answer", src="# Exercise 1\n### BEGIN SOLUTION\nx = 1\n### END SOLUTION",
           **kw):
    return nbformat.v4.new_code_cell(src, metadata=_meta(grade_id=gid, solution=True, **kw))


def grade(gid="nb07-ex1-check", src="feedback = check(x)\nassert feedback, feedback.message\ndisplay(feedback)",
          points=2, **kw):
    kw.setdefault("locked", True)
    return nbformat.v4.new_code_cell(src, metadata=_meta(grade_id=gid, grade=True, points=points,
                                                         **kw))


def notebook(*cells):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("import numpy as np"), *cells]
    return nb


PATH = Path("07_example.ipynb")


def test_a_well_formed_exercise_passes():
    assert ce.problems(notebook(answer(), grade()), PATH) == []


def test_require_counts_as_raising():
    cell = grade(src="display(ex.require(ex.check_ex1(x)))")
    assert ce.problems(notebook(answer(), cell), PATH) == []


@pytest.mark.parametrize("cells, expected", [
    ((), "no exercise"),
    ((answer(),), "answer cell with no grade cell after it"),
    ((answer(), answer(gid="nb07-ex2-answer"), grade()), "answer cell with no grade cell after it"),
    ((grade(), answer()), "grade cell before any answer cell"),
    ((answer(), grade(src="check(x)")), "does not assert"),
    ((answer(), grade(src="feedback = check(x)\nfeedback")), "does not assert"),
    ((answer(), grade(src="feedback = check(x)\nassert feedback, feedback.message\nfeedback")),
     "partial-credit score"),
    ((answer(), grade(src="ex.require(ex.check_ex1(x))")), "partial-credit score"),
    ((answer(), grade(locked=False)), "not locked"),
    ((answer(), grade(points=0)), "no points"),
    ((answer(), grade(gid="ex1-check")), "should start with 'nb07-'"),
    ((answer(), grade(gid="nb07-ex1-answer")), "Duplicate grade id"),
    ((answer(src="x = 1"), grade()), "without '### BEGIN SOLUTION'"),
    ((answer(src="### BEGIN SOLUTION\nx = 1"), grade()), "without an '### END SOLUTION'"),
    ((answer(src="### BEGIN SOLUTION\n### BEGIN SOLUTION\nx = 1\n### END SOLUTION"), grade()),
     "nested"),
    ((answer(grade=True, points=1), grade()), "graded by hand"),
    ((answer(locked=True), grade()), "must not be locked"),
    ((nbformat.v4.new_markdown_cell("Put it between `### BEGIN SOLUTION` and `### END SOLUTION`."),
      answer(), grade()), "not an answer cell"),
    ((nbformat.v4.new_code_cell("### BEGIN SOLUTION\nx = 1\n### END SOLUTION"), grade()),
     "not an answer cell"),
    ((answer(), nbformat.v4.new_code_cell("### BEGIN HIDDEN TESTS\nassert x\n### END HIDDEN TESTS"),
      grade()), "hidden-test markers outside a grade cell"),
    ((answer(), grade(src="assert x\n### BEGIN HIDDEN TESTS\nassert x == 1")),
     "without an '### END HIDDEN TESTS'"),
])
def test_each_rule_catches_its_mistake(cells, expected):
    found = ce.problems(notebook(*cells), PATH)
    assert any(expected in p for p in found), found


# -- the real notebooks --------------------------------------------------------------------
def test_there_are_notebooks():
    assert NOTEBOOKS, "no notebooks in notebooks/"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_exercises_are_in_nbgrader_format(path):
    found = ce.problems(nbformat.read(path, as_version=4), path)
    assert not found, f"{path.name} (python tools/check_exercises.py {path.name}):\n  " + \
        "\n  ".join(found)


# -- the course tool (no nbgrader run) ----------------------------------------------------
def _two_notebooks(tmp_path: Path) -> Path:
    src = tmp_path / "nbs"
    src.mkdir()
    for name in ("07_example", "08_other"):
        nbformat.write(notebook(answer(gid=f"nb{name[:2]}-ex1-answer"),
                                grade(gid=f"nb{name[:2]}-ex1-check")), src / f"{name}.ipynb")
    return src


def test_make_course_lays_out_one_assignment_per_notebook(tmp_path, capsys):
    src = _two_notebooks(tmp_path)
    course = tmp_path / "course"
    assert mc.main([str(course), "--notebooks", str(src)]) == 0
    for name in ("07_example", "08_other"):
        assert (course / "source" / name / f"{name}.ipynb").read_bytes() == \
            (src / f"{name}.ipynb").read_bytes()
    config = (course / "nbgrader_config.py").read_text()
    assert "c.CourseDirectory.course_id = 'graphics-transforms'" in config
    assert f"c.Execute.timeout = {mc.CELL_TIMEOUT}" in config
    compile(config, "nbgrader_config.py", "exec")
    assert "warning" not in capsys.readouterr().out


def test_make_course_keeps_an_edited_source_unless_update(tmp_path, capsys):
    src = _two_notebooks(tmp_path)
    course = tmp_path / "course"
    mc.main([str(course), "--notebooks", str(src), "--course-id", "cg-2027"])
    edited = course / "source" / "07_example" / "07_example.ipynb"
    edited.write_text(edited.read_text().replace("x = 1", "x = 2"))
    (course / "nbgrader_config.py").write_text("c = get_config()\n# mine\n")
    capsys.readouterr()
    mc.main([str(course), "--notebooks", str(src)])
    out = capsys.readouterr().out
    assert "kept yours" in out and "x = 2" in edited.read_text()
    assert "# mine" in (course / "nbgrader_config.py").read_text()
    mc.main([str(course), "--notebooks", str(src), "--update", "07_example"])
    assert "x = 1" in edited.read_text()


def test_make_course_warns_about_a_notebook_without_exercises(tmp_path, capsys):
    src = tmp_path / "nbs"
    src.mkdir()
    nbformat.write(notebook(), src / "09_plain.ipynb")
    mc.main([str(tmp_path / "course"), "--notebooks", str(src)])
    assert "no exercise" in capsys.readouterr().out


def test_make_course_runs_nbgrader_with_its_own_bin_on_path():
    import sys

    first = mc.nbgrader_env()["PATH"].split(":")[0]
    assert Path(first) == Path(sys.executable).parent  # nbgrader starts alembic from PATH
    assert (Path(first) / "alembic").exists(), "alembic (an nbgrader dependency) not installed"


def test_release_drops_solutions_outputs_and_saved_widget_state(tmp_path):
    """The course config's release step: nbgrader's own clearing, plus ClearWidgetState."""
    src = tmp_path / "nbs"
    src.mkdir()
    nb = notebook(answer(src="# Exercise 1\n### BEGIN SOLUTION\nx = 41 + 1\n### END SOLUTION"),
                  grade())
    nb.cells[0].outputs = [nbformat.v4.new_output("stream", name="stdout", text="the answer\n")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {
        "state": {"m1": {"model_name": "OutputModel", "state": {"outputs": ["revealed: 42"]}}},
        "version_major": 2, "version_minor": 0}}
    nbformat.write(nb, src / "07_example.ipynb")
    course = tmp_path / "course"
    assert mc.main([str(course), "--notebooks", str(src), "--release"]) == 0
    text = (course / "release" / "07_example" / "07_example.ipynb").read_text()
    release = nbformat.reads(text, as_version=4)
    assert "widgets" not in release.metadata and "revealed: 42" not in text
    assert "x = 41 + 1" not in text and "raise NotImplementedError()" in text
    assert not any(c.get("outputs") for c in release.cells)
