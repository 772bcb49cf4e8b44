"""Loads the PointDetail plugin in pvpython and runs every filter through ParaView's proxies
on a real scan: select, parameterize, fit, extract, map (onto an edited lattice), blend."""

import os
import sys

from paraview import servermanager
from paraview.simple import (
    BaseSurfaceDirectFFD,
    GeometricDetailBlend,
    GeometricDetailExtraction,
    GeometricDetailMapping,
    LoadDistributedPlugin,
    LoadPlugin,
    MaskPoints,
    MeshlessParameterization,
    MultilevelBSplineSurface,
    OpenDataFile,
    PointPatchSelection,
)

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())
# the plugin list names it too (PV_PLUGIN_CONFIG_FILE), as an installed one would be
LoadDistributedPlugin("PointDetail", remote=False, ns=globals())

model_path = os.path.join(os.environ["POINTDETAIL_SHARED_DATA_DIR"], "homer.obj")
model = OpenDataFile(model_path)
model.UpdatePipeline()
bounds = model.GetDataInformation().GetBounds()
diagonal = sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)) ** 0.5
info = servermanager.Fetch(model)
seed = info.GetPoint(info.GetNumberOfPoints() // 2)

selection = PointPatchSelection(Input=model)
selection.SeedPoint = list(seed)
selection.Radius = 0.15 * diagonal
parameterization = MeshlessParameterization(Input=selection)
parameterization.SimplifiedPointCount = 300
fit = MultilevelBSplineSurface(Input=parameterization)
fit.NumberOfLevels = 4
extraction = GeometricDetailExtraction(Input=parameterization, Lattice=servermanager.OutputPort(fit, 0))
mapping = GeometricDetailMapping(Input=extraction, Lattice=servermanager.OutputPort(fit, 0))
blend = GeometricDetailBlend(Input=extraction, SourceDetail=extraction, Lattice=servermanager.OutputPort(fit, 0))

# a few patch points as direct FFD targets: each surface point at its UV sent to the scan point
targets = MaskPoints(Input=parameterization)
targets.OnRatio = 97
targets.MaximumNumberofPoints = 8
targets.GenerateVertices = 1
ffd = BaseSurfaceDirectFFD(Input=servermanager.OutputPort(fit, 0), Constraints=targets)

for proxy in (selection, parameterization, fit, extraction, mapping, blend, ffd):
    proxy.UpdatePipeline()

patch = servermanager.Fetch(selection)
mapped = servermanager.Fetch(mapping)
blended = servermanager.Fetch(blend)
n = patch.GetNumberOfPoints()
assert n > 100, n
assert mapped.GetNumberOfPoints() == n
worst = max(
    sum((a - b) ** 2 for a, b in zip(patch.GetPoint(i), mapped.GetPoint(i))) ** 0.5 for i in range(n)
)
assert worst < 1e-9 * diagonal, worst
# blending a detail with itself changes nothing
worst_blend = max(
    sum((a - b) ** 2 for a, b in zip(patch.GetPoint(i), blended.GetPoint(i))) ** 0.5 for i in range(n)
)
assert worst_blend < 1e-9 * diagonal, worst_blend
for name in ("UV", "Detail", "OriginalIds", "BoundaryIndex"):
    assert mapped.GetPointData().GetArray(name) is not None, name
ffd_error = servermanager.Fetch(ffd).GetFieldData().GetArray("MaximumConstraintError").GetValue(0)
assert ffd_error < 1e-9 * diagonal, ffd_error
print("plugin OK:", n, "points, round trip", worst / diagonal)
