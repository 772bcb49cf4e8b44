// PointDetail core: a warp of the unit-square parameter domain that brings feature points to
// their partners (feature-constrained detail transfer).
//
// w(x) = x + b(x) psi(x), with the bubble b(u,v) = 16 u (1 - u) v (1 - v), which vanishes on
// the square's border (the boundary stays where the parameterization put it), and psi a
// Gaussian radial basis interpolant, solved so that w(source_i) = target_i exactly (of a few
// widths of the Gaussians, the one whose warp stays farthest from folding over). The warp must stay
// one-to-one: its Jacobian determinant is checked on a dense grid and at every feature, and a warp
// that folds the domain over is refused.
#pragma once

#include "Types.h"

#include <vector>

namespace pointdetail
{

class ParameterWarp
{
public:
  /// Pairs (source[i] -> target[i]) strictly inside the unit square. Throws Error when the
  /// counts differ, a feature lies outside, two source features coincide with different
  /// targets, or the warp would fold the domain over.
  ParameterWarp(const Points2& source, const Points2& target);

  Vector2 operator()(const Vector2& uv) const;

  /// The smallest Jacobian determinant found by the check (positive: one-to-one).
  double SmallestJacobian() const { return this->Smallest; }

  /// The Jacobian determinant of the warp at uv.
  double Jacobian(const Vector2& uv) const;

private:
  Vector2 Psi(const Vector2& uv, Eigen::Matrix2d* gradient) const;
  bool Solve(const Points2& source, const Points2& target); // at the current Width
  double SmallestOnGrid(const Points2& source) const;

  Points2 Centers;
  std::vector<Vector2> Weights; // per centre, for the two components
  double Width = 0.25;          // of the Gaussians
  double Smallest = 1.0;
};

} // namespace pointdetail
