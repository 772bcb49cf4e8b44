// PointDetail core: the C1 blending function of a transition belt over the parameter domain.
//
// F = 1 in the effective region, 0 outside the filter region, and h(x) = 3x^2 - 2x^3 across the
// belt between them, so that F and its first derivatives are continuous: blended detail then
// meets the surrounding detail without a crease. A rectangle blends per axis, F(u) F(v); a disk
// blends by the distance to its centre.
#pragma once

#include "Types.h"

#include <array>

namespace pointdetail
{

/// h(x) = 3x^2 - 2x^3 on [0, 1], 0 below, 1 above.
double SmoothStep(double x);

/// F on a line: 1 on [a, b], rising over [e, a], falling over [b, f], 0 outside [e, f].
double BlendInterval(double x, double e, double a, double b, double f);

class BlendingFunction
{
public:
  /// Rectangles (umin, umax, vmin, vmax); the filter rectangle must contain the effective one
  /// with a belt of positive width on every side.
  static BlendingFunction Rectangle(
    const std::array<double, 4>& effective, const std::array<double, 4>& filter);

  /// Disks around `center`; 0 <= effectiveRadius < filterRadius.
  static BlendingFunction Disk(const Vector2& center, double effectiveRadius, double filterRadius);

  double operator()(const Vector2& uv) const;

private:
  bool IsDisk = false;
  std::array<double, 4> Effective{};
  std::array<double, 4> Filter{};
  Vector2 Center = Vector2::Zero();
};

} // namespace pointdetail
