// PointDetail core: maps a closed boundary loop onto the sides of a rectangle by chord length
// (Floater & Reimers 2001), between four corner points.
#pragma once

#include "Types.h"

#include <array>

namespace pointdetail
{

struct RectangleBoundary
{
  /// Parameter of each loop point, in loop order.
  Points2 UV;
  /// Positions in the loop of the points mapped to the corners (umin,vmin), (umax,vmin),
  /// (umax,vmax), (umin,vmax), in that order.
  std::array<Index, 4> Corners;
};

/// Positions in the loop of four corners splitting it into arcs of equal length, placed where
/// the loop turns most sharply (so a patch with real corners keeps them; on a smooth disk any
/// placement is as good, and the first is taken).
std::array<Index, 4> ChooseCorners(const Points3& loopPoints, const Vector3& normal);

/// `loopPoints` in order around the patch, counter-clockwise seen from the patch normal.
/// `corners` as returned by ChooseCorners, or given by the user (strictly increasing along the
/// loop, cyclically). `bounds` = (umin, umax, vmin, vmax).
RectangleBoundary MapBoundaryToRectangle(const Points3& loopPoints,
  const std::array<Index, 4>& corners, const std::array<double, 4>& bounds);

} // namespace pointdetail
