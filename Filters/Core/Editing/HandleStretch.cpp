#include "HandleStretch.h"

#include "BlendingFunction.h"
#include "Error.h"
#include "HierarchicalEdit.h"

#include <cmath>

namespace pointdetail
{

namespace
{
void Check(const BSplineLattice& lattice, const StretchOptions& options)
{
  if (!lattice.IsValid())
  {
    throw Error("the base surface lattice is invalid (empty domain or non-finite control points)");
  }
  const auto& b = lattice.Bounds();
  const Vector2& h = options.Handle;
  if (!h.allFinite() || h.x() < b[0] || h.x() > b[1] || h.y() < b[2] || h.y() > b[3])
  {
    throw Error("the handle is not on the patch: its parameter lies outside the parameter domain");
  }
  if (!(options.Radius > 0.0) || !std::isfinite(options.Radius))
  {
    throw Error("a stretch needs a positive radius");
  }
  if (!(options.Falloff > 0.0) || options.Falloff > 1.0)
  {
    throw Error("the stretch's falloff must be a fraction of its radius in (0, 1]");
  }
}

// one step, the falloff measured from `centre`
BSplineLattice Translate(const BSplineLattice& lattice, const StretchOptions& options,
  const Vector3& center, const Vector3& move)
{
  const double inner = (1.0 - options.Falloff) * options.Radius;
  auto follow = [&](const Vector3& x) -> Vector3 {
    const double weight =
      1.0 - SmoothStep(((x - center).norm() - inner) / (options.Falloff * options.Radius));
    return weight > 0.0 ? Vector3(weight * move) : Vector3::Zero();
  };
  BSplineLattice result = EditAtLevel(lattice, options.Coarsening, follow);
  // the blur of the B-splines on a coarse level, or a supporting control point that stands off
  // the surface beyond the inner radius (as a least-squares base's do past the points' border),
  // leaves the handle short of the full move: scale the change so that the handle moves exactly
  // as asked
  const Vector3 got = result.Evaluate(options.Handle.x(), options.Handle.y()) -
    lattice.Evaluate(options.Handle.x(), options.Handle.y());
  if (got.squaredNorm() > 0.0)
  {
    const double scale = move.dot(got) / got.squaredNorm();
    for (std::size_t c = 0; c < result.Size(); ++c)
    {
      result.Points()[c] = lattice.Points()[c] + scale * (result.Points()[c] - lattice.Points()[c]);
    }
  }
  return result;
}
} // namespace

BSplineLattice StretchAtHandle(
  const BSplineLattice& lattice, const StretchOptions& options, const Vector3& move)
{
  Check(lattice, options);
  if (!move.allFinite())
  {
    throw Error("the stretch vector is not finite");
  }
  return Translate(
    lattice, options, lattice.Evaluate(options.Handle.x(), options.Handle.y()), move);
}

BSplineLattice StretchAlongPath(
  const BSplineLattice& lattice, const StretchOptions& options, const Points3& path)
{
  Check(lattice, options);
  if (path.size() < 2)
  {
    throw Error("a stretch path needs at least two points");
  }
  BSplineLattice result = lattice;
  // the handle is dragged: each step starts where the previous one left the handle
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    if (!path[k].allFinite() || !path[k - 1].allFinite())
    {
      throw Error("the stretch path has a NaN or infinite point");
    }
    const Vector3 here = result.Evaluate(options.Handle.x(), options.Handle.y());
    result = Translate(result, options, here, path[k] - path[k - 1]);
  }
  return result;
}

} // namespace pointdetail
