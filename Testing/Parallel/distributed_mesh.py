"""Meshes split by their cells (PointSetRedistribution: the points on the pieces' borders are on
two ranks, under one global id, as RedistributeDataSet splits them) through the detail pipeline on the ranks of pvbatch, fetched and
compared with the serial result computed here, by OriginalIds to 1e-9 of the bounding box:
every point (a rank's copies of another's too, marked DUPLICATEPOINT in vtkGhostType), and every
face of the patch, each on one rank; selection, parameterization, fit, extraction, mapping, and a
transfer and a paste (filters that gather their inputs whole). Three meshes: the bumpy square;
nefertiti from ../shared/data, whose patch the meshless solve folds (the untangling of its faces
must be the serial one); spot, a point per face corner (coincident points on one rank and on
several). And RedistributeDataSet, which loses the pieces it ships on an expat that defers
reparsing (Debian 12's current): the selection then fails, it does not go on with half a mesh.
Run as: mpirun -np N pvbatch distributed_mesh.py PLUGIN SHARED_DATA_DIR"""

import math
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import ExtractSurface, LoadPlugin, RedistributeDataSet

plugin, shared = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pieces import bumpy_patch, run  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkDataSetAttributes  # noqa: E402
from vtkmodules.vtkIOGeometry import vtkOBJReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402


def bumpy_mesh(n=90):
    """The bumpy square as a triangle mesh."""
    mesh = bumpy_patch(lambda k: True, n=n)
    mesh.GetPointData().RemoveArray("UV")
    mesh.GetPointData().RemoveArray("OriginalIds")
    triangles = vtkCellArray()
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = i + j * n, i + 1 + j * n, i + (j + 1) * n, i + 1 + (j + 1) * n
            for t in ((a, b, d), (a, d, c)):
                triangles.InsertNextCell(3)
                for v in t:
                    triangles.InsertCellPoint(v)
    mesh.SetPolys(triangles)
    return mesh


def scan(name):
    reader = vtkOBJReader()
    reader.SetFileName(os.path.join(shared, name))
    reader.Update()
    assert reader.GetOutput().GetNumberOfPoints() > 0, "missing %s in %s" % (name, shared)
    return reader.GetOutput()


def numbered(mesh):
    """The mesh with its point numbers as global ids (what the ranks' pieces keep)."""
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    ids = vtkIdTypeArray()
    ids.SetName("GlobalIds")
    for i in range(mesh.GetNumberOfPoints()):
        ids.InsertNextValue(i)
    mesh.GetPointData().SetGlobalIds(ids)
    return mesh


def points_by_id(data, name=None, rows=None):
    """OriginalIds (of `rows`, the input whose rows `data` has) -> [(point or tuple of `name`,
    is a copy)], every occurrence."""
    rows = rows or data
    ids = rows.GetPointData().GetArray("OriginalIds")
    values = data.GetPointData().GetArray(name) if name else None
    ghosts = rows.GetPointData().GetArray(vtkDataSetAttributes.GhostArrayName())
    found = {}
    for i in range(data.GetNumberOfPoints()):
        copy = bool(ghosts and int(ghosts.GetValue(i)) & vtkDataSetAttributes.DUPLICATEPOINT)
        found.setdefault(ids.GetValue(i), []).append((values.GetTuple(i) if values else data.GetPoint(i), copy))
    return found


def faces_by_id(data, rows=None):
    """The faces as tuples of OriginalIds, each starting at its smallest (orientation kept)."""
    ids = (rows or data).GetPointData().GetArray("OriginalIds")
    polys = data.GetPolys()
    faces = []
    polys.InitTraversal()
    from vtkmodules.vtkCommonCore import vtkIdList
    cell = vtkIdList()
    while polys.GetNextCell(cell):
        face = [ids.GetValue(cell.GetId(k)) for k in range(cell.GetNumberOfIds())]
        s = face.index(min(face))
        faces.append(tuple(face[s:] + face[:s]))
    return faces


