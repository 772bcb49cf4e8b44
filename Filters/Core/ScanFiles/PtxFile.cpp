#include "PtxFile.h"

#include "BinaryFile.h"
#include "ByteOrder.h"
#include "Error.h"
#include "NumberText.h"
#include "TextLines.h"

#include <Eigen/LU>

#include <algorithm>
#include <cstring>

namespace pointdetail::scan
{

namespace
{
constexpr int HeaderValues = 28; // position 3, axes 9, transform 16

// The next non-empty line's numbers; `expected` of them (or false at the end of the file).
bool NextNumbers(
  LineReader& lines, std::vector<std::string_view>& fields, std::vector<double>& values)
{
  std::string_view line;
  do
  {
    if (!lines.Next(line))
    {
      return false;
    }
    line = Trimmed(line);
  } while (line.empty());
  SplitFields(line, fields);
  values.resize(fields.size());
  for (std::size_t k = 0; k < fields.size(); ++k)
  {
    if (!ParseNumber(fields[k], values[k]))
    {
      lines.Fail("'" + std::string(fields[k]) + "' is not a number");
    }
  }
  return true;
}

Eigen::Matrix4d TransformOf(const double* header)
{
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m(r, c) = header[12 + 4 * r + c];
  return m;
}
} // namespace

PointTable ReadPtx(const std::string& path, const ProgressFunction& progress)
{
  InputFile file(path);
  LineReader lines(file);
  PointTable table;
  std::vector<std::string_view> fields;
  std::vector<double> values;
  std::vector<double> headers;
  std::vector<float> intensities;
  std::vector<std::uint16_t> scanOf;
  std::vector<std::uint8_t> colors;
  bool anyColors = false;
  for (int scan = 0; NextNumbers(lines, fields, values); ++scan)
  {
    std::int64_t columns = 0, rows = 0;
    if (values.size() != 1 || !ParseInteger(fields[0], columns) || columns < 0)
    {
      lines.Fail("a scan starts with its number of columns");
    }
    if (!NextNumbers(lines, fields, values) || values.size() != 1 ||
      !ParseInteger(fields[0], rows) || rows < 0)
    {
      lines.Fail("the number of columns is followed by the number of rows");
    }
    if (scan >= 65535)
    {
      lines.Fail("more than 65535 scans");
    }
    // a point takes at least 8 bytes ("0 0 0 0" and a newline)
    const double cells = static_cast<double>(columns) * static_cast<double>(rows);
    if (cells * 8.0 > static_cast<double>(file.Size()))
    {
      lines.Fail("a scan of " + std::to_string(columns) + " x " + std::to_string(rows) +
        " points does not fit in the file");
    }
    const std::size_t first = headers.size();
    headers.resize(first + HeaderValues);
    for (int k = 0; k < 8; ++k)
    {
      const std::size_t want = k < 4 ? 3 : 4;
      if (!NextNumbers(lines, fields, values) || values.size() != want)
      {
        lines.Fail(std::string("a scan header line holds ") + (want == 3 ? "3" : "4") +
          " numbers (the scanner's position, its axes, then the transform's rows)");
      }
      std::copy(
        values.begin(), values.end(), headers.begin() + first + (k < 4 ? 3 * k : 12 + 4 * (k - 4)));
    }
    const Eigen::Matrix4d m = TransformOf(headers.data() + first);
    for (std::int64_t cell = 0; cell < columns * rows; ++cell)
    {
      if (!NextNumbers(lines, fields, values))
      {
        throw Error("'" + path + "' is truncated: scan " + std::to_string(scan + 1) +
          " ends after " + std::to_string(cell) + " of its " + std::to_string(columns * rows) +
          " points");
      }
      if (values.size() != 4 && values.size() != 7)
      {
        lines.Fail(std::to_string(values.size()) +
          " values where a point has 4 (x y z intensity) or 7 (and r g b)");
      }
      if (values[0] == 0.0 && values[1] == 0.0 && values[2] == 0.0)
      {
        continue; // an empty cell of the grid
      }
      const Eigen::RowVector4d p = Eigen::RowVector4d(values[0], values[1], values[2], 1.0) * m;
      table.Positions.emplace_back(p[0], p[1], p[2]);
      if (!table.Positions.back().allFinite())
      {
        lines.Fail("a coordinate is not a finite number");
      }
      scanOf.push_back(static_cast<std::uint16_t>(scan));
      intensities.push_back(static_cast<float>(values[3]));
      anyColors = anyColors || values.size() == 7;
      for (int c = 0; c < 3; ++c)
      {
        colors.push_back(values.size() == 7
            ? static_cast<std::uint8_t>(std::clamp(values[4 + c], 0.0, 255.0))
            : 0);
      }
      if (progress && table.Size() % 65536 == 0)
      {
        progress(lines.Fraction());
      }
    }
  }
  PointColumn& intensity = table.AddColumn("Intensity", ValueType::Float32);
  std::copy(intensities.begin(), intensities.end(), intensity.Values<float>());
  PointColumn& scans = table.AddColumn("ScanIndex", ValueType::UInt16);
  std::copy(scanOf.begin(), scanOf.end(), scans.Values<std::uint16_t>());
  if (anyColors)
  {
    PointColumn& rgb = table.AddColumn("Colors", ValueType::UInt8, 3);
    std::copy(colors.begin(), colors.end(), rgb.Values<std::uint8_t>());
  }
  auto& kept = table.Metadata["PTXScanHeaders"];
  kept.resize(headers.size() * 8);
  for (std::size_t k = 0; k < headers.size(); ++k)
  {
    StoreLittle<double>(kept.data() + 8 * k, headers[k]);
  }
  return table;
}

void WritePtx(const PointTable& table, const std::string& path, const ProgressFunction& progress)
{
  std::vector<double> headers;
  if (auto found = table.Metadata.find("PTXScanHeaders"); found != table.Metadata.end())
  {
    for (std::size_t at = 0; at + 8 <= found->second.size(); at += 8)
    {
      headers.push_back(LoadLittle<double>(found->second.data() + at));
    }
  }
  const PointColumn* scanIndex = table.Find("ScanIndex");
  const PointColumn* intensity = table.Find("Intensity");
  const PointColumn* colors = table.Find("Colors");
  const bool perScan = scanIndex && headers.size() >= HeaderValues;
  const std::size_t scans = perScan ? headers.size() / HeaderValues : 1;
  const std::size_t n = table.Size();
  std::vector<std::vector<std::size_t>> members(scans);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!table.Positions[i].allFinite())
    {
      throw Error("cannot write '" + path + "': a point has a coordinate that is not finite");
    }
    const std::size_t s = perScan
      ? std::min<std::size_t>(
          static_cast<std::size_t>(std::max(0.0, scanIndex->Value(i))), scans - 1)
      : 0;
    members[s].push_back(i);
  }
  OutputFile file(path);
  std::string text;
  const double identity[HeaderValues] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0,
    0, 0, 0, 1, 0, 0, 0, 0, 1 };
  std::size_t written = 0;
  for (std::size_t s = 0; s < scans; ++s)
  {
    const double* header = perScan ? headers.data() + s * HeaderValues : identity;
    const Eigen::Matrix4d inverse = TransformOf(header).inverse();
    text += std::to_string(members[s].size()) + "\n1\n";
    for (int k = 0; k < 8; ++k)
    {
      const int count = k < 4 ? 3 : 4;
      const double* row = header + (k < 4 ? 3 * k : 12 + 4 * (k - 4));
      for (int c = 0; c < count; ++c)
      {
        text += c ? " " : "";
        AppendNumber(text, row[c]);
      }
      text += "\n";
    }
    for (std::size_t i : members[s])
    {
      const Vector3& p = table.Positions[i];
      const Eigen::RowVector4d local = Eigen::RowVector4d(p[0], p[1], p[2], 1.0) * inverse;
      for (int c = 0; c < 3; ++c)
      {
        AppendNumber(text, local[c]);
        text += " ";
      }
      AppendNumber(text, intensity ? static_cast<float>(intensity->Value(i)) : 0.5f);
      for (int c = 0; colors && c < 3; ++c)
      {
        text += " ";
        AppendNumber(text, static_cast<int>(std::clamp(colors->Value(i, c), 0.0, 255.0)));
      }
      text += "\n";
      if (text.size() > (std::size_t(4) << 20))
      {
        file.Write(text);
        text.clear();
        if (progress)
        {
          progress(static_cast<double>(written) / static_cast<double>(n));
        }
      }
      ++written;
    }
  }
  file.Write(text);
  file.Commit();
}

} // namespace pointdetail::scan
