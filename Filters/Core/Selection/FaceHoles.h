// PointDetail core, patch selection: the holes of a patch that follows faces, a mesh's or those
// of a surface reconstructed through a point cloud (ReconstructSurface).
//
// Besides its loop, the boundary of such a patch's faces can have cycles of four kinds: a gap
// the reconstruction left where the sampling is sparse (which the parameterization closes), a
// hole of the sampled surface, the disk's own rim come round again where the disk wrapped
// around a thin part (a tube, a finger) and met itself, so that its faces are a band, and the
// edge of a gap the front left in a stretched sampling that the neighbours do not see across.
// The points' neighbours tell the first from the others, which the rim then decides
// (GeodesicPatchSelection).
#pragma once

#include "PatchGraph.h"
#include "PatchNeighborhood.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail::patch
{

/// The boundary cycles of `faces` (triangles of the neighbourhood's local points) besides
/// `loop` that are wider than a gap of a random sampling (WiderThanAGap), each in no order.
std::vector<std::vector<LocalIndex>> WideHoles(const Neighborhood& hood,
  const std::vector<std::array<LocalIndex, 3>>& faces, const std::vector<LocalIndex>& loop);

/// Whether the wide `hole` is the geodesic disk's rim come round again: most of its points have
/// a graph neighbour outside the disk `inDisk` (the disk wrapped around a tube, a finger, and
/// its faces are a band). A hole of the surface inside the disk has the disk all round it.
bool IsRimComeRound(
  const Graph& graph, const std::vector<char>& inDisk, const std::vector<LocalIndex>& hole);

/// Whether the wide `hole` is a gap of the reconstruction: most of its points have their
/// neighbours all round (not `isRim`, the rim detection's mark of a patch point on an edge of
/// the sampled surface or beside unselected points) and none outside the geodesic disk `inDisk`.
bool IsReconstructionGap(const Graph& graph, const std::vector<char>& inDisk,
  const std::vector<char>& isRim, const std::vector<LocalIndex>& hole);

} // namespace pointdetail::patch
