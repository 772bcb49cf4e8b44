// PointDetail core: a greedy advancing front over the Delaunay facets of a point set, after
// Cohen-Steiner & Da, "A greedy Delaunay-based surface reconstruction algorithm" (2004): the
// surface SurfaceReconstruction gives.
#pragma once

#include "DelaunayFacets.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// Triangles of `delaunay` (triples of indices into `points`) forming an oriented 2-manifold
/// with boundary, grown part by part from the smallest free facet. A boundary edge takes its
/// smallest facet that keeps the surface a manifold: at once if it turns less than 30 degrees
/// from its neighbour, else by how little it turns, and only while its radius is within a bound
/// of the neighbour's that rises from 1.1 to 5 as the front runs out of candidates. Facets that
/// fold back (more than 150 degrees) or have an angle over 150 degrees at the edge are never
/// taken. Every tie goes by the corners' numbers, so number the points by position to make the
/// surface depend on the positions alone.
std::vector<std::array<Index, 3>> GrowAdvancingFront(
  const Points3& points, const DelaunayFacets& delaunay);

} // namespace pointdetail
