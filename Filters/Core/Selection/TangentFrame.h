// PointDetail core, patch selection: frames of the tangent planes of unit normals.
#pragma once

#include "Types.h"

namespace pointdetail::patch
{

/// A unit vector normal to the unit vector n; the second vector of the frame is n.cross() it.
Vector3 AnyPerpendicular(const Vector3& n);

/// The frame vector e (normal to a) turned by the smallest rotation that takes the unit normal
/// a onto b (Rodrigues' formula), then made exactly normal to b.
Vector3 TurnOnto(const Vector3& e, const Vector3& a, const Vector3& b);

} // namespace pointdetail::patch
