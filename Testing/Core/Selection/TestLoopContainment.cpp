// The points the final loop leaves outside: dropped from the patch, and only they.
#include "LoopContainment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace pointdetail;
using namespace pointdetail::patch;

namespace
{

// a jittered grid on the plane z = 0 with the points within 0.45 of (0.5, 0.5) in the patch and
// those nearest the circle of 0.42 its loop (counter-clockwise seen from +z), and one point
// `stray` put just beyond a loop edge
struct Planar
{
  Neighborhood Hood;
  Points3 Normals;
  LoopResult Boundary;
  LocalIndex Stray = -1;
};

Planar MakePlanar()
{
  Planar planar;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Points3 points;
  const int n = 40;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      points.emplace_back((i + jitter(random)) / n, (j + jitter(random)) / n, 0.0);
    }
  }
  const Vector3 center(0.5, 0.5, 0.0);
  planar.Hood = GatherDiskNeighborhood(points, 10, center, 0.6);
  const std::size_t active = planar.Hood.ActiveCount;
  planar.Normals.assign(active, Vector3::UnitZ());
  planar.Boundary.InPatch.assign(active, 0);
  // the loop: for each of 64 directions the point nearest the circle there, in angle order
  const int directions = 64;
  for (int d = 0; d < directions; ++d)
  {
    const double angle = 2 * M_PI * d / directions;
    const Vector3 target = center + 0.42 * Vector3(std::cos(angle), std::sin(angle), 0.0);
    LocalIndex best = -1;
    for (std::size_t i = 0; i < active; ++i)
    {
      if (best < 0 ||
        (planar.Hood.Points[i] - target).norm() <
          (planar.Hood.Points[static_cast<std::size_t>(best)] - target).norm())
      {
        best = static_cast<LocalIndex>(i);
      }
    }
    if (planar.Boundary.Loop.empty() || planar.Boundary.Loop.back() != best)
    {
      planar.Boundary.Loop.push_back(best);
    }
  }
  // the patch: the loop and the points inside its polygon
  const auto& loop = planar.Boundary.Loop;
  for (std::size_t i = 0; i < active; ++i)
  {
    const Vector3& p = planar.Hood.Points[i];
    bool inside = false;
    for (std::size_t a = 0, b = loop.size() - 1; a < loop.size(); b = a++)
    {
      const Vector3& u = planar.Hood.Points[static_cast<std::size_t>(loop[a])];
      const Vector3& v = planar.Hood.Points[static_cast<std::size_t>(loop[b])];
      if ((u.y() > p.y()) != (v.y() > p.y()) &&
        p.x() < (v.x() - u.x()) * (p.y() - u.y()) / (v.y() - u.y()) + u.x())
      {
        inside = !inside;
      }
    }
    planar.Boundary.InPatch[i] = inside ? 1 : 0;
  }
  for (const LocalIndex v : loop)
  {
    planar.Boundary.InPatch[static_cast<std::size_t>(v)] = 1;
  }
  // the stray: the outside point nearest to a spot a third of a spacing beyond the middle of
  // edge 0-1, moved there (its neighbour lists stay those of a point near the loop)
  const Vector3& a = planar.Hood.Points[static_cast<std::size_t>(loop[0])];
  const Vector3& b = planar.Hood.Points[static_cast<std::size_t>(loop[1])];
  const Vector3 outward = (b - a).cross(Vector3::UnitZ()).normalized();
  LocalIndex stray = -1;
  for (std::size_t i = 0; i < active; ++i)
  {
    if (!planar.Boundary.InPatch[i])
    {
      const Vector3 spot = 0.5 * (a + b) + outward / (3.0 * n);
      if (stray < 0 ||
        (planar.Hood.Points[i] - spot).norm() <
          (planar.Hood.Points[static_cast<std::size_t>(stray)] - spot).norm())
      {
        stray = static_cast<LocalIndex>(i);
      }
    }
  }
  planar.Hood.Points[static_cast<std::size_t>(stray)] = 0.5 * (a + b) + outward / (3.0 * n);
  planar.Boundary.InPatch[static_cast<std::size_t>(stray)] = 1;
  planar.Stray = stray;
  return planar;
}

} // namespace

TEST(LoopContainment, DropsThePointBeyondTheLoopAndNoOther)
{
  Planar planar = MakePlanar();
  const std::vector<char> before = planar.Boundary.InPatch;
  EXPECT_EQ(DropPointsOutsideLoop(planar.Hood, planar.Normals, planar.Boundary), 1);
  EXPECT_FALSE(planar.Boundary.InPatch[static_cast<std::size_t>(planar.Stray)]);
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    if (static_cast<LocalIndex>(i) != planar.Stray)
    {
      EXPECT_EQ(planar.Boundary.InPatch[i], before[i]) << i;
    }
  }
}

TEST(LoopContainment, SeenFromTheOtherSideTheInsideIsOutside)
{
  // normals pointing down: the counter-clockwise loop turns the other way, and every patch
  // point near it lies beyond it
  Planar planar = MakePlanar();
  for (auto& n : planar.Normals)
  {
    n = -n;
  }
  EXPECT_GT(DropPointsOutsideLoop(planar.Hood, planar.Normals, planar.Boundary), 10);
}

TEST(LoopContainment, CutsASpikeIntoThePatchAndNothingElse)
{
  Planar planar = MakePlanar();
  // the loop of the grid points nearest the circle zigzags; cut once it has no spike left
  CutReflexSpikes(planar.Hood, planar.Normals, planar.Boundary);
  LoopResult untouched = planar.Boundary;
  EXPECT_EQ(CutReflexSpikes(planar.Hood, planar.Normals, untouched), 0);
  EXPECT_EQ(untouched.Loop, planar.Boundary.Loop);
  EXPECT_GT(untouched.Loop.size(), 40u);
  // the loop point whose neighbours on the loop are nearest each other moved a spacing into
  // the patch: the loop spikes inwards there
  auto& loop = planar.Boundary.Loop;
  const auto at = [&](std::size_t k) {
    return planar.Hood.Points[static_cast<std::size_t>(loop[k % loop.size()])];
  };
  std::size_t chosen = 1;
  for (std::size_t k = 1; k <= loop.size(); ++k)
  {
    chosen = (at(k - 1) - at(k + 1)).norm() < (at(chosen - 1) - at(chosen + 1)).norm() ? k : chosen;
  }
  const LocalIndex spike = loop[chosen % loop.size()];
  const Vector3 center(0.5, 0.5, 0.0);
  Vector3& p = planar.Hood.Points[static_cast<std::size_t>(spike)];
  p += 1.0 / 40 * (center - p).normalized();
  const std::size_t before = loop.size();
  EXPECT_EQ(CutReflexSpikes(planar.Hood, planar.Normals, planar.Boundary), 1);
  EXPECT_EQ(loop.size(), before - 1);
  EXPECT_EQ(std::find(loop.begin(), loop.end(), spike), loop.end());
  EXPECT_TRUE(planar.Boundary.InPatch[static_cast<std::size_t>(spike)]);
}
