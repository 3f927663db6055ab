"""The notebooks (jupytext percent-format sources in notebooks/) run top to bottom.

Each source is converted with jupytext into a temporary folder and executed there with nbclient; any
failing cell fails the test. Tracked files are never written.
"""

from pathlib import Path

import jupytext
import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.py"))


def test_the_three_notebooks_are_percent_sources():
    assert [p.stem for p in NOTEBOOKS] == ["01_quickstart", "02_uncertainty_gating", "03_kidnapping_recovery"]
    for p in NOTEBOOKS:
        nb = jupytext.read(p)
        kinds = [c.cell_type for c in nb.cells]
        assert kinds[0] == "markdown" and kinds.count("code") >= 3, (p.name, kinds)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs(path, tmp_path):
    nb = jupytext.read(path)
    nbformat.write(nb, tmp_path / f"{path.stem}.ipynb")
    client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors
    assert any(o.output_type in ("stream", "execute_result", "display_data")
               for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])), "no cell printed anything"
