#include "ParameterUntangling.h"

#include "DelaunayTriangulation2.h"
#include "Error.h"
#include "FoldOverCount.h"
#include "NeighborGraph.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace pointdetail
{

namespace
{
double TurnOf(const Points2& uv, const std::array<Index, 3>& t)
{
  const Vector2 e = uv[t[1]] - uv[t[0]];
  const Vector2 f = uv[t[2]] - uv[t[0]];
  return e.x() * f.y() - e.y() * f.x();
}

// the faces turning against the majority (`sign` the majority's)
std::vector<std::size_t> Folded(const Points2& uv, const std::vector<std::array<Index, 3>>& triangles, double sign)
{
  std::vector<std::size_t> folded;
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    if (sign * TurnOf(uv, triangles[f]) < 0.0)
    {
      folded.push_back(f);
    }
  }
  return folded;
}

// Tutte steps around the folded triangles until none is left (or the passes run out)
template <typename FoldedTriangles>
void Untangle(Points2& uv, const Points3& points, const std::vector<std::vector<Index>>& neighbours,
  const std::vector<char>& fixed, int maximumPasses, UntanglingReport& report, FoldedTriangles foldedTriangles,
  const std::array<double, 4>& bounds = { 0.0, 1.0, 0.0, 1.0 })
{
  // a sliding vertex stays on the side of the rectangle it lies on, short of its corners
  const double tolerance = 1e-9 * std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  auto slide = [&](const Vector2& at, const Vector2& to) {
    Vector2 kept = at;
    for (int c = 0; c < 2; ++c)
    {
      const double lo = bounds[2 * c], hi = bounds[2 * c + 1];
      const int other = 1 - c;
      const double margin = 1e-6 * (bounds[2 * other + 1] - bounds[2 * other]);
      if (std::abs(at[c] - lo) < tolerance || std::abs(at[c] - hi) < tolerance)
      {
        kept[other] = std::clamp(to[other], bounds[2 * other] + margin, bounds[2 * other + 1] - margin);
        return kept;
      }
      (void)lo;
      (void)hi;
    }
    return at; // not on a side: it stays
  };
  const std::size_t n = uv.size();
  std::vector<std::array<Index, 3>> folded = foldedTriangles(uv);
  report.Before = static_cast<Index>(folded.size());
  // the steps may trade a fold for another where the sampling is coarse: the best seen is kept
  Points2 best = uv;
  std::size_t fewest = folded.size();
  std::vector<char> inRegion(n, 0);
  std::vector<Index> region;
  for (; report.Passes < maximumPasses && !folded.empty(); ++report.Passes)
  {
    // the free vertices of the folded faces and two rings around them
    region.clear();
    std::fill(inRegion.begin(), inRegion.end(), 0);
    for (const auto& t : folded)
    {
      for (Index v : t)
      {
        if (!inRegion[v])
        {
          inRegion[v] = 1;
          region.push_back(v);
        }
      }
    }
    for (int ring = 0; ring < 2; ++ring)
    {
      const std::size_t end = region.size();
      for (std::size_t r = 0; r < end; ++r)
      {
        for (Index w : neighbours[region[r]])
        {
          if (!inRegion[w])
          {
            inRegion[w] = 1;
            region.push_back(w);
          }
        }
      }
    }
    for (Index v : region)
    {
      if (fixed[v] == 1)
      {
        continue;
      }
      Vector2 sum = Vector2::Zero();
      double total = 0.0;
      for (Index w : neighbours[v])
      {
        const double distance = (points[w] - points[v]).norm();
        if (distance > 0.0) // a duplicated vertex is no direction
        {
          sum += uv[w] / distance;
          total += 1.0 / distance;
        }
      }
      if (total > 0.0)
      {
        uv[v] = fixed[v] == 2 ? slide(uv[v], sum / total) : Vector2(sum / total);
      }
    }
    folded = foldedTriangles(uv);
    if (folded.size() < fewest)
    {
      fewest = folded.size();
      best = uv;
    }
  }
  if (folded.size() > fewest)
  {
    uv = best;
  }
  report.After = static_cast<Index>(fewest);
}

std::vector<std::array<Index, 3>> Faces(const std::vector<std::array<Index, 3>>& triangles, const std::vector<std::size_t>& which)
{
  std::vector<std::array<Index, 3>> faces;
  for (std::size_t f : which)
  {
    faces.push_back(triangles[f]);
  }
  return faces;
}
} // namespace

UntanglingReport UntangleOverMesh(Points2& uv, const Points3& points,
  const std::vector<std::array<Index, 3>>& triangles, const std::vector<char>& fixed, int maximumPasses)
{
  const std::size_t n = uv.size();
  if (points.size() != n || fixed.size() != n)
  {
    throw Error("untangling needs one point and one fixed flag per parameter");
  }
  Index counterClockwise = 0, clockwise = 0;
  for (const auto& t : triangles)
  {
    for (Index v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
      {
        throw Error("a face refers to point " + std::to_string(v) + " of " + std::to_string(n));
      }
    }
    const double turn = TurnOf(uv, t);
    counterClockwise += turn > 0.0;
    clockwise += turn < 0.0;
  }
  const double sign = counterClockwise >= clockwise ? 1.0 : -1.0;
  UntanglingReport report;
  if (Folded(uv, triangles, sign).empty())
  {
    return report;
  }
  // the mesh's neighbours of every point
  std::vector<std::vector<Index>> neighbours(n);
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  for (auto& list : neighbours)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  Untangle(uv, points, neighbours, fixed, maximumPasses, report,
    [&](const Points2& current) { return Faces(triangles, Folded(current, triangles, sign)); });
  return report;
}

UntanglingReport UntangleOverPoints(Points2& uv, const Points3& points, const Points3& normals,
  const std::vector<char>& fixed, int neighbours, double maximumEdge, const std::array<double, 4>& bounds,
  int maximumPasses)
{
  const std::size_t n = uv.size();
  if (points.size() != n || normals.size() != n || fixed.size() != n)
  {
    throw Error("untangling needs one point, one normal and one fixed flag per parameter");
  }
  UntanglingReport report;
  if (n < 4)
  {
    return report;
  }
  const NeighborGraph graph = NeighborGraph::KNearest(points, neighbours);
  if (!(maximumEdge > 0.0) && !graph.Lengths.empty())
  {
    // the triangles across the rectangle's corners join far points: eight typical edges
    std::vector<double> lengths = graph.Lengths;
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    maximumEdge = 8.0 * lengths[lengths.size() / 2];
  }
  auto folded = [&](const Points2& current) { return FlippedTriangles(points, normals, current, maximumEdge); };
  std::vector<std::vector<Index>> lists(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    lists[i].assign(graph.Targets.begin() + graph.Offsets[i], graph.Targets.begin() + graph.Offsets[i + 1]);
  }
  Untangle(uv, points, lists, fixed, maximumPasses, report, folded, bounds);
  return report;
}

} // namespace pointdetail
