#include "HierarchicalEdit.h"

#include "Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pointdetail
{

BSplineLattice EditAtLevel(
  const BSplineLattice& lattice, int coarsening, const DisplacementField& displacement)
{
  if (coarsening < 0 || coarsening > MaximumCoarsening(lattice))
  {
    throw Error("the lattice's " + std::to_string(lattice.SpansU()) + " x " +
      std::to_string(lattice.SpansV()) + " spans cannot be coarsened " +
      std::to_string(coarsening) + " times");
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

namespace
{
void CheckHandle(const BSplineLattice& lattice, int coarsening, int i, int j)
{
  if (coarsening < 0 || coarsening > MaximumCoarsening(lattice))
  {
    throw Error("no such level of handles: the lattice halves " +
      std::to_string(MaximumCoarsening(lattice)) + " times at most");
  }
  const auto count = CoarseHandleCount(lattice, coarsening);
  if (i < 0 || j < 0 || i >= count[0] || j >= count[1])
  {
    throw Error("no handle (" + std::to_string(i) + ", " + std::to_string(j) + ") at this level");
  }
}
} // namespace

std::array<int, 2> CoarseHandleCount(const BSplineLattice& lattice, int coarsening)
{
  const int factor = 1 << std::max(0, coarsening);
  return { lattice.SpansU() / factor + 3, lattice.SpansV() / factor + 3 };
}

Vector3 CoarseHandlePosition(const BSplineLattice& lattice, int coarsening, int i, int j)
{
  CheckHandle(lattice, coarsening, i, j);
  const int factor = 1 << coarsening;
  const auto& b = lattice.Bounds();
  return lattice.Evaluate(
    b[0] + (i - 1) * lattice.SpanWidthU() * factor, b[2] + (j - 1) * lattice.SpanWidthV() * factor);
}

BSplineLattice MoveCoarseHandle(
  const BSplineLattice& lattice, int coarsening, int i, int j, const Vector3& move)
{
  CheckHandle(lattice, coarsening, i, j);
  if (!move.allFinite())
  {
    throw Error("the handle's move is not finite");
  }
  const int factor = 1 << coarsening;
  BSplineLattice change(lattice.SpansU() / factor, lattice.SpansV() / factor, lattice.Bounds());
  change(i, j) = 9.0 / 4.0 * move;
  for (int k = 0; k < coarsening; ++k)
  {
    change = change.Refined();
  }
  BSplineLattice result = lattice;
  result += change;
  return result;
}

int MaximumCoarsening(const BSplineLattice& lattice)
{
  if (lattice.SpansU() <= 0 || lattice.SpansV() <= 0)
  {
    return 0;
  }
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
