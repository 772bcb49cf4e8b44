// PointDetail core: hierarchical editing of a base surface (Forsey & Bartels 1988).
//
// A change is made on a lattice `coarsening` halvings coarser than the base lattice and refined
// exactly onto it: the coarser the level, the wider and smoother the region one control point
// moves, while the finer levels (and the point detail) ride along. Coarsening 0 edits the base
// lattice's own control points.
#pragma once

#include "BSplineLattice.h"
#include "Types.h"

#include <array>
#include <functional>

namespace pointdetail
{

/// How far a point at `position` must move; zero outside the edited region.
using DisplacementField = std::function<Vector3(const Vector3& position)>;

/// The base lattice plus the change `displacement` asks for, solved at the coarser level. At
/// coarsening 0 the field is sampled at the control points themselves (so an affine motion is
/// exact); at coarser levels at the surface points over the coarse control points (the knots).
BSplineLattice EditAtLevel(
  const BSplineLattice& lattice, int coarsening, const DisplacementField& displacement);

/// A handle of the coarser lattice `coarsening` halvings up: the surface point over its control
/// point (i, j) (storage indices of that lattice, whose border control points lie one span
/// outside the domain).
Vector3 CoarseHandlePosition(const BSplineLattice& lattice, int coarsening, int i, int j);

/// The lattice whose surface point under handle (i, j) has moved by `move`: that one coarse
/// control point moves (by 9/4 of `move`, its weight at its own knot being 4/9) and the change
/// is refined exactly onto the base lattice.
BSplineLattice MoveCoarseHandle(
  const BSplineLattice& lattice, int coarsening, int i, int j, const Vector3& move);

/// The number of handles along u and v at a coarsening (the coarse lattice's control points).
std::array<int, 2> CoarseHandleCount(const BSplineLattice& lattice, int coarsening);

/// The most halvings the lattice's spans allow (both directions divisible).
int MaximumCoarsening(const BSplineLattice& lattice);

/// The size of one span on the surface, averaged over the domain.
double SurfaceSpanLength(const BSplineLattice& lattice);

/// The coarsening whose lattice spacing best matches a change `width` wide (in the surface's
/// units) on `lattice`: a change on a lattice of span h is about 4 h wide.
int CoarseningForWidth(const BSplineLattice& lattice, double width);

} // namespace pointdetail
