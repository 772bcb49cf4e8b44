// PointDetail core: one level of a multilevel B-spline fit as the best approximation at its
// resolution: the cubic B-spline lattice that fits the points in the least-squares sense,
// assembled from the points' span moments (SpanMoments) and solved by a sparse LDL^T.
//
// MBA's level (Lee, Wolberg & Shin) is a local weighted average of the points' residuals, so a
// coarse level is a smoothed, shrunken copy of the data; this one is what the level can best
// represent, and the frequency bands of the levels separate cleanly.
#pragma once

#include "BSplineLattice.h"
#include "SpanMoments.h"

namespace pointdetail
{

/// The ridge of a least-squares level: control point k is drawn to the prior's with the weight
/// RidgeOfDiagonal times its own diagonal of the normal equations plus RidgeOfLargest times the
/// largest diagonal.
constexpr double RidgeOfDiagonal = 1e-4;
constexpr double RidgeOfLargest = 1e-9;

/// The lattice G over `moments`' spans (and `prior`'s, which must match) minimising
///   sum_c |f_G(u_c) - value_c|^2 + sum_k lambda_k |G_k - prior_k|^2,
/// where the ridge lambda_k (RidgeOfDiagonal, RidgeOfLargest) barely moves a control point the
/// points hold and keeps one that none reaches at the prior's (the coarser levels' surface
/// refined, as MBA leaves it). `residualSquares` gets sum_c |f_G(u_c) - value_c|^2.
BSplineLattice FitLevelLeastSquares(
  const SpanMoments& moments, const BSplineLattice& prior, double& residualSquares);

} // namespace pointdetail
