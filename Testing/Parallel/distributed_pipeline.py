# The pipeline on a patch split over MPI ranks (pvbatch --symmetric) gives the serial results:
# the parameterization (boundary loop and simplified subset gathered and solved on every rank,
# the rest embedded where it is), the base surface fit (its sums added across ranks: every rank
# holds the serial lattice), and the local stages after it (extraction, mapping), compared
# point by point through OriginalIds.
# Run as: mpirun -np N pvbatch --symmetric distributed_pipeline.py
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pieces import *  # noqa: F401,F403 (the shared helpers)


def parameterize(patch, distributed, **settings):
    return run("vtkMeshlessParameterization", patch, distributed, SimplifiedPointCount=800, **settings)


def fit(patch, distributed):
    return run("vtkMultilevelBSplineSurface", patch, distributed, NumberOfLevels=5)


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


def select(cloud, distributed, **settings):
    settings.setdefault("SeedPoint", (0.55, 0.5, 0.0))
    settings.setdefault("Radius", 0.35)
    return run("vtkPointPatchSelection", cloud, distributed, **settings).GetOutput()


# the selection: a geodesic disk on the cloud split over the ranks (its loop the reconstructed
# rim's, and the polar one), and a marked region
whole = cloud_piece(lambda k: True)
for name, keep in (("interleaved", interleaved), ("blocks", lambda k: k * ranks // (110 * 110) == rank),
                   ("uneven", uneven)):
    serial = select(whole, distributed=False)
    split_patch = select(cloud_piece(keep), distributed=True)
    worst, count = same_points(name + " selection", serial, split_patch, ("Normals", "GeodesicDistance", "BoundaryIndex"))
    check(worst < 1e-9, "%s selection: differs from the serial patch by %g" % (name, worst))
    polar = select(cloud_piece(keep), distributed=True, ReconstructBoundary=False)
    worst, count = same_points(name + " polar selection", select(whole, distributed=False, ReconstructBoundary=False), polar,
                               ("Normals", "GeodesicDistance", "BoundaryIndex"))
    check(worst < 1e-9, "%s polar selection: differs from the serial patch by %g" % (name, worst))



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
split_patch = select(painted(cloud_piece(interleaved)), distributed=True, SelectionArrayName="Painted")
worst, count = same_points("painted selection", serial, split_patch, ("Normals", "BoundaryIndex"))
check(worst < 1e-9 and serial.GetNumberOfPoints() > 1000, "painted selection: differs from the serial patch by %g" % worst)

# the cloud's patch following the surface reconstructed through it, selected and parameterized
# over the ranks (faces joining several ranks' points in FaceCornerIds), gives the serial UV
serial_patch = select(whole, distributed=False)
check(serial_patch.GetFieldData().GetArray("SurfaceReconstructed").GetValue(0) == 1, "the surface was not reconstructed")
serial = by_id(parameterize(serial_patch, False).GetOutput(), "UV")
for name, keep in (("interleaved", interleaved), ("uneven", uneven)):
    split_patch = select(cloud_piece(keep), distributed=True)
    across = split_patch.GetFieldData().GetArray("FaceCornerIds")
    check(ranks == 1 or name == "uneven" or total(across.GetNumberOfTuples() if across else 0) > 0,
          name + ": no face joins the ranks' points")  # (uneven on two ranks: all on one)
    result = parameterize(split_patch, True)
    worst = max((math.dist(uv, serial[k]) for k, uv in by_id(result.GetOutput(), "UV").items()), default=0.0)
    check(worst < 1e-9, "%s reconstructed parameterization: UV differ from the serial ones by %g" % (name, worst))
    solved = result.GetOutput().GetFieldData().GetArray("SolvedOverFaces")
    check(solved is not None and solved.GetValue(0) == 1, name + ": not solved over the reconstructed faces")

# the polar loop over eight neighbours (the reconstructed rim's leaves nothing folded here) and
# the meshless solve alone over five neighbours each (solved over the points' own triangles, or
# over eight neighbours, nothing folds): a fold-over for the distributed untangling to undo; then
# the solve over the triangles, alike on every rank
patch = select(whole, distributed=False, ReconstructBoundary=False, ReconstructSurface=False, NumberOfNeighbors=8)
check(patch.GetNumberOfPoints() > 2000, "the selection gave %d points" % patch.GetNumberOfPoints())
for name, keep in (("interleaved", interleaved), ("uneven", uneven)):
    for over_triangles in (False, True):
        serial = by_id(parameterize(patch, False, SolveOverTriangulation=over_triangles,
                                    NumberOfNeighbors=5).GetOutput(), "UV")
        result = parameterize(split(patch, keep), True, SolveOverTriangulation=over_triangles, NumberOfNeighbors=5)
        mine_uv = by_id(result.GetOutput(), "UV")
        worst = max((math.dist(uv, serial[k]) for k, uv in mine_uv.items()), default=0.0)
        check(worst < 1e-9, "%s parameterization (over its triangles: %s): UV differ from the serial ones by %g"
              % (name, over_triangles, worst))
        fd = result.GetOutput().GetFieldData()
        if over_triangles:
            check(fd.GetArray("SolvedOverTriangulation").GetValue(0) == 1, name + ": not solved over the triangles")
        else:
            check(fd.GetArray("FoldedFacesBefore").GetValue(0) > 0 and fd.GetArray("FoldedFacesAfter").GetValue(0) == 0,
                  name + ": the patch was meant to have fold-overs to undo, and none left")
    # the fit on the simplified subset (its mask absent from an empty piece)
    serial_fit = run("vtkMultilevelBSplineSurface", parameterize(patch, distributed=False, NumberOfNeighbors=5).GetOutput(), False,
                     FitOnSimplifiedSubset=True, NumberOfLevels=4).GetOutput(0)
    split_fit = run("vtkMultilevelBSplineSurface", result.GetOutput(), True, FitOnSimplifiedSubset=True,
                    NumberOfLevels=4).GetOutput(0)
    worst = max((math.dist(serial_fit.GetPoint(i), split_fit.GetPoint(i)) for i in range(serial_fit.GetNumberOfPoints())),
                default=float("inf")) if split_fit.GetNumberOfPoints() == serial_fit.GetNumberOfPoints() else float("inf")
    check(worst < 1e-9, "%s: the fit on the simplified subset differs by %g" % (name, worst))
    solved = result.GetOutput().GetFieldData().GetArray("SolvedPointCount")
    check(solved is not None and solved.GetValue(0) < patch.GetNumberOfPoints(), name + ": the simplified subset was not used")

compare("interleaved", interleaved)
compare("uneven", uneven)  # the last rank holds nothing (a reader that does not split gives such pieces)
# and a bad piece on one rank fails the update on every rank instead of leaving them waiting
bad = bumpy_patch(interleaved)
if rank == 0:
    bad.GetPointData().RemoveArray("UV")
f = pointdetail.vtkMultilevelBSplineSurface()
f.SetInputData(bad)
f.GlobalWarningDisplayOff()
f.Update()
check(f.GetOutput(0).GetNumberOfPoints() == 0, "a piece without UV on rank 0 did not fail the fit on rank %d" % rank)

finish("pipeline")
