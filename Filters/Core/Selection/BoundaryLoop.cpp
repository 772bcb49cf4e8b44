#include "BoundaryLoop.h"

#include "BoundaryLoopRefinement.h"
#include "BoundaryLoopRepair.h"
#include "DiskLikeness.h"
#include "Error.h"
#include "Parallel.h"
#include "PatchPlanarMap.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace pointdetail::patch
{

namespace
{

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The rim candidates (all rim points but the centre and those mapped onto it).
std::vector<LocalIndex> Candidates(const LoopInput& in, const Points2& tangent)
{
  std::vector<LocalIndex> candidates;
  for (const LocalIndex v : in.RimPoints)
  {
    if (v != in.Center && tangent[static_cast<std::size_t>(v)].squaredNorm() > 0)
    {
      candidates.push_back(v);
    }
  }
  return candidates;
}

// The outermost candidate of each polar-angle bin, in angle order; bins two spacings wide
// along the rim, so that nearly every bin holds a point of the rim (the steps are split
// later).
std::vector<LocalIndex> OutermostPerBin(
  const Neighborhood& hood, const Points2& tangent, const std::vector<LocalIndex>& candidates)
{
  std::vector<double> candidateSpacing;
  std::vector<double> candidateRadius;
  for (const LocalIndex v : candidates)
  {
    candidateSpacing.push_back(hood.Spacing[static_cast<std::size_t>(v)]);
    candidateRadius.push_back(tangent[static_cast<std::size_t>(v)].norm());
  }
  const double rimSpacing = Median(candidateSpacing);
  const double rimRadius = Median(candidateRadius);
  int bins = 8;
  if (rimSpacing > 0)
  {
    bins = static_cast<int>(std::clamp(Pi * rimRadius / rimSpacing, 8.0, 1.0e6));
  }
  std::vector<LocalIndex> outermost(static_cast<std::size_t>(bins), -1);
  for (const LocalIndex v : candidates)
  {
    const Vector2& u = tangent[static_cast<std::size_t>(v)];
    const double angle = std::atan2(u.y(), u.x());
    const int b = std::clamp(static_cast<int>((angle + Pi) / (2.0 * Pi) * bins), 0, bins - 1);
    LocalIndex& best = outermost[static_cast<std::size_t>(b)];
    if (best < 0 ||
      tangent[static_cast<std::size_t>(v)].squaredNorm() >
        tangent[static_cast<std::size_t>(best)].squaredNorm())
    {
      best = v;
    }
  }
  std::vector<LocalIndex> loop;
  for (const LocalIndex v : outermost)
  {
    if (v >= 0)
    {
      loop.push_back(v);
    }
  }
  return loop;
}

// Splits the steps of the loop where one bin held several rim points (the rim runs nearly
// radially, or bulges out); the result starts at the smallest angle again, so that the angles
// ascend along it.
std::vector<LocalIndex> Refine(const Neighborhood& hood, const Points2& tangent,
  const std::vector<char>& inPatch, const std::vector<LocalIndex>& candidates,
  const std::vector<LocalIndex>& loop)
{
  auto angleOf = [&](LocalIndex v) {
    const Vector2& u = tangent[static_cast<std::size_t>(v)];
    return std::atan2(u.y(), u.x());
  };
  LoopRefinement refinement{ hood, tangent, inPatch, {} };
  for (const LocalIndex v : candidates)
  {
    refinement.ByAngle.emplace_back(angleOf(v), v);
  }
  std::sort(refinement.ByAngle.begin(), refinement.ByAngle.end());
  std::vector<LocalIndex> refined;
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    refined.push_back(loop[a]);
    refinement.Split(loop[a], loop[(a + 1) % loop.size()], refined);
  }
  const auto first = std::min_element(refined.begin(), refined.end(),
    [&](LocalIndex a, LocalIndex b) { return angleOf(a) < angleOf(b); });
  std::rotate(refined.begin(), first, refined.end());
  return refined;
}

// Drops the patch points outside the loop (farther from the centre than the loop at their
// angle), so that the loop bounds the patch.
void DropPointsOutside(const Neighborhood& hood, const Points2& tangent, LocalIndex center,
  const std::vector<LocalIndex>& loop, std::vector<char>& inPatch)
{
  const std::size_t active = hood.ActiveCount;
  std::vector<double> loopAngle;
  for (const LocalIndex v : loop)
  {
    const Vector2& u = tangent[static_cast<std::size_t>(v)];
    loopAngle.push_back(std::atan2(u.y(), u.x()));
  }
  std::vector<char> onLoop(active, 0);
  for (const LocalIndex v : loop)
  {
    onLoop[static_cast<std::size_t>(v)] = 1;
  }
  ParallelFor(
    0, active,
    [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        if (!inPatch[i] || onLoop[i] || static_cast<LocalIndex>(i) == center)
        {
          continue;
        }
        const Vector2& u = tangent[i];
        const double angle = std::atan2(u.y(), u.x());
        const std::size_t next =
          static_cast<std::size_t>(
            std::upper_bound(loopAngle.begin(), loopAngle.end(), angle) - loopAngle.begin()) %
          loop.size();
        const std::size_t previous = (next + loop.size() - 1) % loop.size();
        const Vector2& a = tangent[static_cast<std::size_t>(loop[previous])];
        const Vector2& b = tangent[static_cast<std::size_t>(loop[next])];
        const Vector2 direction(std::cos(angle), std::sin(angle));
        const double denominator = Cross(direction, b - a);
        const double limit =
          std::abs(denominator) > 1e-300 ? Cross(a, b) / denominator : std::max(a.norm(), b.norm());
        if (u.norm() > limit * (1.0 + 1e-9))
        {
          inPatch[i] = 0;
        }
      }
    },
    1024);
}

