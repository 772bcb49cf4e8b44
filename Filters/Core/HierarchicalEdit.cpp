#include "HierarchicalEdit.h"

#include "Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pointdetail
{

BSplineLattice EditAtLevel(const BSplineLattice& lattice, int coarsening, const DisplacementField& displacement)
{
  if (coarsening < 0 || coarsening > MaximumCoarsening(lattice))
  {
    throw Error("the lattice's " + std::to_string(lattice.SpansU()) + " x " + std::to_string(lattice.SpansV()) +
      " spans cannot be coarsened " + std::to_string(coarsening) + " times");
  }
  BSplineLattice result = lattice;
  if (coarsening == 0)
  {
    for (auto& c : result.Points())
    {
      c += displacement(c);
    }
    return result;
  }
  const int factor = 1 << coarsening;
  const auto& b = lattice.Bounds();
  BSplineLattice change(lattice.SpansU() / factor, lattice.SpansV() / factor, b);
  for (int j = 0; j < change.SizeV(); ++j)
  {
    for (int i = 0; i < change.SizeU(); ++i)
    {
      // the border control points sit one span outside the domain, where the border
      // polynomials continue the surface
      const double u = b[0] + (i - 1) * change.SpanWidthU();
      const double v = b[2] + (j - 1) * change.SpanWidthV();
      change(i, j) = displacement(lattice.Evaluate(u, v));
    }
  }
  for (int k = 0; k < coarsening; ++k)
  {
    change = change.Refined();
  }
  result += change;
  return result;
}

int MaximumCoarsening(const BSplineLattice& lattice)
{
  int c = 0;
  while ((lattice.SpansU() % (2 << c)) == 0 && (lattice.SpansV() % (2 << c)) == 0)
  {
    ++c;
  }
  return c;
}

double SurfaceSpanLength(const BSplineLattice& lattice)
{
  double sum = 0.0;
  const auto& b = lattice.Bounds();
  constexpr int samples = 8;
  for (int j = 0; j < samples; ++j)
  {
    for (int i = 0; i < samples; ++i)
    {
      const SurfaceSample s = lattice.Sample(
        b[0] + (i + 0.5) / samples * (b[1] - b[0]), b[2] + (j + 0.5) / samples * (b[3] - b[2]));
      sum += 0.5 * (s.Du.norm() * lattice.SpanWidthU() + s.Dv.norm() * lattice.SpanWidthV());
    }
  }
  return sum / (samples * samples);
}

int CoarseningForWidth(const BSplineLattice& lattice, double width)
{
  if (!(width > 0.0) || !std::isfinite(width))
  {
    throw Error("the width of an edit must be positive");
  }
  const double span = SurfaceSpanLength(lattice);
  int best = 0;
  double bestError = 1e300;
  const int coarsest = MaximumCoarsening(lattice);
  for (int c = 0; c <= coarsest && (1 << c) <= std::min(lattice.SpansU(), lattice.SpansV()); ++c)
  {
    const double error = std::abs(std::log(4.0 * span * (1 << c) / width));
    if (error < bestError)
    {
      bestError = error;
      best = c;
    }
  }
  return best;
}

} // namespace pointdetail
