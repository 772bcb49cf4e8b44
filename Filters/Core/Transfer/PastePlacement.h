// PointDetail core: where a patch cut from one surface lands on another (cut and paste, Xiao
// et al. 2007, section 4), before the paste itself (PatchPaste) finds what it covers.
//
// The patch leaves its model along its rim: the rim's plane (covariance analysis) is where it
// met the rest of its surface, with the normal on the side its points face. That plane is laid
// on the tangent plane of the target at the target point (the rim's centroid onto the point,
// the normal onto the target's normal), turned by an angle about the target's normal, and the
// patch scaled about the point.
#pragma once

#include "Types.h"

#include <Eigen/Core>

namespace pointdetail
{

/// A rigid motion with a uniform scale: p -> To + Scale * Rotation * (p - From).
struct PastePlacement
{
  Eigen::Matrix3d Rotation = Eigen::Matrix3d::Identity();
  Vector3 From = Vector3::Zero();
  Vector3 To = Vector3::Zero();
  double Scale = 1.0;

  Vector3 Point(const Vector3& p) const
  {
    return this->To + this->Scale * (this->Rotation * (p - this->From));
  }
  Vector3 Normal(const Vector3& n) const { return this->Rotation * n; }
};

/// The placement of a patch whose boundary loop is `rim` and whose points' normals sum to
/// `facing` (zero when it has none: the rim plane's own normal is taken), onto the point `at`
/// whose outward normal is `atNormal` (any length), turned by `degrees` about that normal and
/// scaled by `scale`. Throws Error on a rim of fewer than 3 points or all on a line, a zero
/// normal, or a scale that is not positive.
PastePlacement PlacePatch(const Points3& rim, const Vector3& facing, const Vector3& at,
  const Vector3& atNormal, double degrees, double scale);

} // namespace pointdetail
