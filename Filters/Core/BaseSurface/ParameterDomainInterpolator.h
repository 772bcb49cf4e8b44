// PointDetail core: values given at scattered parameters (u,v), interpolated anywhere in the
// domain: linearly over the Delaunay triangulation of the parameters (CGAL), nearest value
// outside their convex hull. Used to read one patch's detail at another patch's parameters.
#pragma once

#include "Types.h"

#include <array>
#include <memory>

namespace pointdetail
{

class ParameterDomainInterpolator
{
public:
  explicit ParameterDomainInterpolator(const Points2& uv);
  ~ParameterDomainInterpolator();
  ParameterDomainInterpolator(const ParameterDomainInterpolator&) = delete;
  ParameterDomainInterpolator& operator=(const ParameterDomainInterpolator&) = delete;

  /// Indices and barycentric weights (non-negative, summing to 1) of the sites that carry
  /// (u,v); one site with weight 1 outside the convex hull.
  void Weights(
    const Vector2& uv, std::array<Index, 3>& sites, std::array<double, 3>& weights) const;

  /// Interpolates per-site vectors.
  Vector3 Interpolate(const Points3& values, const Vector2& uv) const;

private:
  struct Triangulation;
  std::unique_ptr<Triangulation> Impl;
};

} // namespace pointdetail
