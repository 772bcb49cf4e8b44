// PointDetail core, patch selection: the boundary loop of the patch, its rim put in order by
// polar angle around the polar centre in a planar map.
#pragma once

#include "GeodesicDistance.h"
#include "PatchNeighborhood.h"
#include "Types.h"

#include <vector>

namespace pointdetail::patch
{

/// Everything the boundary loop is built from.
struct LoopInput
{
  const Neighborhood& Hood;
  const std::vector<char>& InPatch;
  const Points3& Normals; // of the patch points, oriented
  const std::vector<LocalIndex>& RimPoints;
  const ShortestPaths& Polar; // the shortest paths from the centre
  LocalIndex Center;
};

struct LoopResult
{
  std::vector<LocalIndex> Loop; // counter-clockwise seen from the normals
  Points2 Tangent;              // the planar map the loop was ordered in
  std::vector<char> InPatch;    // without the points outside the loop
};

/// Orders the rim into the boundary loop in the planar map that suits the patch first (see
/// MapsByFit), in the other when the loop fails in that one, drops the patch points outside the
/// loop, and mends the loop in the local tangent planes (RepairBoundaryLoop). Throws the first
/// map's Error when the patch is not disk-like in either.
LoopResult BuildBoundaryLoop(const LoopInput& in);

} // namespace pointdetail::patch
