// The parameterization over a mesh's own faces: one-to-one on a triangulated disk (Tutte,
// Floater), holes closed for the solve, and a clear "not solved" on faces that are no disk
// bounded by the loop.
#include "FaceParameterization.h"
#include "FoldOverCount.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pointdetail;

namespace
{

struct Mesh
{
  Points3 Points;
  std::vector<std::array<Index, 3>> Faces;
  IndexList Loop; // the outer boundary, counter-clockwise
};

// a polar grid on the unit disk, rings x sectors, on a wavy height field; the rings' radii
// jittered so that the triangles are uneven (slivers among them), the sectors twisted so that
// the triangulation is far from the Delaunay one
Mesh WavyDisk(int rings, int sectors, std::uint32_t seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Mesh mesh;
  auto height = [](double x, double y) { return 0.3 * std::sin(3 * x) * std::cos(2 * y); };
  mesh.Points.emplace_back(0.0, 0.0, height(0, 0));
  for (int r = 1; r <= rings; ++r)
  {
    for (int s = 0; s < sectors; ++s)
    {
      const double radius = (r + (r < rings ? jitter(random) : 0.0)) / rings;
      const double angle = 2 * M_PI * (s + 0.4 * r) / sectors;
      const double x = radius * std::cos(angle), y = radius * std::sin(angle);
      mesh.Points.emplace_back(x, y, height(x, y));
    }
  }
  auto at = [&](int r, int s) {
    return r == 0 ? Index(0) : static_cast<Index>(1 + (r - 1) * sectors + (s % sectors));
  };
  for (int s = 0; s < sectors; ++s)
  {
    mesh.Faces.push_back({ at(0, 0), at(1, s), at(1, s + 1) });
  }
  for (int r = 1; r < rings; ++r)
  {
    for (int s = 0; s < sectors; ++s)
    {
      mesh.Faces.push_back({ at(r, s), at(r + 1, s), at(r + 1, s + 1) });
      mesh.Faces.push_back({ at(r, s), at(r + 1, s + 1), at(r, s + 1) });
    }
  }
  for (int s = 0; s < sectors; ++s)
  {
    mesh.Loop.push_back(at(rings, s));
  }
  return mesh;
}

// the loop onto the unit square's sides by its parameter of angle, corners at four loop points
Points2 LoopOnSquare(const Mesh& mesh, std::vector<char>& fixed)
{
  Points2 uv(mesh.Points.size(), Vector2(0.5, 0.5));
  fixed.assign(mesh.Points.size(), 0);
  const std::size_t n = mesh.Loop.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const double t = 4.0 * static_cast<double>(k) / static_cast<double>(n); // 0..4 round the square
    const int side = static_cast<int>(t);
    const double f = t - side;
    const Vector2 corners[5] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0, 0 } };
    uv[static_cast<std::size_t>(mesh.Loop[k])] = (1 - f) * corners[side] + f * corners[side + 1];
    fixed[static_cast<std::size_t>(mesh.Loop[k])] = 1;
  }
  return uv;
}

// every face's turn in UV, counted against the majority (degenerate ones too)
Index FoldedOrFlat(const Points2& uv, const std::vector<std::array<Index, 3>>& faces)
{
  const FoldOverReport report = CountUVOrientationFlips(uv, faces);
  return report.Flipped + report.Degenerate;
}

} // namespace

// the iterative solve (BiCGSTAB) gives the factorisation's parameters; stopped after one step it
// is refused, not taken for a solution
TEST(FaceParameterization, TheIterativeSolveIsTheDirectOneOrRefused)
{
  const Mesh mesh = WavyDisk(12, 40, 4u);
  std::vector<char> fixed;
  Points2 direct = LoopOnSquare(mesh, fixed);
  ASSERT_TRUE(ParameterizeOverFaces(mesh.Points, mesh.Faces, fixed, direct).Solved);
  FaceParameterizationOptions iterative;
  iterative.DirectSolverLimit = 0;
  Points2 uv = LoopOnSquare(mesh, fixed);
  const FaceParameterizationReport solved =
    ParameterizeOverFaces(mesh.Points, mesh.Faces, fixed, uv, iterative);
  ASSERT_TRUE(solved.Solved) << solved.Why;
  double largest = 0.0;
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    largest = std::max(largest, (uv[i] - direct[i]).norm());
  }
  EXPECT_LT(largest, 1e-6);
  iterative.MaximumIterations = 1;
  uv = LoopOnSquare(mesh, fixed);
  const FaceParameterizationReport stopped =
    ParameterizeOverFaces(mesh.Points, mesh.Faces, fixed, uv, iterative);
  EXPECT_FALSE(stopped.Solved);
  EXPECT_NE(stopped.Why.find("not solved (relative residual"), std::string::npos) << stopped.Why;
}

