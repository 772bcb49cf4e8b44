#include "LoopContainment.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace pointdetail::patch
{

Index DropPointsOutsideLoop(const Neighbourhood& hood, const Points3& patchNormals, LoopResult& boundary)
{
  const std::size_t n = boundary.Loop.size();
  if (n < 3)
  {
    return 0;
  }
  const std::size_t active = hood.ActiveCount;
  std::vector<std::int64_t> place(active, -1); // loop point -> position
  for (std::size_t k = 0; k < n; ++k)
  {
    place[static_cast<std::size_t>(boundary.Loop[k])] = static_cast<std::int64_t>(k);
  }
  // the patch points near the loop: the loop points' neighbours, and the points that list a
  // loop point among theirs (each with the loop points that make it a candidate)
  std::unordered_map<LocalIndex, std::vector<std::size_t>> near;
  for (std::size_t i = 0; i < active; ++i)
  {
    if (!boundary.InPatch[i])
    {
      continue;
    }
    const std::int64_t self = place[i];
    for (int j = 0; j < hood.K; ++j)
    {
      const LocalIndex t = hood.Neighbor(i, j);
      if (t < 0 || static_cast<std::size_t>(t) >= active || !boundary.InPatch[static_cast<std::size_t>(t)])
      {
        continue;
      }
      const std::int64_t other = place[static_cast<std::size_t>(t)];
      if (self < 0 && other >= 0)
      {
        near[static_cast<LocalIndex>(i)].push_back(static_cast<std::size_t>(other));
      }
      else if (self >= 0 && other < 0)
      {
        near[t].push_back(static_cast<std::size_t>(self));
      }
    }
  }
  std::vector<LocalIndex> outside;
  for (const auto& [c, loopPoints] : near)
  {
    const Vector3& p = hood.Points[static_cast<std::size_t>(c)];
    double nearest = std::numeric_limits<double>::infinity();
    bool beyond = false;
    for (const std::size_t k : loopPoints)
    {
      for (const std::size_t e : { (k + n - 1) % n, k }) // the edges (e, e + 1) at loop point k
      {
        const std::size_t ia = static_cast<std::size_t>(boundary.Loop[e]);
        const std::size_t ib = static_cast<std::size_t>(boundary.Loop[(e + 1) % n]);
        const Vector3 &a = hood.Points[ia], &b = hood.Points[ib];
        const Vector3 ab = b - a;
        const double length2 = ab.squaredNorm();
        if (!(length2 > 0))
        {
          continue;
        }
        const double t = (p - a).dot(ab) / length2;
        const double distance = (p - (a + std::clamp(t, 0.0, 1.0) * ab)).norm();
        if (distance < nearest)
        {
          nearest = distance;
          const Vector3 normal = patchNormals[ia] + patchNormals[ib] + patchNormals[static_cast<std::size_t>(c)];
          beyond = t > 0.0 && t < 1.0 && ab.cross(p - a).dot(normal) < 0.0; // (inside is to the left)
        }
      }
    }
    if (beyond)
    {
      outside.push_back(c);
    }
  }
  for (const LocalIndex c : outside)
  {
    boundary.InPatch[static_cast<std::size_t>(c)] = 0;
  }
  return static_cast<Index>(outside.size());
}

} // namespace pointdetail::patch
