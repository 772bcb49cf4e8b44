// PointDetail core: tuples copied between records and rows, a copy of a known size for the sizes
// fields have (a call of memcpy a value would cost more than the value).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace pointdetail::scan
{

namespace detail
{
template <std::size_t Size>
void CopyStridedOf(const std::uint8_t* in, std::size_t inStride, std::uint8_t* out,
  std::size_t outStride, std::size_t count)
{
  for (std::size_t i = 0; i < count; ++i)
    std::memcpy(out + i * outStride, in + i * inStride, Size);
}
} // namespace detail

/// Copies `count` tuples of `size` bytes from `in` (`inStride` bytes apart) to `out` (`outStride`
/// bytes apart): a record's field into a column's row, or back.
inline void CopyStrided(const std::uint8_t* in, std::size_t inStride, std::uint8_t* out,
  std::size_t outStride, std::size_t size, std::size_t count)
{
  switch (size)
  {
    case 1:
      return detail::CopyStridedOf<1>(in, inStride, out, outStride, count);
    case 2:
      return detail::CopyStridedOf<2>(in, inStride, out, outStride, count);
    case 4:
      return detail::CopyStridedOf<4>(in, inStride, out, outStride, count);
    case 6:
      return detail::CopyStridedOf<6>(in, inStride, out, outStride, count);
    case 8:
      return detail::CopyStridedOf<8>(in, inStride, out, outStride, count);
    default:
      for (std::size_t i = 0; i < count; ++i)
        std::memcpy(out + i * outStride, in + i * inStride, size);
  }
}

} // namespace pointdetail::scan
