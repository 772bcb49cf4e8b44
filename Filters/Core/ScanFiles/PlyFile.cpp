#include "PlyFile.h"

#include "BinaryFile.h"
#include "ByteOrder.h"
#include "Error.h"
#include "Parallel.h"
#include "TextLines.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

namespace pointdetail::scan
{

namespace
{
struct PlyProperty
{
  std::string Name;
  ValueType Type = ValueType::Float32;
  bool List = false;
  ValueType CountType = ValueType::UInt8;
};

struct PlyElement
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<PlyProperty> Properties;
  bool HasLists() const
  {
    return std::any_of(this->Properties.begin(), this->Properties.end(),
      [](const PlyProperty& p) { return p.List; });
  }
  std::size_t Stride() const
  {
    std::size_t size = 0;
    for (const PlyProperty& p : this->Properties)
      size += ValueSize(p.Type);
    return size;
  }
};

enum class PlyEncoding
{
  Ascii,
  Little,
  Big
};

struct PlyHeader
{
  PlyEncoding Encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> Elements;
  std::uint64_t DataOffset = 0;
};

PlyHeader ParseHeader(LineReader& lines)
{
  PlyHeader h;
  std::string_view line;
  std::vector<std::string_view> f;
  if (!lines.Next(line) || Trimmed(line) != "ply")
  {
    lines.Fail("not a PLY file: it does not start with 'ply'");
  }
  bool format = false;
  while (lines.Next(line))
  {
    SplitFields(line, f);
    if (f.empty())
    {
      lines.Fail("an empty line in the PLY header");
    }
    const std::string key(f[0]);
    if (key == "comment" || key == "obj_info")
    {
      continue;
    }
    if (key == "end_header")
    {
      if (!format)
      {
        lines.Fail("the header has no format line");
      }
      h.DataOffset = lines.Offset();
      return h;
    }
    if (key == "format" && f.size() == 3 && !format)
    {
      format = true;
      h.Encoding = f[1] == "ascii"       ? PlyEncoding::Ascii
        : f[1] == "binary_little_endian" ? PlyEncoding::Little
        : f[1] == "binary_big_endian"
        ? PlyEncoding::Big
        : (lines.Fail("format '" + std::string(f[1]) + "' is not ascii or binary"),
            PlyEncoding::Ascii);
      continue;
    }
    if (key == "element" && f.size() == 3)
    {
      std::int64_t count = 0;
      if (!ParseInteger(f[2], count) || count < 0)
      {
        lines.Fail("element '" + std::string(f[1]) + "' has no count");
      }
      h.Elements.push_back({ std::string(f[1]), static_cast<std::uint64_t>(count), {} });
      continue;
    }
    if (key == "property" && !h.Elements.empty())
    {
      PlyProperty p;
      const bool list = f.size() == 5 && f[1] == "list";
      if ((list && PlyValueType(f[2], p.CountType) && PlyValueType(f[3], p.Type)) ||
        (f.size() == 3 && PlyValueType(f[1], p.Type)))
      {
        p.List = list;
        p.Name = std::string(f.back());
        if (list && (p.CountType == ValueType::Float32 || p.CountType == ValueType::Float64))
        {
          lines.Fail("the list '" + p.Name + "' is counted by a float");
        }
        h.Elements.back().Properties.push_back(p);
        continue;
      }
    }
    lines.Fail("'" + std::string(Trimmed(line)) + "' is not a line of a PLY header");
  }
  lines.Fail("the header ends without 'end_header'");
}

// What the header declares, as ReadPlyLayout tells it
PlyLayout LayoutOf(const PlyHeader& h)
{
  PlyLayout layout;
  layout.Binary = h.Encoding != PlyEncoding::Ascii;
  for (const PlyElement& element : h.Elements)
  {
    if (element.Name == "vertex")
      layout.Vertices += element.Count;
    else if (element.Name == "face")
    {
      layout.Faces += element.Count;
      layout.FacesHoldIndicesOnly = layout.FacesHoldIndicesOnly && element.Properties.size() == 1 &&
        element.Properties.front().List;
    }
  }
  return layout;
}

// Reads the binary data sequentially, a block at a time.
class ByteStream
{
public:
  ByteStream(InputFile& file, std::uint64_t offset, bool big)
    : File(file)
    , Next(offset)
    , Big(big)
  {
  }

