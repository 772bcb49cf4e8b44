#include "FaceBoundaryLoop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

using namespace pointdetail;

namespace
{
using Faces = std::vector<std::array<Index, 3>>;

// an n x n grid of points at `offset`, its cells split into two counter-clockwise triangles
void AddGrid(int n, const Vector3& offset, Points3& points, Faces& faces)
{
  const Index first = static_cast<Index>(points.size());
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      points.push_back(offset + Vector3(i, j, 0.0));
    }
  }
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const Index a = first + i + j * n, b = a + 1, c = a + n, d = c + 1;
      faces.push_back({ a, b, d });
      faces.push_back({ a, d, c });
    }
  }
}

// a grid of n, then one of m at its last corner sharing that corner's point (the second grid's
// first point stays unused); returns the shared point
Index AddGridsSharingACorner(int n, int m, Points3& points, Faces& faces)
{
  AddGrid(n, Vector3::Zero(), points, faces);
  const std::size_t first = faces.size();
  const auto shared = static_cast<Index>(n * n - 1);
  AddGrid(m, Vector3(n - 1, n - 1, 0), points, faces);
  for (std::size_t f = first; f < faces.size(); ++f)
  {
    for (Index& v : faces[f])
    {
      v = v == shared + 1 ? shared : v;
    }
  }
  return shared;
}

// the loop's steps are edges that one face uses, and it turns counter-clockwise seen from +z
// (the signed area of the polygon it makes in the plane)
void ExpectBoundaryLoop(
  const IndexList& loop, const Points3& points, const Faces& faces, double turn)
{
  std::map<std::pair<Index, Index>, int> uses;
  for (const auto& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++uses[{ std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3]) }];
    }
  }
  double area = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    const Index a = loop[k], b = loop[(k + 1) % loop.size()];
    const std::pair<Index, Index> edge(std::min(a, b), std::max(a, b));
    EXPECT_EQ(uses[edge], 1) << "step " << a << " - " << b;
    area += points[a].x() * points[b].y() - points[b].x() * points[a].y();
  }
  EXPECT_GT(turn * area, 0.0);
}
} // namespace

TEST(FaceBoundaryLoop, AGridIsBoundedByItsBorderCounterClockwiseSeenFromTheNormals)
{
  Points3 points;
  Faces faces;
  AddGrid(6, Vector3::Zero(), points, faces);
  for (const double side : { 1.0, -1.0 })
  {
    const Points3 normals(points.size(), Vector3(0, 0, side));
    const FaceBoundary boundary = FaceBoundaryLoop(points, normals, faces, {}, 14);
    ASSERT_EQ(boundary.Loop.size(), 20u);
    EXPECT_EQ(boundary.Loop.front(), 0);
    EXPECT_EQ(boundary.Faces.size(), faces.size());
    EXPECT_FALSE(boundary.Closed);
    ExpectBoundaryLoop(boundary.Loop, points, faces, side);
  }
}

TEST(FaceBoundaryLoop, PartsTouchingAtAVertexKeepTheSeedsPart)
{
  // two grids sharing one corner, (4, 4): the boundary touches itself there
  Points3 points;
  Faces faces;
  AddGridsSharingACorner(5, 3, points, faces);
  const std::size_t first = 32; // the first grid's faces
  const Points3 normals(points.size(), Vector3::UnitZ());
  const FaceBoundary large = FaceBoundaryLoop(points, normals, faces, {}, 12);
  EXPECT_EQ(large.Loop.size(), 16u);
  EXPECT_EQ(large.Faces.size(), first);
  ExpectBoundaryLoop(large.Loop, points, large.Faces, 1.0);
  // a seed on the small one: that part, even where the pinch cut its corner fan off
  const FaceBoundary small = FaceBoundaryLoop(points, normals, faces, {}, 30);
  ASSERT_FALSE(small.Loop.empty());
  EXPECT_LT(small.Faces.size(), 8u);
  EXPECT_TRUE(
    std::none_of(small.Loop.begin(), small.Loop.end(), [](Index v) { return v < 25 && v != 24; }));
}

// Two grids of one size sharing a corner, the seed on it: which one stays goes by position, so
// the same points numbered the other way round keep the same grid
TEST(FaceBoundaryLoop, EqualPartsTouchingAtTheSeedKeepTheOneLowestByPosition)
{
  Points3 points;
  Faces faces;
  const Index shared = AddGridsSharingACorner(3, 3, points, faces);
  const Points3 normals(points.size(), Vector3::UnitZ());
  auto keptCorner = [&](const Points3& where, const Faces& with, Index seed) {
    const FaceBoundary kept = FaceBoundaryLoop(where, normals, with, {}, seed);
    Vector3 lowest = Vector3::Constant(1e9);
    for (const auto& f : kept.Faces)
    {
      for (const Index v : f)
      {
        lowest = where[static_cast<std::size_t>(v)].x() + where[static_cast<std::size_t>(v)].y() <
            lowest.x() + lowest.y()
          ? where[static_cast<std::size_t>(v)]
          : lowest;
      }
    }
    return lowest;
  };
  EXPECT_EQ(keptCorner(points, faces, shared), Vector3::Zero()) << "the grid lowest by position";
  // numbered backwards, the faces too
  const auto n = static_cast<Index>(points.size());
  Points3 reversed(points.rbegin(), points.rend());
  Faces renumbered(faces.rbegin(), faces.rend());
  for (auto& f : renumbered)
  {
    for (Index& v : f)
    {
      v = n - 1 - v;
    }
  }
  EXPECT_EQ(keptCorner(reversed, renumbered, n - 1 - shared), Vector3::Zero());
}

