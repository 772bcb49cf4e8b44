#include "BSplineLattice.h"

#include "CubicBSpline.h"
#include "Error.h"

#include <algorithm>
#include <cmath>

namespace pointdetail
{

Vector3 SurfaceSample::Normal() const
{
  const Vector3 n = this->Du.cross(this->Dv);
  const double length = n.norm();
  return length > 0.0 ? Vector3(n / length) : Vector3::Zero();
}

BSplineLattice::BSplineLattice(
  int spansU, int spansV, const std::array<double, 4>& bounds, const Vector3& fill)
  : NumberOfSpansU(spansU)
  , NumberOfSpansV(spansV)
  , ParameterBounds(bounds)
  , SpansPerUnitU(spansU / (bounds[1] - bounds[0]))
  , SpansPerUnitV(spansV / (bounds[3] - bounds[2]))
{
  if (spansU < 1 || spansV < 1)
  {
    throw Error("a B-spline lattice needs at least one span in each direction");
  }
  this->ControlPoints.assign(static_cast<std::size_t>(this->SizeU()) * this->SizeV(), fill);
}

double BSplineLattice::SpanWidthU() const
{
  return (this->ParameterBounds[1] - this->ParameterBounds[0]) / this->NumberOfSpansU;
}

double BSplineLattice::SpanWidthV() const
{
  return (this->ParameterBounds[3] - this->ParameterBounds[2]) / this->NumberOfSpansV;
}

SurfaceSample2 BSplineLattice::SampleWithCurvature(double u, double v) const
{
  const LatticeSpan span = this->Locate(u, v);
  double bu[4], bv[4], du[4], dv[4], ddu[4], ddv[4];
  CubicBSpline::Values(span.S, bu);
  CubicBSpline::Values(span.T, bv);
  CubicBSpline::Derivatives(span.S, du);
  CubicBSpline::Derivatives(span.T, dv);
  CubicBSpline::SecondDerivatives(span.S, ddu);
  CubicBSpline::SecondDerivatives(span.T, ddv);
  SurfaceSample2 sample;
  sample.Position = sample.Du = sample.Dv = Vector3::Zero();
  sample.Duu = sample.Duv = sample.Dvv = Vector3::Zero();
  const int nu = this->SizeU();
  for (int l = 0; l < 4; ++l)
  {
    const Vector3* row = &this->ControlPoints[span.I + (span.J + l) * nu];
    const Vector3 value = bu[0] * row[0] + bu[1] * row[1] + bu[2] * row[2] + bu[3] * row[3];
    const Vector3 slope = du[0] * row[0] + du[1] * row[1] + du[2] * row[2] + du[3] * row[3];
    const Vector3 bend = ddu[0] * row[0] + ddu[1] * row[1] + ddu[2] * row[2] + ddu[3] * row[3];
    sample.Position += bv[l] * value;
    sample.Du += bv[l] * slope;
    sample.Dv += dv[l] * value;
    sample.Duu += bv[l] * bend;
    sample.Duv += dv[l] * slope;
    sample.Dvv += ddv[l] * value;
  }
  const double ku = this->SpansPerUnitU;
  const double kv = this->SpansPerUnitV;
  sample.Du *= ku;
  sample.Dv *= kv;
  sample.Duu *= ku * ku;
  sample.Duv *= ku * kv;
  sample.Dvv *= kv * kv;
  return sample;
}

void BSplineLattice::Weights(
  double u, double v, std::array<int, 16>& indices, std::array<double, 16>& weights) const
{
  const LatticeSpan span = this->Locate(u, v);
  double bu[4], bv[4];
  CubicBSpline::Values(span.S, bu);
  CubicBSpline::Values(span.T, bv);
  const int nu = this->SizeU();
  for (int l = 0; l < 4; ++l)
  {
    for (int k = 0; k < 4; ++k)
    {
      indices[k + 4 * l] = span.I + k + (span.J + l) * nu;
      weights[k + 4 * l] = bu[k] * bv[l];
    }
  }
}

namespace
{
// 1D subdivision of a uniform cubic B-spline: coarse index i sits at fine index 2i.
// `coarse` has m+3 entries (indices -1..m+1), the result 2m+3 (indices -1..2m+1).
void RefineLine(const Vector3* coarse, int stride, int m, Vector3* fine, int fineStride)
{
  for (int f = -1; f <= 2 * m + 1; ++f)
  {
    Vector3 value;
    if (f % 2 == 0)
    {
      const int i = f / 2;
      value =
        (coarse[i * stride] + 6.0 * coarse[(i + 1) * stride] + coarse[(i + 2) * stride]) / 8.0;
    }
    else
    {
      const int i = (f - 1) / 2; // f = 2i + 1, i from -1
      value = (coarse[(i + 1) * stride] + coarse[(i + 2) * stride]) / 2.0;
    }
    fine[(f + 1) * fineStride] = value;
  }
}
} // namespace

BSplineLattice BSplineLattice::Refined() const
{
  const int m = this->NumberOfSpansU;
  const int n = this->NumberOfSpansV;
  // along u for every coarse row, then along v for every fine column
  const int fineU = 2 * m + 3;
  std::vector<Vector3> half(static_cast<std::size_t>(fineU) * this->SizeV());
  for (int j = 0; j < this->SizeV(); ++j)
  {
    RefineLine(&this->ControlPoints[j * this->SizeU()], 1, m, &half[j * fineU], 1);
  }
  BSplineLattice fine(2 * m, 2 * n, this->ParameterBounds);
  for (int i = 0; i < fineU; ++i)
  {
    RefineLine(&half[i], fineU, n, &fine.ControlPoints[i], fineU);
  }
  return fine;
}

BSplineLattice& BSplineLattice::operator+=(const BSplineLattice& other)
{
  if (!this->SameShape(other))
  {
    throw Error("cannot add B-spline lattices of different sizes");
  }
  for (std::size_t i = 0; i < this->ControlPoints.size(); ++i)
  {
    this->ControlPoints[i] += other.ControlPoints[i];
  }
  return *this;
}

bool BSplineLattice::SameShape(const BSplineLattice& other) const
{
  return this->NumberOfSpansU == other.NumberOfSpansU &&
    this->NumberOfSpansV == other.NumberOfSpansV && this->ParameterBounds == other.ParameterBounds;
}

bool BSplineLattice::IsValid() const
{
  const auto& b = this->ParameterBounds;
  if (this->NumberOfSpansU < 1 || this->NumberOfSpansV < 1 ||
    this->ControlPoints.size() != static_cast<std::size_t>(this->SizeU()) * this->SizeV())
  {
    return false;
  }
  for (double value : b)
  {
    if (!std::isfinite(value))
    {
      return false;
    }
  }
  if (!(b[1] > b[0]) || !(b[3] > b[2]))
  {
    return false;
  }
  return std::all_of(this->ControlPoints.begin(), this->ControlPoints.end(),
    [](const Vector3& p) { return p.allFinite(); });
}

} // namespace pointdetail
