# The pipeline on a patch split over MPI ranks (pvbatch --symmetric) gives the serial results:
# the parameterization (boundary loop and simplified subset gathered and solved on every rank,
# the rest embedded where it is), the base surface fit (its sums added across ranks: every rank
# holds the serial lattice), and the local stages after it (extraction, mapping), compared
# point by point through OriginalIds.
# Run as: mpirun -np N pvbatch --symmetric distributed_pipeline.py
import math
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

import pointdetail

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
ranks = controller.GetNumberOfProcesses()


def bumpy_patch(keep, n=90):
    """A jittered, bumpy square with parameters, the points `keep` accepts (by global id)."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    uv = vtkDoubleArray()
    uv.SetName("UV")
    uv.SetNumberOfComponents(2)
    ids = vtkIdTypeArray()
    ids.SetName("OriginalIds")
    for j in range(n):
        for i in range(n):
            k = i + j * n
            if not keep(k):
                continue
            u = (i + 0.3 * math.sin(7.1 * k)) / (n - 1)
            v = (j + 0.3 * math.cos(3.7 * k)) / (n - 1)
            u, v = min(max(u, 0.0), 1.0), min(max(v, 0.0), 1.0)
            z = 0.1 * math.exp(-((u - 0.4) ** 2 + (v - 0.6) ** 2) / 0.02) + 0.004 * math.sin(40 * u) * math.sin(40 * v)
            points.InsertNextPoint(u + 0.05 * v, v, z + 0.2 * u * v)
            uv.InsertNextTuple2(u, v)
            ids.InsertNextValue(k)
    patch = vtkPolyData()
    patch.SetPoints(points)
    patch.GetPointData().AddArray(uv)
    patch.GetPointData().AddArray(ids)
    return patch


def split(data, keep):
    """The points of `data` whose OriginalIds `keep` accepts, with all their arrays."""
    from vtkmodules.vtkCommonCore import vtkIdList
    ids = data.GetPointData().GetArray("OriginalIds")
    chosen = vtkIdList()
    for i in range(data.GetNumberOfPoints()):
        if keep(ids.GetValue(i)):
            chosen.InsertNextId(i)
    piece = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    data.GetPoints().GetPoints(chosen, points) if chosen.GetNumberOfIds() else None
    piece.SetPoints(points)
    piece.GetPointData().CopyAllocate(data.GetPointData(), chosen.GetNumberOfIds())
    for k in range(chosen.GetNumberOfIds()):
        piece.GetPointData().CopyData(data.GetPointData(), chosen.GetId(k), k)
    return piece


def by_id(data, name=None):
    """OriginalIds -> point (or tuple of the array `name`)."""
    ids = data.GetPointData().GetArray("OriginalIds")
    values = data.GetPointData().GetArray(name) if name else None
    return {ids.GetValue(i): (values.GetTuple(i) if values else data.GetPoint(i)) for i in range(data.GetNumberOfPoints())}


def run(stage, data, distributed, **settings):
    """A PointDetail filter on `data`, serial (no controller) or over the ranks."""
    f = getattr(pointdetail, stage)()
    if not distributed:
        f.SetController(None)
    for name, value in settings.items():
        getattr(f, "Set" + name)(value)
    f.SetInputData(data)
    f.Update()
    return f


def parameterize(patch, distributed):
    return run("vtkMeshlessParameterization", patch, distributed, SimplifiedPointCount=800)


def fit(patch, distributed):
    return run("vtkMultilevelBSplineSurface", patch, distributed, NumberOfLevels=5)


failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def compare(name, keep):
    full = bumpy_patch(lambda k: True)
    piece = bumpy_patch(keep)
    diagonal = math.sqrt(full.GetLength2())
    serial = fit(full, distributed=False)
    split = fit(piece, distributed=True)
    a, b = serial.GetOutput(0), split.GetOutput(0)
    check(a.GetNumberOfPoints() == b.GetNumberOfPoints() and a.GetNumberOfPoints() > 0, name + ": lattice sizes differ")
    worst = max((math.dist(a.GetPoint(i), b.GetPoint(i)) for i in range(a.GetNumberOfPoints())), default=0.0)
    check(worst < 1e-9 * diagonal, "%s: the lattice differs from the serial one by %g of the diagonal" % (name, worst / diagonal))
    # the base surface at this rank's points is the serial one at the same points
    base, serial_base = split.GetOutput(1), serial.GetOutput(1)
    ids = piece.GetPointData().GetArray("OriginalIds")
    worst = max((math.dist(base.GetPoint(i), serial_base.GetPoint(ids.GetValue(i))) for i in range(piece.GetNumberOfPoints())), default=0.0)
    check(worst < 1e-9 * diagonal, "%s: the base surface at the rank's points differs by %g" % (name, worst / diagonal))
    # extraction and mapping are local: the round trip on this rank's points (every rank runs
    # them, an empty piece too: a filter's update is collective)
    extraction = pointdetail.vtkGeometricDetailExtraction()
    extraction.SetInputData(piece)
    extraction.SetLatticeConnection(split.GetOutputPort(0))
    mapping = pointdetail.vtkGeometricDetailMapping()
    mapping.SetInputConnection(extraction.GetOutputPort())
    mapping.SetLatticeConnection(split.GetOutputPort(0))
    mapping.Update()
    out = mapping.GetOutput()
    check(out.GetNumberOfPoints() == piece.GetNumberOfPoints(), "%s: the mapping lost points on rank %d" % (name, rank))
    worst = max((math.dist(out.GetPoint(i), piece.GetPoint(i)) for i in range(out.GetNumberOfPoints())), default=0.0)
    check(worst < 1e-9 * diagonal, "%s: the round trip on rank %d is off by %g" % (name, rank, worst / diagonal))
    return piece.GetNumberOfPoints()


def cloud_piece(keep):
    """The bumpy cloud (no parameters), its global ids the point numbers."""
    cloud = bumpy_patch(keep, n=110)
    cloud.GetPointData().RemoveArray("UV")
    cloud.GetPointData().SetGlobalIds(cloud.GetPointData().GetArray("OriginalIds"))
    return cloud


def select(cloud, distributed, **settings):
    settings.setdefault("SeedPoint", (0.55, 0.5, 0.0))
    settings.setdefault("Radius", 0.35)
    return run("vtkPointPatchSelection", cloud, distributed, **settings).GetOutput()


def same_points(name, serial, split, arrays=()):
    """The split result's points (and arrays) are the serial ones of the same ids."""
    reference = {a: by_id(serial, a) for a in arrays}
    points = by_id(serial)
    mine = by_id(split)
    check(all(k in points for k in mine), name + ": points that the serial result does not have")
    worst = max((math.dist(p, points[k]) for k, p in mine.items() if k in points), default=0.0)
    for a in arrays:
        values = by_id(split, a)
        worst = max([worst] + [math.dist(v, reference[a][k]) for k, v in values.items() if k in reference[a]])
    return worst, len(mine)


