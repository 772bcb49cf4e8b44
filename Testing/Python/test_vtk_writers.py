"""Every filter's output written with VTK's own writers and read back whole.

The pipeline runs on a synthetic point cloud and on a mesh (spot) through every filter and reader
of the module; each output is then written with vtkPLYWriter (binary and ascii, read back with
vtkPLYReader) and with vtkXMLPolyDataWriter in every data mode (read back with
vtkPointDetailXMLPolyDataReader, which reads appended files on any expat). The writes run in this
process: a crash fails the run. (The filters once marked their double `UV` array as the texture
coordinates, and vtkPLYWriter then said "PLY writer only supports float texture coordinates" and
crashed; an attribute of a type it refuses now fails the test of that output before the write.)"""

import numpy as np
import pointdetail
import pytest
from conftest import XML_MODES, assert_same_arrays, bumpy_grid, make_polydata, points_of, shared_data
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData
from vtkmodules.vtkFiltersParallel import vtkExtractPolyDataPiece
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkIOParallelXML import vtkXMLPPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

INPUTS = ["cloud", "mesh"]
# every output of every filter and reader of the module ("name:port" for a second port)
FILTER_OUTPUTS = [
    "vtkPointSetRedistribution",
    "vtkPointPatchSelection",
    "vtkMeshlessParameterization",
    "vtkMultilevelBSplineSurface:0",
    "vtkMultilevelBSplineSurface:1",
    "vtkGeometricDetailExtraction",
    "vtkBaseSurfaceDirectFFD",
    "vtkBaseSurfaceSculpt",
    "vtkBaseSurfaceTwist",
    "vtkBaseSurfaceStretch",
    "vtkGeometricDetailMapping",
    "vtkDetailResample",
    "vtkPatchPaste:0",
    "vtkPatchPaste:1",
    "vtkGeometricDetailBlend",
    "vtkGeometricDetailTransfer:0",
    "vtkGeometricDetailTransfer:1",
    "vtkGeometricDetailMix:0",
    "vtkGeometricDetailMix:1",
    "vtkPointDetailXMLPolyDataReader",
    "vtkPointDetailXMLPPolyDataReader",
]
OUTPUTS = [f"{kind}/{name}" for kind in INPUTS for name in FILTER_OUTPUTS]


# ---------------------------------------------------------------------------------------------
# the pipelines


class Events:
    """The error and warning messages of the algorithms it watches (and of their executives), as
    (class name, message)."""

    def __init__(self):
        self.errors, self.warnings = [], []

    def watch(self, algorithm):
        for target in (algorithm, algorithm.GetExecutive()):
            target.AddObserver(vtkCommand.ErrorEvent, recorder(self.errors))
            target.AddObserver(vtkCommand.WarningEvent, recorder(self.warnings))
        return algorithm


def recorder(messages):
    @calldata_type(VTK_STRING)
    def record(caller, event, message):
        messages.append((caller.GetClassName(), message.strip()))

    return record


def detached(data):
    copy = vtkPolyData()
    copy.DeepCopy(data)
    return copy


def float_normals(data, normals):
    """Sets (n, 3) normals as the float array `Normals`, as readers and the filters make them."""
    array = numpy_to_vtk(np.ascontiguousarray(normals, dtype=np.float32), deep=True)
    array.SetName("Normals")
    data.GetPointData().SetNormals(array)
    return data


def nearest(data, uv_targets):
    """Ids of the points of `data` whose `UV` is nearest to each of the given parameters."""
    uv = vtk_to_numpy(data.GetPointData().GetArray("UV"))
    return [int(np.argmin(np.linalg.norm(uv - target, axis=1))) for target in uv_targets]


def subset(data, ids, normal_shift=0.0):
    """Points of `data` (moved along their normals by normal_shift), with their normals and `UV`."""
    normals = vtk_to_numpy(data.GetPointData().GetNormals()).astype(np.float64)[ids]
    result = float_normals(make_polydata(points_of(data)[ids] + normal_shift * normals), normals)
    uv = numpy_to_vtk(vtk_to_numpy(data.GetPointData().GetArray("UV"))[ids], deep=True)
    uv.SetName("UV")
    result.GetPointData().AddArray(uv)
    return result


def cloud_input():
    """A jittered 45 x 45 grid on [0,1]^2 with two bumps, its normals, and a patch's seed and radius."""
    points, normals = bumpy_grid(45, 12, [(0.4, 0.45), (0.6, 0.55)], 0.12, 0.03)
    return float_normals(make_polydata(points), normals), (0.5, 0.5, 0.0), 0.4


