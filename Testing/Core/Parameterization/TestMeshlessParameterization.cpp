#include "CoincidentPoints.h"
#include "DelaunayTriangulation2.h"
#include "Error.h"
#include "FoldOverCount.h"
#include "MeshlessParameterization.h"
#include "PointSimplification.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace pointdetail;

namespace
{

// every boundary point on the rectangle's sides, every interior point strictly inside
void ExpectBoundaryOnTheRectangle(const synthetic::DiskPatch& patch, const Points2& uv)
{
  std::vector<char> onBoundary(patch.Points.size(), 0);
  for (Index i : patch.Boundary)
  {
    onBoundary[i] = 1;
    const Vector2& q = uv[i];
    const double toSide =
      std::min({ std::abs(q.x()), std::abs(q.x() - 1), std::abs(q.y()), std::abs(q.y() - 1) });
    EXPECT_LT(toSide, 1e-14);
    EXPECT_GE(q.minCoeff(), -1e-14);
    EXPECT_LE(q.maxCoeff(), 1 + 1e-14);
  }
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    if (!onBoundary[i])
    {
      EXPECT_GT(uv[i].minCoeff(), 0.0);
      EXPECT_LT(uv[i].maxCoeff(), 1.0);
    }
  }
}

} // namespace

TEST(MeshlessParameterization, PlanarDiskWithoutFoldOvers)
{
  const auto patch =
    synthetic::MakeDisk(60, 160, synthetic::BumpyPlane({ { 0.4, 0.5, 0.15, 0.05 } }));
  MeshlessParameterizationOptions options;
  const auto result = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
  ExpectBoundaryOnTheRectangle(patch, result.UV);
  EXPECT_FALSE(result.LoopReversed);
  const auto report = CountFoldOvers(patch.Points, patch.Normals, result.UV, 4.0 / 60);
  EXPECT_GT(report.Triangles, static_cast<Index>(patch.Points.size()));
  EXPECT_EQ(report.Flipped, 0);
}

TEST(MeshlessParameterization, TheIterativeSolverGivesTheDirectSolutionOrSaysItStoppedShort)
{
  const auto patch =
    synthetic::MakeDisk(40, 120, synthetic::BumpyPlane({ { 0.4, 0.5, 0.15, 0.05 } }));
  for (const auto weights : { MeshlessWeights::MeanValue, MeshlessWeights::ReciprocalDistance })
  {
    MeshlessParameterizationOptions options;
    options.Weights = weights;
    options.SolveOverTriangulation = false; // the meshless system alone
    const auto direct = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
    options.DirectSolverLimit = 0; // every system iteratively (CG, or BiCGSTAB for mean values)
    const auto iterative =
      ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
    double largest = 0.0;
    for (std::size_t i = 0; i < direct.UV.size(); ++i)
    {
      largest = std::max(largest, (direct.UV[i] - iterative.UV[i]).norm());
    }
    EXPECT_LT(largest, 1e-6);
    // one iteration does not solve it: an error, not a parameterization that is merely finite
    options.MaximumIterations = 1;
    try
    {
      ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
      ADD_FAILURE() << "one iteration was accepted";
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("was not solved"), std::string::npos) << e.what();
    }
  }
}

TEST(MeshlessParameterization, ClockwiseLoopIsReoriented)
{
  auto patch = synthetic::MakeDisk(40, 100, synthetic::BumpyPlane({}));
  std::reverse(patch.Boundary.begin(), patch.Boundary.end());
  const auto result = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, {});
  EXPECT_TRUE(result.LoopReversed);
  const auto report = CountFoldOvers(patch.Points, patch.Normals, result.UV, 4.0 / 40);
  EXPECT_EQ(report.Flipped, 0);
}

