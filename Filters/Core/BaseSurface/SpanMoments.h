// PointDetail core: the points to fit, summed once into polynomial moments over the spans of
// the finest lattice, from which the least-squares fit of every level is assembled without
// another pass over the points.
//
// Within a span of the finest lattice, with local coordinates (s, t) in [0, 1]^2, a product of
// two cubic B-spline basis functions of any coarser level is a polynomial of degree 6 in s and
// in t, and one basis function times a coordinate of a point a polynomial of degree 3. So the
// normal equations of every level need only, per span, the sums of s^p t^q (p, q <= 6) and of
// s^p t^q times the point (p, q <= 3).
#pragma once

#include "ProcessGroup.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

class SpanMoments
{
public:
  static constexpr int Degree = 6;      // of the basis products
  static constexpr int ValueDegree = 3; // of a basis function times a point
  static constexpr int Powers = (Degree + 1) * (Degree + 1);
  static constexpr int ValuePowers = (ValueDegree + 1) * (ValueDegree + 1);

  /// The order of the points `subset` names (all when it is empty) by the span of spansU x
  /// spansV they fall in, then by parameters and by `values`: an order of the points' geometry
  /// alone, in which sums come out the same whatever order the points came in. Entry k of the
  /// result is a position in `subset` (or a point).
  static std::vector<std::size_t> GeometricOrder(const Points2& uv, const Points3& values,
    const IndexList& subset, int spansU, int spansV, const std::array<double, 4>& bounds);

  /// Sums the points `values` at parameters `uv` (inside `bounds`) over a lattice of spansU x
  /// spansV spans, each span's points in their order; split over `processes`, every process then
  /// holds the sums of all.
  SpanMoments(const Points2& uv, const Points3& values, int spansU, int spansV,
    const std::array<double, 4>& bounds, const ProcessGroup& processes);

  int SpansU() const { return this->NumberOfSpansU; }
  int SpansV() const { return this->NumberOfSpansV; }
  /// Whether span (i, j) holds a point.
  bool Holds(int i, int j) const { return this->Count[this->At(i, j)] > 0.0; }
  /// sum of s^p t^q over span (i, j): index p + (Degree + 1) q
  const double* PowerSums(int i, int j) const
  {
    return this->PowerTotals.data() + static_cast<std::size_t>(Powers) * this->At(i, j);
  }
  /// sum of s^p t^q times the point over span (i, j): index p + (ValueDegree + 1) q
  const Vector3* ValueSums(int i, int j) const
  {
    return this->ValueTotals.data() + static_cast<std::size_t>(ValuePowers) * this->At(i, j);
  }
  /// sum of |point|^2 over all the points (the residual of a fit comes from it).
  double SquaredNormSum() const { return this->SquaredNorms; }

  /// The same sums over a lattice of half as many spans each way (both counts even): each span
  /// of it the four it is made of, their local coordinates carried over.
  SpanMoments Coarsened() const;

private:
  SpanMoments(int spansU, int spansV);

  std::size_t At(int i, int j) const
  {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(j) * this->NumberOfSpansU;
  }

  int NumberOfSpansU, NumberOfSpansV;
  std::vector<double> Count;
  std::vector<double> PowerTotals;
  std::vector<Vector3> ValueTotals;
  double SquaredNorms = 0.0;
};

} // namespace pointdetail