def mesh_input():
    """Spot's triangles with the OBJ's (float) texture coordinates, its corners merged (the OBJ
    reader gives every corner its own point), and a patch's seed and radius."""
    reader = vtkOBJReader()
    reader.SetFileName(shared_data("spot.obj"))
    clean = vtkCleanPolyData()
    clean.SetInputConnection(reader.GetOutputPort())
    clean.Update()
    mesh = detached(clean.GetOutput())
    return mesh, mesh.GetPoint(0), 0.2 * mesh.GetLength()


class Stages:
    """Every filter on one input: select, parameterize, fit, extract, edit, map, resample, paste."""

    def __init__(self, data, seed, radius, events):
        w = events.watch
        self.redistribution = w(pointdetail.vtkPointSetRedistribution())  # (one process: the input)
        self.redistribution.SetInputData(data)
        self.selection = w(pointdetail.vtkPointPatchSelection())
        self.selection.SetInputConnection(self.redistribution.GetOutputPort())
        self.selection.SetSeedPoint(*seed)
        self.selection.SetRadius(radius)
        self.parameterization = w(pointdetail.vtkMeshlessParameterization())
        self.parameterization.SetInputConnection(self.selection.GetOutputPort())
        self.parameterization.SetSimplifiedPointCount(600)
        self.fit = w(pointdetail.vtkMultilevelBSplineSurface())
        self.fit.SetInputConnection(self.parameterization.GetOutputPort())
        self.fit.SetNumberOfLevels(3)
        self.extraction = w(pointdetail.vtkGeometricDetailExtraction())
        self.extraction.SetInputConnection(self.parameterization.GetOutputPort())
        self.extraction.SetLatticeConnection(self.fit.GetOutputPort(0))
        self.extraction.Update()
        patch, base = self.extraction.GetOutput(), self.fit.GetOutput(1)
        size = patch.GetLength()
        center = nearest(patch, [(0.5, 0.5)])[0]
        handle = patch.GetPoint(center)
        normal = np.array(patch.GetPointData().GetNormals().GetTuple3(center))

        # the edits of the base surface
        self.ffd = w(pointdetail.vtkBaseSurfaceDirectFFD())
        self.ffd.SetInputConnection(self.fit.GetOutputPort(0))
        self.ffd.SetConstraintsData(subset(base, [center], 0.05 * size))
        self.sculpt = w(pointdetail.vtkBaseSurfaceSculpt())
        self.sculpt.SetInputConnection(self.fit.GetOutputPort(0))
        self.sculpt.SetStrokeData(subset(base, nearest(base, [(0.3, 0.5), (0.5, 0.5), (0.7, 0.5)])))
        self.sculpt.SetStrength(0.03 * size)
        self.sculpt.SetWidth(0.2 * size)
        self.twist = w(pointdetail.vtkBaseSurfaceTwist())
        self.twist.SetInputConnection(self.fit.GetOutputPort(0))
        self.twist.SetHandlePoint(*handle)
        self.twist.SetAngle(30.0)
        self.twist.SetRadius(0.3 * size)
        self.stretch = w(pointdetail.vtkBaseSurfaceStretch())
        self.stretch.SetInputConnection(self.fit.GetOutputPort(0))
        self.stretch.SetHandlePoint(*handle)
        self.stretch.SetMove(*(0.2 * size * normal))
        self.stretch.SetRadius(0.3 * size)

        # the detail on the stretched surface, and resampled where the stretch opened holes
        self.mapping = w(pointdetail.vtkGeometricDetailMapping())
        self.mapping.SetInputConnection(self.extraction.GetOutputPort())
        self.mapping.SetLatticeConnection(self.stretch.GetOutputPort())
        self.resample = w(pointdetail.vtkDetailResample())
        self.resample.SetInputConnection(self.extraction.GetOutputPort())
        self.resample.SetOriginalLatticeConnection(self.fit.GetOutputPort(0))
        self.resample.SetDeformedLatticeConnection(self.stretch.GetOutputPort())

        # a copy of the middle of the patch, lifted off it, pasted back on
        uv = vtk_to_numpy(patch.GetPointData().GetArray("UV"))
        middle = np.flatnonzero(np.linalg.norm(uv - 0.5, axis=1) < 0.25)
        self.paste = w(pointdetail.vtkPatchPaste())
        self.paste.SetInputData(subset(patch, middle, 0.01 * size))
        self.paste.SetHostConnection(self.extraction.GetOutputPort())
        self.paste.SetLatticeConnection(self.fit.GetOutputPort(0))

    def combine(self, other, events):
        """The filters that combine two patches: this one the target, `other`'s the source."""
        w = events.watch
        self.blend = w(pointdetail.vtkGeometricDetailBlend())
        self.blend.SetInputConnection(self.extraction.GetOutputPort())
        self.blend.SetSourceDetailConnection(other.extraction.GetOutputPort())
        self.blend.SetLatticeConnection(self.fit.GetOutputPort(0))
        self.transfer = w(pointdetail.vtkGeometricDetailTransfer())
        self.transfer.SetInputConnection(other.parameterization.GetOutputPort())
        self.transfer.SetTargetConnection(self.parameterization.GetOutputPort())
        self.transfer.SetNumberOfLevels(2)
        self.transfer.UseBeltOn()
        self.mix = w(pointdetail.vtkGeometricDetailMix())
        self.mix.SetInputConnection(self.parameterization.GetOutputPort())
        self.mix.SetFirstSourceConnection(other.parameterization.GetOutputPort())
        self.mix.SetSecondSourceConnection(self.parameterization.GetOutputPort())
        self.mix.SetNumberOfLevels(2)
        self.mix.SetWeight(0.7)

    def outputs(self, directory, events):
        """Every output, by the names of FILTER_OUTPUTS, detached from the pipeline."""
        ports = {
            "vtkPointSetRedistribution": self.redistribution.GetOutputPort(),
            "vtkPointPatchSelection": self.selection.GetOutputPort(),
            "vtkMeshlessParameterization": self.parameterization.GetOutputPort(),
            "vtkMultilevelBSplineSurface:0": self.fit.GetOutputPort(0),
            "vtkMultilevelBSplineSurface:1": self.fit.GetOutputPort(1),
            "vtkGeometricDetailExtraction": self.extraction.GetOutputPort(),
            "vtkBaseSurfaceDirectFFD": self.ffd.GetOutputPort(),
            "vtkBaseSurfaceSculpt": self.sculpt.GetOutputPort(),
            "vtkBaseSurfaceTwist": self.twist.GetOutputPort(),
            "vtkBaseSurfaceStretch": self.stretch.GetOutputPort(),
            "vtkGeometricDetailMapping": self.mapping.GetOutputPort(),
            "vtkDetailResample": self.resample.GetOutputPort(),
            "vtkPatchPaste:0": self.paste.GetOutputPort(0),
            "vtkPatchPaste:1": self.paste.GetOutputPort(1),
            "vtkGeometricDetailBlend": self.blend.GetOutputPort(),
            "vtkGeometricDetailTransfer:0": self.transfer.GetOutputPort(0),
            "vtkGeometricDetailTransfer:1": self.transfer.GetOutputPort(1),
            "vtkGeometricDetailMix:0": self.mix.GetOutputPort(0),
            "vtkGeometricDetailMix:1": self.mix.GetOutputPort(1),
        }
        result = {}
        for name, port in ports.items():
            algorithm = port.GetProducer()
            algorithm.Update(port.GetIndex())
            result[name] = detached(algorithm.GetOutputDataObject(port.GetIndex()))

        # the readers, on the mapped patch written in VTK's default (appended) mode, whole and in pieces
        path = directory / "mapped.vtp"
        write_xml(self.mapping.GetOutput(), path, "appended base64")
        reader = events.watch(pointdetail.vtkPointDetailXMLPolyDataReader())
        reader.SetFileName(str(path))
        reader.Update()
        result["vtkPointDetailXMLPolyDataReader"] = detached(reader.GetOutput())
        path = directory / "mapped.pvtp"
        pieces = vtkExtractPolyDataPiece()  # (the writer asks it for each piece in turn)
        pieces.SetInputConnection(self.mapping.GetOutputPort())
        writer = vtkXMLPPolyDataWriter()
        writer.SetInputConnection(pieces.GetOutputPort())
        writer.SetNumberOfPieces(2)
        writer.SetStartPiece(0)
        writer.SetEndPiece(1)
        writer.SetFileName(str(path))
        assert writer.Write() == 1
        reader = events.watch(pointdetail.vtkPointDetailXMLPPolyDataReader())
        reader.SetFileName(str(path))
        reader.Update()
        result["vtkPointDetailXMLPPolyDataReader"] = detached(reader.GetOutput())
        return result


