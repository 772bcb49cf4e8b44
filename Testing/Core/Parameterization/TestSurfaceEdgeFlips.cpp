// The flips that make a triangulated disk of points follow their surface: in the plane they end
// at the Delaunay triangulation (Lawson), they keep the disk's boundary, never join two loop
// points across it, and do not depend on how the points are numbered.
#include "DelaunayTriangulation2.h"
#include "LocalRetriangulation.h"
#include "PositionOrder.h"
#include "SurfaceEdgeFlips.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace pointdetail;

namespace
{

using Triangles = std::vector<std::array<Index, 3>>;

struct PlanarSample
{
  Points3 Points;
  Points3 Normals;
  Points2 Flat;
  std::vector<char> OnSquare; // on the unit square's sides
};

// random points in the unit square, `perSide` of them on each side (corners included)
PlanarSample RandomSquare(int inner, int perSide, std::uint32_t seed)
{
  PlanarSample sample;
  auto add = [&](double x, double y, bool side) {
    sample.Points.emplace_back(x, y, 0.0);
    sample.Normals.emplace_back(0.0, 0.0, 1.0);
    sample.Flat.emplace_back(x, y);
    sample.OnSquare.push_back(side ? 1 : 0);
  };
  for (int k = 0; k < perSide; ++k)
  {
    const double t = static_cast<double>(k) / perSide;
    add(t, 0.0, true);
    add(1.0, t, true);
    add(1.0 - t, 1.0, true);
    add(0.0, 1.0 - t, true);
  }
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(0.02, 0.98);
  for (int k = 0; k < inner; ++k)
  {
    add(coordinate(random), coordinate(random), false);
  }
  return sample;
}

// a smooth one-to-one warp of the square onto itself that moves its inside by up to 8%
Points2 Warped(const Points2& flat)
{
  Points2 warped;
  for (const Vector2& p : flat)
  {
    warped.emplace_back(p.x() + 0.08 * std::sin(2 * M_PI * p.x()) * std::sin(M_PI * p.y()),
      p.y() + 0.08 * std::sin(2 * M_PI * p.y()) * std::sin(M_PI * p.x()));
  }
  return warped;
}

std::set<std::pair<Index, Index>> EdgesOf(const Triangles& triangles)
{
  std::set<std::pair<Index, Index>> edges;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  return edges;
}

// the edges of one triangle only
std::set<std::pair<Index, Index>> BoundaryOf(const Triangles& triangles)
{
  std::map<std::pair<Index, Index>, int> uses;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      uses[{ std::min(a, b), std::max(a, b) }]++;
    }
  }
  std::set<std::pair<Index, Index>> boundary;
  for (const auto& [edge, count] : uses)
  {
    EXPECT_LE(count, 2) << "an edge of more than two triangles";
    if (count == 1)
    {
      boundary.insert(edge);
    }
  }
  return boundary;
}

} // namespace

TEST(SurfaceEdgeFlips, InThePlaneTheyEndAtTheDelaunayTriangulation)
{
  const PlanarSample sample = RandomSquare(600, 12, 7);
  Triangles triangles = TriangulatedParameters(Warped(sample.Flat));
  const auto delaunay = EdgesOf(TriangulatedParameters(sample.Flat));
  ASSERT_NE(EdgesOf(triangles), delaunay) << "the warp should change the triangulation";
  const auto boundary = BoundaryOf(triangles);
  const std::vector<char> free(sample.Points.size(), 0);
  const SurfaceEdgeFlipReport report =
    FlipTowardSurface(sample.Points, sample.Normals, triangles, free);
  EXPECT_GT(report.Flips, 0);
  EXPECT_EQ(report.InvertedAfter, 0);
  EXPECT_EQ(EdgesOf(triangles), delaunay);
  EXPECT_EQ(BoundaryOf(triangles), boundary);
  for (const auto& t : triangles)
  {
    EXPECT_FALSE(TurnsAgainstNormals(sample.Points, sample.Normals, t[0], t[1], t[2]));
  }
}

