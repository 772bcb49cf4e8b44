// PointDetail core: the byte offsets of the LAS public header block's fields (LAS 1.4 R15,
// table 3) and the sizes of its parts, shared by the LAS reader and writer.
#pragma once

#include <cstddef>

namespace pointdetail::scan::las
{
constexpr std::size_t GlobalEncodingAt = 6, VersionAt = 24, SystemAt = 26, SoftwareAt = 58,
                      CreationDayAt = 90, HeaderSizeAt = 94, PointOffsetAt = 96, VlrCountAt = 100,
                      FormatAt = 104, RecordLengthAt = 105, LegacyCountAt = 107,
                      LegacyByReturnAt = 111, ScaleAt = 131, OffsetAt = 155, BoundsAt = 179,
                      WaveformStartAt = 227, EvlrStartAt = 235, EvlrCountAt = 243, CountAt = 247,
                      ByReturnAt = 255;
constexpr std::size_t HeaderSize12 = 227, HeaderSize13 = 235, HeaderSize14 = 375;
constexpr std::size_t VlrHeaderSize = 54, EvlrHeaderSize = 60;
/// Records are encoded a block of this many bytes at a time.
constexpr std::size_t BlockBytes = std::size_t(8) << 20;

constexpr std::size_t StandardHeaderSize(int minor)
{
  return minor >= 4 ? HeaderSize14 : minor == 3 ? HeaderSize13 : HeaderSize12;
}
} // namespace pointdetail::scan::las
