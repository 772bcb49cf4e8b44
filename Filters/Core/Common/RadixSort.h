// PointDetail core: a stable sort of values by 64-bit keys in linear time, for the stages that
// order a million points by a cell or a hash of their position, where a comparison sort takes
// several times as long.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace pointdetail
{

/// Sorts `keys` and `values` (one value per key) by key, stably (equal keys keep their values'
/// order): least significant digit first, 11 bits a pass, skipping the digits every key shares
/// (keys below 2^22 take two passes). Keys and Values are contiguous containers made by size
/// (std::vector, LargeBuffer) with a swap.
template <typename Keys, typename Values>
void RadixSortByKey(Keys& keys, Values& values)
{
  const std::size_t n = keys.size();
  if (n < 2)
  {
    return;
  }
  std::uint64_t all = ~std::uint64_t(0), any = 0; // the bits every key has, and any key has
  for (std::size_t i = 0; i < n; ++i)
  {
    all &= keys[i];
    any |= keys[i];
  }
  const std::uint64_t varying = all ^ any;
  constexpr int Bits = 11;
  constexpr std::uint64_t Mask = (std::uint64_t(1) << Bits) - 1;
  Keys keysOut(n);
  Values valuesOut(n);
  for (int shift = 0; shift < 64; shift += Bits)
  {
    if (((varying >> shift) & Mask) == 0)
    {
      continue;
    }
    std::array<std::size_t, Mask + 1> start{};
    for (std::size_t i = 0; i < n; ++i)
    {
      ++start[(keys[i] >> shift) & Mask];
    }
    std::size_t sum = 0;
    for (std::size_t& s : start)
    {
      const std::size_t count = s;
      s = sum;
      sum += count;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t at = start[(keys[i] >> shift) & Mask]++;
      keysOut[at] = keys[i];
      valuesOut[at] = values[i];
    }
    keys.swap(keysOut);
    values.swap(valuesOut);
  }
}

} // namespace pointdetail
