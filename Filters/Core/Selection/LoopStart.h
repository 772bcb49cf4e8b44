// PointDetail core: where a closed boundary loop starts.
//
// A loop found by walking a graph starts wherever the walk did, which depends on how the points
// are numbered; the corners of the rectangle, and so the whole parameterization, follow the
// start. Starting at the loop's lowest point (by x, then y, then z) depends on the geometry
// alone.
#pragma once

#include "PositionOrder.h"

#include <algorithm>

namespace pointdetail
{

/// Rotates `loop` (any indices) so that it starts at its lowest point, `position(index)` giving
/// each one's place; the loop's direction is kept.
template <typename Position>
void StartAtLowestPoint(IndexList& loop, Position position)
{
  const auto lowest = std::min_element(loop.begin(), loop.end(),
    [&](Index a, Index b) { return LexicographicallyBefore(position(a), position(b)); });
  std::rotate(loop.begin(), lowest, loop.end());
}

} // namespace pointdetail