def compare(what, got, want, scale, name=None, rows=(None, None), tolerance=1e-9):
    """Every point of `got` (owned once, any copies) is the serial one `want`; every face is
    there once. `rows`: the inputs whose rows they have (distributed, serial), for outputs that
    do not carry OriginalIds."""
    mine, reference = points_by_id(got, name, rows[0]), points_by_id(want, name, rows[1])
    owned = {k: [v for v, copy in found if not copy] for k, found in mine.items()}
    assert all(len(v) == 1 for v in owned.values()) and set(owned) == set(reference), \
        "%s: %d points owned over the ranks (%d ids), %d serially" % (
            what, sum(len(v) for v in owned.values()), len(owned), len(reference))
    # (an array of coefficients, like Detail's in units of the base surface's derivatives, to
    # 1e-9 of its largest value when that exceeds the model's size)
    scale = max([scale] + [abs(x) for found in reference.values() for v, _ in found for x in v] if name else [scale])
    worst = max(math.dist(v, reference[k][0][0]) for k, found in mine.items() for v, _ in found)
    assert worst < tolerance * scale, "%s differs from the serial one by %g (of %g)" % (what, worst, scale)
    faces, serial_faces = faces_by_id(got, rows[0]), faces_by_id(want, rows[1])
    assert len(faces) == len(serial_faces) and set(faces) == set(serial_faces), \
        "%s: %d faces over the ranks (%d distinct), %d serially, %d in common" % (
            what, len(faces), len(set(faces)), len(serial_faces), len(set(faces) & set(serial_faces)))
    return sum(copy for found in mine.values() for _, copy in found)


def want_points(data):
    return data.GetNumberOfPoints()