class Built:
    """Every output ("kind/name"), and per kind of input the input and the events raised."""

    def __init__(self, directory):
        self.inputs, self.events, stages = {}, {}, {}
        for kind, make in [("cloud", cloud_input), ("mesh", mesh_input)]:
            self.inputs[kind], seed, radius = make()
            self.events[kind] = Events()
            stages[kind] = Stages(self.inputs[kind], seed, radius, self.events[kind])
        stages["cloud"].combine(stages["mesh"], self.events["cloud"])
        stages["mesh"].combine(stages["cloud"], self.events["mesh"])
        self.outputs = {}
        for kind in INPUTS:
            for name, data in stages[kind].outputs(directory / kind, self.events[kind]).items():
                self.outputs[f"{kind}/{name}"] = data


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    directory = tmp_path_factory.mktemp("pipelines")
    for kind in INPUTS:
        (directory / kind).mkdir()
    return Built(directory)


# ---------------------------------------------------------------------------------------------
# what each filter did, beyond an output that is not empty


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData())


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    assert array is not None, f"no field data {name}"
    return array.GetTuple1(0)


def point_array(data, name):
    array = data.GetPointData().GetArray(name)
    assert array is not None, f"no point array {name}"
    return vtk_to_numpy(array)


def moved(data, before):
    same_count = data.GetNumberOfPoints() == before.GetNumberOfPoints()
    return same_count and not np.allclose(points(data), points(before))


