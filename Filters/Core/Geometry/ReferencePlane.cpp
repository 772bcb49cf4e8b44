#include "ReferencePlane.h"

#include "Error.h"

#include <Eigen/Eigenvalues>

namespace pointdetail
{

ReferencePlane FitReferencePlane(const Points3& points, const IndexList& ids)
{
  const std::size_t n = ids.empty() ? points.size() : ids.size();
  auto at = [&](std::size_t k) -> const Vector3& {
    return ids.empty() ? points[k] : points[static_cast<std::size_t>(ids[k])];
  };
  if (n < 3)
  {
    throw Error("a reference plane needs at least three points");
  }
  ReferencePlane plane;
  for (std::size_t k = 0; k < n; ++k)
  {
    plane.Origin += at(k);
  }
  plane.Origin /= static_cast<double>(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < n; ++k)
  {
    const Vector3 d = at(k) - plane.Origin;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const auto& values = solver.eigenvalues(); // ascending
  if (solver.info() != Eigen::Success || !(values(1) > 1e-12 * values(2)))
  {
    throw Error("the points span no plane (they are all on one line or one point)");
  }
  plane.Normal = solver.eigenvectors().col(0).normalized();
  plane.AxisU = solver.eigenvectors().col(2).normalized();
  plane.AxisV = plane.Normal.cross(plane.AxisU);
  return plane;
}

} // namespace pointdetail