  // `size` bytes (at most a block); throws when the file ends first
  const std::uint8_t* Take(std::size_t size, const char* what)
  {
    if (this->End - this->Begin < size)
    {
      if (this->End > this->Begin)
      {
        std::memmove(
          this->Buffer.data(), this->Buffer.data() + this->Begin, this->End - this->Begin);
      }
      this->End -= this->Begin;
      this->Begin = 0;
      const std::size_t want = std::max<std::size_t>(size, std::size_t(8) << 20);
      const std::uint64_t left = this->File.Size() - std::min(this->File.Size(), this->Next);
      const std::size_t read = static_cast<std::size_t>(std::min<std::uint64_t>(want, left));
      this->Buffer.resize(this->End + read);
      this->File.ReadAt(this->Next, this->Buffer.data() + this->End, read, what);
      this->End += read;
      this->Next += read;
      if (this->End < size)
      {
        throw Error("'" + this->File.Path() + "' is truncated: " + what + " runs past its end");
      }
    }
    const std::uint8_t* at = this->Buffer.data() + this->Begin;
    this->Begin += size;
    return at;
  }

  double Value(ValueType type, const char* what)
  {
    const std::size_t size = ValueSize(type);
    const std::uint8_t* at = this->Take(size, what);
    std::uint8_t native[8];
    for (std::size_t b = 0; b < size; ++b)
      native[b] = at[this->Big == detail::HostIsLittleEndian ? size - 1 - b : b];
    return LoadValue(native, type);
  }

  bool Swapped() const { return this->Big == detail::HostIsLittleEndian; }

  InputFile& Source() { return this->File; }
  // the file offset of the next byte Take gives
  std::uint64_t Position() const { return this->Next - (this->End - this->Begin); }

