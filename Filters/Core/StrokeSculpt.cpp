#include "StrokeSculpt.h"

#include "BlendingFunction.h"
#include "DirectFFD.h"
#include "Error.h"

#include <algorithm>
#include <cmath>

namespace pointdetail
{

BSplineLattice SculptAlongStroke(const BSplineLattice& lattice, const Points2& strokeUV,
  const Points3& displacement, const StrokeOptions& options)
{
  if (strokeUV.size() < 2 || displacement.size() != strokeUV.size())
  {
    throw Error("a stroke needs at least two points, each with a displacement");
  }
  const int factor = 1 << std::max(0, options.Coarsening);
  const double spacing = std::min(lattice.SpanWidthU(), lattice.SpanWidthV()) * factor;
  std::vector<double> length(strokeUV.size(), 0.0);
  for (std::size_t k = 1; k < strokeUV.size(); ++k)
  {
    length[k] = length[k - 1] + (strokeUV[k] - strokeUV[k - 1]).norm();
  }
  const double total = length.back();
  if (!(total > 0.0))
  {
    throw Error("the stroke has zero length");
  }
  // samples a quarter of a coarse span apart: a continuous ridge, not a row of dimples
  const double step = spacing / 4.0;
  const double ramp = std::clamp(options.EndFalloff, 0.0, 0.5) * total;
  std::vector<SurfaceConstraint> samples;
  std::size_t segment = 1;
  for (double s = 0.0; s <= total + 1e-12 * total; s += step)
  {
    const double at = std::min(s, total);
    while (segment + 1 < strokeUV.size() && length[segment] < at)
    {
      ++segment;
    }
    const double span = length[segment] - length[segment - 1];
    const double t = span > 0.0 ? (at - length[segment - 1]) / span : 0.0;
    const Vector2 uv = (1 - t) * strokeUV[segment - 1] + t * strokeUV[segment];
    double weight = 1.0;
    if (ramp > 0.0)
    {
      weight = SmoothStep(std::min(at, total - at) / ramp);
    }
    samples.push_back({ uv, weight * ((1 - t) * displacement[segment - 1] + t * displacement[segment]) });
  }
  return ApplyDisplacementAtLevel(lattice, samples, options.Coarsening, false);
}

int CoarseningForWidth(const BSplineLattice& lattice, double width)
{
  if (!(width > 0.0) || !std::isfinite(width))
  {
    throw Error("the stroke width must be positive");
  }
  // the size of one span on the surface, averaged over a grid of samples
  double sum = 0.0;
  int count = 0;
  const auto& b = lattice.Bounds();
  for (int j = 0; j < 8; ++j)
  {
    for (int i = 0; i < 8; ++i)
    {
      const SurfaceSample s = lattice.Sample(b[0] + (i + 0.5) / 8 * (b[1] - b[0]), b[2] + (j + 0.5) / 8 * (b[3] - b[2]));
      sum += 0.5 * (s.Du.norm() * lattice.SpanWidthU() + s.Dv.norm() * lattice.SpanWidthV());
      ++count;
    }
  }
  const double span = sum / count;
  int best = 0;
  double bestError = 1e300;
  for (int c = 0; (lattice.SpansU() % (1 << c)) == 0 && (lattice.SpansV() % (1 << c)) == 0; ++c)
  {
    const double error = std::abs(std::log(4.0 * span * (1 << c) / width));
    if (error < bestError)
    {
      bestError = error;
      best = c;
    }
    if ((1 << c) >= std::min(lattice.SpansU(), lattice.SpansV()))
    {
      break;
    }
  }
  return best;
}

} // namespace pointdetail
