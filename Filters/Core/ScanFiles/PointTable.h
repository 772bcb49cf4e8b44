// PointDetail core: a scanned point cloud as a table, the common ground of the scan file formats.
//
// Every format reads into a PointTable and writes from one: the positions in double precision
// (lidar coordinates are large: float loses centimetres), one column per attribute of the file
// under its own name and in its own type, and what a format keeps of its header to write the
// data back as it was read (a LAS file's header and variable-length records).
#pragma once

#include "LargeBuffer.h"
#include "Types.h"

#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace pointdetail::scan
{

/// The value types of the formats' fields.
enum class ValueType : std::uint8_t
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

/// The size of one value of `type` in bytes.
std::size_t ValueSize(ValueType type);

/// The name of `type` as the messages print it ("uint16", "float32", ...).
const char* ValueTypeName(ValueType type);

/// The value of `type` at `at` (host byte order, any alignment) as a double.
double LoadValue(const std::uint8_t* at, ValueType type);
/// Stores `value` at `at` as `type`: rounded and clamped to the range of an integer type (an
/// interpolated class or count stays a valid one; NaN gives 0).
void StoreValue(std::uint8_t* at, ValueType type, double value);

/// The ValueType of a C++ arithmetic type.
template <typename T>
constexpr ValueType ValueTypeOf();

/// One attribute of every point: `components` values of `type` a point, in host byte order.
struct PointColumn
{
  std::string Name;
  ValueType Type = ValueType::Float64;
  int Components = 1;
  LargeBuffer<std::uint8_t> Bytes;

  std::size_t TupleSize() const
  {
    return ValueSize(this->Type) * static_cast<std::size_t>(this->Components);
  }

  /// The values as `T` (which must be the column's type).
  template <typename T>
  T* Values()
  {
    return reinterpret_cast<T*>(this->Bytes.data());
  }
  template <typename T>
  const T* Values() const
  {
    return reinterpret_cast<const T*>(this->Bytes.data());
  }

  /// Value `component` of point `point`, converted to double.
  double Value(std::size_t point, int component = 0) const;
  /// Sets value `component` of point `point` from a double (as StoreValue).
  void SetValue(std::size_t point, int component, double value);
};

/// A part of a file's points to read (one process's share): run `Index` of `Count` runs of about
/// equal length, in the file's order.
struct ScanPiece
{
  std::size_t Index = 0;
  std::size_t Count = 1;

  /// The first of the `n` points this piece holds.
  std::size_t First(std::size_t n) const
  {
    return static_cast<std::size_t>(static_cast<unsigned __int128>(n) * this->Index / this->Count);
  }
  /// One past its last.
  std::size_t End(std::size_t n) const
  {
    return static_cast<std::size_t>(
      static_cast<unsigned __int128>(n) * (this->Index + 1) / this->Count);
  }
};

/// A point cloud read from, or to be written to, a scan file.
struct PointTable
{
  LargeBuffer<Vector3> Positions;
  std::deque<PointColumn> Columns; // (a deque: adding a column moves no other)
  /// What a format keeps of its file to write it back alike, by name (raw bytes).
  std::map<std::string, std::vector<std::uint8_t>> Metadata;
  /// A mesh's faces (PLY): face f's point indices are FaceIndices[FaceOffsets[f]] to
  /// FaceIndices[FaceOffsets[f + 1]]; empty for a point cloud.
  LargeBuffer<std::int64_t> FaceOffsets;
  LargeBuffer<std::int64_t> FaceIndices;

  /// The points of the file the table was read from, which a piece of it holds only some of
  /// (LAS and PLY say; 0 from the other readers, which read the whole file: Size()).
  std::uint64_t FilePoints = 0;

  std::size_t Size() const { return this->Positions.size(); }

  /// Adds a column of Size() points (zeros); replaces one of the same name.
  PointColumn& AddColumn(const std::string& name, ValueType type, int components = 1);
  /// As AddColumn, for a reader that writes every value: the values are left uninitialized (the
  /// zeros of a gigabyte of columns cost as much as their values).
  PointColumn& AddColumnToFill(const std::string& name, ValueType type, int components = 1);
  /// The column called `name`, or nullptr.
  const PointColumn* Find(const std::string& name) const;
  PointColumn* Find(const std::string& name);

  /// Keeps the points for which `keep[i]` is true, in order, in every column (and drops the
  /// faces).
  void Compact(const std::vector<bool>& keep);
};

template <typename T>
constexpr ValueType ValueTypeOf()
{
  if constexpr (std::is_same_v<T, std::int8_t>)
    return ValueType::Int8;
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return ValueType::UInt8;
  else if constexpr (std::is_same_v<T, std::int16_t>)
    return ValueType::Int16;
  else if constexpr (std::is_same_v<T, std::uint16_t>)
    return ValueType::UInt16;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return ValueType::Int32;
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return ValueType::UInt32;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return ValueType::Int64;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return ValueType::UInt64;
  else if constexpr (std::is_same_v<T, float>)
    return ValueType::Float32;
  else
  {
    static_assert(std::is_same_v<T, double>, "not a value type of the scan formats");
    return ValueType::Float64;
  }
}

/// Calls `f(T{})` with the C++ type of `type`.
template <typename F>
decltype(auto) DispatchValueType(ValueType type, F&& f)
{
  switch (type)
  {
    case ValueType::Int8:
      return f(std::int8_t{});
    case ValueType::UInt8:
      return f(std::uint8_t{});
    case ValueType::Int16:
      return f(std::int16_t{});
    case ValueType::UInt16:
      return f(std::uint16_t{});
    case ValueType::Int32:
      return f(std::int32_t{});
    case ValueType::UInt32:
      return f(std::uint32_t{});
    case ValueType::Int64:
      return f(std::int64_t{});
    case ValueType::UInt64:
      return f(std::uint64_t{});
    case ValueType::Float32:
      return f(float{});
    case ValueType::Float64:
      break;
  }
  return f(double{});
}

} // namespace pointdetail::scan
