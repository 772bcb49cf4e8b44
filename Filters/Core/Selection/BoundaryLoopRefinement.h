// PointDetail core, patch selection: the refinement of a step of the boundary loop with the
// rim points it passes by.
#pragma once

#include "PatchNeighborhood.h"
#include "Types.h"

#include <utility>
#include <vector>

namespace pointdetail::patch
{

/// Refines the boundary between two consecutive loop points a and b (in angle order) with the
/// rim candidates strictly between them in angle, like quickhull in polar coordinates: the one
/// farthest outside the chord a-b in the tangent plane goes in first, so that no rim point is
/// left outside the loop; when none is outside and the step is longer than 1.5 spacings, the
/// one nearest the step's middle within a spacing of the chord splits it (so that the loop
/// follows a rim that runs nearly radially, and does not dive inwards to a hole's rim).
struct LoopRefinement
{
  const Neighborhood& Hood;
  const Points2& Tangent; // the planar map, centred on the polar centre
  const std::vector<char>& InPatch;
  std::vector<std::pair<double, LocalIndex>> ByAngle; // rim candidates, ascending angle

  /// Appends the points that go between a and b to `out`, in order; `depth` bounds the
  /// recursion on pathological rims (what is left outside is dropped later).
  void Split(LocalIndex a, LocalIndex b, std::vector<LocalIndex>& out, int depth = 0) const;

  /// An angle difference in [0, 2 pi).
  static double Wrap(double angle);
};

} // namespace pointdetail::patch
