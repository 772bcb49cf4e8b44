# What a patch split over MPI ranks refuses, and that every rank refuses it together (none left
# waiting in a collective step, none computing without the others): numbers that repeat or are
# negative (the parameterization matches points across ranks by OriginalIds), a piece without
# normals, and a rank whose piece file cannot be read (vtkPointDetailXMLPPolyDataReader).
# Run as: mpirun -np N pvbatch --symmetric distributed_refusals.py
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pieces import *  # noqa: F401,F403 (the shared helpers)

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkIOParallelXML import vtkXMLPPolyDataWriter


class Errors:
    """The error messages a VTK object says (instead of the output window)."""

    def __init__(self, obj):
        self.messages = []

        @calldata_type(VTK_STRING)
        def said(caller, event, message):
            self.messages.append(message)

        obj.AddObserver("ErrorEvent", said)

    def said(self, text):
        return any(text in m for m in self.messages)


def refused_everywhere(name, stage, piece, here, elsewhere, **settings):
    """`stage` on the ranks' pieces fails on every rank: the rank whose piece is bad (`here` is
    true there) says `here`'s text, the others `elsewhere`."""
    f = getattr(pointdetail, stage)()
    for key, value in settings.items():
        getattr(f, "Set" + key)(value)
    errors = Errors(f)
    f.SetInputData(piece)
    f.Update()
    check(total(f.GetOutput().GetNumberOfPoints()) == 0, "%s: the update gave points" % name)
    bad = total(1 if here[0] else 0) > 0
    check(bad, name + ": no rank had the bad piece (the test is wrong)")
    expected = here[1] if here[0] else elsewhere
    check(errors.said(expected), "%s: rank %d said %r, not %r" % (name, rank, errors.messages, expected))


patch = run("vtkPointPatchSelection", cloud_piece(lambda k: True), False,
            SeedPoint=(0.55, 0.5, 0.0), Radius=0.35).GetOutput()
check(patch.GetNumberOfPoints() > 2000, "the selection gave %d points" % patch.GetNumberOfPoints())
all_ids = sorted(by_id(patch))
if ranks > 1:
    # a negative number on the last rank
    piece = split(patch, interleaved)
    last = rank == ranks - 1
    if last:
        piece.GetPointData().GetArray("OriginalIds").SetValue(0, -3)
    refused_everywhere("negative id", "vtkMeshlessParameterization", piece, (last, "non-negative"),
                       "another process could not read its piece of the patch")

    # the smallest number of the patch, held again by the rank after its owner
    piece = split(patch, interleaved)
    owner = all_ids[0] % ranks
    again = rank == (owner + 1) % ranks
    if again:
        piece.GetPointData().GetArray("OriginalIds").SetValue(0, all_ids[0])
    refused_everywhere("repeated id", "vtkMeshlessParameterization", piece, (True, "have the same OriginalIds"),
                       "")

    # a piece without normals on the first rank
    piece = split(patch, interleaved)
    if rank == 0:
        piece.GetPointData().RemoveArray("Normals")
    refused_everywhere("no normals", "vtkMeshlessParameterization", piece, (rank == 0, "needs its normals"),
                       "another process could not read its piece of the patch")

# the cloud written as one piece a rank, the last rank's piece file broken: read back, the
# selection fails on every rank; whole again, it reads every point
folder = os.path.join(os.getcwd(), "refusals-%d" % ranks)
if rank == 0:
    os.makedirs(folder, exist_ok=True)
controller.Barrier()
writer = vtkXMLPPolyDataWriter()
writer.SetFileName(os.path.join(folder, "cloud.pvtp"))
writer.SetNumberOfPieces(ranks)
writer.SetStartPiece(rank)
writer.SetEndPiece(rank)
writer.SetInputData(cloud_piece(interleaved))
writer.SetDataModeToAscii()
writer.Write()
controller.Barrier()
piece_file = os.path.join(folder, "cloud_%d.vtp" % (ranks - 1))
with open(piece_file) as file:
    good = file.read()
controller.Barrier()
if rank == ranks - 1:
    with open(piece_file, "w") as file:
        file.write(good[: len(good) // 2])  # truncated
controller.Barrier()


def selection_of_file(name="cloud.pvtp"):
    reader = pointdetail.vtkPointDetailXMLPPolyDataReader()
    reader.SetFileName(os.path.join(folder, name))
    reader_errors = Errors(reader)
    select = pointdetail.vtkPointPatchSelection()
    select.SetInputConnection(reader.GetOutputPort())
    select.SetSeedPoint(0.55, 0.5, 0.0)
    select.SetRadius(0.35)
    errors = Errors(select)
    select.UpdatePiece(rank, ranks, 0)
    return select.GetOutput(), reader_errors, errors


selected, reader_errors, errors = selection_of_file()
mine_bad = rank == ranks - 1
check(total(selected.GetNumberOfPoints()) == 0, "a broken piece file: the selection gave points")
check(reader_errors.said("cannot read") == mine_bad,
      "rank %d: the reader said %r" % (rank, reader_errors.messages))
expected = "this process could not read" if mine_bad else "another process could not read"
check(errors.said(expected), "rank %d: the selection said %r, not %r" % (rank, errors.messages, expected))
controller.Barrier()
if rank == ranks - 1:
    with open(piece_file, "w") as file:
        file.write(good)
controller.Barrier()
selected, reader_errors, errors = selection_of_file()
check(not reader_errors.messages and not errors.messages, "rank %d: the whole file gave %r" % (rank, reader_errors.messages + errors.messages))
check(total(selected.GetNumberOfPoints()) == patch.GetNumberOfPoints(),
      "the whole file: %d points selected over the ranks, %d serially" % (total(selected.GetNumberOfPoints()), patch.GetNumberOfPoints()))

# the summary file missing on the last rank alone: that rank's reader fails (VTK's would stop
# its pipeline there and leave the others waiting), the selection fails on every rank
selected, reader_errors, errors = selection_of_file("cloud.pvtp" if rank < ranks - 1 else "missing.pvtp")
check(total(selected.GetNumberOfPoints()) == 0, "a missing summary file: the selection gave points")
check(reader_errors.said("cannot read the summary file") == mine_bad,
      "rank %d: the reader said %r" % (rank, reader_errors.messages))
check(errors.said(expected), "rank %d: the selection said %r, not %r" % (rank, errors.messages, expected))

finish("refusals")
