#include "FoldOverCount.h"

#include "DelaunayTriangulation2.h"
#include "Error.h"

#include <algorithm>

namespace pointdetail
{

namespace
{

// +1 when the 3D triangle (a, b, c) faces the normals' side, -1 when it faces away, 0 when it
// is too close to collinear to say
int Orientation(const Points3& points, const Points3& normals, Index a, Index b, Index c)
{
  const Vector3 e = points[b] - points[a];
  const Vector3 f = points[c] - points[a];
  const Vector3 reference = (normals[a] + normals[b] + normals[c]).normalized();
  const double projected = e.cross(f).dot(reference);
  const double scale = e.squaredNorm() + f.squaredNorm();
  if (!(std::abs(projected) > DegenerateTriangleRatio * scale))
  {
    return 0;
  }
  return projected > 0 ? 1 : -1;
}

// +1 counter-clockwise in UV, -1 clockwise, 0 collinear (three boundary points on one side of
// the rectangle, a triangle the rectangle's straight sides flatten)
int UVOrientation(const Points2& uv, Index a, Index b, Index c)
{
  const Vector2 e = uv[b] - uv[a];
  const Vector2 f = uv[c] - uv[a];
  const double area = e.x() * f.y() - e.y() * f.x();
  const double scale = e.squaredNorm() + f.squaredNorm();
  if (!(std::abs(area) > 1e-12 * scale))
  {
    return 0;
  }
  return area > 0 ? 1 : -1;
}

} // namespace

namespace
{
// every Delaunay triangle of `uv` not skipped by `maximumEdge`, with its orientation against the
// normals
template <typename Visit>
void VisitDelaunayTriangles(
  const Points3& points, const Points3& normals, const Points2& uv, double maximumEdge, Visit visit)
{
  if (points.size() != normals.size() || points.size() != uv.size())
  {
    throw Error("points, normals and parameters must have the same count");
  }
  DelaunayTriangulation2 triangulation;
  TriangulateParameters(uv, triangulation);
  const double limit2 = maximumEdge * maximumEdge;
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end();
       ++face)
  {
    const Index a = face->vertex(0)->info();
    const Index b = face->vertex(1)->info();
    const Index c = face->vertex(2)->info();
    if (maximumEdge > 0 &&
      ((points[a] - points[b]).squaredNorm() > limit2 ||
        (points[b] - points[c]).squaredNorm() > limit2 ||
        (points[c] - points[a]).squaredNorm() > limit2))
    {
      continue;
    }
    // CGAL's faces are counter-clockwise in the plane
    visit(std::array<Index, 3>{ a, b, c }, Orientation(points, normals, a, b, c));
  }
}

} // namespace

FoldOverReport CountFoldOvers(
  const Points3& points, const Points3& normals, const Points2& uv, double maximumEdge)
{
  FoldOverReport report;
  VisitDelaunayTriangles(
    points, normals, uv, maximumEdge, [&](const std::array<Index, 3>&, int facing) {
      ++report.Triangles;
      report.Flipped += facing < 0;
      report.Degenerate += facing == 0;
    });
  return report;
}

std::vector<std::array<Index, 3>> FlippedTriangles(const Points3& points, const Points3& normals,
  const Points2& uv, double maximumEdge, Index* checked, const std::array<double, 4>* window)
{
  std::vector<std::array<Index, 3>> flipped;
  Index count = 0;
  VisitDelaunayTriangles(
    points, normals, uv, maximumEdge, [&](const std::array<Index, 3>& t, int facing) {
      if (window)
      {
        const Vector2 c = (uv[t[0]] + uv[t[1]] + uv[t[2]]) / 3.0;
        if (c.x() < (*window)[0] || c.x() >= (*window)[1] || c.y() < (*window)[2] ||
          c.y() >= (*window)[3])
        {
          return;
        }
      }
      ++count;
      if (facing < 0)
      {
        flipped.push_back(t);
      }
    });
  if (checked)
  {
    *checked = count;
  }
  // in the order of the points, not of the triangulation's storage (which follows CGAL's
  // shuffled insertion): whoever walks them gets one result
  for (auto& t : flipped)
  {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::sort(flipped.begin(), flipped.end());
  return flipped;
}

FoldOverReport CountFoldOvers(const Points3& points, const Points3& normals, const Points2& uv,
  const std::vector<std::array<Index, 3>>& triangles)
{
  FoldOverReport report;
  for (const auto& t : triangles)
  {
    const int inPlane = UVOrientation(uv, t[0], t[1], t[2]);
    const int facing = Orientation(points, normals, t[0], t[1], t[2]);
    ++report.Triangles;
    // counter-clockwise in UV and facing the normals, or clockwise and facing away: no flip
    report.Flipped += inPlane * facing < 0;
    report.Degenerate += inPlane * facing == 0;
  }
  return report;
}

FoldOverReport CountUVOrientationFlips(
  const Points2& uv, const std::vector<std::array<Index, 3>>& triangles)
{
  FoldOverReport report;
  Index counterClockwise = 0, clockwise = 0;
  for (const auto& t : triangles)
  {
    const int turn = UVOrientation(uv, t[0], t[1], t[2]);
    ++report.Triangles;
    counterClockwise += turn > 0;
    clockwise += turn < 0;
    report.Degenerate += turn == 0;
  }
  report.Flipped = std::min(counterClockwise, clockwise);
  return report;
}

FoldOverReport CountFoldsAgainstFaces(const Points3& points,
  const std::vector<std::array<Index, 3>>& faces, const std::vector<char>& onLoop,
  const Points2& uv)
{
  Points3 normals(points.size(), Vector3::Zero());
  std::vector<double> lengths;
  Index counterClockwise = 0;
  for (const auto& f : faces)
  {
    const auto a = static_cast<std::size_t>(f[0]), b = static_cast<std::size_t>(f[1]),
               c = static_cast<std::size_t>(f[2]);
    const Vector3 n = (points[b] - points[a]).cross(points[c] - points[a]);
    for (const std::size_t v : { a, b, c })
    {
      normals[v] += n;
    }
    lengths.push_back((points[a] - points[b]).norm());
    counterClockwise += UVOrientation(uv, f[0], f[1], f[2]) > 0 ? 1 : 0;
  }
  const double up = 2 * counterClockwise >= static_cast<Index>(faces.size()) ? 1.0 : -1.0;
  for (Vector3& n : normals)
  {
    n = up * n.normalized();
  }
  double longest = 0.0;
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(),
      lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
    longest = 4.0 * lengths[lengths.size() / 2];
  }
  FoldOverReport report;
  for (const auto& t : FlippedTriangles(points, normals, uv, longest, &report.Triangles))
  {
    const int corners = onLoop[static_cast<std::size_t>(t[0])] +
      onLoop[static_cast<std::size_t>(t[1])] + onLoop[static_cast<std::size_t>(t[2])];
    report.Flipped += corners < 2 ? 1 : 0;
  }
  return report;
}

} // namespace pointdetail
