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
///   sum_c |f_G(u_c) - value_c|^2 + sum_k lambda_k |G_k - prior_k|^2 + mu E(f_G),
/// where the ridge lambda_k (RidgeOfDiagonal, RidgeOfLargest) barely moves a control point the
/// points hold and keeps one that none reaches at the prior's (the coarser levels' surface
/// refined, as MBA leaves it). `residualSquares` gets sum_c |f_G(u_c) - value_c|^2.
///
/// E is the surface's third-derivative energy in units of the level's spans (a quadratic costs
/// nothing), mu `smoothing` times the points a span. With smoothing 0 the level is the best
/// approximation at its resolution; but the best approximation of a feature narrower than a span
/// holds its local mean (a blob of up to a third of a narrow bump's height), which then is
/// missing from the detail. Smoothing damps a wave of L spans (L of 4 or more) about by
/// 1 / (1 + smoothing (2 pi / L)^6): a few hundredths leave the level's coarse shape (a sphere
/// cap within 1e-3 at 8 x 8 spans) and take most of a narrow feature out of it.
BSplineLattice FitLevelLeastSquares(const SpanMoments& moments, const BSplineLattice& prior,
  double& residualSquares, double smoothing = 0.0);

} // namespace pointdetail
