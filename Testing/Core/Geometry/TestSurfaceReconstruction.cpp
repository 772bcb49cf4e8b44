#include "FaceBoundaryLoop.h"
#include "GeodesicPatchSelection.h"
#include "SurfaceReconstruction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <numeric>
#include <random>

using namespace pointdetail;

namespace
{
using Faces = std::vector<std::array<Index, 3>>;

// a jittered grid on the cap z = sqrt(1 - x^2 - y^2) over the disk of `radius`
Points3 SphereCap(int n, double radius, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Points3 points;
  const double step = 2.0 * radius / n;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = -radius + (i + jitter(random)) * step;
      const double y = -radius + (j + jitter(random)) * step;
      if (x * x + y * y <= radius * radius)
      {
        points.emplace_back(x, y, std::sqrt(1.0 - x * x - y * y));
      }
    }
  }
  return points;
}

// directed edge -> uses
std::map<std::pair<Index, Index>, int> DirectedEdges(const Faces& faces)
{
  std::map<std::pair<Index, Index>, int> edges;
  for (const auto& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++edges[{ f[static_cast<std::size_t>(k)], f[static_cast<std::size_t>((k + 1) % 3)] }];
    }
  }
  return edges;
}

// The reconstruction of `points` shuffled by `seed`, its faces in the unshuffled numbers (each
// starting at its smallest corner, sorted, as ReconstructSurface gives them)
Faces ReconstructShuffled(const Points3& points, unsigned seed)
{
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(seed));
  Points3 shuffled;
  for (std::size_t i : order)
  {
    shuffled.push_back(points[i]);
  }
  Faces faces = ReconstructSurface(shuffled);
  for (auto& f : faces)
  {
    for (Index& v : f)
    {
      v = static_cast<Index>(order[static_cast<std::size_t>(v)]);
    }
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

} // namespace

TEST(SurfaceReconstruction, SphereCapIsAConsistentlyWoundDiskThroughItsPoints)
{
  const Points3 points = SphereCap(40, 0.6, 1);
  const Faces faces = ReconstructSurface(points);
  ASSERT_GT(faces.size(), points.size()); // a disk of n points has about 2n triangles
  const auto edges = DirectedEdges(faces);
  std::vector<char> used(points.size(), 0);
  for (const auto& f : faces)
  {
    for (Index v : f)
    {
      used[static_cast<std::size_t>(v)] = 1;
    }
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "points left out of the surface";
  int boundary = 0;
  for (const auto& [edge, uses] : edges)
  {
    EXPECT_EQ(uses, 1) << "an edge used twice the same way: not consistently wound";
    const auto twin = edges.find({ edge.second, edge.first });
    boundary += twin == edges.end() ? 1 : 0;
  }
  // the boundary is the cap's rim: one loop of its outer points, the front's steps along it up
  // to about four spacings, where it cuts across the convex rim (the rim is 2 pi 0.6 / 0.03 =
  // 126 spacings long; the selection drops such long triangles itself)
  Points3 normals(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    normals[i] = points[i].normalized();
  }
  const FaceBoundary rim =
    FaceBoundaryLoop(points, normals, faces, std::vector<char>(points.size(), 0), -1);
  ASSERT_FALSE(rim.Closed);
  EXPECT_EQ(static_cast<int>(rim.Loop.size()), boundary);
  EXPECT_GT(boundary, 60);
  EXPECT_LT(boundary, 200);
  for (std::size_t a = 0; a < rim.Loop.size(); ++a)
  {
    const Vector3& p = points[static_cast<std::size_t>(rim.Loop[a])];
    const Vector3& q = points[static_cast<std::size_t>(rim.Loop[(a + 1) % rim.Loop.size()])];
    EXPECT_LT((p - q).norm(), 5 * 0.03) << "a boundary step across the cap";
  }
  for (Index v : rim.Loop)
  {
    const Vector3& p = points[static_cast<std::size_t>(v)];
    EXPECT_GT(std::hypot(p.x(), p.y()), 0.6 - 2 * 0.03) << "a loop point far inside the rim";
  }
}

TEST(SurfaceReconstruction, DependsOnThePositionsNotOnTheirOrder)
{
  const Points3 points = SphereCap(30, 0.5, 2);
  const Faces expected = ReconstructSurface(points);
  const Faces got = ReconstructShuffled(points, 5);
  EXPECT_EQ(got, expected);
}

// A regular grid on a cylinder, whose square cells tie between their two diagonals: the same
// surface, wound the same way, with the points in any order and other memory in use.
TEST(SurfaceReconstruction, TiesOfARegularGridGoByPosition)
{
  Points3 grid;
  for (int j = 0; j < 30; ++j)
  {
    for (int i = 0; i < 24; ++i)
    {
      const double a = 0.05 * i;
      grid.emplace_back(std::cos(a), std::sin(a), 0.05 * j);
    }
  }
  const Faces expected = ReconstructSurface(grid);
  ASSERT_GT(expected.size(), grid.size());
  std::vector<std::vector<double>> ballast;
  for (int run = 0; run < 6; ++run)
  {
    ballast.emplace_back(
      static_cast<std::size_t>(1000 * (run + 1)), 1.0); // (moves what the allocator hands out)
    const Faces got = ReconstructShuffled(grid, static_cast<unsigned>(run));
    Faces differ;
    std::set_symmetric_difference(
      got.begin(), got.end(), expected.begin(), expected.end(), std::back_inserter(differ));
    EXPECT_TRUE(differ.empty()) << "run " << run << ": " << differ.size() << " of "
                                << expected.size() << " faces differ, the first "
                                << differ.front()[0] << " " << differ.front()[1] << " "
                                << differ.front()[2];
  }
}

TEST(SurfaceReconstruction, NothingFromAPlaneOrTooFewPoints)
{
  Points3 plane;
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 10; ++i)
    {
      plane.emplace_back(i, j, 0.0);
    }
  }
  EXPECT_TRUE(ReconstructSurface(plane).empty());
  EXPECT_TRUE(ReconstructSurface({ Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 1) }).empty());
  EXPECT_TRUE(ReconstructSurface({}).empty());
}

