#include "MeshUntangling.h"

#include "Error.h"

#include <algorithm>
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
  std::vector<std::size_t> folded = Folded(uv, triangles, sign);
  report.Before = static_cast<Index>(folded.size());
  if (folded.empty())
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
  std::vector<char> inRegion(n, 0);
  std::vector<Index> region;
  for (; report.Passes < maximumPasses && !folded.empty(); ++report.Passes)
  {
    // the free vertices of the folded faces and two rings around them
    region.clear();
    std::fill(inRegion.begin(), inRegion.end(), 0);
    for (std::size_t f : folded)
    {
      for (Index v : triangles[f])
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
      if (fixed[v])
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
        uv[v] = sum / total;
      }
    }
    folded = Folded(uv, triangles, sign);
  }
  report.After = static_cast<Index>(folded.size());
  return report;
}

} // namespace pointdetail
