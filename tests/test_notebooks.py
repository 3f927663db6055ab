"""Execute the notebooks top to bottom (nbclient); any failing cell fails the test."""

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs(path):
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors


def test_notebooks_are_built_from_their_sources():
    import subprocess
    import sys

    assert len(NOTEBOOKS) == 3
    before = {p: nbformat.read(p, as_version=4).cells for p in NOTEBOOKS}
    subprocess.run([sys.executable, str(NOTEBOOKS[0].parent / "build_notebooks.py")], check=True, capture_output=True)
    after = {p: nbformat.read(p, as_version=4).cells for p in NOTEBOOKS}
    assert [[c.source for c in before[p]] for p in NOTEBOOKS] == [[c.source for c in after[p]] for p in NOTEBOOKS]
