// PointDetail core: what transferring and mixing detail between patches share: the checks of a
// patch, the fit of its base surface, and the scale between two base surfaces.
#pragma once

#include "BSplineLattice.h"
#include "MultilevelFitOptions.h"
#include "Types.h"

namespace pointdetail
{

/// Throws Error unless the patch has at least three points, one parameter each, all in the
/// unit square. `which` names it in the message ("source", "target").
void CheckTransferPatch(const char* which, const Points3& points, const Points2& uv);

/// The smoothing of the base surfaces of a transfer or a mix by default
/// (MultilevelFitOptions::Smoothing): each base then holds only what is coarser than its
/// levels, so that a feature narrower than a span moves whole with the detail instead of
/// leaving its local mean behind in the source's base (at 3 levels, a bump of a sixth of a span
/// keeps 0.87 of its height instead of 0.71), while a wave of 8 spans stays in the base but for
/// 0.5%. Source and target are smoothed alike: a patch's detail moved onto itself gives it back.
constexpr double DefaultTransferSmoothing = 0.02;

/// The fit of a base surface of `levels` levels (1 to 12) from `initialSpans` spans, its
/// least-squares levels smoothed by `smoothing` (the fit refuses one below 0).
MultilevelFitOptions TransferFitOptions(int levels, int initialSpans, double smoothing);

/// The area of a base surface, by the midpoint rule on a 64 x 64 grid of its domain.
double SurfaceArea(const BSplineLattice& lattice);

/// The detail scale between two base surfaces: sqrt(area target / area source).
double AutomaticDetailScale(const BSplineLattice& target, const BSplineLattice& source);

} // namespace pointdetail
