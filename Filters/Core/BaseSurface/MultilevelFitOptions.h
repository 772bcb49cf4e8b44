// PointDetail core: what the multilevel B-spline fit is asked and what it delivers (the
// lattice, the residual of each level). The algorithm is MultilevelBSplineFit.h.
#pragma once

#include "BSplineLattice.h"
#include "ProcessGroup.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// How each level is fitted.
enum class LevelFit
{
  /// LeastSquares up to a finest lattice of 16,384 spans (128 x 128) with at least a point a
  /// span, MBA beyond: there the solve of the finest level's normal equations (about 0.6 s at
  /// 128 x 128, and growing faster than the spans) costs more than MBA's passes over the points
  Automatic,
  /// each level the best approximation at its resolution (LeastSquaresLevel.h)
  LeastSquares,
  /// the paper's B-spline approximation: a local weighted average per level, one pass over the
  /// points a level; a coarse level is a smoothed, shrunken copy of the data
  Approximation
};

struct MultilevelFitOptions
{
  int NumberOfLevels = 5;
  LevelFit Method = LevelFit::Automatic;
  /// Of least-squares levels: the weight of the surface's third-derivative energy against the
  /// points (LeastSquaresLevel.h), relative to the level's span and its points a span.
  double Smoothing = 0.0;
  int InitialSpansU = 2; // spans of the coarsest lattice; level k has 2^k times as many
  int InitialSpansV = 2;
  std::array<double, 4> Bounds{ 0.0, 1.0, 0.0, 1.0 }; // parameter domain
  bool KeepLevels = false; // also return the cumulative surface of each level
  /// Points split over processes: the fit is made of sums over the points (the affine start's
  /// moments, each level's delta and omega per control point, the residuals), so each process
  /// sums its own and the group adds them up; every process then holds the same lattice. Null:
  /// all the points are here. A process may hold none of them.
  const ProcessGroup* Processes = nullptr;
};

struct MultilevelFitResult
{
  BSplineLattice Lattice;
  /// Root-mean-square distance between the points and the surface after each level.
  std::vector<double> LevelResiduals;
  /// With KeepLevels: the sum of levels 0..k, refined to the finest lattice, for every k.
  std::vector<BSplineLattice> CumulativeLevels;
};

} // namespace pointdetail
