// PointDetail core: a triangle surface through the points of a cloud (CGAL's advancing-front
// surface reconstruction, Cohen-Steiner & Da, "A greedy Delaunay-based surface reconstruction
// algorithm", 2004), for the boundary of a point-cloud patch (BoundaryLoopReconstruction).
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// Triangles (triples of indices into `points`) of a surface interpolating the points: an
/// orientable 2-manifold, possibly with boundaries, through nearly all of them (isolated
/// outliers stay out). The points go in in the order of their positions and each part is wound
/// by a fixed rule, so the caller's order does not matter; but the front breaks ties between
/// equal candidates in an order of memory addresses, so runs (and processes) may differ where
/// candidates tie. Empty when the points are fewer than 4 or all on one plane.
std::vector<std::array<Index, 3>> ReconstructSurface(const Points3& points);

} // namespace pointdetail