def pipeline(mesh, seed, radius, simplified, shared_borders=True, over_faces=1):
    """The stages on the ranks (through paraview.simple) and serially; compared stage by stage."""
    path = os.path.join(tempfile.mkdtemp(), "mesh.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(path)
    writer.Write()
    spread = PointSetRedistribution(Input=PointDetailXMLPolyDataReader(FileName=path))
    spread.UpdatePipeline()
    pieces = [servermanager.Fetch(spread, r).GetNumberOfPoints() for r in range(ranks)]
    assert ranks == 1 or (min(pieces) > 0 and (sum(pieces) > mesh.GetNumberOfPoints()) == shared_borders), \
        "the mesh was not split by cells (pieces %s)" % pieces
    selection = PointPatchSelection(Input=spread, SeedPoint=seed, Radius=radius)
    parameterization = MeshlessParameterization(Input=selection, SimplifiedPointCount=simplified,
                                                SolveOverMeshFaces=over_faces)
    fit = MultilevelBSplineSurface(Input=parameterization, NumberOfLevels=4)
    extraction = GeometricDetailExtraction(Input=parameterization, Lattice=servermanager.OutputPort(fit, 0))
    mapping = GeometricDetailMapping(Input=extraction, Lattice=servermanager.OutputPort(fit, 0))
    # (gathered whole by the filter, each rank then taking its rows and faces back)
    transfer = GeometricDetailTransfer(Input=parameterization, Target=parameterization, NumberOfLevels=3)
    piece = PointPatchSelection(Input=spread, SeedPoint=seed, Radius=0.3 * radius)
    paste = PatchPaste(Input=piece, Host=extraction, Lattice=servermanager.OutputPort(fit, 0))

    serial = {"selection": run("vtkPointPatchSelection", mesh, False, SeedPoint=seed, Radius=radius)}
    serial["parameterization"] = run("vtkMeshlessParameterization", serial["selection"].GetOutput(), False,
                                     SimplifiedPointCount=simplified, SolveOverMeshFaces=over_faces)
    serial["fit"] = run("vtkMultilevelBSplineSurface", serial["parameterization"].GetOutput(), False, NumberOfLevels=4)
    lattice = serial["fit"].GetOutput(0)
    serial["extraction"] = run("vtkGeometricDetailExtraction", [serial["parameterization"].GetOutput(), lattice], False)
    serial["mapping"] = run("vtkGeometricDetailMapping", [serial["extraction"].GetOutput(), lattice], False)
    serial["transfer"] = run("vtkGeometricDetailTransfer", [serial["parameterization"].GetOutput()] * 2, False,
                             NumberOfLevels=3)
    serial["piece"] = run("vtkPointPatchSelection", mesh, False, SeedPoint=seed, Radius=0.3 * radius)
    serial["paste"] = run("vtkPatchPaste", [serial["piece"].GetOutput(), serial["extraction"].GetOutput(), lattice], False)
    scale = mesh.GetLength()
    copies = compare("selection", servermanager.Fetch(selection), serial["selection"].GetOutput(), scale)
    parameters = servermanager.Fetch(parameterization)
    compare("parameterization", parameters, serial["parameterization"].GetOutput(), 1.0, "UV")
    compare("base surface", servermanager.Fetch(fit, idx=1), serial["fit"].GetOutput(1), scale)
    # (the foot points are found to the last bit: a lattice summed in another order over the
    # ranks moves the detail by rounding only)
    compare("detail", servermanager.Fetch(extraction), serial["extraction"].GetOutput(), scale, "Detail",
            tolerance=1e-9)
    compare("mapping", servermanager.Fetch(mapping), serial["mapping"].GetOutput(), scale)
    compare("transfer", servermanager.Fetch(transfer), serial["transfer"].GetOutput(), scale,
            rows=(parameters, serial["parameterization"].GetOutput()))
    compare("pasted patch", servermanager.Fetch(paste, idx=0), serial["paste"].GetOutput(0), scale, "UV",
            rows=(servermanager.Fetch(piece), serial["piece"].GetOutput()))
    compare("uncovered host", servermanager.Fetch(paste, idx=1), serial["paste"].GetOutput(1), scale)
    # the resampling (onto the same lattice: every point kept) gives each rank InputIds of its
    # own piece's rows
    resample = DetailResample(Input=extraction, OriginalLattice=servermanager.OutputPort(fit, 0),
                              DeformedLattice=servermanager.OutputPort(fit, 0))
    kept = 0
    for r in range(ranks):
        samples, source = servermanager.Fetch(resample, r), servermanager.Fetch(extraction, r)
        ids, names = samples.GetPointData().GetArray("InputIds"), source.GetPointData().GetArray("OriginalIds")
        for i in range(samples.GetNumberOfPoints()):
            row = int(ids.GetTuple1(i))
            assert 0 <= row < source.GetNumberOfPoints(), "rank %d: InputIds %d of %d rows" % (r, row, source.GetNumberOfPoints())
            assert math.dist(samples.GetPoint(i), source.GetPoint(row)) < 1e-9 * scale, \
                "rank %d: sample %d is not at its input row %d (OriginalIds %d)" % (r, i, row, names.GetValue(row))
            kept += 1
    assert kept == want_points(serial["extraction"].GetOutput()), \
        "%d samples over the ranks, %d patch points serially" % (kept, want_points(serial["extraction"].GetOutput()))
    distributed_lattice = servermanager.Fetch(fit, 0, idx=0)  # (the same on every rank)
    worst = max(math.dist(distributed_lattice.GetPoint(i), lattice.GetPoint(i)) for i in range(lattice.GetNumberOfPoints()))
    assert distributed_lattice.GetNumberOfPoints() == lattice.GetNumberOfPoints() and worst < 1e-9 * scale, \
        "the lattice differs from the serial one by %g" % worst
    folded = serial["parameterization"].GetOutput().GetFieldData().GetArray("FoldedFacesBefore").GetValue(0)
    got = servermanager.Fetch(parameterization).GetFieldData().GetArray("FoldedFacesBefore").GetValue(0)
    assert got == folded, "%d folded faces untangled on the ranks, %d serially" % (got, folded)
    if over_faces:
        for name, data in (("serially", serial["parameterization"].GetOutput()), ("on the ranks", parameters)):
            solved = data.GetFieldData().GetArray("SolvedOverFaces")
            assert solved and solved.GetValue(0) == 1, "the patch was not solved over its faces %s" % name
    return pieces, serial["selection"].GetOutput(), copies, folded, selection


def redistribute_dataset_loses_nothing_silently(mesh, seed, radius):
    """ParaView's RedistributeDataSet: its pieces add up and the selection runs, or a piece was
    lost on the way and the selection fails (the reader's FilePointCount tells)."""
    path = os.path.join(tempfile.mkdtemp(), "mesh.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(path)
    writer.Write()
    spread = ExtractSurface(Input=RedistributeDataSet(Input=PointDetailXMLPolyDataReader(FileName=path)))
    spread.UpdatePipeline()
    held = sum(servermanager.Fetch(spread, r).GetNumberOfPoints() for r in range(ranks))
    selection = PointPatchSelection(Input=spread, SeedPoint=seed, Radius=radius)
    selection.UpdatePipeline()
    selected = sum(servermanager.Fetch(selection, r).GetNumberOfPoints() for r in range(ranks))
    lost = held < mesh.GetNumberOfPoints()
    assert (selected == 0) == lost, "RedistributeDataSet's pieces hold %d of %d points, and the selection has %d" % (
        held, mesh.GetNumberOfPoints(), selected)
    return lost


lost = redistribute_dataset_loses_nothing_silently(numbered(bumpy_mesh()), [0.55, 0.5, 0.0], 0.3)
print("RedistributeDataSet on %d ranks: %s" % (ranks, "a piece lost, and the selection failed" if lost else "every piece kept"))
pieces, patch, copies, folded, _ = pipeline(numbered(bumpy_mesh()), [0.55, 0.5, 0.0], 0.3, 600)
print("bumpy mesh on %d ranks (pieces %s): %d patch points and %d faces as serially, %d copies on the ranks"
      % (ranks, pieces, patch.GetNumberOfPoints(), patch.GetNumberOfPolys(), copies))
assert ranks == 1 or copies > 0, "no rank holds a copy of another's point: the faces across the pieces were lost"

nefertiti = numbered(scan("nefertiti.obj"))
seed = nefertiti.GetPoint(int(0.5 * (nefertiti.GetNumberOfPoints() - 1)))
# the meshless solve alone folds faces of this patch: the untangling on the ranks is the serial one
pieces, patch, copies, folded, _ = pipeline(nefertiti, list(seed), 0.15 * nefertiti.GetLength(), 2000, over_faces=0)
print("nefertiti on %d ranks (pieces %s): %d patch points, %d faces, %d folded and untangled as serially"
      % (ranks, pieces, patch.GetNumberOfPoints(), patch.GetNumberOfPolys(), folded))
assert folded > 0, "nefertiti's patch has no folded face to untangle: the check says nothing"
# solved over its faces, on the ranks as serially, and then nothing folds
pieces, patch, copies, folded, _ = pipeline(nefertiti, list(seed), 0.15 * nefertiti.GetLength(), 2000)
assert folded == 0, "solved over its faces, nefertiti's patch still has %d faces folded" % folded
print("nefertiti on %d ranks, solved over its faces: nothing folded" % ranks)

# spot has a point per face corner (17568 points at 2930 positions): the coincident points are
# one position for the solve, and split over ranks they sit on different ones
spot = numbered(scan("spot.obj"))
seed = spot.GetPoint(int(0.8 * (spot.GetNumberOfPoints() - 1)))
pieces, patch, copies, folded, selection = pipeline(spot, list(seed), 0.15 * spot.GetLength(), 2000, shared_borders=False)
print("spot on %d ranks (pieces %s): %d patch points, %d faces, as serially"
      % (ranks, pieces, patch.GetNumberOfPoints(), patch.GetNumberOfPolys()))
# the coincident points are on several ranks, not only within one
ranks_at = {}
for r in range(ranks):
    piece = servermanager.Fetch(selection, r)
    for i in range(piece.GetNumberOfPoints()):
        ranks_at.setdefault(piece.GetPoint(i), set()).add(r)
across = sum(len(held) > 1 for held in ranks_at.values())
# (PointSetRedistribution cuts by position, so a position's points mostly stay on one rank: the
# patch crosses no cut on 2 ranks, several on 4)
assert ranks < 4 or across > 0, "no position of spot's patch is on two ranks: the check says nothing"
print("spot: %d positions of the patch on more than one rank" % across)