// the selection's loop from the reconstructed rim: closed, of distinct patch points, short
// steps, the patch inside it; on a plane the reconstruction gives nothing and the polar loop
// stays exactly
TEST(SurfaceReconstruction, SelectionLoopFollowsTheReconstructedRim)
{
  const Points3 points = SphereCap(60, 0.8, 3);
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.0, 0.0, 1.0);
  options.Radius = 0.5;
  options.ReconstructSurface = false; // (the rim's loop, not the surface's)
  PatchSelection polar, reconstructed;
  options.ReconstructBoundary = false;
  ASSERT_NO_THROW(polar = SelectGeodesicPatch(points, {}, options));
  options.ReconstructBoundary = true;
  ASSERT_NO_THROW(reconstructed = SelectGeodesicPatch(points, {}, options));
  const IndexList& loop = reconstructed.BoundaryLoop;
  ASSERT_GT(loop.size(), 40u);
  EXPECT_TRUE(reconstructed.BoundaryReconstructed);
  EXPECT_FALSE(polar.BoundaryReconstructed);
  std::vector<Index> sorted = loop;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end()) << "a point twice on the loop";
  double longest = 0.0;
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    const Vector3& p =
      points[static_cast<std::size_t>(reconstructed.PatchIds[static_cast<std::size_t>(loop[a])])];
    const Vector3& q = points[static_cast<std::size_t>(
      reconstructed.PatchIds[static_cast<std::size_t>(loop[(a + 1) % loop.size()])])];
    longest = std::max(longest, (p - q).norm());
  }
  EXPECT_LT(longest, 3.0 * reconstructed.MeanSpacing);
  // counter-clockwise round the pole seen from outside, every patch point inside it (the cap
  // projects one-to-one onto the plane z = 0)
  double area = 0.0;
  std::vector<Vector2> polygon;
  for (Index b : loop)
  {
    const Vector3& p =
      points[static_cast<std::size_t>(reconstructed.PatchIds[static_cast<std::size_t>(b)])];
    polygon.emplace_back(p.x(), p.y());
  }
  for (std::size_t a = 0; a < polygon.size(); ++a)
  {
    const Vector2& p = polygon[a];
    const Vector2& q = polygon[(a + 1) % polygon.size()];
    area += 0.5 * (p.x() * q.y() - p.y() * q.x());
  }
  EXPECT_GT(area, 0.0);
  std::vector<char> onLoop(reconstructed.PatchIds.size(), 0);
  for (Index b : loop)
  {
    onLoop[static_cast<std::size_t>(b)] = 1;
  }
  for (std::size_t i = 0; i < reconstructed.PatchIds.size(); ++i)
  {
    if (onLoop[i])
    {
      continue;
    }
    const Vector3& p = points[static_cast<std::size_t>(reconstructed.PatchIds[i])];
    double winding = 0.0;
    for (std::size_t a = 0; a < polygon.size(); ++a)
    {
      const Vector2 u = polygon[a] - Vector2(p.x(), p.y());
      const Vector2 v = polygon[(a + 1) % polygon.size()] - Vector2(p.x(), p.y());
      winding += std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
    }
    EXPECT_NEAR(winding, 2.0 * M_PI, 1e-6)
      << "patch point " << reconstructed.PatchIds[i] << " outside the loop";
  }

  Points3 plane;
  for (const Vector3& p : points)
  {
    plane.emplace_back(p.x(), p.y(), 0.0);
  }
  options.SeedPoint = Vector3::Zero();
  PatchSelection flat, flatPolar;
  ASSERT_NO_THROW(flat = SelectGeodesicPatch(plane, {}, options));
  options.ReconstructBoundary = false;
  ASSERT_NO_THROW(flatPolar = SelectGeodesicPatch(plane, {}, options));
  EXPECT_FALSE(flat.BoundaryReconstructed);
  EXPECT_EQ(flat.BoundaryLoop, flatPolar.BoundaryLoop);
  EXPECT_EQ(flat.PatchIds, flatPolar.PatchIds);
}

