// PointDetail core: the uniform cubic B-spline basis (Lee, Wolberg & Shin 1997, eq. 2).
//
// Values and first derivatives of the four basis functions on one span, t in [0, 1).
// The polynomials extend smoothly outside [0, 1]; the lattice uses that to evaluate the base
// surface slightly beyond its parameter domain.
#pragma once

namespace pointdetail
{
namespace CubicBSpline
{

inline void Values(double t, double b[4])
{
  // (times a sixth: a division by 6 is not rounded like it, so the compiler keeps four of them)
  const double sixth = 1.0 / 6.0;
  const double t2 = t * t;
  const double t3 = t2 * t;
  const double u = 1.0 - t;
  b[0] = u * u * u * sixth;
  b[1] = (3.0 * t3 - 6.0 * t2 + 4.0) * sixth;
  b[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) * sixth;
  b[3] = t3 * sixth;
}

inline void Derivatives(double t, double d[4])
{
  const double t2 = t * t;
  const double u = 1.0 - t;
  d[0] = -u * u / 2.0;
  d[1] = (3.0 * t2 - 4.0 * t) / 2.0;
  d[2] = (-3.0 * t2 + 2.0 * t + 1.0) / 2.0;
  d[3] = t2 / 2.0;
}

inline void SecondDerivatives(double t, double d[4])
{
  d[0] = 1.0 - t;
  d[1] = 3.0 * t - 2.0;
  d[2] = -3.0 * t + 1.0;
  d[3] = t;
}

} // namespace CubicBSpline
} // namespace pointdetail
