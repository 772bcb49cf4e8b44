#include "HandleTwist.h"

#include "BlendingFunction.h"
#include "Error.h"
#include "HierarchicalEdit.h"

#include <Eigen/Geometry>

#include <cmath>

namespace pointdetail
{

BSplineLattice TwistAroundHandle(const BSplineLattice& lattice, const TwistOptions& options)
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
  if (!std::isfinite(options.Angle) || !(options.Radius > 0.0) || !std::isfinite(options.Radius))
  {
    throw Error("a twist needs a finite angle and a positive radius");
  }
  if (!(options.Falloff > 0.0) || options.Falloff > 1.0)
  {
    throw Error("the twist's falloff must be a fraction of its radius in (0, 1]");
  }
  const SurfaceSample at = lattice.Sample(h.x(), h.y());
  Vector3 axis = options.Axis.squaredNorm() > 0.0 ? Vector3(options.Axis) : at.Normal();
  if (!axis.allFinite() || !(axis.norm() > 0.0))
  {
    throw Error("the twist axis is undefined (the surface has no normal at the handle)");
  }
  axis.normalize();
  const double inner = (1.0 - options.Falloff) * options.Radius;
  auto turn = [&](const Vector3& x) -> Vector3 {
    const double weight =
      1.0 - SmoothStep(((x - at.Position).norm() - inner) / (options.Falloff * options.Radius));
    if (!(weight > 0.0))
    {
      return Vector3::Zero();
    }
    return at.Position + Eigen::AngleAxisd(weight * options.Angle, axis) * (x - at.Position) - x;
  };
  return EditAtLevel(lattice, options.Coarsening, turn);
}

} // namespace pointdetail
