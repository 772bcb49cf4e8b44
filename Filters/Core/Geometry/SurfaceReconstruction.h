// PointDetail core: a triangle surface through the points of a cloud (an advancing front over
// their Delaunay facets after Cohen-Steiner & Da, "A greedy Delaunay-based surface
// reconstruction algorithm", 2004; see AdvancingFront): the surface a point-cloud patch follows
// (GeodesicPatchSelection) and the boundary of its rim (BoundaryLoopReconstruction).
#pragma once

#include "ProcessGroup.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// Triangles (triples of indices into `points`) of a surface interpolating the points: an
/// orientable 2-manifold, possibly with boundaries, through nearly all of them (isolated
/// outliers stay out). The same points in any order give the same triangles, run after run:
/// they are numbered in the order of their positions, which breaks every tie of the front and
/// winds each part. Empty when the points are fewer than 4 or all on one plane.
std::vector<std::array<Index, 3>> ReconstructSurface(const Points3& points);

/// The first process's reconstruction of `points` on every process of `group` (the same points
/// everywhere): the processes agree even where the reconstruction fails on one (then: no
/// triangles).
std::vector<std::array<Index, 3>> ReconstructSurface(
  const Points3& points, const ProcessGroup& group);

} // namespace pointdetail
