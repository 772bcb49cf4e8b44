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

/// The fit of a base surface of `levels` levels (1 to 12) from `initialSpans` spans.
MultilevelFitOptions TransferFitOptions(int levels, int initialSpans);

/// The area of a base surface, by the midpoint rule on a 64 x 64 grid of its domain.
double SurfaceArea(const BSplineLattice& lattice);

/// The detail scale between two base surfaces: sqrt(area target / area source).
double AutomaticDetailScale(const BSplineLattice& target, const BSplineLattice& source);

} // namespace pointdetail
