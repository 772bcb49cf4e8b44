// PointDetail core: a bicubic uniform B-spline surface f(u,v) in R^3, given by its control
// lattice over a rectangular parameter domain.
//
// A lattice of m x n spans has (m+3) x (n+3) control points phi(i,j), i = -1..m+1 along u and
// j = -1..n+1 along v (Lee, Wolberg & Shin 1997); control point (i,j) is stored at
// (i+1) + (j+1) * (m+3). The base surface is linear in these points, which is what lets every
// editing operator work on the lattice alone.
#pragma once

#include "CubicBSpline.h"
#include "Types.h"

#include <algorithm>
#include <array>

namespace pointdetail
{

/// Value and first derivatives of the surface at one parameter.
struct SurfaceSample
{
  Vector3 Position;
  Vector3 Du;
  Vector3 Dv;

  /// Unit normal (f_u x f_v normalised); zero when the tangents are parallel.
  Vector3 Normal() const;
};

/// Value, first and second derivatives at one parameter.
struct SurfaceSample2 : SurfaceSample
{
  Vector3 Duu;
  Vector3 Duv;
  Vector3 Dvv;
};

/// Where a parameter falls in the lattice: the first of the 4 x 4 control points that carry it
/// (storage indices) and the local coordinates in that span.
struct LatticeSpan
{
  int I; // storage index along u of the first supporting control point
  int J;
  double S; // local coordinate in the span, in [0, 1] inside the domain
  double T;
};

class BSplineLattice
{
public:
  BSplineLattice() = default;

  /// A lattice of spansU x spansV spans over bounds = (umin, umax, vmin, vmax), all control
  /// points at `fill`.
  BSplineLattice(int spansU, int spansV, const std::array<double, 4>& bounds,
    const Vector3& fill = Vector3::Zero());

  int SpansU() const { return this->NumberOfSpansU; }
  int SpansV() const { return this->NumberOfSpansV; }
  int SizeU() const { return this->NumberOfSpansU + 3; }
  int SizeV() const { return this->NumberOfSpansV + 3; }
  std::size_t Size() const { return this->ControlPoints.size(); }
  const std::array<double, 4>& Bounds() const { return this->ParameterBounds; }
  double SpanWidthU() const;
  double SpanWidthV() const;

  Vector3& operator()(int i, int j) { return this->ControlPoints[i + j * this->SizeU()]; }
  const Vector3& operator()(int i, int j) const
  {
    return this->ControlPoints[i + j * this->SizeU()];
  }
  std::vector<Vector3>& Points() { return this->ControlPoints; }
  const std::vector<Vector3>& Points() const { return this->ControlPoints; }

  /// The span carrying (u,v). Parameters outside the domain fall in the border spans, with local
  /// coordinates outside [0, 1]: the border polynomials extend the surface smoothly.
  LatticeSpan Locate(double u, double v) const;

  Vector3 Evaluate(double u, double v) const;
  SurfaceSample Sample(double u, double v) const;
  SurfaceSample2 SampleWithCurvature(double u, double v) const;

  /// The 16 control points (storage indices) and basis weights of the surface at (u,v).
  void Weights(
    double u, double v, std::array<int, 16>& indices, std::array<double, 16>& weights) const;

  /// The same surface on twice the spans in each direction (B-spline subdivision).
  BSplineLattice Refined() const;

  /// Adds the control points of a lattice of the same size (the surfaces add).
  BSplineLattice& operator+=(const BSplineLattice& other);

  bool SameShape(const BSplineLattice& other) const;

  /// False when a control point or bound is NaN or infinite, or the domain is empty.
  bool IsValid() const;

private:
  int NumberOfSpansU = 0;
  int NumberOfSpansV = 0;
  std::array<double, 4> ParameterBounds{ 0.0, 1.0, 0.0, 1.0 };
  // the inverse span widths: a sample multiplies by them (divisions would dominate its cost)
  double SpansPerUnitU = 0.0;
  double SpansPerUnitV = 0.0;
  std::vector<Vector3> ControlPoints;
};

// inline: the mapping and the foot-point search sample a million points per frame

inline LatticeSpan BSplineLattice::Locate(double u, double v) const
{
  const double x = (u - this->ParameterBounds[0]) * this->SpansPerUnitU;
  const double y = (v - this->ParameterBounds[2]) * this->SpansPerUnitV;
  // clamped in floating point first (a huge x must not overflow the int conversion), the
  // truncation is the floor: x's span, the border span outside the domain (floor itself is a
  // library call without SSE4.1)
  const int i = static_cast<int>(std::clamp(x, 0.0, this->NumberOfSpansU - 1.0));
  const int j = static_cast<int>(std::clamp(y, 0.0, this->NumberOfSpansV - 1.0));
  return LatticeSpan{ i, j, x - i, y - j };
}

inline Vector3 BSplineLattice::Evaluate(double u, double v) const
{
  const LatticeSpan span = this->Locate(u, v);
  double bu[4], bv[4];
  CubicBSpline::Values(span.S, bu);
  CubicBSpline::Values(span.T, bv);
  double f[3] = { 0, 0, 0 };
  const double* points = this->ControlPoints.data()->data();
  const int nu = this->SizeU();
  for (int l = 0; l < 4; ++l)
  {
    const double* row = points + 3 * (span.I + (span.J + l) * nu);
    for (int c = 0; c < 3; ++c)
    {
      f[c] += bv[l] *
        (bu[0] * row[c] + bu[1] * row[3 + c] + bu[2] * row[6 + c] + bu[3] * row[9 + c]);
    }
  }
  return Vector3(f[0], f[1], f[2]);
}

inline SurfaceSample BSplineLattice::Sample(double u, double v) const
{
  const LatticeSpan span = this->Locate(u, v);
  double bu[4], bv[4], du[4], dv[4];
  CubicBSpline::Values(span.S, bu);
  CubicBSpline::Values(span.T, bv);
  CubicBSpline::Derivatives(span.S, du);
  CubicBSpline::Derivatives(span.T, dv);
  // contract along u first: 4 rows of value and u-derivative sums, then along v; on plain
  // doubles, which compile to half the instructions of the same sums on Vector3 temporaries (the
  // mapping samples a million points per frame)
  double p[3] = { 0, 0, 0 }, fu[3] = { 0, 0, 0 }, fv[3] = { 0, 0, 0 };
  const double* points = this->ControlPoints.data()->data();
  const int nu = this->SizeU();
  for (int l = 0; l < 4; ++l)
  {
    const double* row = points + 3 * (span.I + (span.J + l) * nu);
    for (int c = 0; c < 3; ++c)
    {
      const double value =
        bu[0] * row[c] + bu[1] * row[3 + c] + bu[2] * row[6 + c] + bu[3] * row[9 + c];
      const double slope =
        du[0] * row[c] + du[1] * row[3 + c] + du[2] * row[6 + c] + du[3] * row[9 + c];
      p[c] += bv[l] * value;
      fu[c] += bv[l] * slope;
      fv[c] += dv[l] * value;
    }
  }
  return SurfaceSample{ Vector3(p[0], p[1], p[2]),
    Vector3(fu[0], fu[1], fu[2]) * this->SpansPerUnitU,
    Vector3(fv[0], fv[1], fv[2]) * this->SpansPerUnitV };
}

} // namespace pointdetail
