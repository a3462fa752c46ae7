"""The examples run as they are: the notebook, cell by cell, with its own assertions on
the numbers it shows (jupyter nbconvert, Debian's jupyter-nbconvert and python3-ipykernel),
and the script that makes the README's figure."""

import json
import os
import subprocess
import sys

import pytest

from conftest import REPO

EXAMPLES = REPO / "examples"


def test_the_rope_bridge_notebook_runs_and_shows_its_plots(tmp_path):
    pytest.importorskip("nbconvert")
    notebook = EXAMPLES / "rope_bridge_step1.ipynb"
    result = subprocess.run(
        [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
         "--ExecutePreprocessor.timeout=120", "--output-dir", str(tmp_path), str(notebook)],
        capture_output=True, text=True, env={**os.environ, "PYDEVD_DISABLE_FILE_VALIDATION": "1"})
    assert result.returncode == 0, result.stderr[-3000:]
    executed = json.loads((tmp_path / notebook.name).read_text())
    outputs = [output for cell in executed["cells"] if cell["cell_type"] == "code" for output in cell["outputs"]]
    assert not [output for output in outputs if output["output_type"] == "error"]
    images = [output for output in outputs if "image/png" in output.get("data", {})]
    assert len(images) == 2


def test_the_notebook_is_kept_without_outputs():
    # What a student opens shows what their own run prints, never a stale copy.
    notebook = json.loads((EXAMPLES / "rope_bridge_step1.ipynb").read_text())
    for cell in notebook["cells"]:
        if cell["cell_type"] == "code":
            assert cell["outputs"] == [] and cell["execution_count"] is None


def test_the_readme_figure_script_makes_a_png(tmp_path):
    out = tmp_path / "figure.png"
    subprocess.run([sys.executable, str(EXAMPLES / "bridge_lambda_plot.py"), str(out)], check=True)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
