# The editing and transfer filters on patches split over MPI ranks (pvbatch --symmetric) give
# the serial results: the lattice operators (sculpt, twist, stretch, direct FFD: their lattice,
# stroke and constraints given on rank 0 only, as a reader that does not split would), the blend, the transfer, the mix, the paste and the
# resampling (which gather the patches they need whole), compared through OriginalIds.
# Run as: mpirun -np N pvbatch --symmetric distributed_editing.py
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pieces import *  # noqa: F401,F403 (the shared helpers)


def stage(name, inputs, distributed, **settings):
    """The outputs of filter `name` with input port k = inputs[k]."""
    f = run(name, inputs, distributed, **settings)
    return [f.GetOutput(k) for k in range(f.GetNumberOfOutputPorts())]


def on_rank0(data):
    """`data` on rank 0, nothing elsewhere."""
    return data if rank == 0 else vtkPolyData()


def largest_difference(a, b):
    if a.GetNumberOfPoints() != b.GetNumberOfPoints() or a.GetNumberOfPoints() == 0:
        return float("inf")
    return max(math.dist(a.GetPoint(i), b.GetPoint(i)) for i in range(a.GetNumberOfPoints()))


def rows_as_ids(output, ids_from):
    """The output's rows named by the OriginalIds of the input they follow (row i = input row i)."""
    ids = ids_from.GetPointData().GetArray("OriginalIds")
    return {ids.GetValue(i): output.GetPoint(i) for i in range(output.GetNumberOfPoints())}


def compare_rows(name, serial, serial_input, split_output, split_input):
    reference = rows_as_ids(serial, serial_input)
    mine = rows_as_ids(split_output, split_input)
    check(split_output.GetNumberOfPoints() == split_input.GetNumberOfPoints(), name + ": one output point per input point")
    check(total(len(mine)) == len(reference), "%s: %d points over the ranks, %d serially" % (name, total(len(mine)), len(reference)))
    worst = max((math.dist(p, reference[k]) for k, p in mine.items()), default=0.0)
    check(worst < 1e-9, "%s: differs from the serial result by %g" % (name, worst))


def patch_at(seed, radius):
    """A parameterized patch of the bumpy cloud, serially (every rank holds it whole)."""
    selected = run("vtkPointPatchSelection", cloud_piece(lambda k: True), False, SeedPoint=seed, Radius=radius)
    return run("vtkMeshlessParameterization", selected.GetOutput(), False).GetOutput()


target = patch_at((0.55, 0.5, 0.0), 0.35)
lattice = run("vtkMultilevelBSplineSurface", target, False, NumberOfLevels=4).GetOutput(0)
detail = stage("vtkGeometricDetailExtraction", [target, lattice], False)[0]

# the lattice operators: the lattice and the stroke on rank 0 only
stroke = vtkPolyData()
stroke_points = vtkPoints()
for t in range(9):
    stroke_points.InsertNextPoint(0.35 + 0.05 * t, 0.5, 0.1)
stroke.SetPoints(stroke_points)
serial_sculpt = stage("vtkBaseSurfaceSculpt", [lattice, stroke], False, Strength=0.05, Width=0.2)[0]
split_sculpt = stage("vtkBaseSurfaceSculpt", [on_rank0(lattice), on_rank0(stroke)], True, Strength=0.05, Width=0.2)[0]
check(largest_difference(serial_sculpt, split_sculpt) < 1e-12, "sculpt: the lattice differs on rank %d" % rank)
check(largest_difference(serial_sculpt, lattice) > 1e-3, "sculpt: the stroke did not bend the surface")
twist = dict(HandlePoint=(0.55, 0.5, 0.1), Angle=40.0, Radius=0.25)
serial_twist = stage("vtkBaseSurfaceTwist", [serial_sculpt], False, **twist)[0]
split_twist = stage("vtkBaseSurfaceTwist", [on_rank0(split_sculpt)], True, **twist)[0]
check(largest_difference(serial_twist, split_twist) < 1e-12, "twist: the lattice differs on rank %d" % rank)

stretch = dict(HandlePoint=(0.5, 0.55, 0.1), Move=(0.0, 0.02, 0.05), Radius=0.2)
serial_stretch = stage("vtkBaseSurfaceStretch", [lattice], False, **stretch)[0]
split_stretch = stage("vtkBaseSurfaceStretch", [on_rank0(lattice)], True, **stretch)[0]
check(largest_difference(serial_stretch, split_stretch) < 1e-12, "stretch: the lattice differs on rank %d" % rank)
# direct FFD: three patch points moved, the constraints on rank 0 only
constraints = vtkPolyData()
constraint_points = vtkPoints()
constraint_uv = vtkDoubleArray()
constraint_uv.SetName("UV")
constraint_uv.SetNumberOfComponents(2)
for i in (100, 2000, 3000):
    x, y, z = target.GetPoint(i)
    constraint_points.InsertNextPoint(x, y, z + 0.02)
    constraint_uv.InsertNextTuple(target.GetPointData().GetArray("UV").GetTuple(i))
constraints.SetPoints(constraint_points)
constraints.GetPointData().AddArray(constraint_uv)
serial_ffd = stage("vtkBaseSurfaceDirectFFD", [lattice, constraints], False)[0]
split_ffd = stage("vtkBaseSurfaceDirectFFD", [on_rank0(lattice), on_rank0(constraints)], True)[0]
check(largest_difference(serial_ffd, split_ffd) < 1e-12, "direct FFD: the lattice differs on rank %d" % rank)
check(largest_difference(serial_ffd, lattice) > 1e-3, "direct FFD: the constraints did not move the surface")

