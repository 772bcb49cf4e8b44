// PointDetail core, patch selection: the rim of the patch, the points its boundary loop is
// made of.
#pragma once

#include "PatchGraph.h"
#include "PatchNeighborhood.h"
#include "Types.h"

#include <vector>

namespace pointdetail::patch
{

struct Rim
{
  std::vector<char> IsRim;        // per active point
  std::vector<LocalIndex> Points; // the rim points, ascending
};

/// The patch points with a graph neighbour outside the patch, and those on an edge of the
/// sampled surface: their neighbours (their k nearest and those that have them among theirs),
/// seen in their tangent plane, leave an empty sector wider than a right angle. On irregular
/// samplings a few interior points in a thousand show such a sector among their neighbours, none
/// among their neighbours' neighbours; an edge point shows it in both, so both are asked. A
/// point without a normal (all its neighbours coincide) is on the rim only by the first rule.
Rim DetectRim(const Neighborhood& hood, const Graph& graph, const std::vector<char>& inPatch,
  const Points3& patchNormals);

/// The patch point farthest from the rim along the graph within the patch: the polar centre
/// when the seed lies on the rim, and the seed of a marked patch. Throws Error when every patch
/// point lies on the rim.
LocalIndex FarthestFromRim(const Graph& graph, const Neighborhood& hood,
  const std::vector<LocalIndex>& rimPoints, const std::vector<char>& inPatch);

} // namespace pointdetail::patch
