#include "DiskLikeness.h"

#include "Error.h"
#include "ErrorMessage.h"
#include "PatchPlanarMap.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace pointdetail::patch
{

namespace
{

// Longest step of the boundary loop, in local point spacings (a notch's mouth, at most).
constexpr double MaximumStepInSpacings = 16.0;
// Largest angular sector around the polar centre the rim may leave without a point.
constexpr double MaximumRimGap = 0.5 * Pi;

} // namespace

void CheckSpansAPlane(
  const Neighbourhood& hood, const std::vector<char>& inPatch, std::size_t inputCount)
{
  Vector3 mean = Vector3::Zero();
  double count = 0.0;
  for (std::size_t i = 0; i < hood.ActiveCount; ++i)
  {
    if (inPatch[i])
    {
      mean += hood.Points[i];
      count += 1.0;
    }
  }
  mean /= count;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < hood.ActiveCount; ++i)
  {
    if (inPatch[i])
    {
      const Vector3 d = hood.Points[i] - mean;
      covariance += d * d.transpose();
    }
  }
  covariance /= count;
  if (inputCount > 0)
  {
    count = static_cast<double>(inputCount); // what the user sees: input points, not positions
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance, Eigen::EigenvaluesOnly);
  const Vector3 lambda = solver.eigenvalues().cwiseMax(0.0); // ascending
  const double scale = 1e-12 * std::max(1.0, mean.norm());
  if (std::sqrt(lambda[2]) <= scale)
  {
    throw Error(Message("the ", count, " points of the patch all coincide: they span no surface"));
  }
  if (lambda[1] <= 1e-10 * lambda[2])
  {
    throw Error(Message("the ", count, " points of the patch are collinear: they span no surface"));
  }
}

void CheckHasRim(std::size_t rimCount, bool marked, double radius)
{
  if (rimCount > 0)
  {
    return;
  }
  if (marked)
  {
    throw Error("the patch is not disk-like: the marked points cover a whole closed surface (they "
                "have no rim); leave some points unmarked");
  }
  throw Error(Message("the patch is not disk-like: the geodesic radius ", radius,
    " covers a whole closed component of the point set (no rim); reduce the radius"));
}

void CheckRimGoesAround(const std::vector<LocalIndex>& loop, const Points2& tangent)
{
  auto angleOf = [&](LocalIndex v) {
    const Vector2& u = tangent[static_cast<std::size_t>(v)];
    return std::atan2(u.y(), u.x());
  };
  double widest = 2.0 * Pi;
  if (!loop.empty())
  {
    widest = angleOf(loop.front()) + 2.0 * Pi - angleOf(loop.back());
    for (std::size_t a = 1; a < loop.size(); ++a)
    {
      widest = std::max(widest, angleOf(loop[a]) - angleOf(loop[a - 1]));
    }
  }
  if (loop.size() < 3 || widest > MaximumRimGap)
  {
    throw Error(Message("the patch is not disk-like: its rim does not go all the way around the "
                        "seed (no rim point in a sector of ",
      std::lround(widest * 180.0 / Pi),
      " degrees); the selection may wrap around a thin part of the surface: reduce the radius or "
      "move the seed"));
  }
}

void CheckBoundaryStaysOnSurface(const Neighbourhood& hood, const std::vector<LocalIndex>& loop)
{
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    const std::size_t i = static_cast<std::size_t>(loop[a]);
    const std::size_t j = static_cast<std::size_t>(loop[(a + 1) % loop.size()]);
    const double step = (hood.Points[i] - hood.Points[j]).norm();
    const double local = 0.5 * (hood.Spacing[i] + hood.Spacing[j]);
    if (step <= 3.0 * local)
    {
      continue;
    }
    bool nearSurface = step <= MaximumStepInSpacings * local;
    const double tolerance = std::max(2.0 * local, 0.1 * step);
    for (int sample = 1; sample < 10 && nearSurface; ++sample)
    {
      const double t = 0.1 * sample;
      const Vector3 q = (1.0 - t) * hood.Points[i] + t * hood.Points[j];
      nearSurface = std::sqrt(hood.Tree.Nearest(q).SquaredDistance) <= tolerance;
    }
    if (!nearSurface)
    {
      throw Error(Message("the patch is not disk-like: its boundary jumps by ", step,
        " between the points ", hood.Ids[i], " and ", hood.Ids[j], " (", step / local,
        " times the local point spacing); the selection may reach around a thin part of the "
        "surface or across a gap: reduce the radius or move the seed"));
    }
  }
}

} // namespace pointdetail::patch
