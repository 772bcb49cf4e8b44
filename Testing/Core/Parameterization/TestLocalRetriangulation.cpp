// The retriangulation of the regions that turn against the normals: a point a first solve put
// on the wrong side of its neighbours comes back among them, and the disk stays a disk with the
// same boundary and the same points.
#include "DelaunayTriangulation2.h"
#include "LocalRetriangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace pointdetail;

namespace
{

using Triangles = std::vector<std::array<Index, 3>>;

std::map<std::pair<Index, Index>, int> EdgeUses(const Triangles& triangles)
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
  return uses;
}

std::set<std::pair<Index, Index>> Boundary(const Triangles& triangles)
{
  std::set<std::pair<Index, Index>> boundary;
  for (const auto& [edge, count] : EdgeUses(triangles))
  {
    if (count == 1)
    {
      boundary.insert(edge);
    }
  }
  return boundary;
}

std::set<Index> Vertices(const Triangles& triangles)
{
  std::set<Index> vertices;
  for (const auto& t : triangles)
  {
    vertices.insert(t.begin(), t.end());
  }
  return vertices;
}

} // namespace

TEST(LocalRetriangulation, BringsAMisplacedPointBackAmongItsNeighbors)
{
  // a wavy sheet over a random sampling of the unit square; one point's first parameter lies
  // past its nearest neighbour, so the triangulation of the parameters turns its triangles over
  std::mt19937 random(21);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  Points3 points;
  Points3 normals;
  Points2 first;
  std::vector<char> fixed;
  auto height = [](double x, double y) { return 0.1 * std::sin(3 * x) * std::cos(2 * y); };
  for (int k = 0; k < 800; ++k)
  {
    const double x = coordinate(random), y = coordinate(random);
    points.emplace_back(x, y, height(x, y));
    normals.push_back(Vector3(
      -0.3 * std::cos(3 * x) * std::cos(2 * y), 0.2 * std::sin(3 * x) * std::sin(2 * y), 1.0)
                        .normalized());
    first.emplace_back(x, y);
    fixed.push_back(0);
  }
  const std::size_t p = 0;
  std::size_t q = 1;
  for (std::size_t k = 1; k < points.size(); ++k)
  {
    q = (first[k] - first[p]).squaredNorm() < (first[q] - first[p]).squaredNorm() ? k : q;
  }
  first[p] = first[q] + 0.8 * (first[q] - first[p]);
  Triangles triangles = TriangulatedParameters(first);
  const auto boundary = Boundary(triangles);
  const auto vertices = Vertices(triangles);
  const LocalRetriangulationReport report =
    RetriangulateInvertedRegions(points, normals, triangles, fixed);
  EXPECT_GT(report.InvertedBefore, 0);
  EXPECT_GE(report.Regions, 1);
  EXPECT_EQ(report.InvertedAfter, 0);
  for (const auto& t : triangles)
  {
    EXPECT_FALSE(TurnsAgainstNormals(points, normals, t[0], t[1], t[2]));
  }
  // still a disk: the same boundary and points, every edge of at most two triangles, V - E + F = 1
  EXPECT_EQ(Boundary(triangles), boundary);
  EXPECT_EQ(Vertices(triangles), vertices);
  const auto uses = EdgeUses(triangles);
  for (const auto& [edge, count] : uses)
  {
    EXPECT_LE(count, 2);
  }
  EXPECT_EQ(static_cast<long>(vertices.size()) - static_cast<long>(uses.size()) +
      static_cast<long>(triangles.size()),
    1);
}

TEST(LocalRetriangulation, LeavesARightTriangulationAlone)
{
  std::mt19937 random(4);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  Points3 points;
  Points2 flat;
  for (int k = 0; k < 300; ++k)
  {
    const double x = coordinate(random), y = coordinate(random);
    points.emplace_back(x, y, 0.0);
    flat.emplace_back(x, y);
  }
  const Points3 normals(points.size(), Vector3::UnitZ());
  Triangles triangles = TriangulatedParameters(flat);
  const Triangles before = triangles;
  const LocalRetriangulationReport report =
    RetriangulateInvertedRegions(points, normals, triangles, std::vector<char>(points.size(), 0));
  EXPECT_EQ(report.Regions, 0);
  EXPECT_EQ(triangles, before);
}

TEST(LocalRetriangulation, RefusesMismatchedInput)
{
  Points3 points{ Vector3::Zero(), Vector3::UnitX(), Vector3::UnitY() };
  Triangles triangles{ { 0, 1, 2 } };
  EXPECT_THROW(
    RetriangulateInvertedRegions(points, {}, triangles, std::vector<char>(3, 0)), std::exception);
}