// Makes the loop counter-clockwise seen from the normals: its vector area along their sum. The
// first point stays first.
void OrientCounterClockwise(const Neighborhood& hood, const Points3& normals,
  const std::vector<char>& inPatch, std::vector<LocalIndex>& loop)
{
  Vector3 centroid = Vector3::Zero();
  for (const LocalIndex v : loop)
  {
    centroid += hood.Points[static_cast<std::size_t>(v)];
  }
  centroid /= static_cast<double>(loop.size());
  Vector3 area = Vector3::Zero();
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    area += (hood.Points[static_cast<std::size_t>(loop[a])] - centroid)
              .cross(hood.Points[static_cast<std::size_t>(loop[(a + 1) % loop.size()])] - centroid);
  }
  Vector3 up = Vector3::Zero();
  for (std::size_t i = 0; i < hood.ActiveCount; ++i)
  {
    if (inPatch[i])
    {
      up += normals[i];
    }
  }
  if (area.dot(up) < 0)
  {
    std::reverse(loop.begin() + 1, loop.end());
  }
}

// The loop in one map; throws Error when the patch is not disk-like in it.
LoopResult BuildLoopInMap(const LoopInput& in, PolarMap map)
{
  LoopResult result;
  result.Tangent = MapAroundCenter(in.Hood, in.InPatch, in.Normals, in.Polar, in.Center, map);
  result.InPatch = in.InPatch;
  const std::vector<LocalIndex> candidates = Candidates(in, result.Tangent);
  std::vector<LocalIndex> loop = OutermostPerBin(in.Hood, result.Tangent, candidates);
  CheckRimGoesAround(loop, result.Tangent);
  loop = Refine(in.Hood, result.Tangent, result.InPatch, candidates, loop);
  DropPointsOutside(in.Hood, result.Tangent, in.Center, loop, result.InPatch);
  OrientCounterClockwise(in.Hood, in.Normals, result.InPatch, loop);
  // the map is one plane for the whole patch: mend the loop where the surface's own tangent
  // planes order the rim differently (it needs to know the inside, so after orienting)
  RepairBoundaryLoop(in.Hood, in.Normals, loop, result.InPatch);
  CheckBoundaryStaysOnSurface(in.Hood, loop);
  result.Loop = std::move(loop);
  return result;
}

} // namespace

LoopResult BuildBoundaryLoop(const LoopInput& in)
{
  LoopResult boundary;
  std::string firstFailure;
  bool rimNotClosed = false;
  for (const PolarMap map : MapsByFit(in.InPatch, in.Normals))
  {
    try
    {
      boundary = BuildLoopInMap(in, map);
      break;
    }
    catch (const Error& e)
    {
      if (firstFailure.empty())
      {
        firstFailure = e.what();
        rimNotClosed = dynamic_cast<const RimNotClosed*>(&e) != nullptr;
      }
    }
  }
  if (boundary.Loop.empty())
  {
    if (rimNotClosed)
    {
      throw RimNotClosed(firstFailure);
    }
    throw Error(firstFailure);
  }
  return boundary;
}

} // namespace pointdetail::patch
