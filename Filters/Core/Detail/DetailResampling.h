// PointDetail core: resampling a detailed patch after its base surface was deformed.
//
// An edit that stretches a region spreads its samples apart (holes appear); one that
// compresses it piles them up. Both are repaired in the parameter domain, and only where the
// base surface changed (points carried by a control point that moved):
// - insertion: the Delaunay triangulation of the parameters is refined, the midpoint of every
//   edge longer on the deformed surface than the original sampling's local edge length (the
//   longest original edge at either end) inserted, until none is; each new sample's parameter
//   and detail are interpolated from the edge's ends;
// - thinning: a point is dropped when a kept point lies, on the deformed surface, closer than
//   ThinningRatio times its original distance to its nearest neighbour.
// Every original point that is kept keeps its index, so mapping the kept points back onto the
// original lattice undoes the edit exactly.
#pragma once

#include "BSplineLattice.h"
#include "Progress.h"
#include "Types.h"

#include <vector>

namespace pointdetail
{

struct DetailResamplingOptions
{
  /// An edge is split when its deformed length exceeds this times the original local length.
  double InsertionRatio = 1.0;
  /// Points closer than this times their original nearest-neighbour distance are thinned.
  double ThinningRatio = 0.6;
  /// Refinement passes (each at most halves the longest edges).
  int MaximumPasses = 8;
  /// Safety limit on the points inserted, as a multiple of the points in the deformed region.
  double MaximumGrowth = 64.0;
};

struct DetailResamplingResult
{
  // every output point: the kept original points first (in their order), then the inserted
  Points2 UV;
  Points3 Detail;
  Points3 NormalCoefficients; // when given
  IndexList InputIds;         // index of the kept input point; -1 for an inserted one
  std::size_t Kept = 0;       // output points [0, Kept) are input points, the rest inserted
  // each inserted point as a weighted sum of input points: inserted point k (output point
  // Kept + k) has the terms [TermOffsets[k], TermOffsets[k + 1])
  std::vector<std::size_t> TermOffsets;
  IndexList TermPoints;
  std::vector<double> TermWeights;
  std::size_t DeformedPoints = 0; // input points in the deformed region
  std::size_t Inserted = 0;
  std::size_t Thinned = 0;

  /// The input points output point k is made of, with their weights (summing to one); a kept
  /// point is itself, with weight one.
  void Terms(std::size_t k, IndexList& points, std::vector<double>& weights) const;
};

/// Resamples the points (uv, detail, optional normal coefficients) for the edit `original` ->
/// `deformed` (lattices of one shape).
DetailResamplingResult ResampleDetail(const BSplineLattice& original,
  const BSplineLattice& deformed, const Points2& uv, const Points3& detail,
  const Points3& normalCoefficients, const DetailResamplingOptions& options,
  const ProgressFunction& progress = nullptr);

} // namespace pointdetail
