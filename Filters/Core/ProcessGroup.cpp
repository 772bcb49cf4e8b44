#include "ProcessGroup.h"

#include <algorithm>
#include <numeric>

namespace pointdetail
{

const ProcessGroup& ProcessGroup::Single()
{
  static const ProcessGroup one;
  return one;
}

KeyedRecords GatherByKey(
  const ProcessGroup& group, const std::vector<std::int64_t>& keys, const std::vector<double>& values, std::size_t width)
{
  const std::vector<std::int64_t> allKeys = group.Gather(keys);
  const std::vector<double> allValues = group.Gather(values);
  const std::vector<std::int64_t> counts = group.Gather(std::vector<std::int64_t>{ static_cast<std::int64_t>(keys.size()) });
  std::vector<int> from;
  for (std::size_t r = 0; r < counts.size(); ++r)
  {
    from.insert(from.end(), static_cast<std::size_t>(counts[r]), static_cast<int>(r));
  }
  std::vector<std::size_t> order(allKeys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return allKeys[a] < allKeys[b]; });
  KeyedRecords records;
  records.Width = width;
  records.Keys.reserve(order.size());
  records.Ranks.reserve(order.size());
  records.Values.reserve(order.size() * width);
  for (std::size_t k : order)
  {
    records.Keys.push_back(allKeys[k]);
    records.Ranks.push_back(from[k]);
    records.Values.insert(records.Values.end(), allValues.begin() + static_cast<std::ptrdiff_t>(k * width),
      allValues.begin() + static_cast<std::ptrdiff_t>((k + 1) * width));
  }
  return records;
}

} // namespace pointdetail
