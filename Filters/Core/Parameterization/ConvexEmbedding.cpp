#include "ConvexEmbedding.h"

#include "DelaunayTriangulation2.h"
#include "Error.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace pointdetail
{

namespace
{

// Closest point of triangle (a, b, c) to p, as barycentric coordinates (Ericson, Real-Time
// Collision Detection, 5.1.5: by Voronoi regions of the vertices, edges and face).
Vector3 ClosestBarycentric(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c)
{
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return { 1, 0, 0 };
  }
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return { 0, 1, 0 };
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return { 1 - v, v, 0 };
  }
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return { 0, 0, 1 };
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return { 1 - w, 0, w };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { 0, 1 - w, w };
  }
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0))
  {
    return { 1, 0, 0 }; // degenerate triangle: its first vertex
  }
  const double v = vb / denominator, w = vc / denominator;
  return { 1 - v - w, v, w };
}

} // namespace

ConvexEmbedding::ConvexEmbedding(const Points3& subsetPoints, const Points2& subsetUV)
  : ConvexEmbedding(subsetPoints, subsetUV,
      subsetUV.size() == subsetPoints.size() ? TriangulatedParameters(subsetUV)
                                             : std::vector<std::array<Index, 3>>{})
{
}

ConvexEmbedding::ConvexEmbedding(
  const Points3& subsetPoints, const Points2& subsetUV, std::vector<std::array<Index, 3>> triangles)
  : Points(subsetPoints)
  , UV(subsetUV)
  , Triangles(std::move(triangles))
{
  const Index m = static_cast<Index>(subsetPoints.size());
  if (m < 3 || subsetUV.size() != subsetPoints.size())
  {
    throw Error("a convex embedding needs at least 3 parameterized points");
  }
  for (const auto& t : this->Triangles)
  {
    // a triangle of nearly collinear samples (an angle near 180 degrees) has no interior to
    // interpolate in: projecting onto it would spread points along a fat UV triangle; leave it
    // out unless nothing else is near. (A sliver with a sharp corner is no such triangle: the
    // ones between the dense boundary loop and the subset's first points inside are slivers,
    // and leaving them out sent the points near the rim to triangles farther in, folding them.)
    bool thin = false;
    for (int k = 0; k < 3; ++k)
    {
      const Vector3& corner = subsetPoints[t[k]];
      const Vector3 e = subsetPoints[t[(k + 1) % 3]] - corner;
      const Vector3 f = subsetPoints[t[(k + 2) % 3]] - corner;
      const double lengths = e.norm() * f.norm();
      thin = thin || !(lengths > 0.0) || e.dot(f) < -0.985 * lengths;
    }
    this->Thin.push_back(thin);
    const Vector3 centre = (subsetPoints[t[0]] + subsetPoints[t[1]] + subsetPoints[t[2]]) / 3.0;
    double radius = 0.0;
    for (int k = 0; k < 3; ++k)
      radius = std::max(radius, (subsetPoints[t[k]] - centre).norm());
    this->Spheres.emplace_back(centre.x(), centre.y(), centre.z(), radius * (1.0 + 1e-12));
  }
  if (this->Triangles.empty())
  {
    throw Error("the parameters of the subset are collinear: nothing to embed into");
  }
  this->VertexTriangleOffsets.assign(static_cast<std::size_t>(m) + 1, 0);
  for (const auto& t : this->Triangles)
  {
    for (Index v : t)
    {
      this->VertexTriangleOffsets[v + 1]++;
    }
  }
  for (Index k = 0; k < m; ++k)
  {
    this->VertexTriangleOffsets[k + 1] += this->VertexTriangleOffsets[k];
  }
  this->VertexTriangles.resize(this->Triangles.size() * 3);
  std::vector<Index> fill(
    this->VertexTriangleOffsets.begin(), this->VertexTriangleOffsets.end() - 1);
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    for (Index v : this->Triangles[t])
    {
      this->VertexTriangles[fill[v]++] = static_cast<Index>(t);
    }
  }
  this->Tree.Build(subsetPoints);
}

Vector2 ConvexEmbedding::Embed(const Vector3& p) const
{
  std::vector<KdTree3::Neighbor> nearest;
  return this->Embed(p, nearest);
}

Vector2 ConvexEmbedding::Embed(const Vector3& p, std::vector<KdTree3::Neighbor>& nearest) const
{
  // the nearest triangle is almost always around one of the nearest subset points; each
  // triangle around them is tried once (in the order first met: the same result as trying
  // every one, equally near ones included)
  this->Tree.KNearest(p, 3, nearest);
  constexpr std::size_t Most = 96;
  std::array<Index, Most> tried;
  double best = std::numeric_limits<double>::infinity();
  Vector2 result = this->UV[nearest.front().Index];
  for (int pass = 0; pass < 2 && best == std::numeric_limits<double>::infinity(); ++pass)
  {
    std::size_t count = 0;
    for (const auto& vertex : nearest)
    {
      for (Index e = this->VertexTriangleOffsets[vertex.Index];
           e < this->VertexTriangleOffsets[vertex.Index + 1]; ++e)
      {
        const Index triangle = this->VertexTriangles[e];
        if ((pass == 0 && this->Thin[triangle]) ||
          std::find(tried.begin(), tried.begin() + count, triangle) != tried.begin() + count)
        {
          continue;
        }
        if (count < Most)
        {
          tried[count++] = triangle;
        }
        // (a triangle whose bounding sphere lies farther than the best cannot be nearer)
        const Eigen::Vector4d& sphere = this->Spheres[triangle];
        const double beyond = (p - sphere.head<3>()).norm() - sphere[3];
        if (beyond > 0.0 && beyond * beyond > best * (1.0 + 1e-9))
        {
          continue;
        }
        const auto& t = this->Triangles[triangle];
        const Vector3 w =
          ClosestBarycentric(p, this->Points[t[0]], this->Points[t[1]], this->Points[t[2]]);
        const Vector3 q =
          w[0] * this->Points[t[0]] + w[1] * this->Points[t[1]] + w[2] * this->Points[t[2]];
        const double d = (p - q).squaredNorm();
        if (d < best)
        {
          best = d;
          result = w[0] * this->UV[t[0]] + w[1] * this->UV[t[1]] + w[2] * this->UV[t[2]];
        }
      }
    }
  }
  return result;
}

} // namespace pointdetail
