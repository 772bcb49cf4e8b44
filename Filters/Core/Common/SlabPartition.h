// PointDetail core: sharing a point set out over processes in slabs of about equal counts.
//
// The slabs cut one axis of the set's bounding box at places read off a histogram of the
// points' coordinates along it, summed over the processes. A point's slab follows from its
// position alone, so the pieces do not depend on the order the points are stored in or on how
// they were split before.
#pragma once

#include <cstdint>
#include <vector>

namespace pointdetail
{

class SlabPartition
{
public:
  /// The slabs of `parts` pieces over [low, high] (the axis' extent over every process) from
  /// `histogram`: counts of points in `histogram.size()` equal bins of that extent, summed
  /// over the processes. Throws Error when parts < 1 or the histogram is empty.
  SlabPartition(double low, double high, const std::vector<double>& histogram, int parts);

  /// The bin of `coordinate` among `bins` equal bins of [low, high] (clamped to the ends).
  static std::size_t Bin(double coordinate, double low, double high, std::size_t bins);

  /// The slab (0 .. parts-1) a point at `coordinate` belongs to.
  int SlabOf(double coordinate) const;

private:
  double Low, High;
  std::vector<int> SlabOfBin; // non-decreasing
};

} // namespace pointdetail
