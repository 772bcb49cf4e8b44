#include "SurfaceEdgeFlips.h"

#include "Error.h"
#include "LocalRetriangulation.h"
#include "PositionOrder.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <unordered_set>

namespace pointdetail
{
namespace
{

constexpr double Pi = 3.14159265358979323846;

class Flipper
{
public:
  Flipper(const Points3& points, const Points3& normals,
    std::vector<std::array<Index, 3>>& triangles, const std::vector<char>& fixed)
    : Points(points)
    , Normals(normals)
    , Triangles(triangles)
    , Fixed(fixed)
    , Across(triangles.size(), { -1, -1, -1 })
    , Degree(points.size(), 0)
  {
    std::unordered_map<std::uint64_t, std::pair<Index, int>>
      directed; // (a, b) -> (triangle, corner)
    directed.reserve(3 * triangles.size());
    auto key = [](Index a, Index b) {
      return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
    };
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        const Index a = triangles[t][(i + 1) % 3], b = triangles[t][(i + 2) % 3];
        if (!directed.emplace(key(a, b), std::make_pair(static_cast<Index>(t), i)).second)
        {
          throw Error("the triangles to flip are not a manifold wound alike (an edge runs twice "
                      "the same way)");
        }
      }
    }
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        const Index a = triangles[t][(i + 1) % 3], b = triangles[t][(i + 2) % 3];
        const auto other = directed.find(key(b, a));
        this->Across[t][static_cast<std::size_t>(i)] =
          other == directed.end() ? -1 : other->second.first;
        if (other == directed.end() || a < b)
        {
          this->Edges.insert(EdgeKey(a, b));
          ++this->Degree[static_cast<std::size_t>(a)];
          ++this->Degree[static_cast<std::size_t>(b)];
        }
      }
    }
  }

  Index CountInverted() const
  {
    Index inverted = 0;
    for (const auto& t : this->Triangles)
    {
      inverted += this->Inverted(t[0], t[1], t[2]);
    }
    return inverted;
  }

  Index Run()
  {
    std::deque<std::pair<Index, int>> queue;
    for (std::size_t t = 0; t < this->Triangles.size(); ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        queue.emplace_back(static_cast<Index>(t), i);
      }
    }
    // Lawson's flips end on a plane; on a surface a cycle is conceivable, so they are bounded
    const Index limit = 20 * static_cast<Index>(this->Triangles.size()) + 100;
    Index flips = 0;
    while (!queue.empty() && flips < limit)
    {
      const auto [t, i] = queue.front();
      queue.pop_front();
      if (this->ShouldFlip(t, i))
      {
        this->Flip(t, i, queue);
        ++flips;
      }
    }
    return flips;
  }