TEST(FaceParameterization, ADiskOfUnevenTrianglesFoldsNowhere)
{
  for (std::uint32_t seed : { 1u, 2u, 3u })
  {
    const Mesh mesh = WavyDisk(12, 40, seed);
    std::vector<char> fixed;
    Points2 uv = LoopOnSquare(mesh, fixed);
    const FaceParameterizationReport report =
      ParameterizeOverFaces(mesh.Points, mesh.Faces, fixed, uv);
    ASSERT_TRUE(report.Solved) << report.Why;
    EXPECT_EQ(report.Holes, 0);
    EXPECT_EQ(report.Unknowns, static_cast<Index>(mesh.Points.size() - mesh.Loop.size()));
    EXPECT_EQ(FoldedOrFlat(uv, mesh.Faces), 0) << "seed " << seed;
    for (std::size_t i = 0; i < uv.size(); ++i)
    {
      if (!fixed[i])
      {
        EXPECT_GT(uv[i].minCoeff(), 0.0);
        EXPECT_LT(uv[i].maxCoeff(), 1.0);
      }
    }
  }
}

TEST(FaceParameterization, AHoleIsClosedForTheSolve)
{
  Mesh mesh = WavyDisk(12, 40, 4);
  // the faces of the two innermost rings out: a hole round the centre
  std::vector<std::array<Index, 3>> holed;
  for (const auto& f : mesh.Faces)
  {
    if (std::none_of(f.begin(), f.end(), [](Index v) { return v <= 40; }))
    {
      holed.push_back(f);
    }
  }
  std::vector<char> fixed;
  Points2 uv = LoopOnSquare(mesh, fixed);
  const FaceParameterizationReport report = ParameterizeOverFaces(mesh.Points, holed, fixed, uv);
  ASSERT_TRUE(report.Solved) << report.Why;
  EXPECT_EQ(report.Holes, 1);
  EXPECT_EQ(FoldedOrFlat(uv, holed), 0);
}

TEST(FaceParameterization, CoincidentPointsAreOneVertex)
{
  Mesh mesh = WavyDisk(8, 24, 5);
  // every face gets its own copy of its first corner where that is an inner vertex
  const std::size_t original = mesh.Points.size();
  for (auto& f : mesh.Faces)
  {
    if (f[0] > 24 * 7)
    {
      continue; // (the loop's own points stay single)
    }
    mesh.Points.push_back(mesh.Points[static_cast<std::size_t>(f[0])]);
    f[0] = static_cast<Index>(mesh.Points.size()) - 1;
  }
  std::vector<char> fixed;
  Points2 uv = LoopOnSquare(mesh, fixed);
  const FaceParameterizationReport report =
    ParameterizeOverFaces(mesh.Points, mesh.Faces, fixed, uv);
  ASSERT_TRUE(report.Solved) << report.Why;
  EXPECT_EQ(FoldedOrFlat(uv, mesh.Faces), 0);
  for (std::size_t i = original; i < mesh.Points.size(); ++i)
  {
    // a copy has its first's parameters
    for (std::size_t j = 0; j < original; ++j)
    {
      if (mesh.Points[j] == mesh.Points[i])
      {
        EXPECT_EQ(uv[i], uv[j]);
        break;
      }
    }
  }
}

TEST(FaceParameterization, FacesThatAreNoDiskBoundedByTheLoopAreNotSolved)
{
  const Mesh mesh = WavyDisk(6, 16, 6);
  std::vector<char> fixed;
  Points2 uv = LoopOnSquare(mesh, fixed);
  const Points2 before = uv;

  // the loop moved one ring in: its points are off the faces' boundary
  std::vector<char> inner(mesh.Points.size(), 0);
  for (int s = 0; s < 16; ++s)
  {
    inner[static_cast<std::size_t>(1 + 4 * 16 + s)] = 1;
  }
  FaceParameterizationReport report = ParameterizeOverFaces(mesh.Points, mesh.Faces, inner, uv);
  EXPECT_FALSE(report.Solved);
  EXPECT_NE(report.Why.find("boundary"), std::string::npos) << report.Why;

  // a third face on an edge
  auto faces = mesh.Faces;
  faces.push_back({ faces[20][0], faces[20][1], 0 });
  report = ParameterizeOverFaces(mesh.Points, faces, fixed, uv);
  EXPECT_FALSE(report.Solved);
  EXPECT_NE(report.Why.find("more than two faces"), std::string::npos) << report.Why;

  // a separate piece beside the disk
  faces = mesh.Faces;
  Points3 points = mesh.Points;
  const Index n = static_cast<Index>(points.size());
  for (const Vector3& p :
    { Vector3(5, 0, 0), Vector3(6, 0, 0), Vector3(5, 1, 0), Vector3(6, 1, 0) })
  {
    points.push_back(p);
  }
  faces.push_back({ n, n + 1, n + 2 });
  faces.push_back({ n + 1, n + 3, n + 2 });
  fixed.resize(points.size(), 0);
  uv.resize(points.size(), Vector2(0.5, 0.5));
  report = ParameterizeOverFaces(points, faces, fixed, uv);
  EXPECT_FALSE(report.Solved);
  EXPECT_NE(report.Why.find("not a disk"), std::string::npos) << report.Why;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    if (!fixed[i])
    {
      EXPECT_EQ(uv[i], before[i]); // untouched when not solved
    }
  }
}
