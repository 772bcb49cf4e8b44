// PointDetail core: a stable sort of (64-bit key, value) pairs in linear time, for the stages
// that order a million points by a cell or a hash of their position, where a comparison sort
// takes several times as long.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace pointdetail
{

/// Sorts `items` by key, stably (equal keys keep their order): least significant digit first,
/// 11 bits a pass, skipping the digits every key shares (keys below 2^22 take two passes).
template <typename Value>
void RadixSortByKey(std::vector<std::pair<std::uint64_t, Value>>& items)
{
  if (items.size() < 2)
  {
    return;
  }
  std::uint64_t all = ~std::uint64_t(0), any = 0; // the bits every key has, and any key has
  for (const auto& item : items)
  {
    all &= item.first;
    any |= item.first;
  }
  const std::uint64_t varying = all ^ any;
  std::vector<std::pair<std::uint64_t, Value>> other(items.size());
  constexpr int Bits = 11;
  constexpr std::uint64_t Mask = (std::uint64_t(1) << Bits) - 1;
  for (int shift = 0; shift < 64; shift += Bits)
  {
    if (((varying >> shift) & Mask) == 0)
    {
      continue;
    }
    std::array<std::size_t, Mask + 1> start{};
    for (const auto& item : items)
    {
      ++start[(item.first >> shift) & Mask];
    }
    std::size_t sum = 0;
    for (std::size_t& s : start)
    {
      const std::size_t count = s;
      s = sum;
      sum += count;
    }
    for (const auto& item : items)
    {
      other[start[(item.first >> shift) & Mask]++] = item;
    }
    items.swap(other);
  }
}

} // namespace pointdetail
