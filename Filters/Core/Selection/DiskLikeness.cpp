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
  const Neighborhood& hood, const std::vector<char>& inPatch, std::size_t inputCount)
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
    throw RimNotClosed(
      Message("the patch is not disk-like: its rim does not go all the way around the "
              "seed (no rim point in a sector of ",
        std::lround(widest * 180.0 / Pi),
        " degrees); the selection may wrap around a thin part of the surface: reduce the radius or "
        "move the seed"));
  }
}

void CheckBoundaryStaysOnSurface(const Neighborhood& hood, const std::vector<LocalIndex>& loop)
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
      throw RimNotClosed(Message("the patch is not disk-like: its boundary jumps by ", step,
        " between the points ", hood.Ids[i], " and ", hood.Ids[j], " (", step / local,
        " times the local point spacing); the selection may reach around a thin part of the "
        "surface or across a gap: reduce the radius or move the seed"));
    }
  }
}

namespace
{
// whether the points go round their centroid in their own plane (no angular gap over 90 degrees)
bool GoesRound(const Neighborhood& hood, const std::vector<LocalIndex>& group)
{
  Vector3 center = Vector3::Zero();
  for (LocalIndex v : group)
  {
    center += hood.Points[static_cast<std::size_t>(v)];
  }
  center /= static_cast<double>(group.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (LocalIndex v : group)
  {
    const Vector3 d = hood.Points[static_cast<std::size_t>(v)] - center;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Vector3 a = solver.eigenvectors().col(2), b = solver.eigenvectors().col(1);
  std::vector<double> angles;
  for (LocalIndex v : group)
  {
    const Vector3 d = hood.Points[static_cast<std::size_t>(v)] - center;
    angles.push_back(std::atan2(d.dot(b), d.dot(a)));
  }
  std::sort(angles.begin(), angles.end());
  double widest = angles.front() + 2.0 * M_PI - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k)
  {
    widest = std::max(widest, angles[k] - angles[k - 1]);
  }
  return widest < 0.5 * M_PI;
}
// whether no patch point lies near the middle of the ring (a hole), rather than interior points
// of a sparse, stretched sampling that only look like an edge from where they are
bool EmptyInside(
  const Neighborhood& hood, const std::vector<char>& inPatch, const std::vector<LocalIndex>& group)
{
  Vector3 center = Vector3::Zero();
  for (LocalIndex v : group)
  {
    center += hood.Points[static_cast<std::size_t>(v)];
  }
  center /= static_cast<double>(group.size());
  double radius = 0.0;
  for (LocalIndex v : group)
  {
    radius += (hood.Points[static_cast<std::size_t>(v)] - center).norm();
  }
  radius /= static_cast<double>(group.size());
  std::vector<KdTree3::Neighbor> found;
  hood.Tree.Radius(center, 0.5 * radius, found);
  for (const auto& f : found)
  {
    const auto i = static_cast<std::size_t>(f.Index);
    if (i < inPatch.size() && inPatch[i])
    {
      return false;
    }
  }
  return true;
}
// whether the ring is wider than the gaps a uniformly random sampling leaves: the widest empty
// circle among n random points has a radius of about sqrt(ln n / pi) spacings (two at 200,000
// points), which their mean distance to their K nearest, the spacing here, puts near 1.6; a
// hole of the surface is wider than 2.5 of them
} // namespace

bool WiderThanAGap(const Neighborhood& hood, const std::vector<LocalIndex>& group)
{
  Vector3 center = Vector3::Zero();
  double spacing = 0.0;
  for (LocalIndex v : group)
  {
    center += hood.Points[static_cast<std::size_t>(v)];
    spacing += hood.Spacing[static_cast<std::size_t>(v)];
  }
  center /= static_cast<double>(group.size());
  spacing /= static_cast<double>(group.size());
  double radius = 0.0;
  for (LocalIndex v : group)
  {
    radius += (hood.Points[static_cast<std::size_t>(v)] - center).norm();
  }
  radius /= static_cast<double>(group.size());
  return radius > 2.5 * spacing;
}

void CheckNoInteriorBoundary(const Neighborhood& hood, const Graph& graph,
  const std::vector<char>& inPatch, const std::vector<char>& isRim,
  const std::vector<LocalIndex>& loop)
{
  // the loop and what lies within two steps of it: the outer rim, several points deep
  const std::size_t n = graph.Size();
  std::vector<int> hops(n, -1);
  std::vector<LocalIndex> front(loop.begin(), loop.end());
  for (LocalIndex v : loop)
  {
    hops[static_cast<std::size_t>(v)] = 0;
  }
  for (int step = 1; step <= 2; ++step)
  {
    std::vector<LocalIndex> next;
    for (LocalIndex v : front)
    {
      for (auto e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
      {
        const LocalIndex w = graph.Targets[static_cast<std::size_t>(e)];
        if (inPatch[static_cast<std::size_t>(w)] && hops[static_cast<std::size_t>(w)] < 0)
        {
          hops[static_cast<std::size_t>(w)] = step;
          next.push_back(w);
        }
      }
    }
    front = std::move(next);
  }
  // the other rim points, in groups connected through rim points
  constexpr std::size_t ringSize = 8; // fewer is noise; a hole's rim goes round it
  std::vector<char> seen(n, 0);
  for (std::size_t start = 0; start < n; ++start)
  {
    if (!inPatch[start] || !isRim[start] || hops[start] >= 0 || seen[start])
    {
      continue;
    }
    std::vector<LocalIndex> group = { static_cast<LocalIndex>(start) };
    seen[start] = 1;
    for (std::size_t g = 0; g < group.size(); ++g)
    {
      const LocalIndex v = group[g];
      for (auto e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
      {
        const auto w = static_cast<std::size_t>(graph.Targets[static_cast<std::size_t>(e)]);
        if (inPatch[w] && isRim[w] && hops[w] < 0 && !seen[w])
        {
          seen[w] = 1;
          group.push_back(static_cast<LocalIndex>(w));
        }
      }
    }
    if (group.size() >= ringSize && GoesRound(hood, group) && EmptyInside(hood, inPatch, group) &&
      WiderThanAGap(hood, group))
    {
      throw Error("the patch is not disk-like: it has a hole (" + std::to_string(group.size()) +
        " points on an edge of the surface inside it, away from its boundary): choose a patch "
        "around "
        "the hole or fill it first");
    }
  }
}

} // namespace pointdetail::patch
