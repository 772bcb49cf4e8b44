// PointDetail core: one patch's detail blended into another's across a transition belt.
//
// Both patches carry detail coordinates over parameters of one rectangle. Each target point
// keeps its own detail where the belt's blending function is 0, takes the source's (scaled)
// where it is 1, and in the belt an affine mix of the two: the C1 function makes the seam
// smooth. The source's detail at a target parameter is interpolated linearly over the Delaunay
// triangulation of the source's parameters (ParameterDomainInterpolator).
#pragma once

#include "BlendingFunction.h"
#include "Types.h"

#include <vector>

namespace pointdetail
{

struct DetailBlendResult
{
  Points3 Detail;             // per target point
  Points3 Normal;             // the detail normals likewise, when both sides gave them
  std::vector<double> Weight; // the blending function at each target point: 0 target, 1 source
};

/// `targetNormal` and `sourceNormal` (detail normals) may both be empty; if not, they are one per
/// point of their side. Throws Error when the sizes disagree or the source has no points.
DetailBlendResult BlendDetail(const BlendingFunction& blend, const Points2& targetUV,
  const Points3& targetDetail, const Points3& targetNormal, const Points2& sourceUV,
  const Points3& sourceDetail, const Points3& sourceNormal, double sourceScale);

} // namespace pointdetail