private:
  bool Inverted(Index a, Index b, Index c) const
  {
    return TurnsAgainstNormals(this->Points, this->Normals, a, b, c);
  }

  // the angle at `at` in the triangle (at, b, c)
  double Angle(Index at, Index b, Index c) const
  {
    const Vector3& p = this->Points[static_cast<std::size_t>(at)];
    const Vector3 e = this->Points[static_cast<std::size_t>(b)] - p,
                  f = this->Points[static_cast<std::size_t>(c)] - p;
    return std::atan2(e.cross(f).norm(), e.dot(f));
  }

  // The edge opposite corner i of t is (a, b); t = (c, a, b), its neighbour u = (d, b, a).
  bool ShouldFlip(Index t, int i) const
  {
    const Index u = this->Across[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)];
    if (u < 0)
    {
      return false;
    }
    const auto& tt = this->Triangles[static_cast<std::size_t>(t)];
    const Index c = tt[static_cast<std::size_t>(i)], a = tt[(i + 1) % 3], b = tt[(i + 2) % 3];
    const Index d = this->Opposite(u, t);
    if (c == d || this->Edges.count(EdgeKey(c, d)) ||
      (this->Fixed[static_cast<std::size_t>(c)] && this->Fixed[static_cast<std::size_t>(d)]) ||
      this->Degree[static_cast<std::size_t>(a)] <= 3 ||
      this->Degree[static_cast<std::size_t>(b)] <= 3)
    {
      return false;
    }
    const int before = this->Inverted(c, a, b) + this->Inverted(d, b, a);
    const int after = this->Inverted(c, a, d) + this->Inverted(c, d, b);
    if (after != before)
    {
      return after < before;
    }
    return this->Angle(c, a, b) + this->Angle(d, b, a) > Pi * (1.0 + 1e-9);
  }

  Index Opposite(Index u, Index t) const
  {
    const auto& across = this->Across[static_cast<std::size_t>(u)];
    const int j = static_cast<int>(std::find(across.begin(), across.end(), t) - across.begin());
    return this->Triangles[static_cast<std::size_t>(u)][static_cast<std::size_t>(j)];
  }

  void Flip(Index t, int i, std::deque<std::pair<Index, int>>& queue)
  {
    const Index u = this->Across[static_cast<std::size_t>(t)][static_cast<std::size_t>(i)];
    auto& tt = this->Triangles[static_cast<std::size_t>(t)];
    auto& uu = this->Triangles[static_cast<std::size_t>(u)];
    const auto& ua = this->Across[static_cast<std::size_t>(u)];
    const int j = static_cast<int>(std::find(ua.begin(), ua.end(), t) - ua.begin());
    const Index c = tt[static_cast<std::size_t>(i)], a = tt[(i + 1) % 3], b = tt[(i + 2) % 3];
    const Index d = uu[static_cast<std::size_t>(j)];
    const Index nbc = this->Across[static_cast<std::size_t>(t)][(i + 1) % 3]; // across (b, c)
    const Index nca = this->Across[static_cast<std::size_t>(t)][(i + 2) % 3]; // across (c, a)
    const Index nad = ua[(j + 1) % 3];                                        // across (a, d)
    const Index ndb = ua[(j + 2) % 3];                                        // across (d, b)
    tt = { c, a, d };
    uu = { c, d, b };
    this->Across[static_cast<std::size_t>(t)] = { nad, u, nca };
    this->Across[static_cast<std::size_t>(u)] = { ndb, nbc, t };
    this->Point(nad, u, t);
    this->Point(nbc, t, u);
    this->Edges.erase(EdgeKey(a, b));
    this->Edges.insert(EdgeKey(c, d));
    --this->Degree[static_cast<std::size_t>(a)];
    --this->Degree[static_cast<std::size_t>(b)];
    ++this->Degree[static_cast<std::size_t>(c)];
    ++this->Degree[static_cast<std::size_t>(d)];
    // the quad's four sides may now want flipping
    queue.emplace_back(t, 0);
    queue.emplace_back(t, 2);
    queue.emplace_back(u, 0);
    queue.emplace_back(u, 1);
  }

  // the neighbour `n` now lies across from `to` where it was across from `from`
  void Point(Index n, Index from, Index to)
  {
    if (n < 0)
    {
      return;
    }
    for (Index& x : this->Across[static_cast<std::size_t>(n)])
    {
      if (x == from)
      {
        x = to;
        return;
      }
    }
  }

  const Points3& Points;
  const Points3& Normals;
  std::vector<std::array<Index, 3>>& Triangles;
  const std::vector<char>& Fixed;
  std::vector<std::array<Index, 3>> Across; // across the edge opposite each corner; -1: boundary
  std::vector<Index> Degree;
  std::unordered_set<std::uint64_t> Edges;
};

} // namespace

SurfaceEdgeFlipReport FlipTowardSurface(const Points3& points, const Points3& normals,
  std::vector<std::array<Index, 3>>& triangles, const std::vector<char>& fixed)
{
  if (normals.size() != points.size() || fixed.size() != points.size())
  {
    throw Error("flipping toward the surface needs a normal and a fixed flag per point");
  }
  SortTrianglesByPosition(points, triangles); // (the flips go in an order of the geometry)
  Flipper flipper(points, normals, triangles, fixed);
  SurfaceEdgeFlipReport report;
  report.InvertedBefore = flipper.CountInverted();
  report.Flips = flipper.Run();
  report.InvertedAfter = flipper.CountInverted();
  return report;
}

} // namespace pointdetail
