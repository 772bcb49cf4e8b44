#include "PastePlacement.h"

#include "Error.h"
#include "ReferencePlane.h"

#include <Eigen/Geometry>

#include <cmath>

namespace pointdetail
{

PastePlacement PlacePatch(const Points3& rim, const Vector3& facing, const Vector3& at,
  const Vector3& atNormal, double degrees, double scale)
{
  if (!(scale > 0.0))
  {
    throw Error("the paste's scale must be positive");
  }
  if (!(atNormal.norm() > 0.0))
  {
    throw Error("the surface the patch is pasted on has no normal at the paste point");
  }
  if (rim.size() < 3)
  {
    throw Error("the patch to paste has no rim (fewer than 3 boundary points)");
  }
  ReferencePlane plane;
  try
  {
    plane = FitReferencePlane(rim);
  }
  catch (const Error&)
  {
    throw Error("the patch to paste has a degenerate rim (all on a line)");
  }
  const Vector3 from = facing.dot(plane.Normal) < 0.0 ? Vector3(-plane.Normal) : plane.Normal;
  const Vector3 to = atNormal.normalized();
  PastePlacement placement;
  placement.Rotation =
    (Eigen::AngleAxisd(degrees * M_PI / 180.0, to) * Eigen::Quaterniond::FromTwoVectors(from, to))
      .toRotationMatrix();
  placement.From = plane.Origin;
  placement.To = at;
  placement.Scale = scale;
  return placement;
}

} // namespace pointdetail
