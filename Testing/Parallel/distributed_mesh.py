"""A mesh split by its cells (RedistributeDataSet: the points on the pieces' borders are on two
ranks, under one global id) through the selection and the parameterization on the ranks of
pvbatch, fetched and compared with the serial result computed here (OriginalIds, 1e-9).
Run as: mpirun -np N pvbatch distributed_mesh.py PLUGIN"""

import math
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import ExtractSurface, LoadPlugin, OpenDataFile, RedistributeDataSet

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pieces import bumpy_patch, by_id, run  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

# the bumpy square as a triangle mesh, its global ids the point numbers
n = 90
mesh = bumpy_patch(lambda k: True, n=n)
mesh.GetPointData().RemoveArray("UV")
mesh.GetPointData().SetGlobalIds(mesh.GetPointData().GetArray("OriginalIds"))
triangles = vtkCellArray()
for j in range(n - 1):
    for i in range(n - 1):
        a, b, c, d = i + j * n, i + 1 + j * n, i + (j + 1) * n, i + 1 + (j + 1) * n
        for t in ((a, b, d), (a, d, c)):
            triangles.InsertNextCell(3)
            for v in t:
                triangles.InsertCellPoint(v)
mesh.SetPolys(triangles)
path = os.path.join(tempfile.mkdtemp(), "mesh.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetInputData(mesh)
writer.SetFileName(path)
writer.Write()

spread = ExtractSurface(Input=RedistributeDataSet(Input=OpenDataFile(path)))
spread.UpdatePipeline()
pieces = [servermanager.Fetch(spread, r).GetNumberOfPoints() for r in range(ranks)]
assert ranks == 1 or (min(pieces) > 0 and sum(pieces) > mesh.GetNumberOfPoints()), \
    "the mesh was not split by cells (pieces %s)" % pieces
selection = PointPatchSelection(Input=spread, SeedPoint=[0.55, 0.5, 0.0], Radius=0.3)
parameterization = MeshlessParameterization(Input=selection, SimplifiedPointCount=600)
selected = servermanager.Fetch(selection)
parameterized = servermanager.Fetch(parameterization)

serial_selection = run("vtkPointPatchSelection", mesh, False, SeedPoint=(0.55, 0.5, 0.0), Radius=0.3).GetOutput()
serial = run("vtkMeshlessParameterization", serial_selection, False, SimplifiedPointCount=600).GetOutput()
folded = serial.GetFieldData().GetArray("FoldedFacesBefore").GetValue(0)
for what, got, want, name in (("selection", selected, serial_selection, None), ("parameterization", parameterized, serial, "UV")):
    mine, reference = by_id(got, name), by_id(want, name)
    assert got.GetNumberOfPoints() == len(mine) == len(reference), \
        "%s: %d points (%d ids) from the ranks, %d serially" % (what, got.GetNumberOfPoints(), len(mine), len(reference))
    worst = max(math.dist(p, reference[k]) for k, p in mine.items())
    assert worst < 1e-9, "%s differs from the serial one by %g" % (what, worst)
print("mesh split by cells on %d ranks (pieces %s): %d patch points as serially, %d folded faces serially"
      % (ranks, pieces, len(by_id(selected)), folded))
