// PointDetail core, patch selection: the checks that the patch is a topological disk with one
// closed boundary loop, as the parameterization after this stage needs. Each throws Error with
// a message for the user.
#pragma once

#include "PatchGraph.h"
#include "PatchNeighborhood.h"
#include "Types.h"

#include <cstddef>
#include <vector>

namespace pointdetail::patch
{

/// Rejects patches whose points coincide or lie on one line: they have no tangent plane.
/// inputCount, when not 0, is the number of input points the patch stands for.
void CheckSpansAPlane(
  const Neighborhood& hood, const std::vector<char>& inPatch, std::size_t inputCount);

/// Rejects a patch without rim points: it covers a closed surface. `radius` is the geodesic
/// disk's, unused for a marked patch.
void CheckHasRim(std::size_t rimCount, bool marked, double radius);

/// Rejects a loop (in ascending polar angle in the planar map `tangent`) that leaves a sector
/// of more than a right angle around the centre without a point, or has fewer than 3 points:
/// the rim does not go round the centre.
void CheckRimGoesAround(const std::vector<LocalIndex>& loop, const Points2& tangent);

/// A long step may bridge the mouth of a narrow notch of unselected surface (a rim that is not
/// star-shaped around the centre), but not empty space, which is a disk that wrapped around a
/// thin part and met itself or a rim across a gap in the sampling: such a step must stay near
/// the sampled surface all along. And no step may be much longer than the spacing.
void CheckBoundaryStaysOnSurface(const Neighborhood& hood, const std::vector<LocalIndex>& loop);

/// Whether the points of `group` ring a hole wider than the gaps a uniformly random sampling
/// leaves (their mean distance from their centre above 2.5 spacings).
bool WiderThanAGap(const Neighborhood& hood, const std::vector<LocalIndex>& group);

/// Rejects a patch with a hole: rim points (on an edge of the sampled surface) that gather, away
/// from the boundary loop, into a ring of their own (going round their centre, no gap wider than
/// a right angle, and no patch point in its middle), an interior boundary the parameterization
/// onto a rectangle cannot take. Rim points that do not go round an empty middle (sampling
/// noise, a sparse stretched sampling) pass.
void CheckNoInteriorBoundary(const Neighborhood& hood, const Graph& graph,
  const std::vector<char>& inPatch, const std::vector<char>& isRim,
  const std::vector<LocalIndex>& loop);

} // namespace pointdetail::patch
