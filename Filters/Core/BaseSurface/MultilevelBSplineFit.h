// PointDetail core: multilevel B-spline approximation (Lee, Wolberg & Shin 1997) of scattered
// points p(u,v) in R^3.
//
// Level 0 fits the points on the coarsest lattice; each further level doubles the spans and
// fits what the previous levels left. The levels are summed into one lattice by refinement,
// so the base surface is a single bicubic lattice whatever the number of levels. A level is
// the least-squares fit at its resolution (LeastSquaresLevel.h) or the paper's local
// approximation (MultilevelFitOptions::Method).
#pragma once

#include "BSplineLattice.h"
#include "MultilevelFitOptions.h"
#include "ProcessGroup.h"
#include "Progress.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// Fits the points `xyz` at parameters `uv`. When `subset` is not empty, only those points are
/// fitted (the paper's acceleration: fit the simplified set). Parameters outside the bounds are
/// clamped onto them.
MultilevelFitResult FitMultilevelBSpline(const Points2& uv, const Points3& xyz,
  const IndexList& subset, const MultilevelFitOptions& options,
  const ProgressFunction& progress = nullptr);

/// One level of B-spline approximation: the lattice that minimises, per point, the change of
/// its 16 control points, blended over all points by the delta/omega sums of the paper.
/// Exposed for tests; `values` are the residuals to fit at the parameters `uv`.
BSplineLattice ApproximateLevel(const Points2& uv, const Points3& values, int spansU, int spansV,
  const std::array<double, 4>& bounds, const ProcessGroup& processes = ProcessGroup::Single());

} // namespace pointdetail
