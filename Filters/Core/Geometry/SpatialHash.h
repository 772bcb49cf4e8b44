// PointDetail core: points in cubic cells, for "is any point within r of q" while points are
// being added (a k-d tree is static). r must not exceed the cell size.
#pragma once

#include "Types.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace pointdetail
{

class SpatialHash
{
public:
  explicit SpatialHash(double cell)
    : Cell(cell > 0.0 && std::isfinite(cell) ? cell : 1.0)
  {
  }

  void Add(const Vector3& p) { this->Cells[Key(this->CellOf(p))].push_back(p); }

  bool AnyWithin(const Vector3& q, double radius) const
  {
    const Eigen::Vector3i c = this->CellOf(q);
    for (int dz = -1; dz <= 1; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const auto found = this->Cells.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == this->Cells.end())
          {
            continue;
          }
          for (const auto& p : found->second)
          {
            if ((p - q).squaredNorm() < radius * radius)
            {
              return true;
            }
          }
        }
      }
    }
    return false;
  }

private:
  Eigen::Vector3i CellOf(const Vector3& p) const
  {
    return (p / this->Cell).array().floor().cast<int>();
  }

  static std::int64_t Key(const Eigen::Vector3i& c)
  {
    return (static_cast<std::int64_t>(c.x()) * 73856093) ^
      (static_cast<std::int64_t>(c.y()) * 19349663) ^ (static_cast<std::int64_t>(c.z()) * 83492791);
  }

  double Cell;
  std::unordered_map<std::int64_t, Points3> Cells;
};

} // namespace pointdetail
