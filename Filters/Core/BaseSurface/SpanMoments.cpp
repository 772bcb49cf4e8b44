#include "SpanMoments.h"

#include "BSplineLattice.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace pointdetail
{

namespace
{
// Each point's span (of `subset`'s points when it is not empty) on `lattice`.
std::vector<std::uint32_t> SpansOf(
  const Points2& uv, const IndexList& subset, const BSplineLattice& lattice)
{
  const std::size_t n = subset.empty() ? uv.size() : subset.size();
  std::vector<std::uint32_t> spanOf(n);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
    {
      const Vector2& q = uv[subset.empty() ? c : static_cast<std::size_t>(subset[c])];
      const LatticeSpan span = lattice.Locate(q.x(), q.y());
      spanOf[c] = static_cast<std::uint32_t>(span.I + span.J * lattice.SpansU());
    }
  });
  return spanOf;
}

// Where each span's points start in an order by span: first[s] .. first[s + 1].
std::vector<std::size_t> SpanStarts(const std::vector<std::uint32_t>& spanOf, std::size_t spans)
{
  std::vector<std::size_t> first(spans + 1, 0);
  for (std::uint32_t s : spanOf)
    ++first[s + 1];
  for (std::size_t s = 0; s < spans; ++s)
    first[s + 1] += first[s];
  return first;
}

// The points by span (a counting sort: each span's in their order); `first` gets SpanStarts.
std::vector<std::size_t> BySpan(
  const std::vector<std::uint32_t>& spanOf, std::size_t spans, std::vector<std::size_t>& first)
{
  first = SpanStarts(spanOf, spans);
  std::vector<std::size_t> order(spanOf.size()), next(first.begin(), first.end() - 1);
  for (std::size_t c = 0; c < spanOf.size(); ++c)
    order[next[spanOf[c]]++] = c;
  return order;
}
} // namespace

std::vector<std::size_t> SpanMoments::GeometricOrder(const Points2& uv, const Points3& values,
  const IndexList& subset, int spansU, int spansV, const std::array<double, 4>& bounds)
{
  // (read through `subset` where they lie: a copy of a million points in the subset's order
  // costs the fit more than its sums, in fresh pages)
  auto point = [&](std::size_t c) {
    return subset.empty() ? c : static_cast<std::size_t>(subset[c]);
  };
  const std::vector<std::uint32_t> spanOf =
    SpansOf(uv, subset, BSplineLattice(spansU, spansV, bounds));
  const std::size_t spans = static_cast<std::size_t>(spansU) * static_cast<std::size_t>(spansV);
  std::vector<std::size_t> first;
  std::vector<std::size_t> order = BySpan(spanOf, spans, first);
  ParallelFor(0, spans, [&](std::size_t begin, std::size_t end) {
    for (std::size_t s = begin; s < end; ++s)
      std::sort(order.begin() + static_cast<std::ptrdiff_t>(first[s]),
        order.begin() + static_cast<std::ptrdiff_t>(first[s + 1]),
        [&](std::size_t a, std::size_t b) {
          const std::size_t i = point(a), j = point(b);
          return std::tie(uv[i].x(), uv[i].y(), values[i].x(), values[i].y(), values[i].z()) <
            std::tie(uv[j].x(), uv[j].y(), values[j].x(), values[j].y(), values[j].z());
        });
  });
  return order;
}

SpanMoments::SpanMoments(const Points2& uv, const Points3& values, int spansU, int spansV,
  const std::array<double, 4>& bounds, const ProcessGroup& processes)
  : NumberOfSpansU(spansU)
  , NumberOfSpansV(spansV)
{
  const std::size_t spans = static_cast<std::size_t>(spansU) * static_cast<std::size_t>(spansV);
  const std::size_t n = uv.size();
  const BSplineLattice lattice(spansU, spansV, bounds);
  std::vector<std::size_t> first;
  std::vector<std::size_t> order; // empty: the points come span by span
  {
    const std::vector<std::uint32_t> spanOf = SpansOf(uv, {}, lattice);
    if (std::is_sorted(spanOf.begin(), spanOf.end()))
    {
      // (the fit's points come in their geometric order: no order to keep, and the local
      // coordinates are found again below rather than kept, 24 MB of fresh pages a million)
      first = SpanStarts(spanOf, spans);
    }
    else
    {
      order = BySpan(spanOf, spans, first);
    }
  }

  this->Count.assign(spans, 0.0);
  this->PowerTotals.assign(spans * Powers, 0.0);
  this->ValueTotals.assign(spans * ValuePowers, Vector3::Zero());
  ParallelFor(0, spans, [&](std::size_t begin, std::size_t end) {
    double ps[Degree + 1], pt[Degree + 1];
    for (std::size_t s = begin; s < end; ++s)
    {
      double* powers = this->PowerTotals.data() + s * Powers;
      Vector3* sums = this->ValueTotals.data() + s * ValuePowers;
      for (std::size_t k = first[s]; k < first[s + 1]; ++k)
      {
        const std::size_t c = order.empty() ? k : order[k];
        const LatticeSpan at = lattice.Locate(uv[c].x(), uv[c].y());
        ps[0] = pt[0] = 1.0;
        for (int p = 1; p <= Degree; ++p)
        {
          ps[p] = ps[p - 1] * at.S;
          pt[p] = pt[p - 1] * at.T;
        }
        for (int q = 0; q <= Degree; ++q)
          for (int p = 0; p <= Degree; ++p)
            powers[p + (Degree + 1) * q] += ps[p] * pt[q];
        for (int q = 0; q <= ValueDegree; ++q)
          for (int p = 0; p <= ValueDegree; ++p)
            sums[p + (ValueDegree + 1) * q] += (ps[p] * pt[q]) * values[c];
      }
      this->Count[s] = static_cast<double>(first[s + 1] - first[s]);
    }
  });
  this->SquaredNorms = ParallelReduce(
    std::size_t(0), n, 0.0,
    [&](std::size_t begin, std::size_t end) {
      double sum = 0.0;
      for (std::size_t c = begin; c < end; ++c)
        sum += values[c].squaredNorm();
      return sum;
    },
    [](double& total, double part) { total += part; });

  if (processes.Size() > 1)
  {
    // (one sum of everything: the counts, the powers, the values' three coordinates, the norms)
    std::vector<double> all;
    all.reserve(spans * (1 + Powers + 3 * ValuePowers) + 1);
    all.insert(all.end(), this->Count.begin(), this->Count.end());
    all.insert(all.end(), this->PowerTotals.begin(), this->PowerTotals.end());
    for (const Vector3& v : this->ValueTotals)
      all.insert(all.end(), v.data(), v.data() + 3);
    all.push_back(this->SquaredNorms);
    processes.Sum(all);
    auto at = all.begin();
    std::copy(at, at + static_cast<std::ptrdiff_t>(spans), this->Count.begin());
    at += static_cast<std::ptrdiff_t>(spans);
    std::copy(at, at + static_cast<std::ptrdiff_t>(spans * Powers), this->PowerTotals.begin());
    at += static_cast<std::ptrdiff_t>(spans * Powers);
    for (Vector3& v : this->ValueTotals)
    {
      v = Vector3(at[0], at[1], at[2]);
      at += 3;
    }
    this->SquaredNorms = *at;
  }
}