# the detail mapped onto the edited lattice, each rank its own points
for name, keep in (("interleaved", interleaved), ("uneven", uneven)):
    serial = stage("vtkGeometricDetailMapping", [detail, serial_twist], False)[0]
    mine = split(detail, keep)
    split_map = stage("vtkGeometricDetailMapping", [mine, on_rank0(split_twist)], True)[0]
    worst, _ = same_points(name + " mapping", serial, split_map, ("Normals",))
    check(worst < 1e-9, "%s mapping: differs from the serial one by %g" % (name, worst))

# the blend: the detail blended in, split too, is gathered by the filter
boosted = vtkPolyData()
boosted.DeepCopy(detail)
d = boosted.GetPointData().GetArray("Detail")
for i in range(d.GetNumberOfTuples()):
    d.SetTuple3(i, *(1.5 * x for x in d.GetTuple3(i)))
serial = stage("vtkGeometricDetailBlend", [detail, boosted, lattice], False)[0]
split_blend = stage("vtkGeometricDetailBlend", [split(detail, interleaved), split(boosted, uneven), on_rank0(lattice)], True)[0]
worst, _ = same_points("blend", serial, split_blend, ("BlendWeight", "Detail"))
check(worst < 1e-9, "blend: differs from the serial one by %g" % worst)

# the transfer and the mix: both patches split, gathered by the filters
source = patch_at((0.3, 0.35, 0.0), 0.2)
serial = stage("vtkGeometricDetailTransfer", [source, target], False, NumberOfLevels=3, UseBelt=True)
mine = split(source, interleaved)
split_transfer = stage("vtkGeometricDetailTransfer", [mine, split(target, uneven)], True, NumberOfLevels=3, UseBelt=True)
compare_rows("transfer", serial[0], source, split_transfer[0], mine)
check(largest_difference(serial[1], split_transfer[1]) < 1e-12, "transfer: the target's lattice differs")
second = patch_at((0.7, 0.65, 0.0), 0.2)
serial = stage("vtkGeometricDetailMix", [target, source, second], False, NumberOfLevels=3, Weight=0.3)
mine = split(target, interleaved)
split_mix = stage("vtkGeometricDetailMix", [mine, split(source, uneven), split(second, interleaved)], True,
                  NumberOfLevels=3, Weight=0.3)
compare_rows("mix", serial[0], target, split_mix[0], mine)

# the paste: a small piece of the cloud lifted over the patch; the host keeps its own points
piece = run("vtkPointPatchSelection", cloud_piece(lambda k: True), False, SeedPoint=(0.45, 0.55, 0.0), Radius=0.08).GetOutput()
moved = vtkPoints()
for i in range(piece.GetNumberOfPoints()):
    x, y, z = piece.GetPoint(i)
    moved.InsertNextPoint(x, y, z + 0.01)
piece.SetPoints(moved)
serial = stage("vtkPatchPaste", [piece, detail, lattice], False)
mine = split(piece, interleaved)
split_paste = stage("vtkPatchPaste", [mine, split(detail, uneven), on_rank0(lattice)], True)
compare_rows("paste", serial[0], piece, split_paste[0], mine)
worst, _ = same_points("paste host", serial[1], split_paste[1])
check(worst < 1e-9, "paste: the host without the covered points differs by %g" % worst)
check(serial[1].GetNumberOfPoints() < detail.GetNumberOfPoints(), "paste: no host point was covered")

# the resampling after a strong stretch: the points kept and the samples inserted, over all ranks
stretched = stage("vtkBaseSurfaceStretch", [lattice], False, HandlePoint=(0.55, 0.5, 0.1), Move=(0.0, 0.0, 0.25), Radius=0.2)[0]
serial = stage("vtkDetailResample", [detail, lattice, stretched], False)[0]
split_resample = stage("vtkDetailResample", [split(detail, interleaved), on_rank0(lattice), on_rank0(stretched)], True)[0]
mine_points, everyone = vtkDoubleArray(), vtkDoubleArray()
mine_points.SetNumberOfComponents(3)
for i in range(split_resample.GetNumberOfPoints()):
    mine_points.InsertNextTuple3(*split_resample.GetPoint(i))
controller.AllGatherV(mine_points, everyone)
gathered = sorted(tuple(round(c, 9) for c in everyone.GetTuple3(i)) for i in range(everyone.GetNumberOfTuples()))
reference = sorted(tuple(round(c, 9) for c in serial.GetPoint(i)) for i in range(serial.GetNumberOfPoints()))
check(len(gathered) == len(reference) and len(reference) > detail.GetNumberOfPoints(),
      "resample: %d points over the ranks, %d serially (%d before)" % (len(gathered), len(reference), detail.GetNumberOfPoints()))
worst = max((math.dist(a, b) for a, b in zip(gathered, reference)), default=0.0)
check(worst < 1e-8, "resample: the points differ from the serial ones by %g" % worst)
# the kept points name their row of this rank's input
ids = split_resample.GetPointData().GetArray("InputIds")
out_ids = split_resample.GetPointData().GetArray("OriginalIds")
mine = split(detail, interleaved)
in_ids = mine.GetPointData().GetArray("OriginalIds")
kept = [i for i in range(split_resample.GetNumberOfPoints()) if ids.GetValue(i) >= 0]
check(total(len(kept)) == detail.GetNumberOfPoints(), "resample: the kept points over the ranks are not the input")
check(all(ids.GetValue(i) < mine.GetNumberOfPoints() and out_ids.GetValue(i) == in_ids.GetValue(ids.GetValue(i))
          for i in kept), "resample: InputIds do not name this rank's input rows")

finish("editing")
