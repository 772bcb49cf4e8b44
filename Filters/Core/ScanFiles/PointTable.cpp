#include "PointTable.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pointdetail::scan
{

std::size_t ValueSize(ValueType type)
{
  return DispatchValueType(type, [](auto value) { return sizeof(value); });
}

const char* ValueTypeName(ValueType type)
{
  static const char* const names[] = { "int8", "uint8", "int16", "uint16", "int32", "uint32",
    "int64", "uint64", "float32", "float64" };
  return names[static_cast<int>(type)];
}

double LoadValue(const std::uint8_t* at, ValueType type)
{
  return DispatchValueType(type, [&](auto value) {
    std::memcpy(&value, at, sizeof(value));
    return static_cast<double>(value);
  });
}

void StoreValue(std::uint8_t* at, ValueType type, double value)
{
  DispatchValueType(type, [&](auto typed) {
    using T = decltype(typed);
    if constexpr (std::is_integral_v<T>)
    {
      const double low = static_cast<double>(std::numeric_limits<T>::lowest());
      const double high = static_cast<double>(std::numeric_limits<T>::max());
      const double rounded = std::isnan(value) ? 0.0 : std::round(value);
      typed = rounded <= low ? std::numeric_limits<T>::lowest()
        : rounded >= high    ? std::numeric_limits<T>::max()
                             : static_cast<T>(rounded);
    }
    else
    {
      typed = static_cast<T>(value);
    }
    std::memcpy(at, &typed, sizeof(T));
  });
}

double PointColumn::Value(std::size_t point, int component) const
{
  const std::size_t at = point * static_cast<std::size_t>(this->Components) + component;
  return LoadValue(this->Bytes.data() + at * ValueSize(this->Type), this->Type);
}

void PointColumn::SetValue(std::size_t point, int component, double value)
{
  const std::size_t at = point * static_cast<std::size_t>(this->Components) + component;
  StoreValue(this->Bytes.data() + at * ValueSize(this->Type), this->Type, value);
}

PointColumn& PointTable::AddColumn(const std::string& name, ValueType type, int components)
{
  PointColumn& column = this->AddColumnToFill(name, type, components);
  std::fill(column.Bytes.begin(), column.Bytes.end(), std::uint8_t(0));
  return column;
}

PointColumn& PointTable::AddColumnToFill(const std::string& name, ValueType type, int components)
{
  PointColumn* column = this->Find(name);
  if (!column)
  {
    column = &this->Columns.emplace_back();
  }
  column->Name = name;
  column->Type = type;
  column->Components = components;
  column->Bytes.clear();
  column->Bytes.resize(this->Size() * column->TupleSize());
  return *column;
}

const PointColumn* PointTable::Find(const std::string& name) const
{
  for (const PointColumn& column : this->Columns)
  {
    if (column.Name == name)
    {
      return &column;
    }
  }
  return nullptr;
}

PointColumn* PointTable::Find(const std::string& name)
{
  return const_cast<PointColumn*>(static_cast<const PointTable*>(this)->Find(name));
}

void PointTable::Compact(const std::vector<bool>& keep)
{
  this->FaceOffsets.clear();
  this->FaceIndices.clear();
  const std::size_t n = this->Size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (keep[i])
    {
      this->Positions[kept++] = this->Positions[i];
    }
  }
  this->Positions.resize(kept);
  for (PointColumn& column : this->Columns)
  {
    const std::size_t size = column.TupleSize();
    std::size_t to = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (keep[i])
      {
        std::memmove(column.Bytes.data() + to * size, column.Bytes.data() + i * size, size);
        ++to;
      }
    }
    column.Bytes.resize(kept * size);
  }
}

} // namespace pointdetail::scan
