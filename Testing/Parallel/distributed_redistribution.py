# PointSetRedistribution over MPI ranks (pvbatch --symmetric): a bare cloud held whole by the
# first rank, or split otherwise, or stored in another order, comes out in the same slabs by
# position, every point once; a mesh's cells each on one rank with their points; a piece lost
# on the way (the reader's FilePointCount more than the pieces hold) fails the update; a LAS
# read a piece per rank spreads as the file read whole by the first.
# Run as: mpirun -np N pvbatch --symmetric distributed_redistribution.py
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pieces import *  # noqa: F401,F403 (the shared helpers)
from vtkmodules.vtkCommonCore import vtkCommand, vtkIdTypeArray  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray  # noqa: E402

N = 90 * 90


def bare_cloud(keep, order=1):
    """The bumpy square's points `keep` accepts, no cells, stored in `order` (1 or -1)."""
    cloud = bumpy_patch(keep)
    if order < 0:
        flipped = vtkPolyData()
        flipped.SetPoints(vtkPoints())
        flipped.GetPoints().SetDataTypeToDouble()
        flipped.GetPointData().CopyAllocate(cloud.GetPointData(), cloud.GetNumberOfPoints())
        for k, i in enumerate(reversed(range(cloud.GetNumberOfPoints()))):
            flipped.GetPoints().InsertNextPoint(cloud.GetPoint(i))
            flipped.GetPointData().CopyData(cloud.GetPointData(), i, k)
        cloud = flipped
    cloud.GetPointData().SetGlobalIds(cloud.GetPointData().GetArray("OriginalIds"))
    return cloud


def redistribute(data):
    f = pointdetail.vtkPointSetRedistribution()
    errors = []
    f.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    f.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    f.SetInputData(data)
    f.Update()
    return f.GetOutput(), errors


def ids_of(data):
    ids = data.GetPointData().GetArray("OriginalIds")
    return sorted(ids.GetValue(i) for i in range(data.GetNumberOfPoints()))


whole_on_first, _ = redistribute(bare_cloud(lambda k: rank == 0))
mine = ids_of(whole_on_first)
check(total(len(mine)) == N, "%d points over the ranks, %d in the cloud" % (total(len(mine)), N))
check(ranks == 1 or len(mine) > N / ranks / 2, "rank %d holds %d of %d points" % (rank, len(mine), N))
check(whole_on_first.GetNumberOfCells() == 0, "a bare cloud gained cells")
check(whole_on_first.GetPointData().GetGlobalIds() is not None, "no global ids")
# the slabs follow one another along x (the longest axis here) without overlap
xs = [whole_on_first.GetPoint(i)[0] for i in range(whole_on_first.GetNumberOfPoints())]
lows, highs = vtkDoubleArray(), vtkDoubleArray()
for r in range(ranks):
    lows.InsertNextValue(min(xs) if r == rank and xs else 0.0)
    highs.InsertNextValue(max(xs) if r == rank and xs else 0.0)
all_lows, all_highs = vtkDoubleArray(), vtkDoubleArray()
controller.AllReduce(lows, all_lows, vtkCommunicator.SUM_OP)
controller.AllReduce(highs, all_highs, vtkCommunicator.SUM_OP)
for r in range(ranks - 1):
    check(all_highs.GetValue(r) <= all_lows.GetValue(r + 1),
          "slab %d reaches x = %g, past slab %d's start %g" % (r, all_highs.GetValue(r), r + 1, all_lows.GetValue(r + 1)))

# every rank holding the whole cloud under the same global ids: each point kept once
out, errors = redistribute(bare_cloud(lambda k: True))
check(not errors and total(out.GetNumberOfPoints()) == N,
      "the cloud held whole by every rank: %d points over the ranks, %d in the cloud" % (total(out.GetNumberOfPoints()), N))
check(ids_of(out) == mine, "the cloud held whole by every rank: another slab on rank %d" % rank)

# the same points split otherwise, or stored backwards: the same slab on this rank
for name, cloud in [("interleaved", bare_cloud(interleaved)), ("uneven", bare_cloud(uneven)),
                    ("backwards", bare_cloud(lambda k: rank == 0, order=-1))]:
    out, errors = redistribute(cloud)
    check(not errors, name + ": the update failed")
    check(ids_of(out) == mine, "%s: rank %d holds %d points, %d in common with the first split" % (
        name, rank, len(ids_of(out)), len(set(ids_of(out)) & set(mine))))

