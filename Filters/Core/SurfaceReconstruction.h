// PointDetail core: a triangle surface through the points of a cloud (CGAL's advancing-front
// surface reconstruction, Cohen-Steiner & Da, "A greedy Delaunay-based surface reconstruction
// algorithm", 2004).
//
// The point cloud's patch boundary is ordered from rim points; where the rim is not
// star-shaped in any one planar map (a patch wrapping round a bump, over the base of an ear)
// that order skips or crosses points and the parameterization folds there. The boundary of a
// reconstructed surface has no such ambiguity: it is the edges one triangle uses.
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// Triangles (triples of indices into `points`) of a surface interpolating the points: an
/// orientable 2-manifold, possibly with boundaries, through nearly all of them (isolated
/// outliers stay out). The result depends on the positions alone, not on their order beyond
/// the indices. Empty when the points are fewer than 4 or all on one plane.
std::vector<std::array<Index, 3>> ReconstructSurface(const Points3& points);

} // namespace pointdetail
