// Helpers of the scan file tests: a temporary folder, a file's bytes, a synthetic scan, the
// fixtures in ../shared/data/scans.
#pragma once

#include "Error.h"
#include "PointTable.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace pointdetail::scan::testing
{

/// A folder removed with everything in it at the end of the test.
class TemporaryFolder
{
public:
  TemporaryFolder()
  {
    std::string pattern =
      (std::filesystem::temp_directory_path() / "pointdetail-scan-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
    {
      throw std::runtime_error("cannot make a temporary folder");
    }
    this->Path = pattern;
  }
  ~TemporaryFolder() { std::filesystem::remove_all(this->Path); }
  std::string File(const std::string& name) const { return this->Path + "/" + name; }
  std::string Path;
};

/// A table's buffer (its faces) as a vector, to compare and print.
template <typename T>
std::vector<T> AsVector(const LargeBuffer<T>& values)
{
  return std::vector<T>(values.begin(), values.end());
}

inline std::vector<std::uint8_t> FileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void WriteBytes(const std::string& path, const std::vector<std::uint8_t>& bytes)
{
  std::ofstream out(path, std::ios::binary);
  out.write(
    reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// The path of a file of ../shared/data/scans.
inline std::string ScanFixture(const std::string& name)
{
  const char* dir = std::getenv("POINTDETAIL_SHARED_DATA_DIR");
  return std::string(dir ? dir : POINTDETAIL_SHARED_DATA_DIR) + "/scans/" + name;
}

/// `n` points of a 30 m lidar tile far from the origin (as UTM coordinates are), with random
/// values in the columns named.
inline PointTable SyntheticScan(std::size_t n, unsigned seed = 7)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PointTable table;
  for (std::size_t i = 0; i < n; ++i)
  {
    table.Positions.emplace_back(
      500000.0 + 30.0 * unit(random), 4100000.0 + 30.0 * unit(random), 120.0 + 5.0 * unit(random));
  }
  PointColumn& intensity = table.AddColumn("Intensity", ValueType::UInt16);
  PointColumn& returns = table.AddColumn("ReturnNumber", ValueType::UInt8);
  PointColumn& count = table.AddColumn("NumberOfReturns", ValueType::UInt8);
  PointColumn& classes = table.AddColumn("Classification", ValueType::UInt8);
  PointColumn& time = table.AddColumn("GPSTime", ValueType::Float64);
  PointColumn& colors = table.AddColumn("Colors", ValueType::UInt8, 3);
  PointColumn& angle = table.AddColumn("ScanAngleRank", ValueType::Int8);
  PointColumn& source = table.AddColumn("PointSourceId", ValueType::UInt16);
  for (std::size_t i = 0; i < n; ++i)
  {
    intensity.SetValue(i, 0, std::floor(65535 * unit(random)));
    count.SetValue(i, 0, 1 + std::floor(5 * unit(random)));
    returns.SetValue(i, 0, 1 + std::floor(count.Value(i) * unit(random)));
    classes.SetValue(i, 0, std::floor(20 * unit(random)));
    time.SetValue(i, 0, 3.0e8 + 1000.0 * unit(random));
    for (int c = 0; c < 3; ++c)
      colors.SetValue(i, c, std::floor(256 * unit(random)));
    angle.SetValue(i, 0, std::floor(-90 + 181 * unit(random)));
    source.SetValue(i, 0, std::floor(100 * unit(random)));
  }
  return table;
}

/// The message of the Error `f` throws, or "" when it throws none.
inline std::string ErrorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

/// Expects the column `name` of `a` and `b` to hold the same values.
inline void ExpectSameColumn(const PointTable& a, const PointTable& b, const std::string& name)
{
  const PointColumn* x = a.Find(name);
  const PointColumn* y = b.Find(name);
  ASSERT_TRUE(x) << name;
  ASSERT_TRUE(y) << name << " was not read back";
  ASSERT_EQ(a.Size(), b.Size());
  ASSERT_EQ(x->Components, y->Components) << name;
  for (std::size_t i = 0; i < a.Size(); ++i)
  {
    for (int c = 0; c < x->Components; ++c)
    {
      ASSERT_EQ(x->Value(i, c), y->Value(i, c)) << name << " of point " << i << ", component " << c;
    }
  }
}

} // namespace pointdetail::scan::testing