def is_lattice(data):
    dimensions = data.GetFieldData().GetArray("LatticeDimensions")
    nu, nv = int(dimensions.GetComponent(0, 0)), int(dimensions.GetComponent(0, 1))
    return data.GetNumberOfPoints() == nu * nv and data.GetNumberOfPolys() == (nu - 1) * (nv - 1)


def job(name, o, other, given):
    """What the filter output `name` should show, and whether it does, from this input's outputs
    `o`, the other input's, and the input."""
    x, fit, extraction = o[name], o["vtkMultilevelBSplineSurface:0"], o["vtkGeometricDetailExtraction"]
    mapped = o["vtkGeometricDetailMapping"]
    n = x.GetNumberOfPoints()
    edit = ("the lattice edited", lambda: is_lattice(x) and moved(x, fit))
    jobs = {
        "vtkPointSetRedistribution": ("the input whole (one process)", lambda:
            np.array_equal(points(x), points(given))),
        "vtkPointPatchSelection": ("a patch of 100 points or more, not all", lambda:
            100 <= n < given.GetNumberOfPoints()),
        "vtkMeshlessParameterization": ("UV onto the unit square", lambda: np.allclose(
            [point_array(x, "UV").min(axis=0), point_array(x, "UV").max(axis=0)], [[0, 0], [1, 1]])),
        "vtkMultilevelBSplineSurface:0": ("a lattice", lambda: is_lattice(x)),
        "vtkMultilevelBSplineSurface:1": ("the patch on its base surface", lambda: moved(x, extraction)),
        "vtkGeometricDetailExtraction": ("heights over the base", lambda:
            np.abs(point_array(x, "Detail")[:, 2]).max() > 0),
        "vtkBaseSurfaceDirectFFD": edit,
        "vtkBaseSurfaceSculpt": edit,
        "vtkBaseSurfaceTwist": edit,
        "vtkBaseSurfaceStretch": edit,
        "vtkGeometricDetailMapping": ("the patch moved by the stretch", lambda: moved(x, extraction)),
        "vtkDetailResample": ("samples inserted where the stretch opened gaps", lambda:
            field(x, "InsertedPoints") > 0 and n > extraction.GetNumberOfPoints()),
        "vtkPatchPaste:0": ("host points covered", lambda: field(x, "CoveredHostPoints") > 0),
        "vtkPatchPaste:1": ("the host without the covered points", lambda:
            n == extraction.GetNumberOfPoints() - field(o["vtkPatchPaste:0"], "CoveredHostPoints")),
        "vtkGeometricDetailBlend": ("the other detail blended in", lambda:
            point_array(x, "BlendWeight").max() == 1 and moved(x, extraction)),
        "vtkGeometricDetailTransfer:0": ("the other patch's samples placed on this one", lambda:
            n == other["vtkMeshlessParameterization"].GetNumberOfPoints()),
        "vtkGeometricDetailTransfer:1": ("a lattice", lambda: is_lattice(x)),
        "vtkGeometricDetailMix:0": ("the patch with the mixed detail", lambda: moved(x, extraction)),
        "vtkGeometricDetailMix:1": ("a lattice", lambda: is_lattice(x)),
        "vtkPointDetailXMLPolyDataReader": ("the file whole", lambda:
            np.array_equal(points(x), points(mapped))
            and field(x, "FilePointCount") == mapped.GetNumberOfPoints()),
        "vtkPointDetailXMLPPolyDataReader": ("both pieces", lambda: same_points_by_id(x, mapped)),
    }
    what, check = jobs[name]
    return what, check()


