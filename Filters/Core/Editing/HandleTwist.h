// PointDetail core: twisting a base surface around a handle.
//
// The control points near the handle rotate around an axis through it (the surface normal at
// the handle, or given) by the full angle out to (1 - Falloff) Radius, then by an angle that
// falls to zero at Radius with a C1 profile: the surface turns as a whole at the handle and is
// untouched beyond the region (plus the B-spline support of the last moved control points).
// The edit is hierarchical (HierarchicalEdit.h): made on a coarser level, the turn is smoother
// and reaches up to two of that level's spans past the radius.
#pragma once

#include "BSplineLattice.h"
#include "Types.h"

namespace pointdetail
{

struct TwistOptions
{
  Vector2 Handle = Vector2(0.5, 0.5); // the handle's parameter on the surface
  double Angle = 0.0;                 // radians, counter-clockwise about the axis
  double Radius = 0.0;                // of the region that turns, in the surface's units
  double Falloff = 0.7;               // fraction of Radius over which the angle falls to zero
  int Coarsening = 0;                 // halvings of the base lattice the edit is made on
  Vector3 Axis = Vector3::Zero();     // zero: the surface normal at the handle
};

BSplineLattice TwistAroundHandle(const BSplineLattice& lattice, const TwistOptions& options);

} // namespace pointdetail
