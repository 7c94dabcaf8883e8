"""The tutorial notebook (python/examples/tutorial.ipynb) runs from top to
bottom in a fresh kernel (nbclient): on the built-in creature, and on a
shared mesh when the shared data folder is there."""

import os
import pathlib

import pytest

nbformat = pytest.importorskip("nbformat", reason="nbformat is not installed (pip install nbformat)")
nbclient = pytest.importorskip("nbclient", reason="nbclient is not installed (pip install nbclient)")
pytest.importorskip("ipykernel", reason="ipykernel is not installed (pip install ipykernel)")

import pamesh  # noqa: E402

NOTEBOOK = pathlib.Path(__file__).resolve().parents[2] / "python" / "examples" / "tutorial.ipynb"
DATA = pathlib.Path(os.environ.get("PAMESH_DATA", pathlib.Path(__file__).resolve().parents[2].parent / "shared" / "data"))


def run_notebook(tmp_path, monkeypatch, mesh=None):
    # The kernel inherits this environment: pamesh where this process found it.
    package_parent = str(pathlib.Path(pamesh.__file__).resolve().parents[1])
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [package_parent, os.environ.get("PYTHONPATH")])))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    if mesh is None:
        monkeypatch.delenv("PAMESH_TUTORIAL_MESH", raising=False)
    else:
        monkeypatch.setenv("PAMESH_TUTORIAL_MESH", str(mesh))
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    return notebook


def outputs(notebook, kind):
    return [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.get("outputs", [])
            if o.get("output_type") in kind]


def test_tutorial_runs_on_the_built_in_creature(tmp_path, monkeypatch):
    notebook = run_notebook(tmp_path, monkeypatch)
    assert not outputs(notebook, ("error",))
    pictures = [o for o in outputs(notebook, ("display_data", "execute_result")) if "image/png" in o.get("data", {})]
    assert len(pictures) >= 2, "the skeleton picture and the posed picture"
    text = "".join(o.get("text", "") for o in outputs(notebook, ("stream",)))
    assert "weights sum to 1: True" in text and "watertight: True" in text


def test_tutorial_runs_on_a_shared_mesh(tmp_path, monkeypatch):
    mesh = DATA / "spot_triangulated.obj"
    if not mesh.is_file():
        pytest.skip(f"{mesh} is not there: the shared test data folder is absent")
    notebook = run_notebook(tmp_path, monkeypatch, mesh)
    assert not outputs(notebook, ("error",))
    text = "".join(o.get("text", "") for o in outputs(notebook, ("stream",)))
    assert "5856 triangles" in text
