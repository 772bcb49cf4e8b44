// The survey's judge: the disk test and the fold count on meshes whose answers are known.
#include "SurveyGroundTruth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace pointdetail;
using namespace pointdetail::survey;

namespace
{

// an n x n grid of vertices on the unit square, two triangles per cell, wound counter-clockwise
TriangleMesh Grid(int n)
{
  TriangleMesh mesh;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      mesh.Points.emplace_back(i / (n - 1.0), j / (n - 1.0), 0.0);
    }
  }
  auto at = [n](int i, int j) { return static_cast<Index>(j * n + i); };
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      mesh.Faces.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
      mesh.Faces.push_back({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  return mesh;
}

Triangles Without(
  const Triangles& faces, const TriangleMesh& mesh, double x0, double x1, double y0, double y1)
{
  Triangles kept;
  for (const auto& f : faces)
  {
    const Vector3 c = (mesh.Points[f[0]] + mesh.Points[f[1]] + mesh.Points[f[2]]) / 3.0;
    if (!(c.x() > x0 && c.x() < x1 && c.y() > y0 && c.y() < y1))
    {
      kept.push_back(f);
    }
  }
  return kept;
}

Points2 Flat(const TriangleMesh& mesh)
{
  Points2 uv;
  for (const auto& p : mesh.Points)
  {
    uv.emplace_back(p.x(), p.y());
  }
  return uv;
}

} // namespace

TEST(SurveyGroundTruth, TellsADiskFromAnAnnulusTwoPiecesAndAClosedSurface)
{
  const TriangleMesh grid = Grid(9);
  EXPECT_TRUE(CheckDisk(grid.Faces).Disk);
  EXPECT_EQ(CheckDisk(grid.Faces).Vertices, 81);

  // a square of 2 x 2 cells out of the middle
  const DiskVerdict annulus = CheckDisk(Without(grid.Faces, grid, 0.37, 0.63, 0.37, 0.63));
  EXPECT_FALSE(annulus.Disk);
  EXPECT_EQ(annulus.Why, "1 hole(s)");

  const DiskVerdict split = CheckDisk(Without(grid.Faces, grid, 0.45, 0.55, -1.0, 2.0));
  EXPECT_FALSE(split.Disk);
  EXPECT_EQ(split.Why, "falls into 2 parts");

  // an octahedron: closed
  const Triangles octahedron{ { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 },
    { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  EXPECT_EQ(CheckDisk(octahedron).Why, "a closed surface");

  // two fans sharing only their tip: pinched
  const Triangles bowtie{ { 0, 1, 2 }, { 0, 2, 3 }, { 0, 4, 5 }, { 0, 5, 6 } };
  EXPECT_FALSE(CheckDisk(bowtie).Disk);
}

TEST(SurveyGroundTruth, TellsAHandleByTheEulerCharacteristic)
{
  // a torus of 6 x 6 vertices with a square hole cut out of it: one boundary loop, but genus 1
  TriangleMesh torus;
  const int n = 6;
  auto at = [n](int i, int j) { return static_cast<Index>(((j + n) % n) * n + (i + n) % n); };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / n;
      torus.Points.emplace_back(
        (2 + std::cos(b)) * std::cos(a), (2 + std::cos(b)) * std::sin(a), std::sin(b));
    }
  }
  Triangles faces;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      if (i == 0 && j == 0)
      {
        continue; // the hole: one quad
      }
      faces.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
      faces.push_back({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  const DiskVerdict verdict = CheckDisk(faces);
  EXPECT_FALSE(verdict.Disk);
  EXPECT_EQ(verdict.Why, "handles (Euler characteristic -1)");
}

TEST(SurveyGroundTruth, CountsTheFacesThatTurnAgainstTheOthers)
{
  const TriangleMesh grid = Grid(9);
  Points2 uv = Flat(grid);
  const std::vector<char> none(grid.Points.size(), 0);
  EXPECT_EQ(CountFolds(grid.Faces, uv, none, grid.Points).Folded, 0);
  EXPECT_EQ(
    CountFolds(grid.Faces, uv, none, grid.Points).Checked, static_cast<Index>(grid.Faces.size()));

  // mirrored as a whole, nothing folds (the majority's turn is the right one)
  Points2 mirrored = uv;
  for (auto& p : mirrored)
  {
    p.x() = -p.x();
  }
  EXPECT_EQ(CountFolds(grid.Faces, mirrored, none, grid.Points).Folded, 0);

  // an inner vertex pushed across its neighbour folds the faces around it
  Points2 folded = uv;
  const Index middle = 4 * 9 + 4;
  folded[static_cast<std::size_t>(middle)].x() += 0.2; // past the vertex at x + 1/8
  const FoldCount count = CountFolds(grid.Faces, folded, none, grid.Points);
  EXPECT_GE(count.Folded, 2);
  EXPECT_LE(count.Folded, 6);

  // a mesh wound inconsistently (every other face reversed) is oriented before it is judged
  Triangles shuffled = grid.Faces;
  for (std::size_t f = 0; f < shuffled.size(); f += 2)
  {
    std::swap(shuffled[f][1], shuffled[f][2]);
  }
  EXPECT_EQ(CountFolds(shuffled, uv, none, grid.Points).Folded, 0);
  EXPECT_EQ(CountFolds(shuffled, folded, none, grid.Points).Folded, count.Folded);

  // faces with every corner on the loop are not judged
  const std::vector<char> all(grid.Points.size(), 1);
  EXPECT_EQ(CountFolds(grid.Faces, folded, all, grid.Points).Checked, 0);
}

TEST(SurveyGroundTruth, CopiesOfALoopPointAreOnTheLoop)
{
  // a grid with a point per face corner: the loop's flag on one copy of a place, its faces
  // using the others
  const TriangleMesh grid = Grid(5);
  Points3 corners;
  Triangles faces;
  for (const auto& f : grid.Faces)
  {
    Triangle t;
    for (int c = 0; c < 3; ++c)
    {
      t[static_cast<std::size_t>(c)] = static_cast<Index>(corners.size());
      corners.push_back(grid.Points[static_cast<std::size_t>(f[static_cast<std::size_t>(c)])]);
    }
    faces.push_back(t);
  }
  const Vector3 middle = grid.Points[12]; // (in six faces of the 5 x 5 grid)
  const auto first = std::find(corners.begin(), corners.end(), middle) - corners.begin();
  std::vector<char> onLoop(corners.size(), 0);
  onLoop[static_cast<std::size_t>(first)] = 1; // one copy of the place
  const std::vector<char> marked = WithCopiesOnLoop(corners, onLoop);
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    EXPECT_EQ(marked[i], corners[i] == middle ? 1 : 0) << i;
  }
  EXPECT_GE(std::count(marked.begin(), marked.end(), 1), 4) << "the place's copies";
}
