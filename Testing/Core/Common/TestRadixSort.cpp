// The radix sort against the standard library's stable sort, on keys that differ in every
// digit, in the high digits only, and not at all.
#include "RadixSort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace pointdetail;

namespace
{
using Items = std::vector<std::pair<std::uint64_t, int>>;

void ExpectSortedLikeStableSort(const Items& items)
{
  Items expected = items;
  std::stable_sort(expected.begin(), expected.end(),
    [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::uint64_t> keys;
  std::vector<int> values;
  for (const auto& [key, value] : items)
  {
    keys.push_back(key);
    values.push_back(value);
  }
  RadixSortByKey(keys, values);
  Items sorted;
  for (std::size_t i = 0; i < keys.size(); ++i)
    sorted.emplace_back(keys[i], values[i]);
  EXPECT_EQ(sorted, expected);
}
} // namespace

TEST(RadixSort, SortsStablyWhateverDigitsTheKeysDifferIn)
{
  std::mt19937_64 random(3);
  Items any, high, few;
  for (int k = 0; k < 20000; ++k)
  {
    any.emplace_back(random(), k);
    high.emplace_back((random() % 7) << 58 | 0x1234, k); // (only the top digit varies)
    few.emplace_back(random() % 5, k);                   // (many equal keys: order kept)
  }
  ExpectSortedLikeStableSort(any);
  ExpectSortedLikeStableSort(high);
  ExpectSortedLikeStableSort(few);
  ExpectSortedLikeStableSort(Items(100, { 42, 0 }));
  ExpectSortedLikeStableSort({ { 5, 1 } });
  ExpectSortedLikeStableSort({});
}
