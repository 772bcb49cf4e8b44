# Shared by the distributed tests (pvbatch --symmetric, one piece per rank): synthetic data cut
# into pieces by id, the filters run serially (no controller) or over the ranks, comparisons of
# the results through OriginalIds, and the report that fails the run.
import math
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

import pointdetail

controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
ranks = controller.GetNumberOfProcesses()
# two ways of cutting n points into pieces
interleaved = lambda k: k % ranks == rank
uneven = lambda k: ranks == 1 or (rank < ranks - 1 and k % (ranks - 1) == rank)  # the last rank empty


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
    """A PointDetail filter on `data` (or a list: one data set per input port), serial (no
    controller) or over the ranks."""
    f = getattr(pointdetail, stage)()
    if not distributed:
        f.SetController(None)
    for name, value in settings.items():
        getattr(f, "Set" + name)(value)
    for port, d in enumerate(data if isinstance(data, list) else [data]):
        f.SetInputData(port, d)
    f.Update()
    return f


def total(count):
    """The sum of `count` over the ranks."""
    mine, everyone = vtkDoubleArray(), vtkDoubleArray()
    mine.InsertNextValue(count)
    controller.AllReduce(mine, everyone, vtkCommunicator.SUM_OP)
    return int(everyone.GetValue(0))


failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def cloud_piece(keep):
    """The bumpy cloud (no parameters), its global ids the point numbers."""
    cloud = bumpy_patch(keep, n=110)
    cloud.GetPointData().RemoveArray("UV")
    cloud.GetPointData().SetGlobalIds(cloud.GetPointData().GetArray("OriginalIds"))
    return cloud


def same_points(name, serial, split, arrays=()):
    """The split result's points (and arrays) are the serial ones of the same ids."""
    reference = {a: by_id(serial, a) for a in arrays}
    points = by_id(serial)
    mine = by_id(split)
    check(all(k in points for k in mine), name + ": points that the serial result does not have")
    check(total(len(mine)) == len(points), "%s: %d points over the ranks, %d serially" % (name, total(len(mine)), len(points)))
    worst = max((math.dist(p, points[k]) for k, p in mine.items() if k in points), default=0.0)
    for a in arrays:
        values = by_id(split, a)
        worst = max([worst] + [math.dist(v, reference[a][k]) for k, v in values.items() if k in reference[a]])
    return worst, len(mine)


def finish(what):
    for message in failures:
        print("rank %d of %d: FAILED: %s" % (rank, ranks, message), file=sys.stderr)
    print("rank %d of %d: %s %s" % (rank, ranks, what, "ok" if not failures else "%d failures" % len(failures)))
    sys.stdout.flush()
    if failures:
        # an exception, not sys.exit: pvbatch then finalizes MPI and returns non-zero
        raise RuntimeError("%d checks failed on rank %d" % (len(failures), rank))
