// PointDetail core: the order of points by position, for breaking ties.
//
// Every choice between equals (which point of a cell stays, where a loop starts, which of two
// equally near neighbours comes first) is made by where the points are, never by their index:
// the same points in another order, or split over other processes, then give the same result.
#pragma once

#include "Types.h"

#include <algorithm>

namespace pointdetail
{

/// True when `a` comes before `b` in the order of x, then y, then z.
inline bool LexicographicallyBefore(const Vector3& a, const Vector3& b)
{
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

} // namespace pointdetail
