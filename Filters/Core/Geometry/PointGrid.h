// PointDetail core: a uniform grid over a large point set, built once and kept, for the points
// within a ball and the point nearest a spot in the time those points take (a selection on a
// 20M-point cloud then costs what its patch costs, not the cloud).
//
// The grid holds point indices only, grouped by cell (4 bytes a point below 2^32 points): the
// positions stay where the caller has them and are read through an accessor.
#pragma once

#include "LargeBuffer.h"
#include "Types.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace pointdetail
{

class PointGrid
{
public:
  /// Reads the position of point i (called from several threads at once while the grid is
  /// built).
  using Positions = std::function<Vector3(std::size_t)>;

  /// Builds the grid over points 0 to count - 1 (all finite), with cells sized for about 16
  /// points each on a surface.
  void Build(std::size_t count, const Positions& position);

  std::size_t Size() const { return this->Count; }

  /// The indices of the points within `radius` of `center` (distance <= radius), ascending.
  void Within(
    const Vector3& center, double radius, const Positions& position, IndexList& result) const;

  /// The point nearest `q`, equally near ones by position, then index (as NearestPoint of the
  /// selection); -1 for an empty grid.
  Index Nearest(const Vector3& q, const Positions& position) const;

private:
  void Sort(const Positions& position);
  std::uint64_t KeyOf(const Vector3& p) const;
  /// The range of Order in cell (x, y, z), empty where none.
  std::pair<std::size_t, std::size_t> CellRange(
    std::int64_t x, std::int64_t y, std::int64_t z) const;

  std::size_t Count = 0;
  Vector3 Origin = Vector3::Zero();
  double Cell = 1.0;
  std::int64_t Dims[3] = { 1, 1, 1 };
  std::vector<std::uint64_t> Keys;   ///< the non-empty cells, ascending
  std::vector<std::uint64_t> Starts; ///< Order's range of cell Keys[k]: Starts[k] to Starts[k+1]
  LargeBuffer<std::uint32_t> Order;  ///< the point indices, by cell, ascending within one
};

} // namespace pointdetail
