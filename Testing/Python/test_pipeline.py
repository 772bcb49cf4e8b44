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


class Pipeline:
    """select -> parameterize -> fit -> extract -> map, every filter kept alive."""

    def __init__(self, data, seed, radius, simplified=0, levels=5):
        self.selection = select_patch(data, seed, radius)
        self.parameterization = pointdetail.vtkMeshlessParameterization()
        self.parameterization.SetInputConnection(self.selection.GetOutputPort())
        self.parameterization.SetSimplifiedPointCount(simplified)
        self.fit = pointdetail.vtkMultilevelBSplineSurface()
        self.fit.SetInputConnection(self.parameterization.GetOutputPort())
        self.fit.SetNumberOfLevels(levels)
        self.extraction = pointdetail.vtkGeometricDetailExtraction()
        self.extraction.SetInputConnection(self.parameterization.GetOutputPort())
        self.extraction.SetLatticeConnection(self.fit.GetOutputPort(0))
        self.mapping = pointdetail.vtkGeometricDetailMapping()
        self.mapping.SetInputConnection(self.extraction.GetOutputPort())
        self.mapping.SetLatticeConnection(self.fit.GetOutputPort(0))
        self.mapping.Update()

    def round_trip_error(self):
        """Largest distance between a patch point and its mapped copy, over the diagonal."""
        patch = points_of(self.selection.GetOutput())
        diagonal = np.linalg.norm(patch.max(axis=0) - patch.min(axis=0))
        return np.abs(points_of(self.mapping.GetOutput()) - patch).max() / diagonal


def test_every_stage_is_wrapped():
    for name in [
        "vtkPointPatchSelection",
        "vtkMeshlessParameterization",
        "vtkMultilevelBSplineSurface",
        "vtkGeometricDetailExtraction",
        "vtkGeometricDetailMapping",
        "vtkGeometricDetailBlend",
        "vtkBaseSurfaceDirectFFD",
        "vtkBaseSurfaceSculpt",
        "vtkBaseSurfaceTwist",
        "vtkBaseSurfaceStretch",
        "vtkPatchPaste",
        "vtkDetailResample",
        "vtkGeometricDetailTransfer",
        "vtkGeometricDetailMix",
    ]:
        algorithm = getattr(pointdetail, name)()
        assert algorithm.IsA("vtkPolyDataAlgorithm"), name


def test_plugin_path_names_the_plugin():
    path = pointdetail.paraview_plugin_path()
    assert path.endswith("PointDetail.so")


def test_round_trip_and_bending(bumpy_plane):
    data, centers = bumpy_plane
    pipeline = Pipeline(data, (0.5, 0.5, 0.0), 0.45, simplified=1500, levels=2)
    selection, parameterization, fit = pipeline.selection, pipeline.parameterization, pipeline.fit
    extraction, mapping = pipeline.extraction, pipeline.mapping
    assert pipeline.round_trip_error() < 1e-9
    patch = points_of(selection.GetOutput())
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


def test_the_array_names_are_the_data_contracts(bumpy_plane):
    """The names Python reads (pointdetail.vtkPointDetailArrays) are those the stages write."""
    data, _ = bumpy_plane
    pipeline = Pipeline(data, (0.5, 0.5, 0.0), 0.45, simplified=1500, levels=2)
    pipeline.mapping.Update()
    names = pointdetail.vtkPointDetailArrays
    patch = pipeline.selection.GetOutput().GetPointData()
    for name in (names.BoundaryIndexName(), names.OriginalIdsName(), names.NormalsName()):
        assert patch.GetArray(name) is not None, name
    parameterized = pipeline.parameterization.GetOutput().GetPointData()
    assert parameterized.GetArray(names.UVName()) is not None
    assert parameterized.GetArray(names.SimplifiedName()) is not None
    lattice = pipeline.fit.GetOutput(0).GetFieldData()
    assert lattice.GetArray(names.LatticeDimensionsName()) is not None
    assert lattice.GetArray(names.ParameterBoundsName()) is not None
    detail = pipeline.extraction.GetOutput().GetPointData()
    for name in (names.DetailName(), names.ParameterUVName(), names.DetailNormalName()):
        assert detail.GetArray(name) is not None, name
    # the single stages' own
    assert patch.GetArray(names.GeodesicDistanceName()) is not None
    selected = pipeline.selection.GetOutput().GetFieldData()
    for name in (names.SeedIdName(), names.NumberOfNeighborsUsedName()):
        assert selected.GetArray(name) is not None, name
    solved = pipeline.parameterization.GetOutput().GetFieldData()
    assert solved.GetArray(names.SolvedPointCountName()) is not None
    assert lattice.GetArray(names.LevelResidualsName()) is not None
    assert names.UVName() == "UV" and names.DetailName() == "Detail"  # (scripts spell them so)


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
    pipeline = Pipeline(model, seed, radius)
    assert pipeline.selection.GetOutput().GetNumberOfPoints() > 100
    assert pipeline.round_trip_error() < 1e-9


def test_point_cloud_loop_from_the_reconstructed_rim():
    # the bunny's vertices without faces, a patch over the base of its ears: the loop of the
    # reconstructed rim lays it flat where the polar order of the rim folds hundreds of the
    # scan's own faces (counted with the faces the pipeline never sees)
    reader = vtkOBJReader()
    reader.SetFileName(shared_data("stanford-bunny.obj"))
    reader.Update()
    mesh = reader.GetOutput()
    cloud = vtkPolyData()
    cloud.SetPoints(mesh.GetPoints())
    faces = vtk_to_numpy(mesh.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    folded = {}
    for reconstruct in (True, False):
        pipeline = Pipeline(cloud, mesh.GetPoint(15772), 0.12 * mesh.GetLength(), simplified=2000, levels=4)
        pipeline.selection.SetReconstructBoundary(reconstruct)
        pipeline.mapping.Update()
        patch = pipeline.parameterization.GetOutput()
        used = pipeline.selection.GetOutput().GetFieldData().GetArray("BoundaryReconstructed").GetValue(0)
        assert used == (1 if reconstruct else 0)
        assert pipeline.round_trip_error() < 1e-9
        position = np.full(mesh.GetNumberOfPoints(), -1)
        position[array_of(patch, "OriginalIds").astype(int)] = np.arange(patch.GetNumberOfPoints())
        inside = position[faces]
        inside = inside[(inside >= 0).all(axis=1)]
        uv = array_of(patch, "UV")
        turn = np.cross(uv[inside[:, 1]] - uv[inside[:, 0]], uv[inside[:, 2]] - uv[inside[:, 0]])
        folded[reconstruct] = int(min((turn > 0).sum(), (turn < 0).sum()))
    assert folded[True] <= 5, folded
    assert folded[False] > 100, folded
