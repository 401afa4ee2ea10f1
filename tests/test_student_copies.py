"""Tests for tools/make_student_copies.py (solutions out, stubs in, outputs cleared)."""

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TOOL = ROOT / "tools" / "make_student_copies.py"

spec = importlib.util.spec_from_file_location("make_student_copies", TOOL)
msc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(msc)

SOLUTION_CELL = [
    "# Build R = Rz(30 deg)\n",
    "def answer():\n",
    "    ### BEGIN SOLUTION\n",
    "    R = rotate_z(np.radians(30))\n",
    "    return R\n",
    "    ### END SOLUTION\n",
    "\n",
    "check(answer())",
]


def notebook(*cells):
    return {"cells": list(cells), "metadata": {"kernelspec": {"name": "python3"}},
            "nbformat": 4, "nbformat_minor": 5}


def code(source, outputs=None):
    return {"cell_type": "code", "execution_count": 3, "id": "c1", "metadata": {},
            "outputs": outputs or [{"output_type": "stream", "name": "stdout", "text": ["hi\n"]}],
            "source": source}


def test_strip_keeps_indentation_and_surrounding_code():
    text, changed = msc.strip_solutions(SOLUTION_CELL)
    assert changed
    assert text == (
        "# Build R = Rz(30 deg)\n"
        "def answer():\n"
        "    # YOUR CODE HERE\n"
        "    raise NotImplementedError()\n"
        "\n"
        "check(answer())"
    )


def test_strip_several_blocks_in_string_source():
    src = "### BEGIN SOLUTION\na = 1\n### END SOLUTION\nx = 2\n### BEGIN SOLUTION\nb = 3\n### END SOLUTION"
    text, changed = msc.strip_solutions(src)
    assert changed
    assert text.count("raise NotImplementedError()") == 2
    assert "a = 1" not in text and "b = 3" not in text and "x = 2" in text
    assert not text.endswith("\n")


def test_cells_without_markers_are_untouched():
    text, changed = msc.strip_solutions(["x = 1\n", "print(x)"])
    assert not changed and text == "x = 1\nprint(x)"


@pytest.mark.parametrize(
    "src, match",
    [
        ("### BEGIN SOLUTION\nx = 1\n", "has no"),
        ("x = 1\n### END SOLUTION\n", "without a"),
        ("### BEGIN SOLUTION\n### BEGIN SOLUTION\n### END SOLUTION\n", "nested"),
    ],
)
def test_unbalanced_markers_are_errors(src, match):
    with pytest.raises(msc.MarkerError, match=match):
        msc.strip_solutions(src, where="nb cell 0")


def test_make_student_copy_clears_outputs_of_changed_cells_only():
    md = {"cell_type": "markdown", "metadata": {},
          "source": ["Why?\n", "### BEGIN SOLUTION\n", "Because EQ 6.\n", "### END SOLUTION"]}
    nb = notebook(code(["print('hi')"]), code(SOLUTION_CELL), md)
    student, n = msc.make_student_copy(nb, "x.ipynb")
    assert n == 2
    kept, stubbed, answer = student["cells"]
    assert kept["outputs"] and kept["execution_count"] == 3
    assert stubbed["outputs"] == [] and stubbed["execution_count"] is None
    assert "".join(stubbed["source"]).count("NotImplementedError") == 1
    assert "".join(answer["source"]) == "Why?\nYOUR ANSWER HERE"
    assert nb["cells"][1]["source"] == SOLUTION_CELL  # input notebook not modified


def test_command_line_writes_student_folder(tmp_path):
    src, out = tmp_path / "notebooks", tmp_path / "student"
    src.mkdir()
    (src / "01_demo.ipynb").write_text(json.dumps(notebook(code(SOLUTION_CELL))))
    result = subprocess.run(
        [sys.executable, str(TOOL), "--src", str(src), "--out", str(out)],
        capture_output=True, text=True, check=True,
    )
    assert "1 solution cell(s)" in result.stdout
    student = json.loads((out / "01_demo.ipynb").read_text())
    source = "".join(student["cells"][0]["source"])
    assert "rotate_z" not in source and "# YOUR CODE HERE" in source
    assert student["metadata"]["kernelspec"]["name"] == "python3"


def test_command_line_reports_bad_markers(tmp_path):
    src = tmp_path / "notebooks"
    src.mkdir()
    (src / "bad.ipynb").write_text(json.dumps(notebook(code(["### BEGIN SOLUTION\n", "x = 1"]))))
    result = subprocess.run(
        [sys.executable, str(TOOL), "--src", str(src), "--out", str(tmp_path / "s")],
        capture_output=True, text=True,
    )
    assert result.returncode == 2 and "bad.ipynb cell 0" in result.stderr


def test_student_folder_is_ignored_by_git():
    assert "student/" in (ROOT / ".gitignore").read_text().split()
