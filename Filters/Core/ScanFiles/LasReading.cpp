#include "LasFile.h"

#include "BinaryFile.h"
#include "ByteOrder.h"
#include "Error.h"
#include "LasHeaderFields.h"
#include "LasPointLayout.h"
#include "Parallel.h"
#include "StridedCopy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace pointdetail::scan
{

namespace
{
using namespace las;

struct LasHeader
{
  int Minor = 2;
  std::size_t HeaderSize = 0;
  std::uint64_t PointOffset = 0;
  std::uint32_t VlrCount = 0;
  int Format = 0;
  std::size_t RecordLength = 0;
  std::uint64_t PointCount = 0;
  std::array<double, 3> Scale{};
  std::array<double, 3> Offset{};
  std::uint64_t EvlrStart = 0;
  std::uint32_t EvlrCount = 0;
};

LasHeader ParseHeader(InputFile& file, std::vector<std::uint8_t>& bytes)
{
  const std::string& path = file.Path();
  if (file.Size() < 4)
  {
    throw Error("'" + path + "' is not a LAS file: it is shorter than the LASF signature");
  }
  bytes = file.BytesAt(0, 4, "the signature");
  if (std::memcmp(bytes.data(), "LASF", 4) != 0)
  {
    throw Error("'" + path + "' is not a LAS file: it does not start with 'LASF'");
  }
  bytes = file.BytesAt(0, HeaderSize12, "the public header block");
  LasHeader h;
  if (bytes[VersionAt] != 1 || bytes[VersionAt + 1] > 4)
  {
    throw Error("'" + path + "': LAS version " + std::to_string(bytes[VersionAt]) + "." +
      std::to_string(bytes[VersionAt + 1]) + " is not read (versions 1.0 to 1.4 are)");
  }
  h.Minor = bytes[VersionAt + 1];
  h.HeaderSize = LoadLittle<std::uint16_t>(&bytes[HeaderSizeAt]);
  if (h.HeaderSize < StandardHeaderSize(h.Minor))
  {
    throw Error("'" + path + "': a header of " + std::to_string(h.HeaderSize) +
      " bytes is shorter than LAS 1." + std::to_string(h.Minor) + "'s " +
      std::to_string(StandardHeaderSize(h.Minor)));
  }
  bytes = file.BytesAt(0, h.HeaderSize, "the public header block");
  h.PointOffset = LoadLittle<std::uint32_t>(&bytes[PointOffsetAt]);
  h.VlrCount = LoadLittle<std::uint32_t>(&bytes[VlrCountAt]);
  const int formatByte = bytes[FormatAt];
  if ((formatByte & 0xC0) != 0)
  {
    throw Error(LazRefusal(path));
  }
  h.Format = formatByte;
  h.RecordLength = LoadLittle<std::uint16_t>(&bytes[RecordLengthAt]);
  h.PointCount = LoadLittle<std::uint32_t>(&bytes[LegacyCountAt]);
  for (int i = 0; i < 3; ++i)
  {
    h.Scale[i] = LoadLittle<double>(&bytes[ScaleAt + 8 * i]);
    h.Offset[i] = LoadLittle<double>(&bytes[OffsetAt + 8 * i]);
    if (!(std::isfinite(h.Scale[i]) && h.Scale[i] != 0.0 && std::isfinite(h.Offset[i])))
    {
      throw Error("'" + path + "': the " + "XYZ"[i] + " scale and offset (" +
        std::to_string(h.Scale[i]) + ", " + std::to_string(h.Offset[i]) +
        ") are not a finite non-zero scale and a finite offset");
    }
  }
  if (h.Minor >= 4)
  {
    h.EvlrStart = LoadLittle<std::uint64_t>(&bytes[EvlrStartAt]);
    h.EvlrCount = LoadLittle<std::uint32_t>(&bytes[EvlrCountAt]);
    const std::uint64_t count = LoadLittle<std::uint64_t>(&bytes[CountAt]);
    // writers of formats 0 to 5 may fill the legacy count only
    h.PointCount = count != 0 ? count : h.PointCount;
  }
  if (h.PointOffset < h.HeaderSize)
  {
    throw Error("'" + path + "': the point data starts at byte " + std::to_string(h.PointOffset) +
      ", inside the header of " + std::to_string(h.HeaderSize) + " bytes");
  }
  return h;
}

// Walks the VLRs between the header and the points; returns the Extra Bytes descriptors.
std::vector<std::uint8_t> FindExtraBytes(
  const std::vector<std::uint8_t>& vlrs, std::uint32_t count, const std::string& path)
{
  std::vector<std::uint8_t> extraBytes;
  std::size_t at = 0;
  for (std::uint32_t k = 0; k < count; ++k)
  {
    if (at + VlrHeaderSize > vlrs.size())
    {
      throw Error("'" + path + "': variable-length record " + std::to_string(k + 1) + " of " +
        std::to_string(count) + " runs into the point data");
    }
    const std::size_t length = LoadLittle<std::uint16_t>(&vlrs[at + 20]);
    if (at + VlrHeaderSize + length > vlrs.size())
    {
      throw Error("'" + path + "': variable-length record " + std::to_string(k + 1) + " of " +
        std::to_string(count) + " (" + std::to_string(length) + " bytes) runs into the point data");
    }
    const bool isExtraBytes = std::memcmp(&vlrs[at + 2], "LASF_Spec\0", 10) == 0 &&
      LoadLittle<std::uint16_t>(&vlrs[at + 18]) == 4;
    if (isExtraBytes)
    {
      extraBytes.assign(
        vlrs.begin() + at + VlrHeaderSize, vlrs.begin() + at + VlrHeaderSize + length);
    }
    at += VlrHeaderSize + length;
  }
  return extraBytes;
}

// LAS 1.4's extended VLRs: from their start to the end of the file, each header checked.
std::vector<std::uint8_t> ReadEvlrs(InputFile& file, const LasHeader& h)
{
  if (h.EvlrCount == 0)
  {
    return {};
  }
  if (h.EvlrStart < h.PointOffset + h.PointCount * h.RecordLength || h.EvlrStart > file.Size())
  {
    throw Error("'" + file.Path() + "': the extended variable-length records start at byte " +
      std::to_string(h.EvlrStart) + ", inside the point data or past the end of the file");
  }
  std::vector<std::uint8_t> evlrs =
    file.BytesAt(h.EvlrStart, file.Size() - h.EvlrStart, "the extended variable-length records");
  std::uint64_t at = 0;
  for (std::uint32_t k = 0; k < h.EvlrCount; ++k)
  {
    if (at + EvlrHeaderSize > evlrs.size() ||
      LoadLittle<std::uint64_t>(&evlrs[at + 20]) > evlrs.size() - at - EvlrHeaderSize)
    {
      throw Error("'" + file.Path() + "' is truncated: extended variable-length record " +
        std::to_string(k + 1) + " of " + std::to_string(h.EvlrCount) + " runs past its end");
    }
    at += EvlrHeaderSize + LoadLittle<std::uint64_t>(&evlrs[at + 20]);
  }
  evlrs.resize(at);
  return evlrs;
}

std::uint64_t BitMask(int width)
{
  return (std::uint64_t(1) << width) - 1;
}

void DecodeBlock(const LasPointLayout& layout, const LasHeader& h, const std::uint8_t* records,
  std::size_t first, std::size_t count, PointTable& table)
{
  const std::size_t length = h.RecordLength;
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::uint8_t* record = records + i * length;
    Vector3& p = table.Positions[first + i];
    for (int c = 0; c < 3; ++c)
    {
      p[c] = LoadLittle<std::int32_t>(record + 4 * c) * h.Scale[c] + h.Offset[c];
    }
  }
  for (std::size_t f = 0; f < layout.Fields.size(); ++f)
  {
    const LasField& field = layout.Fields[f];
    PointColumn& column = table.Columns[f];
    const std::size_t size = column.TupleSize();
    std::uint8_t* out = column.Bytes.data() + first * size;
    if (field.BitWidth > 0)
    {
      const std::uint64_t mask = BitMask(field.BitWidth);
      for (std::size_t i = 0; i < count; ++i)
      {
        out[i] =
          static_cast<std::uint8_t>((records[i * length + field.Offset] >> field.BitShift) & mask);
      }
      continue;
    }
    if (detail::HostIsLittleEndian)
    {
      CopyStrided(records + field.Offset, length, out, size, size, count);
      continue;
    }
    const std::size_t valueSize = ValueSize(field.Type);
    for (std::size_t i = 0; i < count; ++i)
    {
      const std::uint8_t* in = records + i * length + field.Offset;
      for (int c = 0; c < field.Components; ++c)
      {
        for (std::size_t b = 0; b < valueSize; ++b)
        {
          out[i * size + c * valueSize + b] = in[c * valueSize + valueSize - 1 - b];
        }
      }
    }
  }
}

// 8-bit colours from the file's 16-bit ones: the high byte, as the format means them, unless no
// value exceeds 255 (writers that store 8-bit values as they are).
void AddEightBitColors(PointTable& table)
{
  const PointColumn* wide = table.Find("Colors16");
  if (!wide)
  {
    return;
  }
  const std::size_t values = table.Size() * 3;
  const std::uint16_t* in = wide->Values<std::uint16_t>();
  const bool eightBitValues =
    std::all_of(in, in + values, [](std::uint16_t v) { return v <= 255; });
  PointColumn& colors = table.AddColumnToFill("Colors", ValueType::UInt8, 3);
  in = table.Find("Colors16")->Values<std::uint16_t>(); // AddColumn may have moved the columns
  std::uint8_t* out = colors.Values<std::uint8_t>();
  for (std::size_t k = 0; k < values; ++k)
  {
    out[k] = static_cast<std::uint8_t>(eightBitValues ? in[k] : in[k] >> 8);
  }
}
} // namespace