SpanMoments::SpanMoments(int spansU, int spansV)
  : NumberOfSpansU(spansU)
  , NumberOfSpansV(spansV)
{
  const std::size_t spans = static_cast<std::size_t>(spansU) * static_cast<std::size_t>(spansV);
  this->Count.assign(spans, 0.0);
  this->PowerTotals.assign(spans * Powers, 0.0);
  this->ValueTotals.assign(spans * ValuePowers, Vector3::Zero());
}

namespace
{
// T[p][p'] with S^p = sum_p' T[p][p'] s^p' for the parent's S = (a + s) / 2 (a = 0 or 1)
std::array<std::array<double, SpanMoments::Degree + 1>, SpanMoments::Degree + 1> Carry(int a)
{
  std::array<std::array<double, SpanMoments::Degree + 1>, SpanMoments::Degree + 1> t{};
  for (int p = 0; p <= SpanMoments::Degree; ++p)
  {
    double binomial = 1.0; // C(p, p') from p' = p down
    for (int q = p; q >= 0; --q)
    {
      t[p][q] = (a == 1 || q == p ? binomial : 0.0) / std::ldexp(1.0, p);
      binomial = binomial * q / (p - q + 1);
    }
  }
  return t;
}

// sums[p + (D + 1) q] of a parent from a child's, through the carries along s and t
template <int D, typename T>
void AddCarried(const T* child,
  const std::array<std::array<double, SpanMoments::Degree + 1>, SpanMoments::Degree + 1>& cu,
  const std::array<std::array<double, SpanMoments::Degree + 1>, SpanMoments::Degree + 1>& cv,
  T* parent)
{
  for (int q = 0; q <= D; ++q)
    for (int p = 0; p <= D; ++p)
    {
      T sum = child[0] * 0.0;
      for (int qq = 0; qq <= q; ++qq)
        for (int pp = 0; pp <= p; ++pp)
          sum += (cu[p][pp] * cv[q][qq]) * child[pp + (D + 1) * qq];
      parent[p + (D + 1) * q] += sum;
    }
}
} // namespace

SpanMoments SpanMoments::Coarsened() const
{
  SpanMoments coarse(this->NumberOfSpansU / 2, this->NumberOfSpansV / 2);
  coarse.SquaredNorms = this->SquaredNorms;
  const auto carry = std::array{ Carry(0), Carry(1) };
  ParallelFor(
    0, static_cast<std::size_t>(coarse.NumberOfSpansV), [&](std::size_t begin, std::size_t end) {
      for (int j = static_cast<int>(begin); j < static_cast<int>(end); ++j)
        for (int i = 0; i < coarse.NumberOfSpansU; ++i)
        {
          const std::size_t to = coarse.At(i, j);
          for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 2; ++a)
            {
              const std::size_t from = this->At(2 * i + a, 2 * j + b);
              if (this->Count[from] == 0.0)
                continue;
              coarse.Count[to] += this->Count[from];
              AddCarried<Degree>(this->PowerTotals.data() + from * Powers, carry[a], carry[b],
                coarse.PowerTotals.data() + to * Powers);
              AddCarried<ValueDegree>(this->ValueTotals.data() + from * ValuePowers, carry[a],
                carry[b], coarse.ValueTotals.data() + to * ValuePowers);
            }
        }
    });
  return coarse;
}

} // namespace pointdetail
