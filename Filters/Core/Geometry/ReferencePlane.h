// PointDetail core: the plane of a point set by covariance analysis (principal components).
#pragma once

#include "Types.h"

namespace pointdetail
{

struct ReferencePlane
{
  Vector3 Origin = Vector3::Zero();  // the centroid
  Vector3 Normal = Vector3::UnitZ(); // the direction of least variance
  Vector3 AxisU = Vector3::UnitX();  // of most variance
  Vector3 AxisV = Vector3::UnitY();  // Normal x AxisU

  /// Coordinates of the projection of p in the plane's frame.
  Vector2 Project(const Vector3& p) const
  {
    const Vector3 d = p - this->Origin;
    return Vector2(d.dot(this->AxisU), d.dot(this->AxisV));
  }
};

/// The plane of the points `ids` of `points` (all of them when `ids` is empty). Throws when
/// they span no plane (fewer than three, or all on one line).
ReferencePlane FitReferencePlane(const Points3& points, const IndexList& ids = {});

} // namespace pointdetail
