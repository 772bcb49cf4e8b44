// PointDetail core: parameters for points outside a parameterized subset, as convex
// combinations of the subset's parameters.
//
// The subset's parameters are triangulated (Delaunay in UV), which with the subset's 3D
// positions is a triangle mesh of the surface that the parameterization maps one-to-one onto
// the rectangle. A point is projected onto the nearest triangle of that mesh, and its
// parameter is the same barycentric combination of the triangle's parameters: positive
// weights summing to 1 that reproduce linear functions. Weights that only decay with distance
// (Shepard's) flatten the map around every subset point and fold it between them.
#pragma once

#include "KdTree.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

class ConvexEmbedding
{
public:
  ConvexEmbedding(const Points3& subsetPoints, const Points2& subsetUV);
  /// Into the given triangles of the subset (a disk its parameters map one-to-one).
  ConvexEmbedding(const Points3& subsetPoints, const Points2& subsetUV,
    std::vector<std::array<Index, 3>> triangles);

  /// The parameter of a point near the subset's surface.
  Vector2 Embed(const Vector3& p) const;
  /// The same with the caller's buffer for the nearest subset points (no allocation a point).
  Vector2 Embed(const Vector3& p, std::vector<KdTree3::Neighbor>& nearest) const;

  std::size_t NumberOfTriangles() const { return this->Triangles.size(); }

private:
  const Points3& Points;
  const Points2& UV;
  std::vector<std::array<Index, 3>> Triangles;
  std::vector<char> Thin; // nearly collinear in 3D
  std::vector<Eigen::Vector4d, Eigen::aligned_allocator<Eigen::Vector4d>>
    Spheres; // bounding each triangle: centre, radius
  // triangles around each subset point, in compressed rows
  std::vector<Index> VertexTriangleOffsets;
  std::vector<Index> VertexTriangles;
  KdTree3 Tree;
};

} // namespace pointdetail
