#include "ProcessGroup.h"

#include "Error.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace pointdetail
{

const ProcessGroup& ProcessGroup::Single()
{
  static const ProcessGroup one;
  return one;
}

KeyedRecords GatherByKey(const ProcessGroup& group, const std::vector<std::int64_t>& keys,
  const std::vector<double>& values, std::size_t width)
{
  const std::vector<std::int64_t> allKeys = group.Gather(keys);
  const std::vector<double> allValues = group.Gather(values);
  const std::vector<std::int64_t> counts =
    group.Gather(std::vector<std::int64_t>{ static_cast<std::int64_t>(keys.size()) });
  std::vector<int> from;
  for (std::size_t r = 0; r < counts.size(); ++r)
  {
    from.insert(from.end(), static_cast<std::size_t>(counts[r]), static_cast<int>(r));
  }
  std::vector<std::size_t> order(allKeys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return allKeys[a] < allKeys[b]; });
  KeyedRecords records;
  records.Width = width;
  records.Keys.reserve(order.size());
  records.Ranks.reserve(order.size());
  records.Values.reserve(order.size() * width);
  for (std::size_t k : order)
  {
    records.Keys.push_back(allKeys[k]);
    records.Ranks.push_back(from[k]);
    records.Values.insert(records.Values.end(),
      allValues.begin() + static_cast<std::ptrdiff_t>(k * width),
      allValues.begin() + static_cast<std::ptrdiff_t>((k + 1) * width));
  }
  return records;
}

std::vector<double> ValuesAtKeys(const ProcessGroup& group, const std::vector<std::int64_t>& keys,
  const std::vector<double>& values, std::size_t width, const std::vector<std::int64_t>& wanted)
{
  std::vector<std::int64_t> asked = group.Gather(wanted);
  std::sort(asked.begin(), asked.end());
  asked.erase(std::unique(asked.begin(), asked.end()), asked.end());
  std::vector<std::int64_t> sendKeys;
  std::vector<double> sendValues;
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    if (std::binary_search(asked.begin(), asked.end(), keys[i]))
    {
      sendKeys.push_back(keys[i]);
      sendValues.insert(sendValues.end(), values.begin() + static_cast<std::ptrdiff_t>(i * width),
        values.begin() + static_cast<std::ptrdiff_t>((i + 1) * width));
    }
  }
  const KeyedRecords given = GatherByKey(group, sendKeys, sendValues, width);
  std::vector<double> found;
  found.reserve(wanted.size() * width);
  for (std::int64_t key : wanted)
  {
    const auto at = std::lower_bound(given.Keys.begin(), given.Keys.end(), key);
    if (at == given.Keys.end() || *at != key)
    {
      throw Error("no process owns the point numbered " + std::to_string(key) +
        " that another holds a copy of");
    }
    const double* row = given.Row(static_cast<std::size_t>(at - given.Keys.begin()));
    found.insert(found.end(), row, row + width);
  }
  return found;
}

} // namespace pointdetail
