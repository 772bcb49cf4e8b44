#include "FoldOverCount.h"
#include "GridMesh.h"

#include <gtest/gtest.h>

#include <utility>

using namespace pointdetail;
using pointdetail::fixtures::GridMesh;
using pointdetail::fixtures::MakeGridMesh;

TEST(FoldOverCount, ParametersThatFollowTheFacesFoldNothingEitherWayRound)
{
  GridMesh grid = MakeGridMesh(12);
  FoldOverReport report = CountFoldsAgainstFaces(grid.Points, grid.Triangles, grid.Border, grid.UV);
  EXPECT_GT(report.Triangles, 150);
  EXPECT_EQ(report.Flipped, 0);
  for (Vector2& p : grid.UV)
  {
    p.x() = 1.0 - p.x(); // mirrored: the faces now go the other way round in UV
  }
  report = CountFoldsAgainstFaces(grid.Points, grid.Triangles, grid.Border, grid.UV);
  EXPECT_EQ(report.Flipped, 0);
}

TEST(FoldOverCount, TrianglesOfTheParametersAgainstTheFacesAreCountedAwayFromTheLoop)
{
  GridMesh grid = MakeGridMesh(12);
  // two interior points exchange their parameters: the triangles between them turn over
  std::swap(
    grid.UV[static_cast<std::size_t>(5 * 12 + 5)], grid.UV[static_cast<std::size_t>(5 * 12 + 6)]);
  const FoldOverReport inside =
    CountFoldsAgainstFaces(grid.Points, grid.Triangles, grid.Border, grid.UV);
  EXPECT_GT(inside.Flipped, 0);
  // along the loop, the side of the rectangle joins loop points that are no neighbours: two
  // loop points exchanged there are no fold of the map
  GridMesh border = MakeGridMesh(12);
  std::swap(border.UV[3], border.UV[4]);
  const FoldOverReport alongLoop =
    CountFoldsAgainstFaces(border.Points, border.Triangles, border.Border, border.UV);
  EXPECT_EQ(alongLoop.Flipped, 0);
}
