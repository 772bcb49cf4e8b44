#include "TransferSupport.h"

#include "Error.h"

#include <cmath>
#include <string>

namespace pointdetail
{

void CheckTransferPatch(const char* which, const Points3& points, const Points2& uv)
{
  if (points.size() < 3)
  {
    throw Error(std::string("the ") + which + " patch has " + std::to_string(points.size()) +
      " points; a transfer needs at least three");
  }
  if (uv.size() != points.size())
  {
    throw Error(std::string("the ") + which + " patch has " + std::to_string(points.size()) +
      " points but " + std::to_string(uv.size()) + " parameters");
  }
  for (const auto& q : uv)
  {
    if (!q.allFinite() || q.x() < -1e-9 || q.x() > 1 + 1e-9 || q.y() < -1e-9 || q.y() > 1 + 1e-9)
    {
      throw Error(std::string("the ") + which +
        " patch's parameters leave the unit square: parameterize both patches onto it first");
    }
  }
}

MultilevelFitOptions TransferFitOptions(int levels, int initialSpans, double smoothing)
{
  if (levels < 1 || levels > 12 || initialSpans < 1)
  {
    throw Error("a transfer needs 1 to 12 levels of base surface and at least one initial span");
  }
  MultilevelFitOptions fit;
  fit.NumberOfLevels = levels;
  fit.Smoothing = smoothing;
  fit.InitialSpansU = fit.InitialSpansV = initialSpans;
  return fit;
}

double SurfaceArea(const BSplineLattice& lattice)
{
  const auto& b = lattice.Bounds();
  constexpr int n = 64;
  const double du = (b[1] - b[0]) / n, dv = (b[3] - b[2]) / n;
  double area = 0.0;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const SurfaceSample s = lattice.Sample(b[0] + (i + 0.5) * du, b[2] + (j + 0.5) * dv);
      area += s.Du.cross(s.Dv).norm() * du * dv;
    }
  }
  return area;
}

double AutomaticDetailScale(const BSplineLattice& target, const BSplineLattice& source)
{
  const double scale = std::sqrt(SurfaceArea(target) / SurfaceArea(source));
  if (!std::isfinite(scale) || !(scale > 0.0))
  {
    throw Error("a base surface has no area: the patch is degenerate");
  }
  return scale;
}

} // namespace pointdetail
