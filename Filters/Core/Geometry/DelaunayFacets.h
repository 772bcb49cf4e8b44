// PointDetail core: the triangles of the 3D Delaunay triangulation of a set of points, each
// with the radius of its smallest empty ball, and the triangles at every edge: the candidates an
// advancing front (SurfaceReconstruction) chooses its surface from.
#pragma once

#include "Types.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace pointdetail
{

struct DelaunayFacet
{
  std::array<Index, 3> Corners; // ascending
  /// Radius of the smallest ball through the corners with no point inside: a small radius
  /// marks a triangle the surface likely has (Cohen-Steiner & Da 2004).
  double Radius = 0.0;
};

class DelaunayFacets
{
public:
  /// The facets of the Delaunay tetrahedra of `points` (CGAL; its symbolic perturbation makes
  /// the triangulation a function of the positions alone, whatever the order). None when the
  /// points are fewer than 4 or on one plane; facets with collinear corners are left out.
  explicit DelaunayFacets(const Points3& points);

  const std::vector<DelaunayFacet>& Facets() const { return FacetList; }

  /// The facets with the edge {a, b}, as a range [first, last) of pairs (the edge's larger
  /// corner, index into Facets()).
  using EdgeFacet = std::pair<Index, std::uint32_t>;
  std::pair<const EdgeFacet*, const EdgeFacet*> At(Index a, Index b) const;

private:
  std::vector<DelaunayFacet> FacetList;
  std::vector<EdgeFacet> EdgeFacets;     // by the edges' smaller corner, then larger
  std::vector<std::int64_t> EdgeOffsets; // where each smaller corner's edges start
};

} // namespace pointdetail
