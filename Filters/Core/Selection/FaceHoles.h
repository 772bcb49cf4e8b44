// PointDetail core, patch selection: the holes of a point cloud's patch that follows the faces of
// a surface reconstructed through it (ReconstructSurface).
//
// Besides its loop, the boundary of such a patch's faces can have cycles of three kinds: a gap
// the reconstruction left where the sampling is sparse (a few spacings across, which the
// parameterization closes), a hole of the sampled surface, and the disk's own rim come round
// again where the disk wrapped around a thin part (a tube, a finger) and met itself, so that
// its faces are a band. The faces cannot tell the last two from a wide gap the reconstruction
// left in a stretched sampling, so the rim decides those patches (GeodesicPatchSelection).
#pragma once

#include "PatchNeighbourhood.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail::patch
{

/// Whether `faces` (triangles of the neighbourhood's local points) have a boundary cycle besides
/// `loop` that is wider than a gap of a random sampling (WiderThanAGap).
bool HasWideHole(const Neighbourhood& hood, const std::vector<std::array<LocalIndex, 3>>& faces,
  const std::vector<LocalIndex>& loop);

} // namespace pointdetail::patch
