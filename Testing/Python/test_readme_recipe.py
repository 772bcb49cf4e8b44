"""The README's Python recipe, as printed, from a checkout-like folder: it runs, and what it
writes with VTK's own writers reads back: the haunch patch, lifted in the middle only."""

import os
import subprocess
import sys

import numpy as np
import pointdetail
from conftest import shared_data
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkIOPLY import vtkPLYReader

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "Common"))
from readme_blocks import block  # noqa: E402


def test_the_python_recipe_runs_as_printed(tmp_path):
    script = block("From Python", "python", "import pointdetail")
    checkout = tmp_path / "main"
    checkout.mkdir()
    (tmp_path / "shared").symlink_to(os.path.dirname(os.path.dirname(shared_data("stanford-bunny.obj"))))
    (checkout / "recipe.py").write_text(script)
    result = subprocess.run(["/usr/bin/python3", "recipe.py"], cwd=checkout, capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    assert "ERR" not in result.stderr, result.stderr

    ply = vtkPLYReader()
    ply.SetFileName(str(checkout / "edited-haunch.ply"))
    ply.Update()
    vtp = pointdetail.vtkPointDetailXMLPolyDataReader()
    vtp.SetFileName(str(checkout / "edited-haunch.vtp"))
    vtp.Update()
    edited = vtk_to_numpy(vtp.GetOutput().GetPoints().GetData()).astype(np.float64)
    assert len(edited) > 1000
    assert np.abs(vtk_to_numpy(ply.GetOutput().GetPoints().GetData()) - edited).max() < 1e-6
    # the points moved by the lifted middle of the base surface: up to about 5 mm along z, the rim not
    model = vtkOBJReader()
    model.SetFileName(shared_data("stanford-bunny.obj"))
    model.Update()
    original = vtk_to_numpy(model.GetOutput().GetPoints().GetData()).astype(np.float64)
    ids = vtk_to_numpy(vtp.GetOutput().GetPointData().GetArray("OriginalIds"))
    moved = edited - original[ids]
    assert 0.003 < moved[:, 2].max() < 0.007
    boundary = vtk_to_numpy(vtp.GetOutput().GetPointData().GetArray("BoundaryIndex")) >= 0
    assert np.abs(moved[boundary]).max() < 0.2 * moved[:, 2].max()
