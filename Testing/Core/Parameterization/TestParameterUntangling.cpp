#include "FoldOverCount.h"
#include "GridMesh.h"
#include "ParameterUntangling.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

using namespace pointdetail;
using pointdetail::fixtures::GridMesh;
using pointdetail::fixtures::MakeGridMesh;

namespace
{
void ExpectBorderKept(const GridMesh& mesh, const Points2& before)
{
  for (std::size_t v = 0; v < mesh.UV.size(); ++v)
  {
    if (mesh.Border[v])
    {
      ASSERT_EQ(mesh.UV[v], before[v]) << "border point " << v << " moved";
    }
  }
}
} // namespace

TEST(MeshUntangling, FoldedFacesAreUnfoldedAndTheBorderStays)
{
  GridMesh mesh = MakeGridMesh(12);
  // two interior vertices pushed across their neighbours: several faces fold
  mesh.UV[5 + 5 * 12] += Vector2(0.2, 0.13);
  mesh.UV[7 + 3 * 12] -= Vector2(0.15, 0.0);
  ASSERT_GT(CountUVOrientationFlips(mesh.UV, mesh.Triangles).Flipped, 0);
  const Points2 before = mesh.UV;
  const UntanglingReport report =
    UntangleOverMesh(mesh.UV, mesh.Points, mesh.Triangles, mesh.Border);
  EXPECT_GT(report.Before, 0);
  EXPECT_EQ(report.After, 0);
  EXPECT_EQ(CountUVOrientationFlips(mesh.UV, mesh.Triangles).Flipped, 0);
  ExpectBorderKept(mesh, before);
  // far from the folds (beyond two rings) nothing moved
  EXPECT_EQ(mesh.UV[10 + 10 * 12], before[10 + 10 * 12]);
}

TEST(MeshUntangling, AnUnfoldedMeshIsLeftAlone)
{
  GridMesh mesh = MakeGridMesh(8);
  const Points2 before = mesh.UV;
  const UntanglingReport report =
    UntangleOverMesh(mesh.UV, mesh.Points, mesh.Triangles, mesh.Border);
  EXPECT_EQ(report.Before, 0);
  EXPECT_EQ(report.Passes, 0);
  EXPECT_EQ(mesh.UV, before);
  mesh.Triangles.push_back({ 0, 1, 999 });
  EXPECT_THROW(UntangleOverMesh(mesh.UV, mesh.Points, mesh.Triangles, mesh.Border), std::exception);
}

// a point cloud (no faces) whose parameters have points swapped past their neighbours: the
// Delaunay triangles of UV flip against the normals there, and untangling removes every flip
// while the border stays
TEST(PointCloudUntangling, SwappedParametersAreUnfoldedAndTheBorderStays)
{
  GridMesh grid = MakeGridMesh(30);
  const Points3 normals(grid.Points.size(), Vector3(0, 0, 1));
  Points2 uv = grid.UV;
  const double h = 1.0 / 29.0;
  for (Index i : { 5 + 5 * 30, 12 + 17 * 30, 20 + 8 * 30, 24 + 22 * 30 })
  {
    uv[i] += Vector2(1.6 * h, 1.3 * h); // past the neighbour diagonally beyond it
  }
  const Points2 before = uv;
  const FoldOverReport folded = CountFoldOvers(grid.Points, normals, uv, 4 * h);
  ASSERT_GT(folded.Flipped, 0);
  const UntanglingReport report = UntangleOverPoints(uv, grid.Points, normals, grid.Border, 8, 0.0);
  EXPECT_EQ(report.Before, folded.Flipped);
  EXPECT_EQ(report.After, 0);
  EXPECT_EQ(CountFoldOvers(grid.Points, normals, uv, 4 * h).Flipped, 0);
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    if (grid.Border[i])
    {
      EXPECT_EQ(uv[i], before[i]);
    }
  }
}