TEST(FaceBoundaryLoop, AHoleInsideStaysInsideTheOuterLoop)
{
  Points3 points;
  Faces faces;
  AddGrid(7, Vector3::Zero(), points, faces);
  // the cell of the middle (3, 3)-(4, 4) has no faces
  const Index a = 3 + 3 * 7;
  faces.erase(
    std::remove_if(faces.begin(), faces.end(),
      [&](const std::array<Index, 3>& f) { return f[0] == a && (f[1] == a + 1 || f[1] == a + 8); }),
    faces.end());
  ASSERT_EQ(faces.size(), 70u);
  const Points3 normals(points.size(), Vector3::UnitZ());
  std::vector<char> rim(points.size(), 0);
  rim[0] = rim[6] = 1;
  const FaceBoundary boundary = FaceBoundaryLoop(points, normals, faces, rim, 0);
  EXPECT_EQ(boundary.Loop.size(), 24u);
  ExpectBoundaryLoop(boundary.Loop, points, faces, 1.0);
  // preferring the hole's points (a selection's rim that went round the hole) gives the hole
  std::vector<char> hole(points.size(), 0);
  hole[a] = hole[a + 1] = hole[a + 7] = hole[a + 8] = 1;
  EXPECT_EQ(FaceBoundaryLoop(points, normals, faces, hole, 0).Loop.size(), 4u);
}

TEST(FaceBoundaryLoop, ANonManifoldEdgeOrAClosedPartGivesNoLoop)
{
  Points3 points;
  Faces faces;
  AddGrid(4, Vector3::Zero(), points, faces);
  points.emplace_back(1.5, 1.5, 1.0);
  faces.push_back({ 5, 10, static_cast<Index>(points.size() - 1) }); // a third face on edge 5-10
  const Points3 normals(points.size(), Vector3::UnitZ());
  const FaceBoundary fin = FaceBoundaryLoop(points, normals, faces, {}, 0);
  EXPECT_TRUE(fin.Loop.empty());
  EXPECT_FALSE(fin.Closed);

  const Points3 corners{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const Faces tetrahedron{ { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 } };
  const FaceBoundary closed =
    FaceBoundaryLoop(corners, Points3(4, Vector3::UnitZ()), tetrahedron, {}, 0);
  EXPECT_TRUE(closed.Closed);
  EXPECT_TRUE(closed.Loop.empty());
}

TEST(FaceBoundaryLoop, APatchWithAPointPerFaceCornerFollowsItsFaces)
{
  // every triangle of a grid with its own three points: coincident points are one vertex
  Points3 shared;
  Faces gridFaces;
  AddGrid(5, Vector3::Zero(), shared, gridFaces);
  PatchSelection patch;
  Points3 points;
  Faces faces;
  for (const auto& f : gridFaces)
  {
    std::array<Index, 3> own;
    for (int k = 0; k < 3; ++k)
    {
      own[static_cast<std::size_t>(k)] = static_cast<Index>(points.size());
      points.push_back(shared[static_cast<std::size_t>(f[static_cast<std::size_t>(k)])]);
    }
    faces.push_back(own);
  }
  // a stray point beyond the faces, as a selection's rim may take in
  points.emplace_back(-0.5, 2.0, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    patch.PatchIds.push_back(static_cast<Index>(100 + i));
    patch.Normals.push_back(Vector3::UnitZ());
    patch.GeodesicDistance.push_back(points[i].norm());
  }
  patch.SeedId = 100 + 40;
  patch.BoundaryLoop = { 0, 1, 2 };
  const Index dropped = UseFaceBoundary(patch, points, faces);
  EXPECT_EQ(dropped, 1); // the stray point
  EXPECT_EQ(patch.PatchIds.size(), points.size() - 1);
  ASSERT_EQ(patch.BoundaryLoop.size(), 16u);
  // each loop point is the first of the points at its place
  std::set<std::array<double, 3>> places;
  for (Index b : patch.BoundaryLoop)
  {
    const Vector3& p = points[static_cast<std::size_t>(b)];
    EXPECT_TRUE(places.insert({ p.x(), p.y(), p.z() }).second);
    for (Index i = 0; i < b; ++i)
    {
      EXPECT_NE(points[static_cast<std::size_t>(i)], p)
        << "loop point " << b << " is not the first at its place";
    }
  }
  EXPECT_EQ(patch.FaceVertex.size(), patch.PatchIds.size());
  EXPECT_EQ(patch.Faces.size(), faces.size());
}
