// PointDetail core: stretching a base surface by moving a handle.
//
// The control points near the handle translate with it by the full vector out to
// (1 - Falloff) Radius, then by a share that falls to zero at Radius with a C1 profile, so the
// surrounding surface follows smoothly and nothing beyond the region moves (plus the B-spline
// support: two spans of the level the edit is made on, see HierarchicalEdit.h). On a coarse
// level the change is scaled so that the handle itself still moves exactly by the vector. A path
// moves the handle along a polyline: the same edit applied step by step, each from where the handle
// is.
#pragma once

#include "BSplineLattice.h"
#include "Types.h"

namespace pointdetail
{

struct StretchOptions
{
  Vector2 Handle = Vector2(0.5, 0.5); // the handle's parameter on the surface
  double Radius = 0.0;                // of the region that follows, in the surface's units
  double Falloff = 0.7;               // fraction of Radius over which the motion fades out
  int Coarsening = 0;                 // halvings of the base lattice the edit is made on
};

/// The handle moves by `move` (one step).
BSplineLattice StretchAtHandle(
  const BSplineLattice& lattice, const StretchOptions& options, const Vector3& move);

/// The handle follows `path` (positions in space, the first being where it starts), in steps.
BSplineLattice StretchAlongPath(
  const BSplineLattice& lattice, const StretchOptions& options, const Points3& path);

} // namespace pointdetail
