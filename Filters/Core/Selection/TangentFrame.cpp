#include "TangentFrame.h"

#include <cmath>

namespace pointdetail::patch
{

Vector3 AnyPerpendicular(const Vector3& n)
{
  // an axis far from parallel to n, so that the difference never nearly vanishes
  const Vector3 axis = std::abs(n.x()) < 0.6 ? Vector3::UnitX() : Vector3::UnitY();
  return (axis - axis.dot(n) * n).normalized();
}

Vector3 TurnOnto(const Vector3& e, const Vector3& a, const Vector3& b)
{
  const double c = a.dot(b);
  Vector3 turned = e;
  if (c > -1.0 + 1e-12) // opposite normals have no smallest rotation
  {
    const Vector3 k = a.cross(b);
    turned = c * e + k.cross(e) + k * (k.dot(e) / (1.0 + c));
  }
  turned -= turned.dot(b) * b;
  const double length = turned.norm();
  return length > 1e-12 ? Vector3(turned / length) : AnyPerpendicular(b);
}

} // namespace pointdetail::patch
