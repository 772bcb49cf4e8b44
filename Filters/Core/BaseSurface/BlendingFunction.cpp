#include "BlendingFunction.h"

#include "Error.h"

#include <cmath>

namespace pointdetail
{

double SmoothStep(double x)
{
  if (x <= 0.0)
  {
    return 0.0;
  }
  if (x >= 1.0)
  {
    return 1.0;
  }
  return x * x * (3.0 - 2.0 * x);
}

double BlendInterval(double x, double e, double a, double b, double f)
{
  if (x >= a && x <= b)
  {
    return 1.0;
  }
  if (x < a)
  {
    return SmoothStep((x - e) / (a - e));
  }
  return SmoothStep((f - x) / (f - b));
}

BlendingFunction BlendingFunction::Rectangle(
  const std::array<double, 4>& effective, const std::array<double, 4>& filter)
{
  for (double v : effective)
  {
    if (!std::isfinite(v))
    {
      throw Error("the effective region is not finite");
    }
  }
  for (double v : filter)
  {
    if (!std::isfinite(v))
    {
      throw Error("the filter region is not finite");
    }
  }
  if (!(effective[0] <= effective[1]) || !(effective[2] <= effective[3]))
  {
    throw Error("the effective region is empty (min above max)");
  }
  if (!(filter[0] < effective[0]) || !(effective[1] < filter[1]) || !(filter[2] < effective[2]) ||
    !(effective[3] < filter[3]))
  {
    throw Error("the filter region must contain the effective region with a belt of positive "
                "width on every side");
  }
  BlendingFunction f;
  f.Effective = effective;
  f.Filter = filter;
  return f;
}

BlendingFunction BlendingFunction::Disk(
  const Vector2& center, double effectiveRadius, double filterRadius)
{
  if (!center.allFinite() || !std::isfinite(effectiveRadius) || !std::isfinite(filterRadius))
  {
    throw Error("the blending disk is not finite");
  }
  if (!(effectiveRadius >= 0.0) || !(filterRadius > effectiveRadius))
  {
    throw Error(
      "the filter radius must be larger than the effective radius, which must not be negative");
  }
  BlendingFunction f;
  f.IsDisk = true;
  f.Center = center;
  f.Effective = { effectiveRadius, 0, 0, 0 };
  f.Filter = { filterRadius, 0, 0, 0 };
  return f;
}

double BlendingFunction::operator()(const Vector2& uv) const
{
  if (this->IsDisk)
  {
    const double r = (uv - this->Center).norm();
    const double a = this->Effective[0];
    const double f = this->Filter[0];
    return r <= a ? 1.0 : SmoothStep((f - r) / (f - a));
  }
  return BlendInterval(
           uv.x(), this->Filter[0], this->Effective[0], this->Effective[1], this->Filter[1]) *
    BlendInterval(uv.y(), this->Filter[2], this->Effective[2], this->Effective[3], this->Filter[3]);
}

} // namespace pointdetail
