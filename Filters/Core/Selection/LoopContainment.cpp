#include "LoopContainment.h"

#include "PatchPlanarMap.h"
#include "PositionOrder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace pointdetail::patch
{

Index CutReflexSpikes(const Neighborhood& hood, const Points3& patchNormals, LoopResult& boundary)
{
  auto& loop = boundary.Loop;
  // the interior angle of a spike at position k, or 0 for none
  auto spike = [&](std::size_t k) {
    const std::size_t a = static_cast<std::size_t>(loop[(k + loop.size() - 1) % loop.size()]);
    const std::size_t b = static_cast<std::size_t>(loop[k]);
    const std::size_t c = static_cast<std::size_t>(loop[(k + 1) % loop.size()]);
    const Vector3& n = patchNormals[b];
    const Vector3 back = hood.Points[a] - hood.Points[b], ahead = hood.Points[c] - hood.Points[b];
    const Vector3 u = back - back.dot(n) * n, w = ahead - ahead.dot(n) * n;
    // the interior (left of the counter-clockwise loop) angle at b, from `ahead` round to `back`
    double angle = std::atan2(w.cross(u).dot(n), w.dot(u));
    angle = angle < 0 ? angle + 2 * Pi : angle;
    // a spike of the loop, not a stretch of its outline: a side of it short, and the chord
    // that replaces it no jump (within a gap of a random sampling, 2.5 spacings)
    const double spacing = std::max({ hood.Spacing[a], hood.Spacing[b], hood.Spacing[c] });
    return angle > ReflexSpikeAngle && std::min(back.norm(), ahead.norm()) <= 2.0 * spacing &&
        (hood.Points[a] - hood.Points[c]).norm() <= 2.5 * spacing
      ? angle
      : 0.0;
  };
  // pass after pass, the spikes sharper than both loop neighbours (equal ones by position) go
  // at once: which go does not depend on where the loop starts
  Index cut = 0;
  while (loop.size() > 4)
  {
    const std::size_t n = loop.size();
    std::vector<double> angle(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      angle[k] = spike(k);
    }
    auto sharper = [&](std::size_t k, std::size_t other) {
      return angle[k] != angle[other] ? angle[k] > angle[other]
                                      : LowerByPosition(hood.Points, loop[k], loop[other]);
    };
    std::vector<LocalIndex> kept;
    for (std::size_t k = 0; k < n; ++k)
    {
      const bool goes = angle[k] > 0 && sharper(k, (k + n - 1) % n) && sharper(k, (k + 1) % n);
      if (!goes)
      {
        kept.push_back(loop[k]);
      }
    }
    if (kept.size() == n || kept.size() < 4)
    {
      break;
    }
    cut += static_cast<Index>(n - kept.size());
    loop = std::move(kept);
  }
  return cut;
}

Index DropPointsOutsideLoop(
  const Neighborhood& hood, const Points3& patchNormals, LoopResult& boundary)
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
      if (t < 0 || static_cast<std::size_t>(t) >= active ||
        !boundary.InPatch[static_cast<std::size_t>(t)])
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
        if (distance <= nearest)
        {
          const Vector3 normal =
            patchNormals[ia] + patchNormals[ib] + patchNormals[static_cast<std::size_t>(c)];
          const bool out =
            t > 0.0 && t < 1.0 && ab.cross(p - a).dot(normal) < 0.0; // (inside is to the left)
          beyond =
            distance < nearest ? out : beyond && out; // (equally near edges must both say so)
          nearest = distance;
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
