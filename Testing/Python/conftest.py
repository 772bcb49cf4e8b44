"""Shared helpers for the PointDetail Python tests: synthetic patches as VTK data."""

import os

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def make_polydata(points, normals=None):
    """Polydata of the given (n, 3) points, one vertex cell each, with optional normals."""
    data = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    data.SetPoints(vtk_points)
    cells = vtkCellArray()
    for i in range(len(points)):
        cells.InsertNextCell(1)
        cells.InsertCellPoint(i)
    data.SetVerts(cells)
    if normals is not None:
        array = numpy_to_vtk(np.ascontiguousarray(normals, dtype=np.float64), deep=True)
        array.SetName("Normals")
        data.GetPointData().SetNormals(array)
    return data


def points_of(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)


def array_of(data, name):
    array = data.GetPointData().GetArray(name)
    assert array is not None, f"missing point array {name}"
    return vtk_to_numpy(array).astype(np.float64)


def bumps(x, y, centers, radius, height):
    z = np.zeros_like(x)
    for cx, cy in centers:
        r2 = ((x - cx) ** 2 + (y - cy) ** 2) / radius**2
        z += np.where(r2 < 1.0, height * (1.0 - r2) ** 3, 0.0)
    return z


def bumpy_grid(n, seed, centers, radius, height):
    """A jittered n x n grid on [0,1]^2 with bumps, as (n*n, 3) points and their unit normals."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    x = x.ravel() + rng.uniform(-0.3, 0.3, n * n) / n
    y = y.ravel() + rng.uniform(-0.3, 0.3, n * n) / n
    e = 1e-6
    gx = (bumps(x + e, y, centers, radius, height) - bumps(x - e, y, centers, radius, height)) / (2 * e)
    gy = (bumps(x, y + e, centers, radius, height) - bumps(x, y - e, centers, radius, height)) / (2 * e)
    normals = np.stack([-gx, -gy, np.ones_like(x)], axis=1)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    return np.stack([x, y, bumps(x, y, centers, radius, height)], axis=1), normals


@pytest.fixture
def bumpy_plane():
    """A jittered 90 x 90 grid on [0,1]^2 with four bumps of height 0.02, and its normals."""
    centers = [(0.35, 0.35), (0.65, 0.35), (0.5, 0.65), (0.5, 0.5)]
    points, normals = bumpy_grid(90, 4, centers, 0.08, 0.02)
    return make_polydata(points, normals), centers


def shared_data(name):
    directory = os.environ.get("POINTDETAIL_SHARED_DATA_DIR", "")
    path = os.path.join(directory, name)
    if not os.path.exists(path):
        pytest.fail(f"missing test model {path}: ../shared/data must be beside the checkout")
    return path


# the data modes of VTK's XML writers, by name
XML_MODES = {
    "ascii": lambda w: w.SetDataModeToAscii(),
    "inline binary": lambda w: w.SetDataModeToBinary(),
    "inline binary, uncompressed": lambda w: (w.SetDataModeToBinary(), w.SetCompressorTypeToNone()),
    "appended raw": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff()),
    "appended raw, uncompressed": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff(),
                                             w.SetCompressorTypeToNone()),
    "appended base64": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOn()),
    "appended base64, uncompressed": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOn(),
                                                w.SetCompressorTypeToNone()),
    # the compressors, header words and byte orders the readers' checks must read alike
    "inline binary, LZ4": lambda w: (w.SetDataModeToBinary(), w.SetCompressorTypeToLZ4()),
    "appended raw, LZMA, large blocks": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff(),
                                                   w.SetCompressorTypeToLZMA(), w.SetBlockSize(1 << 20)),
    "inline binary, 64-bit headers, big endian": lambda w: (w.SetDataModeToBinary(), w.SetHeaderTypeToUInt64(),
                                                            w.SetByteOrderToBigEndian()),
    "appended raw, 64-bit headers, big endian": lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff(),
                                                           w.SetHeaderTypeToUInt64(), w.SetByteOrderToBigEndian()),
}


def values(array):
    if isinstance(array, vtkStringArray):
        return np.array([array.GetValue(i) for i in range(array.GetNumberOfValues())], dtype=object)
    return vtk_to_numpy(array)


def assert_same_arrays(kept, original, what):
    """Every array of `original` is in `kept` with the same name, type, components and values."""
    for k in range(original.GetNumberOfArrays()):
        expected = original.GetAbstractArray(k)
        name = expected.GetName()
        array = kept.GetAbstractArray(name)
        assert array is not None, f"{what} array {name} lost"
        written, read = expected.GetDataTypeAsString(), array.GetDataTypeAsString()
        assert read == written, f"{what} array {name}: {written} written, {read} read"
        assert array.GetNumberOfComponents() == expected.GetNumberOfComponents(), f"{what} array {name}"
        assert array.GetNumberOfTuples() == expected.GetNumberOfTuples(), f"{what} array {name}"
        np.testing.assert_array_equal(values(array), values(expected), err_msg=f"{what} array {name}")