def same_points_by_id(pieces, whole):
    """Whether the pieces hold every point of the whole (in float: the pieces' filter makes them
    float; mesh pieces repeat the points of their borders), found by `OriginalIds`."""
    ids, whole_ids = point_array(pieces, "OriginalIds"), point_array(whole, "OriginalIds")
    row = {int(i): k for k, i in enumerate(whole_ids)}
    return set(ids.tolist()) == set(row) and np.array_equal(
        points(pieces), points(whole)[[row[int(i)] for i in ids]].astype(points(pieces).dtype))


# ---------------------------------------------------------------------------------------------
# writing and reading back


def run(algorithm):
    """Updates a writer or reader: the error and warning messages it gave."""
    events = Events()
    events.watch(algorithm)
    algorithm.Update()
    return events.errors + events.warnings


def ply_refusals(data):
    """What vtkPLYWriter would refuse in `data`'s point attributes. Of them it writes the texture
    coordinates (as u, v) and the normals (nx, ny, nz), in float only: otherwise it says "PLY
    writer only supports float texture coordinates" and crashes, or "... float normal vectors"
    (a warning) and leaves them out. Scalars, vectors and tensors it does not write (colours
    only when asked for by array name)."""
    refused = []
    for attribute, components in [("TCoords", 2), ("Normals", 3)]:
        array = data.GetPointData().GetAttribute(ATTRIBUTES.index(attribute))
        if array is None:
            continue
        found = (array.GetDataTypeAsString(), array.GetNumberOfComponents())
        if found != ("float", components):
            refused.append(f"{attribute} {array.GetName()}: {found[0]} x {found[1]}")
    return refused


PLY_MODES = {"binary": vtkPLYWriter.SetFileTypeToBinary, "ascii": vtkPLYWriter.SetFileTypeToASCII}


def ply_round_trip(data, path, mode):
    """Writes `data` with vtkPLYWriter and reads it back with vtkPLYReader: the read-back data,
    and the errors and warnings either gave."""
    writer = vtkPLYWriter()
    PLY_MODES[mode](writer)
    writer.SetFileName(str(path))
    writer.SetInputData(data)
    errors = run(writer)
    reader = vtkPLYReader()
    reader.SetFileName(str(path))
    errors += run(reader)
    return reader.GetOutput(), errors


def write_xml(data, path, mode):
    writer = vtkXMLPolyDataWriter()
    XML_MODES[mode](writer)
    writer.SetFileName(str(path))
    writer.SetInputData(data)
    messages = run(writer)
    assert not messages, messages


def xml_round_trip(data, path, mode):
    """Writes `data` with vtkXMLPolyDataWriter in `mode` and reads it back with PointDetail's
    reader: the read-back data, and the reader's errors and warnings."""
    write_xml(data, path, mode)
    reader = pointdetail.vtkPointDetailXMLPolyDataReader()
    reader.SetFileName(str(path))
    errors = run(reader)
    return reader.GetOutput(), errors


def names(arrays):
    return {arrays.GetAbstractArray(k).GetName() for k in range(arrays.GetNumberOfArrays())}


def cells(data):
    """Each kind of cell: (offsets, connectivity) in int64."""
    return {kind: (vtk_to_numpy(array.GetOffsetsArray()).astype(np.int64),
                   vtk_to_numpy(array.GetConnectivityArray()).astype(np.int64))
            for kind, array in [("verts", data.GetVerts()), ("lines", data.GetLines()),
                                ("polys", data.GetPolys()), ("strips", data.GetStrips())]}


ATTRIBUTES = ["Scalars", "Vectors", "Normals", "TCoords", "Tensors", "GlobalIds", "PedigreeIds"]


def active_attributes(attributes):
    """{attribute: name of the array marked as it}."""
    return {ATTRIBUTES[i]: attributes.GetAttribute(i).GetName()
            for i in range(len(ATTRIBUTES)) if attributes.GetAttribute(i) is not None}


# ---------------------------------------------------------------------------------------------
# the tests


