#include "RimDetection.h"

#include "Error.h"
#include "GeodesicDistance.h"
#include "Parallel.h"
#include "TangentFrame.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pointdetail::patch
{

namespace
{

// A monotone stand-in for the polar angle of (x, y), in [0, 4): sorting by it sorts by angle
// without the cost of atan2.
double PseudoAngle(double x, double y)
{
  const double t = y / (std::abs(x) + std::abs(y));
  return x >= 0 ? (t < 0 ? 4.0 + t : t) : 2.0 - t;
}

// True when the given neighbours, seen in the tangent plane (t1, t2) of point i, leave an empty
// sector wider than a right angle.
template <typename Neighbors>
bool LeavesRightAngleGap(const Neighborhood& hood, std::size_t i, const Vector3& t1,
  const Vector3& t2, Neighbors forEachNeighbor, std::vector<std::pair<double, Vector2>>& directions)
{
  directions.clear();
  forEachNeighbor([&](LocalIndex t) {
    const Vector3 d = hood.Points[static_cast<std::size_t>(t)] - hood.Points[i];
    const Vector2 flat(d.dot(t1), d.dot(t2));
    if (flat.x() != 0.0 || flat.y() != 0.0)
    {
      directions.emplace_back(PseudoAngle(flat.x(), flat.y()), flat);
    }
  });
  if (directions.size() < 3)
  {
    return true;
  }
  std::sort(directions.begin(), directions.end(),
    [](const auto& a, const auto& b) { return a.first < b.first; });
  // the counter-clockwise turn from one direction to the next exceeds 90 degrees exactly when
  // their dot product or their cross product is negative
  for (std::size_t a = 0; a < directions.size(); ++a)
  {
    const Vector2& u = directions[a].second;
    const Vector2& v = directions[(a + 1) % directions.size()].second;
    if (u.dot(v) < 0 || u.x() * v.y() - u.y() * v.x() < 0)
    {
      return true;
    }
  }
  return false;
}

// True when point i sits on an edge of the sampled surface (see DetectRim).
bool HasAngularGap(const Neighborhood& hood, const Graph& graph, std::size_t i,
  const Vector3& normal, std::vector<std::pair<double, Vector2>>& directions)
{
  const std::size_t active = hood.ActiveCount;
  // the graph's row holds the active ones of the k nearest; the others are added from the list
  auto ring = [&](std::size_t v, auto&& visit) {
    for (std::int64_t e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
    {
      visit(graph.Targets[static_cast<std::size_t>(e)]);
    }
    for (int j = 0; j < hood.K; ++j)
    {
      const LocalIndex t = hood.Neighbor(v, j);
      if (t >= 0 && static_cast<std::size_t>(t) >= active)
      {
        visit(t);
      }
    }
  };
  const Vector3 t1 = AnyPerpendicular(normal);
  const Vector3 t2 = normal.cross(t1);
  if (!LeavesRightAngleGap(
        hood, i, t1, t2, [&](auto&& visit) { ring(i, visit); }, directions))
  {
    return false;
  }
  auto twoRings = [&](auto&& visit) {
    ring(i, [&](LocalIndex t) {
      visit(t);
      if (static_cast<std::size_t>(t) < active) // only active points have their lists
      {
        ring(static_cast<std::size_t>(t), [&](LocalIndex u) {
          if (static_cast<std::size_t>(u) != i)
          {
            visit(u);
          }
        });
      }
    });
  };
  return LeavesRightAngleGap(hood, i, t1, t2, twoRings, directions);
}

} // namespace

Rim DetectRim(const Neighborhood& hood, const Graph& graph, const std::vector<char>& inPatch,
  const Points3& patchNormals)
{
  const std::size_t active = hood.ActiveCount;
  Rim rim;
  rim.IsRim.assign(active, 0);
  ParallelFor(
    0, active,
    [&](std::size_t begin, std::size_t end) {
      std::vector<std::pair<double, Vector2>> directions;
      for (std::size_t i = begin; i < end; ++i)
      {
        if (!inPatch[i])
        {
          continue;
        }
        bool outside = false;
        for (int j = 0; j < hood.K && !outside; ++j)
        {
          const LocalIndex t = hood.Neighbor(i, j);
          outside = t >= 0 &&
            (static_cast<std::size_t>(t) >= active || !inPatch[static_cast<std::size_t>(t)]);
        }
        for (std::int64_t e = graph.Offsets[i]; e < graph.Offsets[i + 1] && !outside; ++e)
        {
          outside = !inPatch[static_cast<std::size_t>(graph.Targets[static_cast<std::size_t>(e)])];
        }
        rim.IsRim[i] = outside ||
          (patchNormals[i].squaredNorm() > 0 &&
            HasAngularGap(hood, graph, i, patchNormals[i], directions));
      }
    },
    1024);
  for (std::size_t i = 0; i < active; ++i)
  {
    if (rim.IsRim[i])
    {
      rim.Points.push_back(static_cast<LocalIndex>(i));
    }
  }
  return rim;
}

LocalIndex FarthestFromRim(const Graph& graph, const Neighborhood& hood,
  const std::vector<LocalIndex>& rimPoints, const std::vector<char>& inPatch)
{
  const ShortestPaths fromRim = ComputeShortestPaths(graph, hood, rimPoints, Infinity, inPatch);
  LocalIndex best = rimPoints.front();
  for (const LocalIndex v : fromRim.Order)
  {
    if (fromRim.Distance[static_cast<std::size_t>(v)] >
      fromRim.Distance[static_cast<std::size_t>(best)])
    {
      best = v;
    }
  }
  if (!(fromRim.Distance[static_cast<std::size_t>(best)] > 0))
  {
    throw Error("the patch is not disk-like: it is so thin that every point lies on its rim; "
                "select a wider region");
  }
  return best;
}

} // namespace pointdetail::patch
