"""The example notebook (python/examples/lecture.ipynb) runs from top to bottom without an
error, and draws its two pictures."""

import pathlib

import nbformat
from nbclient import NotebookClient

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "examples" / "lecture.ipynb"


def test_the_lecture_notebook_runs(tmp_path, monkeypatch):
    monkeypatch.setenv("FRAMES3D_FIGURES", str(tmp_path))
    nb = nbformat.read(NOTEBOOK, as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors
    for picture in ("python-frames.png", "python-cube.png"):
        assert (tmp_path / picture).stat().st_size > 10_000
