// PointDetail core: direct manipulation of free-form deformation (Hsu, Hughes & Kaufman 1992)
// on a base surface lattice.
//
// Surface points, given by their parameters, must move to targets. The control points change
// by the minimum-norm solution of B dP = dQ (B: the basis weights of the constrained points,
// one row each), dP = B^T (B B^T)^-1 dQ, so that the surface passes exactly through every
// target and the lattice changes as little as possible. B B^T is only constraints x
// constraints.
#pragma once

#include "BSplineLattice.h"
#include "Types.h"

namespace pointdetail
{

struct SurfaceConstraint
{
  Vector2 UV;     // where on the base surface
  Vector3 Target; // where that surface point must go
};

/// The deformed lattice. Throws Error when there is no constraint, a constraint is not finite
/// or lies outside the parameter domain, or the constraints contradict each other (one surface
/// point sent to two places).
BSplineLattice ApplyDirectFFD(
  const BSplineLattice& lattice, const std::vector<SurfaceConstraint>& constraints);

} // namespace pointdetail