  // passes over `size` bytes (read by the caller itself); throws when the file ends first
  void Skip(std::uint64_t size, const char* what)
  {
    if (size <= this->End - this->Begin)
    {
      this->Begin += static_cast<std::size_t>(size);
      return;
    }
    const std::uint64_t to = this->Position() + size;
    if (to > this->File.Size() || to < size)
    {
      throw Error("'" + this->File.Path() + "' is truncated: " + what + " runs past its end");
    }
    this->Begin = this->End = 0;
    this->Next = to;
  }

private:
  InputFile& File;
  std::vector<std::uint8_t> Buffer;
  std::size_t Begin = 0, End = 0;
  std::uint64_t Next;
  bool Big;
};

// Where a vertex property goes: a coordinate, a component of a column, or nowhere.
struct PropertyTarget
{
  int Axis = -1;
  PointColumn* Column = nullptr;
  int Component = 0;
  double Scale = 1.0; ///< a colour of floats (0 to 1) to 0 to 255
};

std::vector<PropertyTarget> VertexTargets(
  const PlyElement& vertex, PointTable& table, LineReader& lines)
{
  struct Role
  {
    const char* Name;
    const char* Column;
    int Component;
    ValueType Type;
  };
  static const Role roles[] = { { "nx", "Normals", 0, ValueType::Float32 },
    { "ny", "Normals", 1, ValueType::Float32 }, { "nz", "Normals", 2, ValueType::Float32 },
    { "normal_x", "Normals", 0, ValueType::Float32 },
    { "normal_y", "Normals", 1, ValueType::Float32 },
    { "normal_z", "Normals", 2, ValueType::Float32 }, { "red", "Colors", 0, ValueType::UInt8 },
    { "green", "Colors", 1, ValueType::UInt8 }, { "blue", "Colors", 2, ValueType::UInt8 },
    { "alpha", "Colors", 3, ValueType::UInt8 }, { "diffuse_red", "Colors", 0, ValueType::UInt8 },
    { "diffuse_green", "Colors", 1, ValueType::UInt8 },
    { "diffuse_blue", "Colors", 2, ValueType::UInt8 },
    { "u", "TextureCoordinates", 0, ValueType::Float32 },
    { "v", "TextureCoordinates", 1, ValueType::Float32 },
    { "s", "TextureCoordinates", 0, ValueType::Float32 },
    { "t", "TextureCoordinates", 1, ValueType::Float32 },
    { "texture_u", "TextureCoordinates", 0, ValueType::Float32 },
    { "texture_v", "TextureCoordinates", 1, ValueType::Float32 } };
  std::vector<PropertyTarget> targets(vertex.Properties.size());
  int axes = 0;
  std::map<std::string, int> components;
  for (const PlyProperty& p : vertex.Properties)
  {
    for (const Role& r : roles)
      if (p.Name == r.Name)
        components[r.Column] = std::max(components[r.Column], r.Component + 1);
  }
  for (std::size_t k = 0; k < vertex.Properties.size(); ++k)
  {
    const PlyProperty& p = vertex.Properties[k];
    if (p.List)
    {
      lines.Fail("the vertex property '" + p.Name + "' is a list: only faces' lists are read");
    }
    const int axis = p.Name == "x" ? 0 : p.Name == "y" ? 1 : p.Name == "z" ? 2 : -1;
    if (axis >= 0)
    {
      if (axes & (1 << axis))
      {
        lines.Fail("the vertex property '" + p.Name + "' is declared twice");
      }
      axes |= 1 << axis;
      targets[k].Axis = axis;
      continue;
    }
    const Role* role = nullptr;
    for (const Role& r : roles)
      if (p.Name == r.Name)
        role = &r;
    const std::string column = role ? role->Column : p.Name;
    PointColumn* found = table.Find(column);
    if (!role && found)
    {
      lines.Fail("the vertex property '" + p.Name + "' is declared twice");
    }
    if (!found)
    {
      found = &table.AddColumn(column, role ? role->Type : p.Type,
        role ? std::max(role->Column == std::string("Colors") ? 3 : 1, components[column]) : 1);
    }
    targets[k].Column = found;
    targets[k].Component = role ? role->Component : 0;
    const bool floating = p.Type == ValueType::Float32 || p.Type == ValueType::Float64;
    targets[k].Scale = column == "Colors" && floating ? 255.0 : 1.0;
  }
  if (axes != 7)
  {
    lines.Fail("the vertices have no x, y and z");
  }
  return targets;
}

void StoreValue(const PropertyTarget& target, std::size_t i, double value, PointTable& table)
{
  if (target.Axis >= 0)
  {
    table.Positions[i][target.Axis] = value;
  }
  else
  {
    target.Column->SetValue(i, target.Component, target.Scale * value);
  }
}

void CheckListLength(double count, const PlyElement& element, const std::string& path)
{
  if (!(count >= 0.0) || count > 1e6)
  {
    throw Error("'" + path + "': a list of element '" + element.Name + "' holds " +
      std::to_string(count) + " values");
  }
}

// Face `face`'s corner `value` must be one of the `n` vertices.
void CheckFaceCorner(double value, std::uint64_t face, std::int64_t n, const std::string& path)
{
  if (!(value >= 0.0 && value < static_cast<double>(n)))
  {
    throw Error("'" + path + "': face " + std::to_string(face) + " uses the vertex " +
      std::to_string(value) + ", which the file does not have (" + std::to_string(n) +
      " vertices)");
  }
}

// The value of type T at `in`, in the file's byte order
template <typename T>
T Load(const std::uint8_t* in, bool swap)
{
  T value;
  std::memcpy(&value, in, sizeof(T));
  return swap ? detail::Swapped(value) : value;
}

// A binary face element whose one property is its vertex index list (as most writers write
// it): each face's count and indices decoded in a typed loop, not value by value.
void ReadBinaryFaceLists(
  const PlyElement& element, ByteStream& bytes, PointTable& table, const std::string& path)
{
  const PlyProperty& list = element.Properties.front();
  const std::size_t countSize = ValueSize(list.CountType), indexSize = ValueSize(list.Type);
  const bool swap = bytes.Swapped();
  const std::int64_t n = static_cast<std::int64_t>(table.Size());
  DispatchValueType(list.CountType, [&](auto countValue) {
    DispatchValueType(list.Type, [&](auto indexValue) {
      using Count = decltype(countValue);
      using IndexType = decltype(indexValue);
      for (std::uint64_t e = 0; e < element.Count; ++e)
      {
        const double count =
          static_cast<double>(Load<Count>(bytes.Take(countSize, "a face"), swap));
        CheckListLength(count, element, path);
        const std::size_t corners = static_cast<std::size_t>(count);
        const std::uint8_t* at = bytes.Take(corners * indexSize, "a face");
        table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
        for (std::size_t k = 0; k < corners; ++k)
        {
          const double value = static_cast<double>(Load<IndexType>(at + k * indexSize, swap));
          CheckFaceCorner(value, e, n, path);
          table.FaceIndices.push_back(static_cast<std::int64_t>(value));
        }
      }
    });
  });
  if (!table.FaceOffsets.empty())
  {
    table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
  }
}

void ReadFaces(const PlyElement& element, PlyEncoding encoding, ByteStream* bytes,
  LineReader* lines, std::vector<std::string_view>& f, PointTable& table, const std::string& path)
{
  const auto index =
    std::find_if(element.Properties.begin(), element.Properties.end(), [](const PlyProperty& p) {
      return p.List && (p.Name == "vertex_indices" || p.Name == "vertex_index");
    });
  const bool faces = element.Name == "face" && index != element.Properties.end();
  const std::int64_t n = static_cast<std::int64_t>(table.Size());
  if (faces)
  {
    // (most meshes are triangles: room for them at once)
    table.FaceOffsets.reserve(table.FaceOffsets.size() + element.Count + 1);
    table.FaceIndices.reserve(table.FaceIndices.size() + 3 * element.Count);
  }
  if (faces && encoding != PlyEncoding::Ascii && element.Properties.size() == 1)
  {
    ReadBinaryFaceLists(element, *bytes, table, path);
    return;
  }
  std::string_view line;
  for (std::uint64_t e = 0; e < element.Count; ++e)
  {
    std::size_t token = 0;
    if (encoding == PlyEncoding::Ascii)
    {
      do
      {
        if (!lines->Next(line))
          throw Error("'" + path + "' is truncated: element '" + element.Name + "' ends after " +
            std::to_string(e) + " of its " + std::to_string(element.Count));
        SplitFields(line, f);
      } while (f.empty());
    }
    const auto next = [&](ValueType type) {
      if (encoding != PlyEncoding::Ascii)
        return bytes->Value(type, "an element");
      double value = 0.0;
      if (token >= f.size() || !ParseNumber(f[token], value))
        lines->Fail(token >= f.size() ? "too few values for element '" + element.Name + "'"
                                      : "'" + std::string(f[token]) + "' is not a number");
      ++token;
      return value;
    };
    for (const PlyProperty& p : element.Properties)
    {
      const double count = p.List ? next(p.CountType) : 1.0;
      CheckListLength(count, element, path);
      const bool indices = faces && &p == &*index;
      if (indices)
      {
        table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
      }
      for (std::int64_t k = 0; k < static_cast<std::int64_t>(count); ++k)
      {
        const double value = next(p.Type);
        if (indices)
        {
          CheckFaceCorner(value, e, n, path);
          table.FaceIndices.push_back(static_cast<std::int64_t>(value));
        }
      }
    }
  }
  if (faces && !table.FaceOffsets.empty())
  {
    table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
  }
}

// Property `target` of `count` records (`stride` bytes apart) in type T, the first being point
// `first`: typed loops for a coordinate and a column of the file's own type (the whole of a
// scanner's export), the general conversion for the rest.
template <typename T>
void DecodeProperty(const PropertyTarget& target, const std::uint8_t* in, std::size_t stride,
  std::size_t first, std::size_t count, bool swap, PointTable& table)
{
  if (target.Axis >= 0)
  {
    double* out = table.Positions[first].data() + target.Axis;
    for (std::size_t i = 0; i < count; ++i)
      out[3 * i] = static_cast<double>(Load<T>(in + i * stride, swap));
    return;
  }
  PointColumn* column = target.Column;
  if (!column)
  {
    return;
  }
  if (column->Type == ValueTypeOf<T>() && target.Scale == 1.0)
  {
    const std::size_t components = static_cast<std::size_t>(column->Components);
    T* out = column->Values<T>() + first * components + static_cast<std::size_t>(target.Component);
    for (std::size_t i = 0; i < count; ++i)
      out[components * i] = Load<T>(in + i * stride, swap);
    return;
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    column->SetValue(first + i, target.Component,
      target.Scale * static_cast<double>(Load<T>(in + i * stride, swap)));
  }
}

// The vertices from `start` on (the table's, of the file's `total`).
void ReadBinaryVertices(const PlyElement& vertex, const std::vector<PropertyTarget>& targets,
  ByteStream& bytes, std::size_t start, std::size_t total, PointTable& table,
  const ProgressFunction& progress)
{
  const std::size_t stride = vertex.Stride();
  const std::size_t n = table.Size();
  std::vector<std::size_t> offsets;
  std::size_t at = 0;
  for (const PlyProperty& p : vertex.Properties)
  {
    offsets.push_back(at);
    at += ValueSize(p.Type);
  }
  const bool swap = bytes.Swapped();
  const std::uint64_t from = bytes.Position() + static_cast<std::uint64_t>(start) * stride;
  bytes.Skip(static_cast<std::uint64_t>(total) * stride, "the vertices");
  ReadRecordsInChunks(
    bytes.Source(), from, n, stride, "the vertices",
    [&](const std::uint8_t* records, std::size_t first, std::size_t count) {
      for (std::size_t k = 0; k < targets.size(); ++k)
      {
        DispatchValueType(vertex.Properties[k].Type, [&](auto value) {
          DecodeProperty<decltype(value)>(
            targets[k], records + offsets[k], stride, first, count, swap, table);
        });
      }
    },
    [&progress](double fraction) {
      if (progress)
        progress(0.9 * fraction);
    });
}
} // namespace