# the selection: a geodesic disk on the cloud split over the ranks, and a marked region
whole = cloud_piece(lambda k: True)
for name, keep in (("interleaved", lambda k: k % ranks == rank),
                   ("blocks", lambda k: k * ranks // (110 * 110) == rank)):
    serial = select(whole, distributed=False)
    split_patch = select(cloud_piece(keep), distributed=True)
    worst, count = same_points(name + " selection", serial, split_patch, ("Normals", "GeodesicDistance", "BoundaryIndex"))
    check(worst < 1e-9, "%s selection: differs from the serial patch by %g" % (name, worst))
    total, mine_count = vtkDoubleArray(), vtkDoubleArray()
    mine_count.InsertNextValue(count)
    controller.AllReduce(mine_count, total, vtkCommunicator.SUM_OP)
    check(int(total.GetValue(0)) == serial.GetNumberOfPoints(),
          "%s selection: %d points over the ranks, %d serially" % (name, int(total.GetValue(0)), serial.GetNumberOfPoints()))

# a painted region (a mask array) instead of a disk
def painted(cloud):
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
    mask = vtkUnsignedCharArray()
    mask.SetName("Painted")
    for i in range(cloud.GetNumberOfPoints()):
        x, y, _ = cloud.GetPoint(i)
        mask.InsertNextValue(1 if (x - 0.45) ** 2 + (y - 0.55) ** 2 < 0.06 else 0)
    cloud.GetPointData().AddArray(mask)
    return cloud


serial = select(painted(cloud_piece(lambda k: True)), distributed=False, SelectionArrayName="Painted")
split_patch = select(painted(cloud_piece(lambda k: k % ranks == rank)), distributed=True, SelectionArrayName="Painted")
worst, count = same_points("painted selection", serial, split_patch, ("Normals", "BoundaryIndex"))
check(worst < 1e-9 and serial.GetNumberOfPoints() > 1000, "painted selection: differs from the serial patch by %g" % worst)

patch = select(whole, distributed=False)
check(patch.GetNumberOfPoints() > 2000, "the selection gave %d points" % patch.GetNumberOfPoints())
for name, keep in (("interleaved", lambda k: k % ranks == rank),
                   ("uneven", lambda k: ranks == 1 or (rank < ranks - 1 and k % (ranks - 1) == rank))):
    serial = by_id(parameterize(patch, distributed=False).GetOutput(), "UV")
    result = parameterize(split(patch, keep), distributed=True)
    mine_uv = by_id(result.GetOutput(), "UV")
    worst = max((math.dist(uv, serial[k]) for k, uv in mine_uv.items()), default=0.0)
    check(worst < 1e-9, "%s parameterization: UV differ from the serial ones by %g" % (name, worst))
    solved = result.GetOutput().GetFieldData().GetArray("SolvedPointCount")
    check(solved is not None and solved.GetValue(0) < patch.GetNumberOfPoints(), name + ": the simplified subset was not used")

mine = compare("interleaved", lambda k: k % ranks == rank)
# the last rank holds nothing (a reader that does not split gives such pieces)
compare("uneven", lambda k: ranks == 1 or (rank < ranks - 1 and k % (ranks - 1) == rank))
# and a bad piece on one rank fails the update on every rank instead of leaving them waiting
bad = bumpy_patch(lambda k: k % ranks == rank)
if rank == 0:
    bad.GetPointData().RemoveArray("UV")
f = pointdetail.vtkMultilevelBSplineSurface()
f.SetInputData(bad)
f.GlobalWarningDisplayOff()
f.Update()
check(f.GetOutput(0).GetNumberOfPoints() == 0, "a piece without UV on rank 0 did not fail the fit on rank %d" % rank)

for message in failures:
    print("rank %d of %d: FAILED: %s" % (rank, ranks, message), file=sys.stderr)
print("rank %d of %d: %d points, %s" % (rank, ranks, mine, "ok" if not failures else "%d failures" % len(failures)))
sys.stdout.flush()
if failures:
    # an exception, not sys.exit: pvbatch then finalizes MPI and returns non-zero
    raise RuntimeError("%d checks failed on rank %d" % (len(failures), rank))