TEST(MeshlessParameterization, HybridSchemeMatchesTheFullSolve)
{
  const auto patch = synthetic::MakeDisk(150, 300, synthetic::SphereCap(0.8));
  MeshlessParameterizationOptions options;
  const auto full = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
  options.SimplifiedPointCount = 2000;
  const auto hybrid = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
  EXPECT_LT(hybrid.SolvedPointCount, static_cast<Index>(patch.Points.size()) / 4);
  EXPECT_GT(hybrid.SolvedPointCount, 1500);
  ExpectBoundaryOnTheRectangle(patch, hybrid.UV);
  double worst = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < patch.Points.size(); ++i)
  {
    worst = std::max(worst, (full.UV[i] - hybrid.UV[i]).norm());
    sum += (full.UV[i] - hybrid.UV[i]).norm();
  }
  EXPECT_LT(worst, 0.04); // near the corners, where the map is most distorted
  EXPECT_LT(sum / patch.Points.size(), 0.01);
  const auto fullReport = CountFoldOvers(patch.Points, patch.Normals, full.UV, 4.0 / 150);
  EXPECT_EQ(fullReport.Flipped, 0);
  EXPECT_LT(fullReport.Degenerate, fullReport.Triangles / 100);
  // the embedding of a strongly curved cap still flips a few triangles next to the boundary
  // (3 of 34000 here): measured, kept below one in ten thousand
  const auto hybridReport = CountFoldOvers(patch.Points, patch.Normals, hybrid.UV, 4.0 / 150);
  EXPECT_LE(hybridReport.Flipped * 10000, hybridReport.Triangles);
  EXPECT_LT(hybridReport.Degenerate, hybridReport.Triangles / 100);
}

TEST(MeshlessParameterization, GivenCornersAreUsed)
{
  const auto patch = synthetic::MakeDisk(30, 80, synthetic::BumpyPlane({}));
  MeshlessParameterizationOptions options;
  options.Corners = { 10, 30, 50, 70 };
  const auto result = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
  EXPECT_EQ(result.UV[patch.Boundary[10]], Vector2(0, 0));
  EXPECT_EQ(result.UV[patch.Boundary[30]], Vector2(1, 0));
  EXPECT_EQ(result.UV[patch.Boundary[50]], Vector2(1, 1));
  EXPECT_EQ(result.UV[patch.Boundary[70]], Vector2(0, 1));
  options.Corners = { 10, 10, 50, 70 };
  EXPECT_THROW(
    ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options), std::exception);
  options.Corners = { 10, -1, 50, 70 };
  EXPECT_THROW(
    ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options), std::exception);
}

TEST(MeshlessParameterization, RejectsBadInput)
{
  const auto patch = synthetic::MakeDisk(20, 40, synthetic::BumpyPlane({}));
  MeshlessParameterizationOptions options;
  EXPECT_THROW(ParameterizeMeshless({}, {}, {}, options), std::exception);
  EXPECT_THROW(
    ParameterizeMeshless(patch.Points, patch.Normals, { 0, 1, 2 }, options), std::exception);
  IndexList twice = patch.Boundary;
  twice[5] = twice[4];
  EXPECT_THROW(ParameterizeMeshless(patch.Points, patch.Normals, twice, options), std::exception);
  // a far-away cluster the neighbourhoods cannot reach
  auto split = patch;
  for (int k = 0; k < 20; ++k)
  {
    split.Points.emplace_back(10.0 + 0.01 * k, 10.0, 0.0);
    split.Normals.emplace_back(0, 0, 1);
  }
  try
  {
    ParameterizeMeshless(split.Points, split.Normals, split.Boundary, options);
    FAIL() << "a patch in two pieces must be rejected";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("not connected"), std::string::npos) << e.what();
  }
}

TEST(PointSimplification, HitsTheTargetAndKeepsTheBoundary)
{
  const auto patch = synthetic::MakeDisk(200, 400, synthetic::SphereCap(1.0));
  const IndexList kept = SimplifyPoints(patch.Points, 3000, patch.Boundary);
  EXPECT_GT(kept.size(), 2400u);
  EXPECT_LT(kept.size(), 3600u);
  for (Index b : patch.Boundary)
  {
    EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), b));
  }
}

