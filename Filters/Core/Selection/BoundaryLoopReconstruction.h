// PointDetail core, patch selection: the boundary loop of a point-cloud patch as the boundary
// of a surface reconstructed over its rim.
//
// The loop ordered by polar angle (BoundaryLoop) is right wherever the rim is star-shaped round
// the centre in one planar map. Where it is not (a patch over the base of an ear, round a bump,
// where the surface curls over) the map overlaps itself, the loop skips or crosses rim points,
// and the parameterization folds tens or hundreds of triangles there. A surface reconstructed
// through the points (SurfaceReconstruction) has a boundary of its own, the edges one triangle
// uses, which follows the rim however it winds. Only a band of points along the rim is
// reconstructed, so that a patch of a million points costs what its rim costs.
#pragma once

#include "BoundaryLoop.h"
#include "PatchGraph.h"
#include "ProcessGroup.h"
#include "RimDetection.h"

namespace pointdetail::patch
{

/// Graph steps from the rim that the reconstructed band reaches into the patch.
constexpr int ReconstructedBandSteps = 4;

/// Reconstructed triangles with an edge longer than this many point spacings (the mean
/// distance to the k nearest, averaged over their corners) bridge a gap in the patch rather
/// than cover surface.
constexpr double LongestReconstructedEdge = 2.5;

/// At least this fraction of the reconstructed loop's points are rim points (the band's inner
/// edge has none).
constexpr double LoopOnRim = 0.8;

/// Loops shorter than this are left as they are (RepairBoundaryLoop's limit too).
constexpr std::size_t SmallestLoop = 6;

/// Replaces `boundary`'s loop with the outer boundary of the surface reconstructed over the
/// band of patch points within ReconstructedBandSteps graph steps of the rim along the loop
/// (the rim points joined to the loop through rim points; the odd rim point that irregular
/// sampling marks inside the patch would make the band cover it whole): of its boundary
/// cycles (FaceBoundaryLoop), the one with the most rim points. Rim points next to the loop
/// that none of its faces covers lie outside it and leave the patch, with the points that
/// leaves cut off; the loop is mended like the polar one (RepairBoundaryLoop) but for its dips,
/// which are the surface's. The loop is kept as it was, and false returned, when the band spans
/// no volume (a plane, where the polar loop is exact), when the reconstruction fails or no loop
/// bounds it, when the loop found is not nearly all rim (LoopOnRim: it runs along the band's
/// inner edge, where a gap cut the band), jumps across empty space or leaves an edge of the
/// surface inside (DiskLikeness), or when a point of `keep` (the seed, the polar centre) would
/// leave the patch. Over several processes (each with the whole region, as the
/// selection has it) the first process's reconstruction is every process's: the front breaks
/// ties in an order of memory addresses.
bool ReconstructBoundaryLoop(const Neighborhood& hood, const Graph& graph, const Rim& rim,
  const Points3& normals, const std::vector<LocalIndex>& keep, LoopResult& boundary,
  const ProcessGroup& group = ProcessGroup::Single());

} // namespace pointdetail::patch
