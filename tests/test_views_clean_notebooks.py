"""tools/clean_notebooks.py, and the rule it enforces on every committed notebook.

A notebook committed with widget-view mime but without a kernel shows
"Error displaying widget: model not found" in JupyterLab (jupyterlab-widgets
prefers the widget mime over the PNG next to it), so committed notebooks carry
no widget mime and no widget state: only the PNG + text the views emit.
"""

from __future__ import annotations

import importlib.util
import pathlib

import pytest

nbformat = pytest.importorskip("nbformat")
from nbformat.v4 import new_code_cell, new_notebook, new_output  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("clean_notebooks", ROOT / "tools" / "clean_notebooks.py")
clean_notebooks = importlib.util.module_from_spec(spec)
spec.loader.exec_module(clean_notebooks)

WIDGET = "application/vnd.jupyter.widget-view+json"


def executed_notebook():
    live = new_output("execute_result", execution_count=1, data={
        WIDGET: {"model_id": "abc", "version_major": 2, "version_minor": 0},
        "image/png": "iVBORw0KGgo=", "text/plain": "[3D view]"})
    widget_only = new_output("display_data", data={WIDGET: {"model_id": "def"}})
    text = new_output("stream", name="stdout", text="1.0\n")
    cell = new_code_cell("views.layout(view)", outputs=[live, widget_only, text], execution_count=1)
    cell.metadata["execution"] = {"iopub.status.busy": "2026-12-13T17:00:00Z"}
    nb = new_notebook(cells=[cell])
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    return nb


def test_clean_strips_widget_state_and_mime_keeps_png_and_text():
    nb = executed_notebook()
    assert clean_notebooks.clean(nb) is True
    assert "widgets" not in nb.metadata
    assert nb.metadata["kernelspec"]["name"] == "python3"
    outs = nb.cells[0].outputs
    assert len(outs) == 2  # the widget-only output is gone
    assert set(outs[0]["data"]) == {"image/png", "text/plain"}
    assert outs[1]["text"] == "1.0\n"
    assert "execution" not in nb.cells[0].metadata
    assert clean_notebooks.clean(nb) is False  # idempotent


def test_check_mode_reports_without_writing(tmp_path, capsys):
    path = tmp_path / "x.ipynb"
    nbformat.write(executed_notebook(), path)
    before = path.read_text()
    assert clean_notebooks.main(["--check", str(path)]) == 1
    assert path.read_text() == before and "would clean" in capsys.readouterr().out
    assert clean_notebooks.main([str(path)]) == 0
    assert clean_notebooks.main(["--check", str(path)]) == 0
    assert WIDGET not in path.read_text()


@pytest.mark.parametrize("path", sorted((ROOT / "notebooks").glob("*.ipynb")), ids=lambda p: p.name)
def test_committed_notebooks_are_clean(path):
    nb = nbformat.read(path, as_version=4)
    assert not clean_notebooks.clean(nb), (
        f"{path.name} has widget state/mime or no python3 kernelspec: "
        f"run `python tools/clean_notebooks.py notebooks/{path.name}`")
    assert path.stat().st_size <= 1.5e6
