// PointDetail core: points at the same place (a mesh read with a point per face corner, scans
// merged): several stages take them as one, the first of them.
#pragma once

#include "Types.h"

#include <vector>

namespace pointdetail
{

/// For every point, the index of the first point (the smallest index) at exactly its position.
std::vector<Index> FirstAtSamePosition(const Points3& points);

} // namespace pointdetail