TEST(SurfaceEdgeFlips, TurnTrianglesThatFaceAwayBack)
{
  // one point's first parameter pushed past its nearest neighbour: its triangles turn over
  PlanarSample sample = RandomSquare(400, 10, 11);
  Points2 first = sample.Flat;
  const std::size_t p = sample.Points.size() - 1;
  std::size_t q = 0;
  double nearest = 1e300;
  for (std::size_t k = 0; k < sample.Points.size(); ++k)
  {
    const double d = (sample.Flat[k] - sample.Flat[p]).squaredNorm();
    if (k != p && !sample.OnSquare[k] && d < nearest)
    {
      nearest = d;
      q = k;
    }
  }
  first[p] = sample.Flat[q] + 0.6 * (sample.Flat[q] - sample.Flat[p]);
  Triangles triangles = TriangulatedParameters(first);
  const SurfaceEdgeFlipReport report =
    FlipTowardSurface(sample.Points, sample.Normals, triangles, sample.OnSquare);
  EXPECT_GT(report.InvertedBefore, 0);
  EXPECT_EQ(report.InvertedAfter, 0);
}

TEST(SurfaceEdgeFlips, NeverJoinTwoLoopPointsAcrossTheDisk)
{
  const PlanarSample sample = RandomSquare(300, 8, 3);
  Triangles triangles = TriangulatedParameters(Warped(sample.Flat));
  const auto before = EdgesOf(triangles);
  FlipTowardSurface(sample.Points, sample.Normals, triangles, sample.OnSquare);
  const auto boundary = BoundaryOf(triangles);
  for (const auto& [a, b] : EdgesOf(triangles))
  {
    if (sample.OnSquare[static_cast<std::size_t>(a)] &&
      sample.OnSquare[static_cast<std::size_t>(b)] && !boundary.count({ a, b }))
    {
      EXPECT_TRUE(before.count({ a, b }))
        << "a new chord between loop points " << a << " and " << b;
    }
  }
}

TEST(SurfaceEdgeFlips, GoByPositionsNotNumbers)
{
  const PlanarSample sample = RandomSquare(500, 10, 5);
  // cocircular points (a grid) make many equal choices
  PlanarSample grid;
  for (int i = 0; i <= 20; ++i)
  {
    for (int j = 0; j <= 20; ++j)
    {
      grid.Points.emplace_back(i / 20.0, j / 20.0, 0.1 * std::sin(i / 4.0));
      grid.Normals.push_back(Vector3(-0.1 / 4.0 * std::cos(i / 4.0) * 20.0, 0.0, 1.0).normalized());
      grid.Flat.emplace_back(i / 20.0 + 0.01 * std::sin(j), j / 20.0);
    }
  }
  for (const PlanarSample* s : { &sample, static_cast<const PlanarSample*>(&grid) })
  {
    const std::size_t n = s->Points.size();
    std::vector<Index> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(9));
    Points3 points(n), normals(n);
    Points2 flat(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      points[k] = s->Points[static_cast<std::size_t>(order[k])];
      normals[k] = s->Normals[static_cast<std::size_t>(order[k])];
      flat[k] = s->Flat[static_cast<std::size_t>(order[k])];
    }
    Triangles original = TriangulatedParameters(s->Flat);
    Triangles shuffled = TriangulatedParameters(flat);
    const std::vector<char> free(n, 0);
    FlipTowardSurface(s->Points, s->Normals, original, free);
    FlipTowardSurface(points, normals, shuffled, free);
    std::set<std::pair<Vector3, Vector3>,
      bool (*)(const std::pair<Vector3, Vector3>&, const std::pair<Vector3, Vector3>&)>
      a([](const auto& x, const auto& y) {
        return LexicographicallyBefore(x.first, y.first) ||
          (x.first == y.first && LexicographicallyBefore(x.second, y.second));
      });
    auto b = a;
    for (const auto& [u, v] : EdgesOf(original))
    {
      const Vector3 &p = s->Points[static_cast<std::size_t>(u)],
                    &q = s->Points[static_cast<std::size_t>(v)];
      a.emplace(LexicographicallyBefore(p, q) ? p : q, LexicographicallyBefore(p, q) ? q : p);
    }
    for (const auto& [u, v] : EdgesOf(shuffled))
    {
      const Vector3 &p = points[static_cast<std::size_t>(u)],
                    &q = points[static_cast<std::size_t>(v)];
      b.emplace(LexicographicallyBefore(p, q) ? p : q, LexicographicallyBefore(p, q) ? q : p);
    }
    EXPECT_TRUE(a == b) << (s == &grid ? "grid" : "random");
  }
}
