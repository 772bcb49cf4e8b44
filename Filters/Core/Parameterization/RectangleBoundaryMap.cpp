#include "RectangleBoundaryMap.h"

#include "Error.h"

#include <algorithm>
#include <cmath>

namespace pointdetail
{

namespace
{

std::vector<double> CumulativeLength(const Points3& loop)
{
  const std::size_t n = loop.size();
  std::vector<double> s(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    s[i + 1] = s[i] + (loop[(i + 1) % n] - loop[i]).norm();
  }
  return s;
}

// the loop position whose arc length is nearest `target` (modulo the total length)
Index NearestAt(const std::vector<double>& s, double target)
{
  const double total = s.back();
  target = std::fmod(target, total);
  if (target < 0)
  {
    target += total;
  }
  const auto it = std::lower_bound(s.begin(), s.end() - 1, target);
  Index i = static_cast<Index>(it - s.begin());
  if (i > 0 && target - s[i - 1] < s[i] - target)
  {
    --i;
  }
  return i % static_cast<Index>(s.size() - 1);
}

} // namespace

std::array<Index, 4> ChooseCorners(const Points3& loop, const Vector3& normal)
{
  const Index n = static_cast<Index>(loop.size());
  if (n < 4)
  {
    throw Error("a boundary loop needs at least 4 points");
  }
  const std::vector<double> s = CumulativeLength(loop);
  const double total = s.back();
  if (!(total > 0.0))
  {
    throw Error("the boundary loop has zero length");
  }
  // turning angle at each point, measured over a window of 1/40 of the loop, in the plane
  // perpendicular to the patch normal
  const double window = total / 40.0;
  std::vector<double> turning(static_cast<std::size_t>(n), 0.0);
  for (Index i = 0; i < n; ++i)
  {
    const Vector3& before = loop[NearestAt(s, s[i] - window)];
    const Vector3& after = loop[NearestAt(s, s[i] + window)];
    Vector3 a = loop[i] - before;
    Vector3 b = after - loop[i];
    a -= a.dot(normal) * normal;
    b -= b.dot(normal) * normal;
    if (a.norm() > 0 && b.norm() > 0)
    {
      turning[i] = std::atan2(a.cross(b).dot(normal), a.dot(b));
    }
  }
  std::array<Index, 4> best{ 0, 0, 0, 0 };
  double bestScore = -1e300;
  const Index candidates = std::min<Index>(n, 400);
  for (Index c = 0; c < candidates; ++c)
  {
    const double start = s[c * n / candidates];
    std::array<Index, 4> corners;
    double score = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      corners[k] = NearestAt(s, start + k * total / 4.0);
      score += turning[corners[k]];
    }
    // only a clearly sharper placement beats the first one
    if (score > bestScore + 1e-3)
    {
      bestScore = score;
      best = corners;
    }
  }
  // keep them in loop order starting from the first
  std::sort(best.begin(), best.end());
  return best;
}

RectangleBoundary MapBoundaryToRectangle(
  const Points3& loop, const std::array<Index, 4>& corners, const std::array<double, 4>& bounds)
{
  const Index n = static_cast<Index>(loop.size());
  for (int k = 0; k < 4; ++k)
  {
    if (corners[k] < 0 || corners[k] >= n)
    {
      throw Error("a corner is not a position in the boundary loop");
    }
  }
  // distinct corners in cyclic order
  for (int k = 0; k < 4; ++k)
  {
    const Index a = corners[k];
    const Index b = corners[(k + 1) % 4];
    const Index gap = ((b - a) % n + n) % n;
    if (gap == 0)
    {
      throw Error("the corners must be four distinct boundary points");
    }
  }
  Index total = 0;
  for (int k = 0; k < 4; ++k)
  {
    total += ((corners[(k + 1) % 4] - corners[k]) % n + n) % n;
  }
  if (total != n)
  {
    throw Error("the corners must follow the boundary loop's order");
  }
  const Vector2 rectangle[4] = { { bounds[0], bounds[2] }, { bounds[1], bounds[2] },
    { bounds[1], bounds[3] }, { bounds[0], bounds[3] } };
  RectangleBoundary result;
  result.UV.resize(static_cast<std::size_t>(n));
  result.Corners = corners;
  for (int side = 0; side < 4; ++side)
  {
    const Index a = corners[side];
    const Index count = ((corners[(side + 1) % 4] - a) % n + n) % n;
    double length = 0.0;
    for (Index k = 0; k < count; ++k)
    {
      length += (loop[(a + k + 1) % n] - loop[(a + k) % n]).norm();
    }
    double walked = 0.0;
    for (Index k = 0; k < count; ++k)
    {
      const double t = length > 0.0 ? walked / length : static_cast<double>(k) / count;
      result.UV[(a + k) % n] = (1.0 - t) * rectangle[side] + t * rectangle[(side + 1) % 4];
      walked += (loop[(a + k + 1) % n] - loop[(a + k) % n]).norm();
    }
  }
  return result;
}

} // namespace pointdetail