bool PlyValueType(std::string_view name, ValueType& type)
{
  static const std::pair<const char*, ValueType> types[] = { { "char", ValueType::Int8 },
    { "int8", ValueType::Int8 }, { "uchar", ValueType::UInt8 }, { "uint8", ValueType::UInt8 },
    { "short", ValueType::Int16 }, { "int16", ValueType::Int16 }, { "ushort", ValueType::UInt16 },
    { "uint16", ValueType::UInt16 }, { "int", ValueType::Int32 }, { "int32", ValueType::Int32 },
    { "uint", ValueType::UInt32 }, { "uint32", ValueType::UInt32 }, { "float", ValueType::Float32 },
    { "float32", ValueType::Float32 }, { "double", ValueType::Float64 },
    { "float64", ValueType::Float64 } };
  for (const auto& [spelling, t] : types)
  {
    if (name == spelling)
    {
      type = t;
      return true;
    }
  }
  return false;
}

PlyLayout ReadPlyLayout(const std::string& path)
{
  InputFile file(path);
  LineReader lines(file);
  return LayoutOf(ParseHeader(lines));
}

PointTable ReadPly(
  const std::string& path, const ProgressFunction& progress, const ScanPiece& piece)
{
  InputFile file(path);
  LineReader lines(file);
  const PlyHeader h = ParseHeader(lines);
  const auto vertex = std::find_if(
    h.Elements.begin(), h.Elements.end(), [](const PlyElement& e) { return e.Name == "vertex"; });
  if (vertex == h.Elements.end())
  {
    throw Error("'" + path + "' has no vertex element");
  }
  // before anything is allocated: every element must fit in the file (a record of a binary
  // file takes at least its fixed values and its lists' counts; an ascii one, a line)
  const std::uint64_t data = file.Size() - std::min(file.Size(), h.DataOffset);
  double need = 0.0;
  for (const PlyElement& element : h.Elements)
  {
    if (element.Count > 0 && element.Properties.empty())
    {
      throw Error("'" + path + "': element '" + element.Name + "' has no properties");
    }
    std::size_t least = 0;
    for (const PlyProperty& p : element.Properties)
      least += ValueSize(p.List ? p.CountType : p.Type);
    need += static_cast<double>(element.Count) *
      (h.Encoding == PlyEncoding::Ascii ? 2.0 : static_cast<double>(least));
  }
  if (need > static_cast<double>(data))
  {
    throw Error("'" + path + "' is truncated: its elements (" + std::to_string(vertex->Count) +
      " vertices, ...) need at least " + std::to_string(static_cast<std::uint64_t>(need)) +
      " bytes of data, and it has " + std::to_string(data));
  }
  // a binary cloud's piece: a run of its vertices (a mesh's faces need them all)
  const ScanPiece part = PlyReadsInPieces(LayoutOf(h)) ? piece : ScanPiece();
  const std::size_t total = static_cast<std::size_t>(vertex->Count);
  const std::size_t start = part.First(total);
  PointTable table;
  table.FilePoints = total;
  table.Positions.resize(part.End(total) - start); // (every vertex has x, y, z)
  const std::vector<PropertyTarget> targets = VertexTargets(*vertex, table, lines);
  ByteStream bytes(file, h.DataOffset, h.Encoding == PlyEncoding::Big);
  std::vector<std::string_view> f;
  std::vector<double> values(vertex->Properties.size());
  for (const PlyElement& element : h.Elements)
  {
    if (&element != &*vertex)
    {
      if (element.Name == "face" && &element < &*vertex)
      {
        throw Error("'" + path + "': the faces come before the vertices");
      }
      ReadFaces(element, h.Encoding, &bytes, &lines, f, table, path);
      continue;
    }
    if (h.Encoding != PlyEncoding::Ascii)
    {
      ReadBinaryVertices(element, targets, bytes, start, total, table, progress);
      continue;
    }
    std::string_view line;
    for (std::size_t i = 0; i < table.Size(); ++i)
    {
      do
      {
        if (!lines.Next(line))
          throw Error("'" + path + "' is truncated: the vertices end after " + std::to_string(i) +
            " of " + std::to_string(table.Size()));
        SplitFields(line, f);
      } while (f.empty());
      if (f.size() != values.size())
      {
        lines.Fail(std::to_string(f.size()) + " values for a vertex of " +
          std::to_string(values.size()) + " properties");
      }
      for (std::size_t k = 0; k < values.size(); ++k)
      {
        if (!ParseNumber(f[k], values[k]))
          lines.Fail("'" + std::string(f[k]) + "' is not a number");
      }
      for (std::size_t k = 0; k < values.size(); ++k)
      {
        StoreValue(targets[k], i, values[k], table);
      }
    }
  }
  for (const Vector3& p : table.Positions)
  {
    if (!p.allFinite())
    {
      throw Error("'" + path + "': a vertex has a coordinate that is not finite");
    }
  }
  return table;
}

} // namespace pointdetail::scan
