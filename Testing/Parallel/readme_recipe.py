"""The README's pvbatch recipe, as printed, on 1, 2 and 4 ranks: the detail it saves is the same
point for point (by OriginalIds), every rank holds a piece, and none is lost. Then the same
recipe on bare scans of the bunny, without cells: a PLY of its vertices alone, the LAS of
../shared/data/scans and an E57 written from it, each on 1, 2 and 4 ranks.

Usage: readme_recipe.py MPIEXEC PVBATCH SHARED_DIR (PV_PLUGIN_CONFIG_FILE names the plugin)."""

import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import pointdetail
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "Common"))
from readme_blocks import block  # noqa: E402

HEADING = "Scans larger than one machine: MPI, pvbatch, pvserver"
mpiexec, pvbatch, shared = sys.argv[1:4]
script = block(HEADING, "python", "PointSetRedistribution")
command = block(HEADING, "sh", "pvbatch script.py").split("#")[0].split()
assert command[:2] == ["mpirun", "-np"] and command[3:] == ["pvbatch", "script.py"], command
saved = re.search(r'SaveData\("([^"]+)"', script).group(1)

# a checkout's place: the recipe's paths are relative to it, ../shared beside it
work = tempfile.mkdtemp()
checkout = os.path.join(work, "main")
os.mkdir(checkout)
os.symlink(os.path.abspath(shared), os.path.join(work, "shared"))
opened = re.search(r'OpenDataFile\("([^"]+)"\)', script).group(1)


def write_script(model, scan_reader=False):
    """The recipe on `model`; a scanner's format opened by the plugin's reader, as the README
    says (ParaView's GDAL reader claims .las too, and OpenDataFile may take it)."""
    text = script.replace(opened, model)
    if scan_reader:
        text = text.replace('OpenDataFile("%s")' % model, 'PointDetailScanReader(FileName="%s")' % model)
    with open(os.path.join(checkout, "script.py"), "w") as out:
        out.write(text)


write_script(opened)


def run(ranks):
    for old in os.listdir(checkout):
        if old not in ("script.py", "scans"):
            path = os.path.join(checkout, old)
            shutil.rmtree(path) if os.path.isdir(path) else os.remove(path)
    # as printed, with the rank count of this run (and root's flags, as the README says)
    line = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + [pvbatch if w == "pvbatch" else w for w in command[3:]]
    result = subprocess.run(line, cwd=checkout, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, "%d ranks: exit %d\n%s\n%s" % (ranks, result.returncode, result.stdout, result.stderr)
    assert "Error" not in result.stderr and "ERROR" not in result.stderr, "%d ranks:\n%s" % (ranks, result.stderr)
    reader = pointdetail.vtkPointDetailXMLPPolyDataReader()
    reader.SetFileName(os.path.join(checkout, saved))
    reader.Update()
    data = reader.GetOutput()
    pieces = reader.GetNumberOfPieces()
    ids = vtk_to_numpy(data.GetPointData().GetArray("OriginalIds"))
    rows = {}
    for row, key in enumerate(ids.tolist()):
        rows.setdefault(key, row)  # a copy of a point on two ranks has its owner's values
    order = sorted(rows)
    take = [rows[k] for k in order]
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)[take]
    detail = vtk_to_numpy(data.GetPointData().GetArray("Detail"))[take]
    counts = []
    for piece in range(pieces):
        one = pointdetail.vtkPointDetailXMLPPolyDataReader()
        one.SetFileName(os.path.join(checkout, saved))
        one.UpdatePiece(piece, pieces, 0)
        counts.append(one.GetOutput().GetNumberOfPoints())
    return order, points, detail, pieces, counts


def compare(name):
    serial = run(1)
    scale = np.linalg.norm(serial[1].max(axis=0) - serial[1].min(axis=0))
    print("%s, 1 rank: %d patch points" % (name, len(serial[0])))
    assert len(serial[0]) > 1000, "%s: the recipe's patch holds %d points" % (name, len(serial[0]))
    for ranks in (2, 4):
        order, points, detail, pieces, counts = run(ranks)
        print("%s, %d ranks: %d patch points, pieces %s" % (name, ranks, len(order), counts))
        assert order == serial[0], "%s, %d ranks: %d patch points, %d on one rank (%d in common)" % (
            name, ranks, len(order), len(serial[0]), len(set(order) & set(serial[0])))
        # (a saved file lists the ranks whose piece is not empty)
        assert pieces >= 2, "%s, %d ranks: the patch is on one rank only (%s)" % (name, ranks, counts)
        worst = np.abs(points - serial[1]).max()
        assert worst < 1e-9 * scale, "%s, %d ranks: points differ by %g" % (name, ranks, worst)
        # (the foot points are found to the last bit: a lattice summed in another order over the
        # ranks moves them by rounding only; the height t is a length, r and s are in the units
        # of the unit square's parameters)
        worst = np.abs(detail[:, 2] - serial[2][:, 2]).max()
        assert worst < 1e-12 * scale, "%s, %d ranks: heights differ by %g" % (name, ranks, worst)
        worst = np.abs(detail[:, :2] - serial[2][:, :2]).max()
        assert worst < 1e-12, "%s, %d ranks: r, s differ by %g" % (name, ranks, worst)
    return serial


compare("the recipe as printed")

# bare scans: points and their fields, no cells
scans = os.path.join(checkout, "scans")
os.mkdir(scans)
las = os.path.join(shared, "data", "scans", "bunny.las")
reader = pointdetail.vtkScanReader()
reader.SetFileName(las)
reader.Update()
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYWriter  # noqa: E402

bare = vtkPolyData()
bare.SetPoints(reader.GetOutput().GetPoints())
ply = vtkPLYWriter()
ply.SetInputData(bare)
ply.SetFileName(os.path.join(scans, "bunny.ply"))
ply.SetFileTypeToBinary()
assert ply.Write() == 1
e57 = pointdetail.vtkScanWriter()
e57.SetInputData(reader.GetOutput())
e57.SetFileName(os.path.join(scans, "bunny.e57"))
assert e57.Write() == 1
for model, scan_reader in ((os.path.join(scans, "bunny.ply"), False), (las, True), (os.path.join(scans, "bunny.e57"), True)):
    write_script(model, scan_reader)
    compare(os.path.basename(model))
print("the README's recipe gives the serial result on 2 and 4 ranks, on a mesh and on bare PLY, LAS and E57 scans")
