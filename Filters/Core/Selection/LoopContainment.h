// PointDetail core, patch selection: the patch points the final loop leaves outside.
//
// The loop is mended in local tangent planes and may be replaced by a reconstructed rim's, so a
// patch point can end up just beyond it: the parameterization then has to put it inside the
// rectangle, on the wrong side of the loop's edge, and the surface folds there.
#pragma once

#include "BoundaryLoop.h"
#include "PatchNeighbourhood.h"
#include "Types.h"

namespace pointdetail::patch
{

/// Drops from `boundary.InPatch` the patch points (not on the loop) that lie beyond the loop:
/// on the outer side of the loop edge nearest to them, among the edges at the loop points near
/// them, seen along their normals (`patchNormals`), with their foot strictly inside that edge.
/// Returns how many were dropped.
Index DropPointsOutsideLoop(const Neighbourhood& hood, const Points3& patchNormals, LoopResult& boundary);

} // namespace pointdetail::patch
