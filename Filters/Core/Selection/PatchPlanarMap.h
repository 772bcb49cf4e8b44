// PointDetail core, patch selection: the planar maps of the patch the boundary loop is ordered
// in, by polar angle around the polar centre.
#pragma once

#include "GeodesicDistance.h"
#include "PatchNeighborhood.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail::patch
{

constexpr double Pi = 3.14159265358979323846;

enum class PolarMap
{
  // the projection onto the patch's mean tangent plane: robust on bumpy patches, right for
  // height fields over that plane (caps up to a hemisphere)
  Projection,
  // the discrete exponential map (Schmidt et al. 2006): follows patches more curved than a
  // hemisphere, but has a cut behind every bump that deflects the shortest paths, where rim
  // points behind the bump take the angles of its sides
  ExponentialMap
};

/// The z component of the cross product of two vectors of a planar map.
inline double Cross(const Vector2& a, const Vector2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/// The coordinates of every active point in the map, with `centre` at the origin. The
/// projection's plane is normal to the mean of the patch normals; the exponential map carries
/// tangent coordinates and frames down `polar`, the shortest paths from the centre, so it is
/// zero for the points they do not reach.
Points2 MapAroundCenter(const Neighborhood& hood, const std::vector<char>& inPatch,
  const Points3& patchNormals, const ShortestPaths& polar, LocalIndex center, PolarMap map);

/// The maps in the order to try them: the projection first when the patch is a height field
/// over its mean plane (all but a few noisy normals within 75 degrees of their mean), else the
/// exponential map first.
std::array<PolarMap, 2> MapsByFit(const std::vector<char>& inPatch, const Points3& patchNormals);

} // namespace pointdetail::patch