// the loop's points slide along the rectangle's sides: one pushed past its neighbour on the
// side (a loop that zigzags) folds the triangles along the side, and sliding undoes it
TEST(PointCloudUntangling, ALoopPointPastItsNeighborSlidesBack)
{
  GridMesh grid = MakeGridMesh(20);
  const Points3 normals(grid.Points.size(), Vector3(0, 0, 1));
  std::vector<char> fixed(grid.Points.size(), 0);
  for (std::size_t i = 0; i < fixed.size(); ++i)
  {
    fixed[i] = grid.Border[i] ? 2 : 0;
  }
  for (Index corner : { 0, 19, 19 * 20, 20 * 20 - 1 })
  {
    fixed[static_cast<std::size_t>(corner)] = 1;
  }
  Points2 uv = grid.UV;
  const double h = 1.0 / 19.0;
  uv[7].x() += 1.5 * h; // on the side v = 0, past point 8
  ASSERT_GT(CountFoldOvers(grid.Points, normals, uv, 4 * h).Flipped, 0);
  const UntanglingReport report = UntangleOverPoints(uv, grid.Points, normals, fixed, 8, 0.0);
  EXPECT_EQ(report.After, 0);
  EXPECT_EQ(CountFoldOvers(grid.Points, normals, uv, 4 * h).Flipped, 0);
  EXPECT_EQ(uv[7].y(), 0.0); // still on its side
  EXPECT_GT(uv[7].x(), uv[6].x());
  EXPECT_LT(uv[7].x(), uv[8].x());
  for (Index corner : { 0, 19, 19 * 20, 20 * 20 - 1 })
  {
    EXPECT_EQ(uv[static_cast<std::size_t>(corner)], grid.UV[static_cast<std::size_t>(corner)]);
  }
}

TEST(PointCloudUntangling, AnUnfoldedCloudIsLeftAlone)
{
  GridMesh grid = MakeGridMesh(12);
  const Points3 normals(grid.Points.size(), Vector3(0, 0, 1));
  Points2 uv = grid.UV;
  const UntanglingReport report = UntangleOverPoints(uv, grid.Points, normals, grid.Border, 8, 0.0);
  EXPECT_EQ(report.Before, 0);
  EXPECT_EQ(report.Passes, 0);
  EXPECT_EQ(uv, grid.UV);
}

// what the local steps cannot reach in their passes (the middle of the mesh mirrored, one pass
// allowed), Tutte's embedding of the whole mesh with its border where it is undoes
TEST(MeshUntangling, WhatTheLocalStepsLeaveTheWholeMeshsEmbeddingUndoes)
{
  GridMesh mesh = MakeGridMesh(14);
  for (std::size_t v = 0; v < mesh.UV.size(); ++v)
  {
    if ((mesh.UV[v] - Vector2(0.5, 0.5)).norm() < 0.3)
    {
      mesh.UV[v].x() = 1.0 - mesh.UV[v].x();
    }
  }
  ASSERT_GT(CountUVOrientationFlips(mesh.UV, mesh.Triangles).Flipped, 20);
  const Points2 before = mesh.UV;
  const UntanglingReport report =
    UntangleOverMesh(mesh.UV, mesh.Points, mesh.Triangles, mesh.Border, { 0.0, 1.0, 0.0, 1.0 }, 1);
  EXPECT_EQ(report.Triangles, static_cast<Index>(mesh.Triangles.size()));
  EXPECT_GT(report.Before, 20);
  EXPECT_EQ(report.After, 0);
  EXPECT_EQ(CountUVOrientationFlips(mesh.UV, mesh.Triangles).Flipped, 0);
  ExpectBorderKept(mesh, before);
}

// A cloud of 100k points is searched for folds window by window (never triangulated at once):
// the windows find the triangles and the folds that the whole triangulation has, but for a
// sliver whose circumcircle reaches past a window's margin (a point pushed across its neighbours
// makes one), which one window's points can leave Delaunay where the whole cloud's do not
TEST(PointCloudUntangling, TheWindowsFindTheFoldsOfTheWholeTriangulation)
{
  const int n = 320;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double h = 1.0 / (n - 1);
  Points3 points;
  Points2 uv;
  std::vector<char> fixed;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const bool border = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      const double u = i * h + (border ? 0.0 : jitter(random) * h),
                   v = j * h + (border ? 0.0 : jitter(random) * h);
      points.emplace_back(u, v, 0.0);
      uv.emplace_back(u, v);
      fixed.push_back(border ? 1 : 0);
    }
  }
  const Points3 normals(points.size(), Vector3(0, 0, 1));
  for (Index k : { 5 + 5 * n, 100 + 160 * n, 250 + 40 * n, 300 + 300 * n, 160 + 161 * n })
  {
    uv[static_cast<std::size_t>(k)] += Vector2(1.6 * h, 1.3 * h); // past its diagonal neighbour
  }
  const FoldOverReport whole = CountFoldOvers(points, normals, uv, 4 * h);
  ASSERT_GT(whole.Flipped, 4);
  const UntanglingReport report = UntangleOverPoints(uv, points, normals, fixed, 8, 4 * h);
  EXPECT_LE(std::abs(report.Before - whole.Flipped), 1)
    << report.Before << " against " << whole.Flipped;
  EXPECT_EQ(report.Triangles, whole.Triangles);
  EXPECT_EQ(report.After, 0);
  EXPECT_EQ(CountFoldOvers(points, normals, uv, 4 * h).Flipped, 0);
}
