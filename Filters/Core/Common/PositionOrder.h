// PointDetail core: the order of points by position, for breaking ties (and the key of an edge,
// which the mesh stages share).
//
// Every choice between equals (which point of a cell stays, where a loop starts, which of two
// equally near neighbours comes first) is made by where the points are, never by their index:
// the same points in another order, or split over other processes, then give the same result.
#pragma once

#include "Types.h"

#include <algorithm>
#include <cstdint>

namespace pointdetail
{

/// True when `a` comes before `b` in the order of x, then y, then z.
inline bool LexicographicallyBefore(const Vector3& a, const Vector3& b)
{
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

/// Point a before point b of `points`: by position, coincident points by index.
inline bool LowerByPosition(const Points3& points, Index a, Index b)
{
  const Vector3& p = points[static_cast<std::size_t>(a)];
  const Vector3& q = points[static_cast<std::size_t>(b)];
  return p != q ? LexicographicallyBefore(p, q) : a < b;
}

/// `a` nearer to `from` than `b`, equally near ones by position.
inline bool NearerByPosition(const Vector3& from, const Vector3& a, const Vector3& b)
{
  const double da = (a - from).squaredNorm(), db = (b - from).squaredNorm();
  return da != db ? da < db : LexicographicallyBefore(a, b);
}

/// Morton's key of a cell (x, y, z below 2^21): the bits of the three interleaved, x lowest. Cells
/// in the order of their keys follow a Z-order curve, which keeps neighbours close.
inline std::uint64_t MortonKey(std::uint64_t x, std::uint64_t y, std::uint64_t z)
{
  auto spread = [](std::uint64_t v) { // 21 bits to every third of 63
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffull;
    v = (v | v << 16) & 0x1f0000ff0000ffull;
    v = (v | v << 8) & 0x100f00f00f00f00full;
    v = (v | v << 4) & 0x10c30c30c30c30c3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
  };
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

/// The key of the undirected edge between two point indices (below 2^32).
inline std::uint64_t EdgeKey(Index a, Index b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
    static_cast<std::uint64_t>(std::max(a, b));
}

/// Triangles (of point indices) each turned to start at its lowest corner by position, winding
/// kept, and sorted by their corners' positions: an order of the geometry alone.
template <typename Triangles>
void SortTrianglesByPosition(const Points3& points, Triangles& triangles)
{
  for (auto& t : triangles)
  {
    std::rotate(t.begin(),
      std::min_element(
        t.begin(), t.end(), [&](Index a, Index b) { return LowerByPosition(points, a, b); }),
      t.end());
  }
  std::sort(triangles.begin(), triangles.end(), [&](const auto& s, const auto& t) {
    for (std::size_t k = 0; k < 3; ++k)
    {
      if (s[k] != t[k])
      {
        return LowerByPosition(points, s[k], t[k]);
      }
    }
    return false;
  });
}

} // namespace pointdetail
