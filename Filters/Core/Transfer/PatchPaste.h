// PointDetail core: cut and paste of a patch onto a host surface (Xiao et al. 2007, section 4).
//
// The patch Y is placed where it should land on the host X (a parameterized point set with its
// base surface). The region X_s of X that Y covers is found by spatial subdivision: the host
// points within reach of Y, then a k-d tree over Y's projections onto the reference plane H of
// X_s (covariance analysis) for a coverage test: a host point is covered when the projections
// of Y surround it and its base surface normal faces like H's (which leaves out a fold curling
// under Y, or the far side of a thin part). Y's points take the parameter of the host
// interpolated at their projection onto H (the nearest projections of X_s, blended linearly
// over their Delaunay triangulation) and are then expressed as local affine coordinates
// (u, v, r, s, t) over X's base surface, the parameter refined to the foot point: Y then rides
// on the base surface like the host's own detail, whatever edit the base takes.
#pragma once

#include "BSplineLattice.h"
#include "DetailExtractionResult.h"
#include "Progress.h"
#include "ReferencePlane.h"
#include "Types.h"

#include <vector>

namespace pointdetail
{

struct PatchPasteOptions
{
  /// The host points searched: within this multiple of the patch's radius (its largest
  /// distance from its centroid) of the patch's centroid.
  double SearchRadiusFactor = 1.5;
  /// A host point is covered when the directions to the patch projections within
  /// CoverageRadius spacings of it leave no gap wider than CoverageGap (radians).
  double CoverageRadius = 2.5;
  double CoverageGap = 0.75 * 3.14159265358979323846;
  /// ... and its base surface normal must lie within CoverageAngle (radians) of the plane's.
  double CoverageAngle = 3.14159265358979323846 / 3;
  DetailExtractionOptions Extraction;
};

struct PatchPasteResult
{
  DetailExtractionResult Detail; // of every patch point, over the host's base surface
  std::vector<char> Covered;     // per host point: under the pasted patch (X_s)
  std::size_t CoveredCount = 0;
  ReferencePlane Plane;      // H
  double PatchSpacing = 0.0; // median distance of a patch projection to its nearest
};

/// Pastes `patch` (with `patchNormals`, or empty) onto the host `host` with parameters `hostUV`
/// and base surface `hostLattice`.
PatchPasteResult PastePatch(const BSplineLattice& hostLattice, const Points3& host,
  const Points2& hostUV, const Points3& patch, const Points3& patchNormals,
  const PatchPasteOptions& options, const ProgressFunction& progress = nullptr);

} // namespace pointdetail
