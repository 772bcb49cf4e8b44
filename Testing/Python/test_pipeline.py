"""The detail pipeline from Python: every stage filter, a lattice edited with numpy, bad input."""

import numpy as np
import pointdetail
from conftest import array_of, make_polydata, points_of, shared_data
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOGeometry import vtkOBJReader


def select_patch(data, seed, radius):
    selection = pointdetail.vtkPointPatchSelection()
    selection.SetInputData(data)
    selection.SetSeedPoint(*seed)
    selection.SetRadius(radius)
    return selection


def test_every_stage_is_wrapped():
    for name in [
        "vtkPointPatchSelection",
        "vtkMeshlessParameterization",
        "vtkMultilevelBSplineSurface",
        "vtkGeometricDetailExtraction",
        "vtkGeometricDetailMapping",
        "vtkGeometricDetailBlend",
    ]:
        algorithm = getattr(pointdetail, name)()
        assert algorithm.IsA("vtkPolyDataAlgorithm"), name


def test_plugin_path_names_the_plugin():
    path = pointdetail.paraview_plugin_path()
    assert path.endswith("PointDetail.so")


def test_round_trip_and_bending(bumpy_plane):
    data, centers = bumpy_plane
    selection = select_patch(data, (0.5, 0.5, 0.0), 0.45)
    parameterization = pointdetail.vtkMeshlessParameterization()
    parameterization.SetInputConnection(selection.GetOutputPort())
    parameterization.SetSimplifiedPointCount(1500)
    fit = pointdetail.vtkMultilevelBSplineSurface()
    fit.SetInputConnection(parameterization.GetOutputPort())
    fit.SetNumberOfLevels(2)
    extraction = pointdetail.vtkGeometricDetailExtraction()
    extraction.SetInputConnection(parameterization.GetOutputPort())
    extraction.SetLatticeConnection(fit.GetOutputPort(0))
    mapping = pointdetail.vtkGeometricDetailMapping()
    mapping.SetInputConnection(extraction.GetOutputPort())
    mapping.SetLatticeConnection(fit.GetOutputPort(0))
    mapping.Update()

    patch = points_of(selection.GetOutput())
    diagonal = np.linalg.norm(patch.max(axis=0) - patch.min(axis=0))
    assert np.abs(points_of(mapping.GetOutput()) - patch).max() < 1e-9 * diagonal
    uv = array_of(parameterization.GetOutput(), "UV")
    assert uv.min() >= 0.0 and uv.max() <= 1.0

    # bend the lattice around a cylinder with numpy: the bumps keep their height
    bent = vtkPolyData()
    bent.DeepCopy(fit.GetOutput(0))
    control = vtk_to_numpy(bent.GetPoints().GetData())
    radius = 0.6
    angle = (control[:, 0] - 0.5) / radius
    r = radius + control[:, 2]
    control[:, 0] = 0.5 + r * np.sin(angle)
    control[:, 2] = r * np.cos(angle) - radius
    bent.GetPoints().Modified()
    mapping.SetLatticeData(bent)
    mapping.Update()
    result = points_of(mapping.GetOutput())
    # the bent base surface under every point: the same mapping with the detail scaled to 0
    base_mapping = pointdetail.vtkGeometricDetailMapping()
    base_mapping.SetInputConnection(extraction.GetOutputPort())
    base_mapping.SetLatticeData(bent)
    base_mapping.SetDetailScale(0.0)
    base_mapping.Update()
    base = points_of(base_mapping.GetOutput())

    def radial(q):
        return np.hypot(q[:, 0] - 0.5, q[:, 2] + radius) - radius

    before = array_of(extraction.GetOutput(), "Detail")[:, 2]  # heights over the flat base
    after = radial(result) - radial(base)
    for cx, cy in centers:
        near = np.hypot(patch[:, 0] - cx, patch[:, 1] - cy) < 0.08
        assert abs(after[near].max() - before[near].max()) < 0.02 * before[near].max()


def test_bad_input_fails_cleanly():
    errors = []

    def on_error(caller, event):
        errors.append(event)

    selection = pointdetail.vtkPointPatchSelection()
    selection.SetInputData(make_polydata(np.zeros((0, 3))))
    selection.SetRadius(1.0)
    selection.AddObserver(vtkCommand.ErrorEvent, on_error)
    selection.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_error)
    selection.Update()
    assert errors
    assert selection.GetOutput().GetNumberOfPoints() == 0


def test_real_scan_round_trip():
    reader = vtkOBJReader()
    reader.SetFileName(shared_data("spot.obj"))
    reader.Update()
    model = reader.GetOutput()
    seed = model.GetPoint(0)
    bounds = np.array(model.GetBounds())
    radius = 0.25 * np.linalg.norm(bounds[1::2] - bounds[::2])
    selection = select_patch(model, seed, radius)
    parameterization = pointdetail.vtkMeshlessParameterization()
    parameterization.SetInputConnection(selection.GetOutputPort())
    fit = pointdetail.vtkMultilevelBSplineSurface()
    fit.SetInputConnection(parameterization.GetOutputPort())
    extraction = pointdetail.vtkGeometricDetailExtraction()
    extraction.SetInputConnection(parameterization.GetOutputPort())
    extraction.SetLatticeConnection(fit.GetOutputPort(0))
    mapping = pointdetail.vtkGeometricDetailMapping()
    mapping.SetInputConnection(extraction.GetOutputPort())
    mapping.SetLatticeConnection(fit.GetOutputPort(0))
    mapping.Update()
    patch = points_of(selection.GetOutput())
    assert len(patch) > 100
    diagonal = np.linalg.norm(patch.max(axis=0) - patch.min(axis=0))
    assert np.abs(points_of(mapping.GetOutput()) - patch).max() < 1e-9 * diagonal