@pytest.mark.parametrize("kind", INPUTS)
def test_the_pipeline_runs_without_errors_or_warnings(built, kind):
    assert built.events[kind].errors == []
    assert built.events[kind].warnings == []


@pytest.mark.parametrize("output", OUTPUTS)
def test_every_filter_does_its_job(built, output):
    kind, name = output.split("/")
    producer = name.split(":")[0]
    errors = [message for caller, message in built.events[kind].errors if caller == producer]
    assert not errors, errors
    assert built.outputs[output].GetNumberOfPoints() > 0, f"{output} is empty"
    other = INPUTS[1 - INPUTS.index(kind)]
    mine = {n: built.outputs[f"{kind}/{n}"] for n in FILTER_OUTPUTS}
    theirs = {n: built.outputs[f"{other}/{n}"] for n in FILTER_OUTPUTS}
    what, done = job(name, mine, theirs, built.inputs[kind])
    assert done, f"{output}: not {what}"


@pytest.mark.parametrize("output", OUTPUTS)
def test_no_point_attribute_is_of_a_type_the_ply_writer_refuses(built, output):
    data = built.outputs[output]
    refused = ply_refusals(data)
    assert not refused, refused
    tcoords = data.GetPointData().GetTCoords()
    assert tcoords is None or tcoords.GetDataTypeAsString() == "float"  # (the double UV once was)


@pytest.mark.parametrize("mode", list(PLY_MODES))
@pytest.mark.parametrize("output", OUTPUTS)
def test_ply_round_trip(built, output, mode, tmp_path):
    data = built.outputs[output]
    refused = ply_refusals(data)  # (what would crash the writer fails here, naming the output)
    assert not refused, f"vtkPLYWriter would refuse (or crash on) {refused}"
    read_back, messages = ply_round_trip(data, tmp_path / "output.ply", mode)
    assert not messages, messages
    assert read_back.GetNumberOfPoints() == data.GetNumberOfPoints()
    np.testing.assert_array_equal(points(read_back), points(data).astype(np.float32))  # PLY stores float
    assert read_back.GetNumberOfPolys() == data.GetNumberOfPolys()
    for kept, written in zip(cells(read_back)["polys"], cells(data)["polys"]):
        np.testing.assert_array_equal(kept, written)
    for attribute in ("Normals", "TCoords"):
        written = data.GetPointData().GetAttribute(ATTRIBUTES.index(attribute))
        if written is not None:
            kept = read_back.GetPointData().GetAttribute(ATTRIBUTES.index(attribute))
            assert kept is not None, f"{attribute} {written.GetName()} lost"
            np.testing.assert_array_equal(vtk_to_numpy(kept), vtk_to_numpy(written), err_msg=attribute)


@pytest.mark.parametrize("mode", list(XML_MODES))
@pytest.mark.parametrize("output", OUTPUTS)
def test_xml_round_trip(built, output, mode, tmp_path):
    data = built.outputs[output]
    read_back, messages = xml_round_trip(data, tmp_path / "output.vtp", mode)
    assert not messages, messages
    assert read_back.GetNumberOfPoints() == data.GetNumberOfPoints()
    kept, written = read_back.GetPoints().GetData(), data.GetPoints().GetData()
    assert kept.GetDataTypeAsString() == written.GetDataTypeAsString()
    np.testing.assert_array_equal(vtk_to_numpy(kept), vtk_to_numpy(written))
    expected = cells(data)
    for kind, (offsets, connectivity) in cells(read_back).items():
        np.testing.assert_array_equal(offsets, expected[kind][0], err_msg=f"{kind} offsets")
        np.testing.assert_array_equal(connectivity, expected[kind][1], err_msg=f"{kind} connectivity")
    assert_same_arrays(read_back.GetPointData(), data.GetPointData(), "point")
    assert_same_arrays(read_back.GetCellData(), data.GetCellData(), "cell")
    assert_same_arrays(read_back.GetFieldData(), data.GetFieldData(), "field")
    for kept, written in [(read_back.GetPointData(), data.GetPointData()),
                          (read_back.GetCellData(), data.GetCellData()),
                          (read_back.GetFieldData(), data.GetFieldData())]:
        assert names(kept) - names(written) <= {"FilePointCount"}  # (the reader's own record)
    assert active_attributes(read_back.GetPointData()) == active_attributes(data.GetPointData())
    assert active_attributes(read_back.GetCellData()) == active_attributes(data.GetCellData())
