// PointDetail core: sculpting a base surface along a stroke.
//
// The stroke is a polyline in the parameter domain with a displacement at each vertex. The
// change is built on a lattice coarser than the base surface's (hierarchical editing, Forsey &
// Bartels): each coarse control point moves by the displacement of its nearest stroke point,
// faded out over two coarse spans, so the coarser the level, the wider the swath the stroke
// bends (Xiao et al. choose the level whose spacing matches the stroke's width). The change is
// refined exactly onto the base lattice: smooth, without ripples, and exactly zero beyond its
// support; it is scaled so that the stroke's middle moves by exactly its displacement.
#pragma once

#include "BSplineLattice.h"
#include "HierarchicalEdit.h" // CoarseningForWidth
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

} // namespace pointdetail
