// PointDetail core: sculpting a base surface along a stroke.
//
// The stroke is a polyline in the parameter domain with a displacement at each vertex. It is
// sampled densely, and the displacement is imposed in the least-squares sense on a lattice
// coarser than the base surface's: the coarser the level, the wider the swath the stroke bends
// (Xiao et al. choose the level whose spacing matches the stroke's width). The change is then
// refined exactly onto the base lattice, so it is smooth and exactly zero beyond its support.
#pragma once

#include "BSplineLattice.h"
#include "Types.h"

namespace pointdetail
{

struct StrokeOptions
{
  int Coarsening = 2;      // halvings of the base lattice the stroke is solved on
  double EndFalloff = 0.2; // fraction of the stroke's length over which each end ramps up (C1)
};

/// `strokeUV` (at least 2 vertices, inside the domain) with one displacement vector per vertex.
BSplineLattice SculptAlongStroke(const BSplineLattice& lattice, const Points2& strokeUV,
  const Points3& displacement, const StrokeOptions& options);

/// The coarsening whose lattice spacing best matches a stroke of `width` (in the surface's
/// units) on `lattice`: a change on a lattice of span h is about 4 h wide.
int CoarseningForWidth(const BSplineLattice& lattice, double width);

} // namespace pointdetail
