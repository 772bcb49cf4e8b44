#include "SlabPartition.h"

#include "Error.h"

#include <algorithm>
#include <cmath>

namespace pointdetail
{

SlabPartition::SlabPartition(
  double low, double high, const std::vector<double>& histogram, int parts)
  : Low(low)
  , High(high)
  , SlabOfBin(histogram.size(), 0)
{
  if (parts < 1 || histogram.empty())
  {
    throw Error("a slab partition needs at least one part and one bin");
  }
  double total = 0.0;
  for (double count : histogram)
  {
    total += count;
  }
  // a bin goes to the slab its middle point falls in when the points are counted off in order:
  // the slabs differ in size by at most a bin's count
  double before = 0.0;
  for (std::size_t b = 0; b < histogram.size(); ++b)
  {
    const double middle = before + 0.5 * histogram[b];
    const int slab = total > 0.0 ? static_cast<int>(std::floor(parts * middle / total)) : 0;
    this->SlabOfBin[b] = std::clamp(slab, 0, parts - 1);
    before += histogram[b];
  }
}

std::size_t SlabPartition::Bin(double coordinate, double low, double high, std::size_t bins)
{
  if (!(high > low) || bins == 0)
  {
    return 0;
  }
  const double at = std::floor((coordinate - low) / (high - low) * static_cast<double>(bins));
  return static_cast<std::size_t>(std::clamp(at, 0.0, static_cast<double>(bins - 1)));
}

int SlabPartition::SlabOf(double coordinate) const
{
  return this->SlabOfBin[Bin(coordinate, this->Low, this->High, this->SlabOfBin.size())];
}

} // namespace pointdetail