TEST(PointSimplification, ChoosesByPositionAndFindsTheCellOnAThinStrip)
{
  // a strip 50 times as long as wide, bent (its box is no flat square), 60,000 random points:
  // the subset hits the target; the same points reversed give the same subset's positions
  std::mt19937 random(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Points3 strip;
  for (int k = 0; k < 60000; ++k)
  {
    const double s = 5.0 * unit(random), w = 0.1 * unit(random);
    strip.emplace_back(std::cos(s), std::sin(s), w);
  }
  auto positions = [](const Points3& points, const IndexList& kept) {
    std::vector<std::array<double, 3>> where;
    for (Index i : kept)
      where.push_back({ points[i].x(), points[i].y(), points[i].z() });
    std::sort(where.begin(), where.end());
    return where;
  };
  const IndexList kept = SimplifyPoints(strip, 2000, {});
  EXPECT_GT(kept.size(), 1800u);
  EXPECT_LT(kept.size(), 2200u);
  Points3 reversed(strip.rbegin(), strip.rend());
  EXPECT_EQ(positions(strip, kept), positions(reversed, SimplifyPoints(reversed, 2000, {})));
  // a regular grid of whole numbers over a box of 256 (the centroids' fixed point is then
  // exact): a cell's centroid often lies exactly halfway between points, and the lower by
  // position stays, whichever came first
  Points3 grid;
  for (int j = 0; j <= 256; ++j)
    for (int i = 0; i <= 256; ++i)
      grid.emplace_back(i, j, 0.0);
  Points3 gridReversed(grid.rbegin(), grid.rend());
  EXPECT_EQ(positions(grid, SimplifyPoints(grid, 2000, {})),
    positions(gridReversed, SimplifyPoints(gridReversed, 2000, {})));
}

TEST(CoincidentPoints, EachCopyNamesTheFirstPointAtItsPosition)
{
  // 5,000 points at 2,000 positions, shuffled, and -0 beside 0: checked against a search of
  // every earlier point
  std::mt19937 random(4);
  Points3 points;
  for (int k = 0; k < 5000; ++k)
  {
    const int d = k < 2000 ? k : static_cast<int>(random() % 2000);
    points.emplace_back(0.001 * (d % 13), 0.01 * (d / 13), d % 5);
  }
  std::shuffle(points.begin(), points.end(), random);
  points.emplace_back(-0.0, 5.0, 5.0);
  points.emplace_back(0.0, 5.0, 5.0);
  const std::vector<Index> first = FirstAtSamePosition(points);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    Index expected = static_cast<Index>(i);
    for (std::size_t j = 0; j < i; ++j)
      if (points[j] == points[i])
      {
        expected = static_cast<Index>(j);
        break;
      }
    ASSERT_EQ(first[i], expected) << "point " << i;
  }
  EXPECT_EQ(first.back(), static_cast<Index>(points.size() - 2));
}