std::string LazRefusal(const std::string& path)
{
  return "'" + path +
    "' is LAZ (compressed LAS), which is not read here: convert it to LAS "
    "first, e.g. with `laszip -i in.laz -o out.las` (LAStools) or `pdal translate in.laz out.las`";
}

PointTable ReadLas(
  const std::string& path, const ProgressFunction& progress, const ScanPiece& piece)
{
  InputFile file(path);
  PointTable table;
  std::vector<std::uint8_t> headerBytes;
  const LasHeader h = ParseHeader(file, headerBytes);
  std::vector<std::uint8_t> vlrs =
    file.BytesAt(h.HeaderSize, h.PointOffset - h.HeaderSize, "the variable-length records");
  const LasPointLayout layout = MakeLasPointLayout(
    h.Format, h.RecordLength, FindExtraBytes(vlrs, h.VlrCount, path), "'" + path + "'");
  const std::uint64_t pointBytes = file.Size() - std::min(file.Size(), h.PointOffset);
  if (h.PointCount > pointBytes / h.RecordLength)
  {
    throw Error("'" + path + "' is truncated: it declares " + std::to_string(h.PointCount) +
      " points of " + std::to_string(h.RecordLength) + " bytes from byte " +
      std::to_string(h.PointOffset) + ", but ends at byte " + std::to_string(file.Size()));
  }
  table.Metadata["LASHeader"] = std::move(headerBytes);
  table.Metadata["LASVariableLengthRecords"] = std::move(vlrs);
  if (h.Minor >= 4 && h.EvlrCount > 0)
  {
    table.Metadata["LASExtendedVariableLengthRecords"] = ReadEvlrs(file, h);
  }

  const std::size_t start = piece.First(static_cast<std::size_t>(h.PointCount));
  const std::size_t n = piece.End(static_cast<std::size_t>(h.PointCount)) - start;
  table.FilePoints = h.PointCount;
  table.Positions.resize(n);
  for (const LasField& field : layout.Fields)
  {
    table.AddColumnToFill(field.Name, field.Type, field.Components);
  }
  ReadRecordsInChunks(
    file, h.PointOffset + start * h.RecordLength, n, h.RecordLength, "the point records",
    [&](const std::uint8_t* records, std::size_t first, std::size_t count) {
      DecodeBlock(layout, h, records, first, count, table);
    },
    progress);
  AddEightBitColors(table);
  return table;
}

} // namespace pointdetail::scan
