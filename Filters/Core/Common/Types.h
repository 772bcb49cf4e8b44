// PointDetail core: the plain containers the algorithms exchange.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace pointdetail
{

using Index = std::int64_t;
using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Points2 = std::vector<Vector2>;
using Points3 = std::vector<Vector3>;
using IndexList = std::vector<Index>;

} // namespace pointdetail
