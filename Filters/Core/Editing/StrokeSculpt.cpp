#include "StrokeSculpt.h"

#include "BlendingFunction.h"
#include "Error.h"
#include "HierarchicalEdit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pointdetail
{

BSplineLattice SculptAlongStroke(const BSplineLattice& lattice, const Points2& strokeUV,
  const Points3& displacement, const StrokeOptions& options)
{
  if (strokeUV.size() < 2 || displacement.size() != strokeUV.size())
  {
    throw Error("a stroke needs at least two points, each with a displacement");
  }
  const auto& b = lattice.Bounds();
  for (const auto& q : strokeUV)
  {
    if (!q.allFinite() || q.x() < b[0] || q.x() > b[1] || q.y() < b[2] || q.y() > b[3])
    {
      throw Error("a stroke point lies outside the parameter domain");
    }
  }
  const int coarsening = std::max(0, options.Coarsening);
  const int factor = 1 << coarsening;
  if (coarsening > MaximumCoarsening(lattice))
  {
    throw Error("the lattice's " + std::to_string(lattice.SpansU()) + " x " +
      std::to_string(lattice.SpansV()) + " spans cannot be coarsened " +
      std::to_string(coarsening) + " times");
  }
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
  const double ramp = std::clamp(options.EndFalloff, 0.0, 0.5) * total;
  // the displacement the stroke asks for at arc length s (ends ramped)
  auto asked = [&](std::size_t segment, double t) {
    const double at = length[segment] + t * (length[segment + 1] - length[segment]);
    const double weight = ramp > 0.0 ? SmoothStep(std::min(at, total - at) / ramp) : 1.0;
    return Vector3(weight * ((1 - t) * displacement[segment] + t * displacement[segment + 1]));
  };

  // Each control point of the coarse lattice moves by the displacement of the nearest stroke
  // point, faded out over two coarse spans: positive weights only, so the change rises and
  // falls without the ripples an interpolating solve leaves beside a ridge.
  BSplineLattice change(lattice.SpansU() / factor, lattice.SpansV() / factor, b);
  const Vector2 span(change.SpanWidthU(), change.SpanWidthV());
  for (int j = 0; j < change.SizeV(); ++j)
  {
    for (int i = 0; i < change.SizeU(); ++i)
    {
      const Vector2 c(b[0] + (i - 1) * span.x(), b[2] + (j - 1) * span.y());
      double nearest = std::numeric_limits<double>::infinity();
      Vector3 value = Vector3::Zero();
      for (std::size_t k = 0; k + 1 < strokeUV.size(); ++k)
      {
        const Vector2 e = (strokeUV[k + 1] - strokeUV[k]).cwiseQuotient(span);
        const Vector2 w = (c - strokeUV[k]).cwiseQuotient(span);
        const double t =
          e.squaredNorm() > 0 ? std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
        const double d = (w - t * e).norm(); // in coarse spans
        if (d < nearest)
        {
          nearest = d;
          value = asked(k, t);
        }
      }
      change(i, j) = (1.0 - SmoothStep(nearest / 2.0)) * value;
    }
  }
  for (int k = 0; k < coarsening; ++k)
  {
    change = change.Refined();
  }
  // the faded control points leave the surface short of what was asked: scale it so that the
  // stroke's middle moves by exactly its displacement there
  const std::size_t middle = (strokeUV.size() - 1) / 2;
  const double t = strokeUV.size() % 2 == 0 ? 0.5 : 0.0;
  const Vector2 at = (1 - t) * strokeUV[middle] + t * strokeUV[middle + (t > 0 ? 1 : 0)];
  const Vector3 wanted = asked(std::min(middle, strokeUV.size() - 2),
    strokeUV.size() % 2 == 0 ? 0.5 : (middle == strokeUV.size() - 1 ? 1.0 : 0.0));
  const Vector3 got = change.Evaluate(at.x(), at.y());
  const double scale = got.squaredNorm() > 0 ? wanted.dot(got) / got.squaredNorm() : 1.0;
  BSplineLattice result = lattice;
  for (std::size_t c = 0; c < result.Size(); ++c)
  {
    result.Points()[c] += scale * change.Points()[c];
  }
  return result;
}

} // namespace pointdetail