# a mesh: every triangle on one rank, with all its points
n = 90
mesh = bumpy_patch(lambda k: True)
triangles = vtkCellArray()
for j in range(n - 1):
    for i in range(n - 1):
        a, b, c, d = i + j * n, i + 1 + j * n, i + (j + 1) * n, i + 1 + (j + 1) * n
        for t in ((a, b, d), (a, d, c)):
            triangles.InsertNextCell(3, t)
mesh.SetPolys(triangles if rank == 0 else vtkCellArray())
if rank != 0:
    mesh = bumpy_patch(lambda k: False)
out, errors = redistribute(mesh)
check(not errors, "mesh: the update failed")
check(total(out.GetNumberOfPolys()) == 2 * (n - 1) ** 2,
      "mesh: %d triangles over the ranks, %d in the mesh" % (total(out.GetNumberOfPolys()), 2 * (n - 1) ** 2))
held = set(ids_of(out))
check(len(held) == out.GetNumberOfPoints(), "mesh: a point twice on one rank")
everyone = total(len(held))
check(everyone >= N and (ranks == 1 or everyone > N), "mesh: %d points over the ranks for %d (copies along the cuts)" % (everyone, N))

# the mesh's pieces again (their cuts' points on two ranks, under one global id): each point
# comes to a rank once, every triangle still once
again, errors = redistribute(out)
check(not errors, "mesh again: the update failed")
check(total(again.GetNumberOfPolys()) == 2 * (n - 1) ** 2, "mesh again: %d triangles" % total(again.GetNumberOfPolys()))
check(ranks == 1 or again.GetPointData().GetGlobalIds() is not None, "mesh again: the global ids were lost")
check(len(set(ids_of(again))) == again.GetNumberOfPoints(), "mesh again: a point twice on one rank")
marks, everywhere = vtkDoubleArray(), vtkDoubleArray()
marks.SetNumberOfValues(N)
marks.Fill(0.0)
for k in ids_of(again):
    marks.SetValue(k, 1.0)
controller.AllReduce(marks, everywhere, vtkCommunicator.SUM_OP)
missing = sum(1 for k in range(N) if everywhere.GetValue(k) == 0.0)
check(missing == 0, "mesh again: %d points on no rank" % missing)

# a reader's record of more points than the pieces hold: a piece was lost, the update fails
lost = bare_cloud(lambda k: rank == 0 and k % 2 == 0)
record = vtkIdTypeArray()
record.SetName("FilePointCount")
record.InsertNextValue(N)
lost.GetFieldData().AddArray(record)
out, errors = redistribute(lost)
check(ranks == 1 or (errors and out.GetNumberOfPoints() == 0), "half the file's points were redistributed without an error")
selection = pointdetail.vtkPointPatchSelection()
selection_errors = []
selection.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda caller, event: selection_errors.append(event))
selection.SetInputData(lost)
selection.SetSeedPoint(0.5, 0.5, 0.0)
selection.SetRadius(0.2)
selection.Update()
check(ranks == 1 or (selection_errors and selection.GetOutput().GetNumberOfPoints() == 0),
      "the selection took half the file's points without an error")

# a LAS read a piece per rank (each its run of the records, as ParaView asks a reader that
# handles pieces) and spread by position: the same slab on this rank, with the same fields, as
# the file read whole by the first rank and spread
las = os.path.join(os.environ["POINTDETAIL_SHARED_DATA_DIR"], "scans", "bunny.las")


def scan_piece(piece, pieces):
    reader = pointdetail.vtkScanReader()
    reader.SetFileName(las)
    reader.UpdatePiece(piece, pieces, 0)
    return reader.GetOutput()


def rows(data):
    """This rank's points with their intensity, in the order of their positions."""
    intensity = data.GetPointData().GetArray("Intensity")
    return sorted(data.GetPoint(i) + (intensity.GetValue(i),) for i in range(data.GetNumberOfPoints()))


file_points = scan_piece(0, 1).GetNumberOfPoints()
piece = scan_piece(rank, ranks)
check(total(piece.GetNumberOfPoints()) == file_points and
      (ranks == 1 or piece.GetNumberOfPoints() < file_points / ranks + 1),
      "rank %d read %d of the scan's %d points" % (rank, piece.GetNumberOfPoints(), file_points))
by_pieces, errors = redistribute(piece)
check(not errors, "the scan read in pieces: the update failed")
by_first, errors = redistribute(scan_piece(0, 1) if rank == 0 else vtkPolyData())
check(not errors and rows(by_pieces) == rows(by_first),
      "the scan read in pieces: rank %d holds %d points, read whole by the first %d" % (
          rank, by_pieces.GetNumberOfPoints(), by_first.GetNumberOfPoints()))

finish("redistribution")