TEST(MeshlessParameterization, CoincidentPointsShareTheirParameter)
{
  // a mesh read with one vertex per face corner has many copies of each position
  auto patch = synthetic::MakeDisk(40, 100, synthetic::BumpyPlane({ { 0.5, 0.5, 0.2, 0.05 } }));
  const std::size_t original = patch.Points.size();
  for (std::size_t i = 0; i < original; i += 3)
  {
    patch.Points.push_back(patch.Points[i]);
    patch.Normals.push_back(patch.Normals[i]);
  }
  // the loop visits a boundary point and its copy one after the other
  const Index copyOfFirst = static_cast<Index>(original); // copy of point 0, a boundary point
  patch.Boundary.insert(patch.Boundary.begin() + 1, copyOfFirst);
  MeshlessParameterizationOptions options;
  options.SimplifiedPointCount = 500;
  const auto result = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
  for (std::size_t k = original, i = 0; k < patch.Points.size(); ++k, i += 3)
  {
    EXPECT_EQ(result.UV[k], result.UV[i]);
  }
  // solved over the distinct points' triangles, which come back over the first of each
  EXPECT_TRUE(result.SolvedOverTriangulation) << result.TriangulationReport;
  ASSERT_GT(result.TriangleCount, 0);
  for (const auto& t : result.Triangles)
  {
    for (const Index v : t)
    {
      EXPECT_LT(v, static_cast<Index>(original));
    }
  }
  Points3 points(patch.Points.begin(), patch.Points.begin() + original);
  Points3 normals(patch.Normals.begin(), patch.Normals.begin() + original);
  Points2 uv(result.UV.begin(), result.UV.begin() + original);
  EXPECT_EQ(CountFoldOvers(points, normals, uv, 4.0 / 40).Flipped, 0);

  // the same through the scheme for a patch split over processes (here one), which merges them
  // as the serial one does: the same parameters, subset and corners
  std::vector<std::int64_t> keys(patch.Points.size());
  std::iota(keys.begin(), keys.end(), 0);
  std::vector<std::pair<Index, Index>> loop;
  for (std::size_t k = 0; k < patch.Boundary.size(); ++k)
  {
    loop.emplace_back(patch.Boundary[k], static_cast<Index>(k));
  }
  options.PointKeys = keys;
  const auto serial = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
  const auto grouped = ParameterizeMeshless(patch.Points, patch.Normals, keys, loop,
    static_cast<Index>(patch.Boundary.size()), options, ProcessGroup::Single());
  ASSERT_EQ(grouped.UV.size(), serial.UV.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < serial.UV.size(); ++i)
  {
    worst = std::max(worst, (grouped.UV[i] - serial.UV[i]).norm());
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(grouped.Simplified, serial.Simplified);
  EXPECT_EQ(grouped.Corners, serial.Corners);
}

// 100k points with 2,000 solved: the loop (1,118 points) is far denser than the subset inside
// it. Solved whole, it skewed the convex combinations of the subset's points next to it, and
// 2,076 triangles by the rim folded; with its share at the subset's spacing, 18 do.
TEST(MeshlessParameterization, AHybridSchemeWithADenseLoopKeepsTheRimUnfolded)
{
  const int n = static_cast<int>(std::sqrt(100000 / (M_PI / 4.0)));
  const auto patch = synthetic::MakeDisk(n, static_cast<int>(M_PI * n), synthetic::SphereCap(1.5));
  MeshlessParameterizationOptions options;
  options.SimplifiedPointCount = 2000;
  const auto hybrid = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
  ExpectBoundaryOnTheRectangle(patch, hybrid.UV);
  EXPECT_LT(hybrid.SolvedPointCount, 2200);
  const auto report = CountFoldOvers(patch.Points, patch.Normals, hybrid.UV, 8.0 / n);
  EXPECT_GT(report.Triangles, 190000);
  EXPECT_LE(report.Flipped * 5000, report.Triangles)
    << report.Flipped << " of " << report.Triangles;
}

namespace
{

// uniform random points (clumps and gaps) of the disk of SyntheticPatches, lifted alike
template <typename Lift>
synthetic::DiskPatch RandomDisk(int inner, int boundaryCount, Lift lift, unsigned seed)
{
  synthetic::DiskPatch patch = synthetic::MakeDisk(2, boundaryCount, lift); // (the rim only)
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  const double gap = 0.5 * M_PI / boundaryCount; // half the rim's spacing
  while (static_cast<int>(patch.Points.size()) < boundaryCount + inner)
  {
    const double x = coordinate(random), y = coordinate(random);
    if (std::hypot(x - 0.5, y - 0.5) < 0.5 - gap)
    {
      const auto [p, normal] = lift(x, y);
      patch.Points.push_back(p);
      patch.Normals.push_back(normal);
    }
  }
  return patch;
}

// the faces of the Delaunay triangulation of the true parameters (x, y) that turn against the
// others in UV: the folds by ground truth
Index FoldedTrueFaces(const synthetic::DiskPatch& patch, const Points2& uv)
{
  Points2 truth;
  for (const Vector3& p : patch.Points)
  {
    truth.emplace_back(p.x(), p.y());
  }
  return CountUVOrientationFlips(uv, TriangulatedParameters(truth)).Flipped;
}

} // namespace

TEST(MeshlessParameterization, OverItsTriangulationARandomSamplingFoldsNothing)
{
  const auto patch = RandomDisk(3000, 120, synthetic::SphereCap(0.8), 17);
  for (const Index simplified : { Index(0), Index(800) })
  {
    MeshlessParameterizationOptions options;
    options.SimplifiedPointCount = simplified;
    const auto result = ParameterizeMeshless(patch.Points, patch.Normals, patch.Boundary, options);
    ASSERT_TRUE(result.SolvedOverTriangulation) << result.TriangulationReport;
    EXPECT_EQ(result.InvertedAfterFlips, 0);
    EXPECT_GT(result.TriangleCount, result.SolvedPointCount);
    ExpectBoundaryOnTheRectangle(patch, result.UV);
    for (const auto& t : result.Triangles) // one-to-one over its own triangles
    {
      const Vector2 e = result.UV[t[1]] - result.UV[t[0]], f = result.UV[t[2]] - result.UV[t[0]];
      EXPECT_GT(e.x() * f.y() - e.y() * f.x(), 0.0);
    }
    EXPECT_EQ(FoldedTrueFaces(patch, result.UV), 0) << simplified << " points solved";
  }
}
