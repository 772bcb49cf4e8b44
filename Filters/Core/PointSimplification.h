// PointDetail core: simplification of a point set to about a target count by grid clustering.
//
// The paper's hybrid scheme parameterizes a simplified subset and embeds the rest. What the
// subset needs is an even spread over the surface, so it keeps one real point per occupied
// cell of a uniform grid (the one nearest the cell's centroid), with the cell size chosen for
// the target count. Linear time, unlike a clustering hierarchy, which matters at 1M points.
#pragma once

#include "Types.h"

namespace pointdetail
{

/// About `targetCount` indices of `points`, evenly spread, always including `keep` (for
/// example the boundary loop, which the parameterization needs whole). Sorted, no duplicates.
/// Returns every index when targetCount >= the number of points. `cellSize`, when given,
/// receives the grid's cell size (the subset's spacing).
IndexList SimplifyPoints(
  const Points3& points, Index targetCount, const IndexList& keep, double* cellSize = nullptr);

} // namespace pointdetail
