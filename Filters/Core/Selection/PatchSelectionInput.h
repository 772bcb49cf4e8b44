// PointDetail core, patch selection: what SelectGeodesicPatch requires of its input.
#pragma once

#include "PatchSelection.h"

#include <cstddef>

namespace pointdetail::patch
{

/// The fewest points a patch may have, and so the fewest the input may have.
constexpr std::size_t MinimumPatchPoints = 10;

/// Throws Error when the input cannot be selected from: too few points, normals or marks that
/// do not match the points, non-finite values, faces using points the input does not have,
/// fewer than 3 neighbours, or (for a geodesic disk)
/// a radius that is not positive and finite or a seed that is not a point of the input.
void CheckInput(
  const Points3& points, const Points3& normals, const PatchSelectionOptions& options);

} // namespace pointdetail::patch
