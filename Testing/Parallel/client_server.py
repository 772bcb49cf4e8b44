"""ParaView's client driving the pipeline on a pvserver of several MPI ranks: the plugin loaded
on both sides, a cloud read on the server (PointDetailXMLPolyDataReader: an appended file) and spread over the
ranks (PointSetRedistribution), the
stages applied through their proxies, the results fetched and compared with the serial ones
computed here by the Python module (points matched through OriginalIds, 1e-9): the parameters,
the lattice, and the detail mapped back at half its height (which depends on both; mapped at
its full height onto the lattice it was extracted over, any lattice gives back the input).
Run as: pvpython client_server.py PORT PLUGIN RANKS (with `mpirun -np RANKS pvserver` listening)."""

import math
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import Connect, LoadPlugin

port, plugin, ranks = int(sys.argv[1]), sys.argv[2], int(sys.argv[3])
Connect("127.0.0.1", port)  # this machine: a minbase root has no /etc/hosts for "localhost"
connection = servermanager.ActiveConnection
assert connection.GetNumberOfDataPartitions() == ranks, "the server has %d ranks" % connection.GetNumberOfDataPartitions()
LoadPlugin(plugin, remote=True, ns=globals())
LoadPlugin(plugin, remote=False, ns=globals())

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pieces import bumpy_patch, by_id, run  # noqa: E402
import pointdetail  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

# the cloud, with global ids and a vertex per point
cloud = bumpy_patch(lambda k: True, n=110)
cloud.GetPointData().RemoveArray("UV")
cloud.GetPointData().SetGlobalIds(cloud.GetPointData().GetArray("OriginalIds"))
verts = vtkCellArray()
for i in range(cloud.GetNumberOfPoints()):
    verts.InsertNextCell(1)
    verts.InsertCellPoint(i)
cloud.SetVerts(verts)
folder = tempfile.mkdtemp()
path = os.path.join(folder, "cloud.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetInputData(cloud)
writer.SetFileName(path)
writer.Write()

# on the server: read, spread over the ranks, the pipeline through the plugin's proxies
reader = PointDetailXMLPolyDataReader(FileName=path)
spread = PointSetRedistribution(Input=reader)
spread.UpdatePipeline()
pieces = [servermanager.Fetch(spread, r).GetNumberOfPoints() for r in range(ranks)]
assert sum(pieces) == cloud.GetNumberOfPoints() and min(pieces) > 0, "the cloud was not spread: %s" % pieces
selection = PointPatchSelection(Input=spread)
selection.SeedPoint = [0.55, 0.5, 0.0]
selection.Radius = 0.35
parameterization = MeshlessParameterization(Input=selection)
parameterization.SimplifiedPointCount = 800
fit = MultilevelBSplineSurface(Input=parameterization)
fit.NumberOfLevels = 3  # (8 spans: the ripple of the patch stays detail)
extraction = GeometricDetailExtraction(Input=parameterization, Lattice=servermanager.OutputPort(fit, 0))
mapping = GeometricDetailMapping(Input=extraction, Lattice=servermanager.OutputPort(fit, 0))
mapping.DetailScale = 0.5
result = servermanager.Fetch(mapping)
parameters = servermanager.Fetch(parameterization)
server_lattice = servermanager.Fetch(fit, 0, idx=0)

# here, serially, with the module
s = run("vtkPointPatchSelection", cloud, False, SeedPoint=(0.55, 0.5, 0.0), Radius=0.35).GetOutput()
p = run("vtkMeshlessParameterization", s, False, SimplifiedPointCount=800).GetOutput()
lattice = run("vtkMultilevelBSplineSurface", p, False, NumberOfLevels=3).GetOutput(0)
e = run("vtkGeometricDetailExtraction", [p, lattice], False).GetOutput()
expected = run("vtkGeometricDetailMapping", [e, lattice], False, DetailScale=0.5).GetOutput()

uv, want_uv = by_id(parameters, "UV"), by_id(p, "UV")
assert len(uv) == len(want_uv) and max(math.dist(q, want_uv[k]) for k, q in uv.items()) < 1e-9, \
    "the server's parameters differ from the serial ones"
assert server_lattice.GetNumberOfPoints() == lattice.GetNumberOfPoints() > 0, "the lattices' sizes differ"
worst_control = max(math.dist(server_lattice.GetPoint(i), lattice.GetPoint(i)) for i in range(lattice.GetNumberOfPoints()))
assert worst_control < 1e-9, "the server's lattice differs from the serial one by %g" % worst_control

got, want = by_id(result), by_id(expected)
assert len(got) == len(want) == result.GetNumberOfPoints() > 2000, "%d points from the server, %d here" % (len(got), len(want))
worst = max(math.dist(q, want[k]) for k, q in got.items())
assert worst < 1e-9, "the server's result differs from the serial one by %g" % worst
moved = max(math.dist(q, cloud.GetPoint(k)) for k, q in got.items())
assert moved > 1e-3, "the detail at half its height left the points where they were"
print("client-server on %d ranks: %d points (pieces %s), largest difference %.2g" % (ranks, len(got), pieces, worst))