// Random points on a noisy saddle, and on a whole sphere: an oriented 2-manifold of genus 0 (a
// disk with small gaps, a sphere with them), every edge on at most two faces wound opposite
// ways and every boundary point on one stretch of boundary (no two fans meeting at a point).
TEST(SurfaceReconstruction, RandomSamplingsGiveAManifoldWithoutHandles)
{
  std::mt19937 random(4);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.2 * 0.02);
  Points3 saddle, sphere;
  for (int i = 0; i < 10000; ++i)
  {
    const double x = uniform(random), y = uniform(random);
    saddle.emplace_back(x, y, 0.5 * (x * x - y * y) + noise(random));
    Vector3 p(uniform(random), uniform(random), uniform(random));
    while (p.norm() > 1.0 || p.norm() < 0.1)
    {
      p = Vector3(uniform(random), uniform(random), uniform(random));
    }
    sphere.push_back(p.normalized());
  }
  for (const Points3* points : { &saddle, &sphere })
  {
    const Faces faces = ReconstructSurface(*points);
    ASSERT_GT(faces.size(), 1.9 * static_cast<double>(points->size()));
    const auto edges = DirectedEdges(faces);
    std::map<Index, Index> next; // along the boundary
    std::size_t undirected = 0;
    for (const auto& [edge, uses] : edges)
    {
      ASSERT_EQ(uses, 1) << "an edge used twice the same way";
      const bool twin = edges.count({ edge.second, edge.first }) != 0;
      undirected += !twin || edge.first < edge.second ? 1 : 0;
      if (!twin)
      {
        EXPECT_TRUE(next.emplace(edge.first, edge.second).second)
          << "a pinch at point " << edge.first;
      }
    }
    std::size_t cycles = 0;
    std::map<Index, char> walked;
    for (const auto& [start, ignored] : next)
    {
      for (Index v = start; !walked[v]; v = next[v])
      {
        walked[v] = 1;
        cycles += v == start ? 1 : 0;
      }
    }
    // parts joined by edges, each of genus 0: V - E + F = sum over the parts of 2 - cycles
    std::map<Index, Index> part;
    auto find = [&](Index v) {
      while (part[v] != v)
      {
        v = part[v] = part[part[v]];
      }
      return v;
    };
    for (const auto& f : faces)
    {
      for (const Index v : f)
      {
        part.emplace(v, v);
      }
      part[find(f[0])] = find(f[1]);
      part[find(f[1])] = find(f[2]);
    }
    std::size_t parts = 0;
    for (const auto& [v, p] : part)
    {
      parts += find(v) == v ? 1 : 0;
    }
    const auto euler = static_cast<long>(part.size()) - static_cast<long>(undirected) +
      static_cast<long>(faces.size());
    EXPECT_EQ(euler, 2 * static_cast<long>(parts) - static_cast<long>(cycles))
      << "handles: " << parts << " parts, " << cycles << " boundary cycles";
    EXPECT_LE(parts, 3u);
    if (points == &sphere)
    {
      EXPECT_LT(next.size(), points->size() / 50) << "the sphere is not closed";
    }
  }
}
