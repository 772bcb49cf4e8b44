// PointDetail core: simplification of a point set to about a target count by grid clustering.
//
// The paper's hybrid scheme parameterizes a simplified subset and embeds the rest. What the
// subset needs is an even spread over the surface, so it keeps one real point per occupied
// cell of a uniform grid (the one nearest the cell's centroid), with the cell size chosen for
// the target count. Linear time, unlike a clustering hierarchy, which matters at 1M points.
#pragma once

#include "ProcessGroup.h"
#include "Types.h"

#include <cstdint>

namespace pointdetail
{

/// About `targetCount` indices of `points`, evenly spread, always including `keep` (for
/// example the boundary loop, which the parameterization needs whole). Sorted, no duplicates.
/// Returns every index when targetCount >= the number of points. `cellSize`, when given,
/// receives the grid's cell size (the subset's spacing).
IndexList SimplifyPoints(
  const Points3& points, Index targetCount, const IndexList& keep, double* cellSize = nullptr);

/// The same over points split across `group`: `keys` number the points across the processes
/// (distinct; the order of the points in one process's set), `keep` and the result are this
/// process's indices. Every process gets the subset the serial call would choose for all the
/// points in key order.
IndexList SimplifyPoints(const Points3& points, const std::vector<std::int64_t>& keys,
  Index targetCount, const IndexList& keep, const ProcessGroup& group, double* cellSize = nullptr);

} // namespace pointdetail
