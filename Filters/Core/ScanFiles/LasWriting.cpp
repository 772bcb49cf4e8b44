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
#include <ctime>
#include <limits>
#include <mutex>

namespace pointdetail::scan
{

namespace
{
using namespace las;

const std::vector<std::uint8_t>* FindMetadata(const PointTable& table, const char* name)
{
  auto found = table.Metadata.find(name);
  return found == table.Metadata.end() ? nullptr : &found->second;
}

// What the file will be: its version, format, header, records and coordinates' quantization.
struct LasPlan
{
  int Minor = 2;
  int Format = 0;
  std::vector<std::uint8_t> Header;
  std::vector<std::uint8_t> Vlrs;
  std::uint32_t VlrCount = 0;
  std::vector<std::uint8_t> Evlrs;
  std::uint32_t EvlrCount = 0;
  std::array<double, 3> Scale{};
  std::array<double, 3> Offset{};
  LasPointLayout Layout;
};

// The VLRs without the Extra Bytes record (for records that no longer have those bytes).
std::vector<std::uint8_t> WithoutExtraBytes(const std::vector<std::uint8_t>& vlrs,
  std::uint32_t& count, std::vector<std::uint8_t>& descriptors)
{
  std::vector<std::uint8_t> kept;
  std::size_t at = 0;
  const std::uint32_t declared = count;
  count = 0;
  for (std::uint32_t k = 0; k < declared && at + VlrHeaderSize <= vlrs.size(); ++k)
  {
    const std::size_t length = LoadLittle<std::uint16_t>(&vlrs[at + 20]);
    const std::size_t end = std::min(vlrs.size(), at + VlrHeaderSize + length);
    const bool isExtraBytes = std::memcmp(&vlrs[at + 2], "LASF_Spec\0", 10) == 0 &&
      LoadLittle<std::uint16_t>(&vlrs[at + 18]) == 4;
    if (isExtraBytes)
    {
      descriptors.assign(vlrs.begin() + at + VlrHeaderSize, vlrs.begin() + end);
    }
    else
    {
      kept.insert(kept.end(), vlrs.begin() + at, vlrs.begin() + end);
      ++count;
    }
    at = end;
  }
  kept.insert(kept.end(), vlrs.begin() + at, vlrs.end()); // bytes after the records
  return kept;
}

int FormatFromColumns(const PointTable& table)
{
  const bool time = table.Find("GPSTime") != nullptr;
  const bool color = table.Find("Colors16") || table.Find("Colors");
  return time ? (color ? 3 : 1) : (color ? 2 : 0);
}

void ChooseQuantization(const PointTable& table, const LasWriteOptions& options,
  const std::vector<std::uint8_t>* header, LasPlan& plan, const std::string& path)
{
  Vector3 low = Vector3::Constant(0.0), high = Vector3::Constant(0.0);
  if (table.Size() > 0)
  {
    low = high = table.Positions.front();
    for (const Vector3& p : table.Positions)
    {
      if (!p.allFinite())
      {
        throw Error("cannot write '" + path + "': a point has a coordinate that is not finite");
      }
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  const auto fits = [&](const std::array<double, 3>& scale, const std::array<double, 3>& offset) {
    for (int c = 0; c < 3; ++c)
    {
      const double a = std::round((low[c] - offset[c]) / scale[c]);
      const double b = std::round((high[c] - offset[c]) / scale[c]);
      if (!(a >= std::numeric_limits<std::int32_t>::min() &&
            b <= std::numeric_limits<std::int32_t>::max()))
      {
        return false;
      }
    }
    return true;
  };
  if (header && options.Resolution <= 0.0)
  {
    for (int c = 0; c < 3; ++c)
    {
      plan.Scale[c] = LoadLittle<double>(&(*header)[ScaleAt + 8 * c]);
      plan.Offset[c] = LoadLittle<double>(&(*header)[OffsetAt + 8 * c]);
    }
    if (fits(plan.Scale, plan.Offset))
    {
      return;
    }
  }
  else
  {
    double scale = options.Resolution;
    if (scale <= 0.0)
    {
      // 1e-7 of the extent, down to a power of ten: 0.1 mm over a kilometre
      const double extent = std::max((high - low).maxCoeff(), 1e-300);
      scale = std::pow(10.0, std::floor(std::log10(extent * 1e-7)));
    }
    plan.Scale = { scale, scale, scale };
  }
  for (int c = 0; c < 3; ++c)
  {
    plan.Offset[c] = std::floor(low[c] / plan.Scale[c]) * plan.Scale[c];
  }
  if (!fits(plan.Scale, plan.Offset))
  {
    throw Error("cannot write '" + path + "': the points span more than 2^32 steps of the scale " +
      std::to_string(plan.Scale[0]) + "; choose a coarser resolution");
  }
}

LasPlan MakePlan(const PointTable& table, const LasWriteOptions& options, const std::string& path)
{
  LasPlan plan;
  const std::vector<std::uint8_t>* header = FindMetadata(table, "LASHeader");
  if (header && header->size() < HeaderSize12)
  {
    header = nullptr; // not one this reader kept
  }
  const int templateFormat = header ? (*header)[FormatAt] & 0x3F : -1;
  plan.Format = options.PointFormat >= 0 ? options.PointFormat
    : header                             ? templateFormat
                                         : FormatFromColumns(table);
  if (LasStandardRecordLength(plan.Format) == 0)
  {
    throw Error("cannot write '" + path + "': point data record format " +
      std::to_string(plan.Format) + " is not one of LAS's formats 0 to 10");
  }
  const int templateMinor = header ? std::min<int>((*header)[VersionAt + 1], 4) : 2;
  plan.Minor = plan.Format >= 6 || table.Size() > std::numeric_limits<std::uint32_t>::max()
    ? 4
    : std::max(templateMinor, plan.Format >= 4 ? 3 : 2);

  std::vector<std::uint8_t> descriptors;
  std::size_t recordLength = LasStandardRecordLength(plan.Format);
  if (header)
  {
    if (const auto* vlrs = FindMetadata(table, "LASVariableLengthRecords"))
    {
      plan.VlrCount = LoadLittle<std::uint32_t>(&(*header)[VlrCountAt]);
      plan.Vlrs = WithoutExtraBytes(*vlrs, plan.VlrCount, descriptors);
    }
    if (plan.Format == templateFormat)
    {
      // the same records: their extra bytes too, so the descriptors stay
      recordLength = LoadLittle<std::uint16_t>(&(*header)[RecordLengthAt]);
      plan.VlrCount = LoadLittle<std::uint32_t>(&(*header)[VlrCountAt]);
      plan.Vlrs = *FindMetadata(table, "LASVariableLengthRecords");
    }
    else
    {
      descriptors.clear();
    }
    const auto* evlrs = FindMetadata(table, "LASExtendedVariableLengthRecords");
    if (evlrs && plan.Minor >= 4 && (*header)[VersionAt + 1] >= 4)
    {
      plan.Evlrs = *evlrs;
      plan.EvlrCount = LoadLittle<std::uint32_t>(&(*header)[EvlrCountAt]);
    }
  }
  plan.Layout =
    MakeLasPointLayout(plan.Format, recordLength, descriptors, "cannot write '" + path + "'");

  // the template's header when of the same version (its user-defined bytes kept), else a new one
  // with the template's identification
  const std::size_t standardSize = StandardHeaderSize(plan.Minor);
  if (header && (*header)[VersionAt + 1] == plan.Minor)
  {
    plan.Header = *header;
  }
  else
  {
    plan.Header.assign(standardSize, 0);
    if (header)
    {
      std::copy(header->begin(), header->begin() + HeaderSizeAt, plan.Header.begin());
    }
    else
    {
      const std::time_t now = std::time(nullptr);
      std::tm date{};
      gmtime_r(&now, &date);
      StoreLittle<std::uint16_t>(
        &plan.Header[CreationDayAt], static_cast<std::uint16_t>(date.tm_yday + 1));
      StoreLittle<std::uint16_t>(
        &plan.Header[CreationDayAt + 2], static_cast<std::uint16_t>(date.tm_year + 1900));
    }
  }
  ChooseQuantization(table, options, header, plan, path);
  return plan;
}

// A field's values for a block of records, from its column or a default.
void EncodeField(const LasField& field, const PointColumn* column, std::size_t first,
  std::size_t count, std::uint8_t* records, std::size_t length)
{
  const std::size_t valueSize = ValueSize(field.Type);
  const double fallback =
    field.Name == "ReturnNumber" || field.Name == "NumberOfReturns" ? 1.0 : 0.0;
  if (field.BitWidth > 0)
  {
    const std::uint64_t mask = (std::uint64_t(1) << field.BitWidth) - 1;
    if (column && column->Type == ValueType::UInt8 && column->Components == 1)
    {
      // (the reader's type for a bit field: no conversion)
      const std::uint8_t* in = column->Values<std::uint8_t>() + first;
      for (std::size_t i = 0; i < count; ++i)
      {
        records[i * length + field.Offset] |=
          static_cast<std::uint8_t>(std::min<std::uint64_t>(in[i], mask) << field.BitShift);
      }
      return;
    }
    for (std::size_t i = 0; i < count; ++i)
    {
      const double value = column ? column->Value(first + i) : fallback;
      const double clamped =
        std::clamp(std::round(std::isnan(value) ? 0.0 : value), 0.0, double(mask));
      records[i * length + field.Offset] |=
        static_cast<std::uint8_t>((static_cast<std::uint64_t>(clamped) & mask) << field.BitShift);
    }
    return;
  }
  const bool same = column && column->Type == field.Type && column->Components == field.Components;
  if (same && detail::HostIsLittleEndian)
  {
    const std::size_t size = column->TupleSize();
    CopyStrided(
      column->Bytes.data() + first * size, size, records + field.Offset, length, size, count);
    return;
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    std::uint8_t* out = records + i * length + field.Offset;
    for (int c = 0; c < field.Components; ++c)
    {
      const double value =
        column && c < column->Components ? column->Value(first + i, c) : fallback;
      std::uint8_t native[8];
      StoreValue(native, field.Type, value);
      for (std::size_t b = 0; b < valueSize; ++b)
      {
        out[c * valueSize + b] = native[detail::HostIsLittleEndian ? b : valueSize - 1 - b];
      }
    }
  }
}

// The file's 16-bit colours where the 8-bit "Colors" still agree with them (untouched points keep
// their exact values), else the 8-bit colours widened.
void EncodeColors(const LasField& field, const PointTable& table, bool eightBitValues,
  std::size_t first, std::size_t count, std::uint8_t* records, std::size_t length)
{
  const PointColumn* wide = table.Find("Colors16");
  const PointColumn* narrow = table.Find("Colors");
  if (wide && (wide->Type != ValueType::UInt16 || wide->Components != 3))
  {
    wide = nullptr;
  }
  const std::uint8_t* bytes = narrow && narrow->Type == ValueType::UInt8 // (the readers' type)
    ? narrow->Values<std::uint8_t>()
    : nullptr;
  const auto narrowValue = [&](std::size_t p, int c) {
    return bytes
      ? static_cast<double>(
          bytes[p * static_cast<std::size_t>(narrow->Components) + static_cast<std::size_t>(c)])
      : narrow->Value(p, c);
  };
  for (std::size_t i = 0; i < count; ++i)
  {
    const std::size_t p = first + i;
    std::uint16_t rgb[3] = { 0, 0, 0 };
    bool fromWide = wide != nullptr;
    if (wide)
    {
      std::memcpy(rgb, wide->Bytes.data() + p * 6, 6);
      for (int c = 0; c < 3 && narrow && fromWide; ++c)
      {
        const int eight = eightBitValues ? rgb[c] : rgb[c] >> 8;
        fromWide = c >= narrow->Components || std::lround(narrowValue(p, c)) == eight;
      }
    }
    if (!fromWide && narrow)
    {
      for (int c = 0; c < 3 && c < narrow->Components; ++c)
      {
        const double eight = std::clamp(std::round(narrowValue(p, c)), 0.0, 255.0);
        rgb[c] = static_cast<std::uint16_t>(eightBitValues ? eight : eight * 257.0);
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      StoreLittle<std::uint16_t>(records + i * length + field.Offset + 2 * c, rgb[c]);
    }
  }
}

bool ColorsAreEightBitValues(const PointTable& table)
{
  const PointColumn* wide = table.Find("Colors16");
  if (!wide || wide->Type != ValueType::UInt16)
  {
    return false;
  }
  const std::uint16_t* v = wide->Values<std::uint16_t>();
  return std::all_of(
    v, v + table.Size() * wide->Components, [](std::uint16_t x) { return x <= 255; });
}

void CompleteHeader(LasPlan& plan, const PointTable& table,
  const std::array<std::uint64_t, 15>& byReturn, const Vector3& low, const Vector3& high)
{
  std::vector<std::uint8_t>& h = plan.Header;
  const std::uint64_t n = table.Size();
  std::memcpy(&h[0], "LASF", 4);
  h[VersionAt] = 1;
  h[VersionAt + 1] = static_cast<std::uint8_t>(plan.Minor);
  char software[32] = "PointDetail";
  std::memcpy(&h[SoftwareAt], software, 32);
  // no waveform data is written: the internal-waveform bit would point at none
  StoreLittle<std::uint16_t>(
    &h[GlobalEncodingAt], LoadLittle<std::uint16_t>(&h[GlobalEncodingAt]) & ~2u);
  StoreLittle<std::uint16_t>(&h[HeaderSizeAt], static_cast<std::uint16_t>(h.size()));
  StoreLittle<std::uint32_t>(
    &h[PointOffsetAt], static_cast<std::uint32_t>(h.size() + plan.Vlrs.size()));
  StoreLittle<std::uint32_t>(&h[VlrCountAt], plan.VlrCount);
  h[FormatAt] = static_cast<std::uint8_t>(plan.Format);
  StoreLittle<std::uint16_t>(
    &h[RecordLengthAt], static_cast<std::uint16_t>(plan.Layout.RecordLength));
  // the legacy counts: zero where they cannot hold the points (LAS 1.4, formats 6 to 10)
  const bool legacy = plan.Format <= 5 && n <= std::numeric_limits<std::uint32_t>::max();
  StoreLittle<std::uint32_t>(&h[LegacyCountAt], legacy ? static_cast<std::uint32_t>(n) : 0);
  for (int r = 0; r < 5; ++r)
  {
    StoreLittle<std::uint32_t>(
      &h[LegacyByReturnAt + 4 * r], legacy ? static_cast<std::uint32_t>(byReturn[r]) : 0);
  }
  for (int c = 0; c < 3; ++c)
  {
    StoreLittle<double>(&h[ScaleAt + 8 * c], plan.Scale[c]);
    StoreLittle<double>(&h[OffsetAt + 8 * c], plan.Offset[c]);
    StoreLittle<double>(&h[BoundsAt + 16 * c], high[c]);
    StoreLittle<double>(&h[BoundsAt + 16 * c + 8], low[c]);
  }
  if (plan.Minor >= 3)
  {
    StoreLittle<std::uint64_t>(&h[WaveformStartAt], 0);
  }
  if (plan.Minor >= 4)
  {
    const std::uint64_t pointsEnd = h.size() + plan.Vlrs.size() + n * plan.Layout.RecordLength;
    StoreLittle<std::uint64_t>(&h[EvlrStartAt], plan.EvlrCount > 0 ? pointsEnd : 0);
    StoreLittle<std::uint32_t>(&h[EvlrCountAt], plan.EvlrCount);
    StoreLittle<std::uint64_t>(&h[CountAt], n);
    for (int r = 0; r < 15; ++r)
    {
      StoreLittle<std::uint64_t>(&h[ByReturnAt + 8 * r], byReturn[r]);
    }
  }
}
// What the header counts of the records written: the points by return, the stored bounds.
struct RecordTally
{
  std::array<std::uint64_t, 15> ByReturn{};
  Vector3 Low = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 High = -Vector3::Constant(std::numeric_limits<double>::infinity());

  void Merge(const RecordTally& other)
  {
    for (std::size_t r = 0; r < this->ByReturn.size(); ++r)
      this->ByReturn[r] += other.ByReturn[r];
    this->Low = this->Low.cwiseMin(other.Low);
    this->High = this->High.cwiseMax(other.High);
  }
};

// The records of points `first` to `first + count` into `records`, tallied in `tally`.
void EncodeRecords(const LasPlan& plan, const PointTable& table,
  const std::vector<const PointColumn*>& sources, bool eightBitValues, std::size_t first,
  std::size_t count, std::uint8_t* records, RecordTally& tally)
{
  const LasPointLayout& layout = plan.Layout;
  const std::size_t length = layout.RecordLength;
  std::fill(records, records + count * length, std::uint8_t(0));
  for (std::size_t i = 0; i < count; ++i)
  {
    const Vector3& p = table.Positions[first + i];
    for (int c = 0; c < 3; ++c)
    {
      const std::int32_t q =
        static_cast<std::int32_t>(std::llround((p[c] - plan.Offset[c]) / plan.Scale[c]));
      StoreLittle<std::int32_t>(&records[i * length + 4 * c], q);
      const double stored = q * plan.Scale[c] + plan.Offset[c];
      tally.Low[c] = std::min(tally.Low[c], stored);
      tally.High[c] = std::max(tally.High[c], stored);
    }
  }
  for (std::size_t f = 0; f < layout.Fields.size(); ++f)
  {
    if (layout.Fields[f].Name == "Colors16")
    {
      EncodeColors(layout.Fields[f], table, eightBitValues, first, count, records, length);
    }
    else
    {
      EncodeField(layout.Fields[f], sources[f], first, count, records, length);
    }
  }
  const LasField& returnField = *std::find_if(layout.Fields.begin(), layout.Fields.end(),
    [](const LasField& f) { return f.Name == "ReturnNumber"; });
  for (std::size_t i = 0; i < count; ++i)
  {
    const int r = (records[i * length + returnField.Offset] >> returnField.BitShift) &
      ((1 << returnField.BitWidth) - 1);
    if (r >= 1 && r <= 15)
    {
      ++tally.ByReturn[r - 1];
    }
  }
}
} // namespace

void WriteLas(const PointTable& table, const std::string& path, const LasWriteOptions& options,
  const ProgressFunction& progress)
{
  LasPlan plan = MakePlan(table, options, path);
  const LasPointLayout& layout = plan.Layout;
  const std::size_t length = layout.RecordLength;
  const std::size_t n = table.Size();
  const bool eightBitValues = ColorsAreEightBitValues(table);
  std::vector<const PointColumn*> sources;
  for (const LasField& field : layout.Fields)
  {
    sources.push_back(table.Find(field.Name));
  }

  OutputFile file(path);
  file.Write(plan.Header.data(), plan.Header.size()); // completed once the points are known
  file.Write(plan.Vlrs.data(), plan.Vlrs.size());
  const std::size_t blockPoints = std::max<std::size_t>(1, BlockBytes / length);
  std::vector<std::uint8_t> block(std::min(n, blockPoints) * length);
  RecordTally tally;
  std::mutex merging;
  for (std::size_t first = 0; first < n; first += blockPoints)
  {
    const std::size_t count = std::min(blockPoints, n - first);
    // the block's records split among the threads, each tallying its own
    ParallelFor(
      0, count,
      [&](std::size_t begin, std::size_t end) {
        RecordTally mine;
        EncodeRecords(plan, table, sources, eightBitValues, first + begin, end - begin,
          block.data() + begin * length, mine);
        const std::lock_guard<std::mutex> lock(merging);
        tally.Merge(mine);
      },
      std::size_t(1) << 15);
    file.Write(block.data(), count * length);
    if (progress)
    {
      progress(static_cast<double>(first + count) / static_cast<double>(n));
    }
  }
  if (n == 0)
  {
    tally.Low = tally.High = Vector3::Zero();
  }
  file.Write(plan.Evlrs.data(), plan.Evlrs.size());
  CompleteHeader(plan, table, tally.ByReturn, tally.Low, tally.High);
  file.WriteAt(0, plan.Header.data(), plan.Header.size());
  file.Commit();
}

} // namespace pointdetail::scan
