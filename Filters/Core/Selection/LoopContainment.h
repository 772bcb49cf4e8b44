// PointDetail core, patch selection: the patch points the final loop leaves outside.
//
// The loop is mended in local tangent planes and may be replaced by a reconstructed rim's, so a
// patch point can end up just beyond it: the parameterization then has to put it inside the
// rectangle, on the wrong side of the loop's edge, and the surface folds there.
#pragma once

#include "BoundaryLoop.h"
#include "PatchNeighborhood.h"
#include "PatchPlanarMap.h"
#include "Types.h"

namespace pointdetail::patch
{

/// An interior angle of the loop above this (radians) is a spike (see CutReflexSpikes).
constexpr double ReflexSpikeAngle = 1.2 * Pi;

/// Takes out of the loop the points where it turns back on itself in a sharp spike into the
/// patch (an interior angle above ReflexSpikeAngle, seen along the normals) when one of its two
/// loop edges is short (two local spacings at most) and the chord that replaces them no jump
/// (2.5 spacings at most): the rectangle's straight
/// side would open the spike flat and fold the faces in its wedge. The point stays in the patch,
/// inside the loop. Returns how many left the loop.
Index CutReflexSpikes(const Neighborhood& hood, const Points3& patchNormals, LoopResult& boundary);

/// Drops from `boundary.InPatch` the patch points (not on the loop) that lie beyond the loop:
/// on the outer side of the loop edge nearest to them, among the edges at the loop points near
/// them, seen along their normals (`patchNormals`), with their foot strictly inside that edge.
/// Returns how many were dropped.
Index DropPointsOutsideLoop(
  const Neighborhood& hood, const Points3& patchNormals, LoopResult& boundary);

} // namespace pointdetail::patch
