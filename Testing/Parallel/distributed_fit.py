# The base surface fitted on a patch split over MPI ranks (pvbatch --symmetric) is the serial
# fit's: every rank holds the same lattice, equal to the one fitted on all the points in one
# process, and the stages after it (extraction, mapping) run on each rank's own points.
# Run as: mpirun -np N pvbatch --symmetric distributed_fit.py
import math
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkParallelCore import vtkMultiProcessController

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


def fit(patch, distributed):
    f = pointdetail.vtkMultilevelBSplineSurface()
    if not distributed:
        f.SetController(None)
    f.SetNumberOfLevels(5)
    f.SetInputData(patch)
    f.Update()
    return f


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
    # extraction and mapping are local: the round trip on this rank's points
    if piece.GetNumberOfPoints() > 0:
        extraction = pointdetail.vtkGeometricDetailExtraction()
        extraction.SetInputData(piece)
        extraction.SetLatticeConnection(split.GetOutputPort(0))
        mapping = pointdetail.vtkGeometricDetailMapping()
        mapping.SetInputConnection(extraction.GetOutputPort())
        mapping.SetLatticeConnection(split.GetOutputPort(0))
        mapping.Update()
        out = mapping.GetOutput()
        worst = max(math.dist(out.GetPoint(i), piece.GetPoint(i)) for i in range(piece.GetNumberOfPoints()))
        check(worst < 1e-9 * diagonal, "%s: the round trip on rank %d is off by %g" % (name, rank, worst / diagonal))
    return piece.GetNumberOfPoints()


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
