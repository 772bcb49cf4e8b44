// PointDetail application support: the check of a PLY file (see PlyFileCheck.h).
#include "PlyFileCheck.h"

#include "ByteOrder.h"
#include "PlyFile.h"
#include "TextParsing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

namespace pointdetail::io::detail
{
namespace
{

using scan::ValueType;

bool PlyTypeIsInteger(ValueType type)
{
  return type != ValueType::Float32 && type != ValueType::Float64;
}

double ReadPlyBinaryValue(const unsigned char* bytes, ValueType type, bool bigEndian)
{
  const std::size_t size = scan::ValueSize(type);
  std::uint8_t native[8];
  for (std::size_t i = 0; i < size; ++i)
  {
    native[i] = bigEndian == scan::detail::HostIsLittleEndian ? bytes[size - 1 - i] : bytes[i];
  }
  return scan::LoadValue(native, type);
}

struct PlyProperty
{
  std::string Name;
  bool IsList = false;
  ValueType CountType = ValueType::UInt8;
  ValueType Type = ValueType::Float32;
  // what the walk checks: a finite coordinate, or face indices in range
  bool IsCoordinate = false;
  bool IsFaceIndices = false;
};

struct PlyElement
{
  std::string Name;
  long long Count = 0;
  std::vector<PlyProperty> Properties;
};

enum class PlyEncoding
{
  None,
  Ascii,
  Little,
  Big
};

// The header after the 'ply' line: the encoding and the elements with their properties; false
// with the message at its first fault.
bool ParsePlyHeader(LineCursor& cursor, const std::string& path, PlyEncoding& encoding,
  std::vector<PlyElement>& elements, std::string& error)
{
  std::string_view line;
  std::vector<std::string_view> tokens;
  encoding = PlyEncoding::None;
  bool ended = false;
  while (!ended && NextLine(cursor, line))
  {
    Split(line, tokens);
    const std::string where = AtLine(path, cursor.LineNumber);
    if (tokens.empty())
    {
      error = where + "an empty line in the PLY header"; // (vtkPLY frees what it never had)
      return false;
    }
    if (tokens[0] == "comment" || tokens[0] == "obj_info")
    {
      continue;
    }
    if (tokens[0] == "format")
    {
      if (encoding != PlyEncoding::None)
      {
        error = where + "a second 'format' line";
        return false;
      }
      if (tokens.size() != 3 || tokens[2] != "1.0")
      {
        error = where + "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'";
        return false;
      }
      if (tokens[1] == "ascii")
      {
        encoding = PlyEncoding::Ascii;
      }
      else if (tokens[1] == "binary_little_endian")
      {
        encoding = PlyEncoding::Little;
      }
      else if (tokens[1] == "binary_big_endian")
      {
        encoding = PlyEncoding::Big;
      }
      else
      {
        error = where + "unknown PLY format " + Quote(tokens[1]);
        return false;
      }
    }
    else if (tokens[0] == "element")
    {
      PlyElement element;
      if (tokens.size() != 3 || !ParseInteger(tokens[2], element.Count) || element.Count < 0)
      {
        error = where + "expected 'element <name> <count>'";
        return false;
      }
      element.Name = std::string(tokens[1]);
      // (vtkPLY finds an element and a property by name: a second one of a name is misread)
      for (const PlyElement& earlier : elements)
      {
        if (earlier.Name == element.Name)
        {
          error = where + "a second element " + Quote(element.Name);
          return false;
        }
      }
      elements.push_back(element);
    }
    else if (tokens[0] == "property")
    {
      if (elements.empty())
      {
        error = where + "a property before any element";
        return false;
      }
      PlyProperty property;
      bool ok = false;
      if (tokens.size() == 5 && tokens[1] == "list")
      {
        property.IsList = true;
        property.Name = std::string(tokens[4]);
        ok = scan::PlyValueType(tokens[2], property.CountType) &&
          scan::PlyValueType(tokens[3], property.Type) && PlyTypeIsInteger(property.CountType);
      }
      else if (tokens.size() == 3)
      {
        property.Name = std::string(tokens[2]);
        ok = scan::PlyValueType(tokens[1], property.Type);
      }
      if (!ok)
      {
        error = where + "expected 'property <type> <name>' or 'property list <integer type> " +
          "<type> <name>' with a known type";
        return false;
      }
      PlyElement& element = elements.back();
      property.IsCoordinate = element.Name == "vertex" && !property.IsList &&
        (property.Name == "x" || property.Name == "y" || property.Name == "z");
      property.IsFaceIndices = element.Name == "face" && property.IsList &&
        (property.Name == "vertex_indices" || property.Name == "vertex_index");
      if (property.IsFaceIndices && !PlyTypeIsInteger(property.Type))
      {
        error = where + "the face indices must have an integer type";
        return false;
      }
      for (const PlyProperty& earlier : element.Properties)
      {
        if (earlier.Name == property.Name)
        {
          error = where + "a second property " + Quote(property.Name) + " in element " +
            Quote(element.Name);
          return false;
        }
      }
      element.Properties.push_back(property);
    }
    else if (tokens[0] == "end_header")
    {
      ended = true;
    }
    else
    {
      error = where + "unexpected " + Quote(tokens[0]) + " in the PLY header";
      return false;
    }
  }
  if (!ended)
  {
    error = path + ": the PLY header has no 'end_header' (truncated file?)";
    return false;
  }
  if (encoding == PlyEncoding::None)
  {
    error = path + ": the PLY header has no 'format' line";
    return false;
  }
  return true;
}

// The numbers of vertices and faces; false when the vertices lack x, y and z or are missing.
bool PlyCounts(const std::vector<PlyElement>& elements, const std::string& path,
  long long& vertexCount, long long& faceCount, std::string& error)
{
  vertexCount = -1;
  faceCount = 0;
  const std::string* unknown = nullptr; // the first element other than vertex and face
  for (const PlyElement& element : elements)
  {
    if (element.Properties.empty() && element.Count > 0)
    {
      // (vtkPLY reads each of its nothing: 80 trillion of them keep it busy for days)
      error = path + ": the PLY element " + Quote(element.Name) + " has no properties";
      return false;
    }
    const bool known = element.Name == "vertex" || element.Name == "face";
    if (known && unknown)
    {
      // (vtkPLYReader then reads the vertices or faces from the other element's data)
      error = path + ": the PLY element " + Quote(*unknown) + " comes before the " + element.Name +
        " element; other elements must follow the vertices and faces";
      return false;
    }
    unknown = known || unknown ? unknown : &element.Name;
    if (element.Name == "vertex")
    {
      // each of x, y and z (vtkPLYReader reads a missing one through a null pointer); the
      // header has no property twice
      int seen = 0;
      for (const PlyProperty& property : element.Properties)
      {
        seen |= property.IsCoordinate ? 1 << (property.Name[0] - 'x') : 0;
      }
      if (seen != 7)
      {
        error = path + ": the PLY vertices need the properties x, y and z, each once";
        return false;
      }
      vertexCount = element.Count;
    }
    else if (element.Name == "face")
    {
      // vtkPLYReader reads faces without their indices (and crashes) when the list is missing
      const bool indexed = std::any_of(element.Properties.begin(), element.Properties.end(),
        [](const PlyProperty& property) { return property.IsFaceIndices; });
      if (!indexed)
      {
        error = path + ": the PLY faces need a list property 'vertex_indices' (or 'vertex_index')";
        return false;
      }
      faceCount = element.Count;
    }
  }
  if (vertexCount < 0)
  {
    error = path + ": the PLY file has no 'vertex' element";
    return false;
  }

  return true;
}

// An ASCII body, element by element: every value parses, coordinates are finite, face indices
// are vertices.
bool CheckPlyAsciiBody(LineCursor& cursor, const std::string& path,
  const std::vector<PlyElement>& elements, long long vertexCount, std::string& error)
{
  std::string_view line;
  std::vector<std::string_view> tokens;
  for (const PlyElement& element : elements)
  {
    for (long long item = 0; item < element.Count; ++item)
    {
      if (!NextLine(cursor, line))
      {
        error = path + ": truncated: the file ends at " + element.Name + " " +
          std::to_string(item) + " of " + std::to_string(element.Count);
        return false;
      }
      Split(line, tokens);
      const std::string where = AtLine(path, cursor.LineNumber);
      std::size_t t = 0;
      for (const PlyProperty& property : element.Properties)
      {
        long long listSize = 1;
        if (property.IsList)
        {
          if (t >= tokens.size() || !ParseInteger(tokens[t], listSize) || listSize < 0)
          {
            error = where + "expected the size of the list '" + property.Name + "'";
            return false;
          }
          ++t;
        }
        for (long long k = 0; k < listSize; ++k, ++t)
        {
          if (t >= tokens.size())
          {
            error = where + "too few values for a " + element.Name + " (" +
              std::to_string(tokens.size()) + ")";
            return false;
          }
          const bool isInteger = PlyTypeIsInteger(property.Type);
          double value = 0;
          long long index = 0;
          if (isInteger ? !ParseInteger(tokens[t], index) : !ParseNumber(tokens[t], value))
          {
            error =
              where + Quote(tokens[t]) + " is not a valid " + (isInteger ? "integer" : "number");
            return false;
          }
          if (isInteger)
          {
            value = static_cast<double>(index);
          }
          if (property.IsCoordinate && !std::isfinite(value))
          {
            error = where + "the coordinate " + Quote(tokens[t]) + " is not finite";
            return false;
          }
          if (property.IsFaceIndices && (index < 0 || index >= vertexCount))
          {
            error = where + "vertex index " + std::to_string(index) + " out of range (" +
              std::to_string(vertexCount) + " vertices)";
            return false;
          }
        }
      }
      if (t != tokens.size())
      {
        error = where + "expected " + std::to_string(t) + " values for a " + element.Name +
          ", found " + std::to_string(tokens.size());
        return false;
      }
    }
  }
  return true;
}

// A binary body (`position`: where it starts in `contents`), element by element: nothing is cut
// short, coordinates are finite, face indices are vertices.
bool CheckPlyBinaryBody(const std::string& contents, std::size_t position, bool bigEndian,
  const std::string& path, const std::vector<PlyElement>& elements, long long vertexCount,
  std::string& error)
{
  const auto* bytes = reinterpret_cast<const unsigned char*>(contents.data());
  const std::size_t size = contents.size();
  for (const PlyElement& element : elements)
  {
    for (long long item = 0; item < element.Count; ++item)
    {
      auto truncated = [&]() {
        error = path + ": truncated: the file ends inside " + element.Name + " " +
          std::to_string(item) + " of " + std::to_string(element.Count);
        return false;
      };
      for (const PlyProperty& property : element.Properties)
      {
        double listSize = 1;
        if (property.IsList)
        {
          const std::size_t countSize = scan::ValueSize(property.CountType);
          if (size - position < countSize)
          {
            return truncated();
          }
          listSize = ReadPlyBinaryValue(bytes + position, property.CountType, bigEndian);
          position += countSize;
          if (listSize < 0)
          {
            error = path + ": " + element.Name + " " + std::to_string(item) +
              " has a list of negative size";
            return false;
          }
        }
        const std::size_t valueSize = scan::ValueSize(property.Type);
        // listSize is below 2^32, so this does not overflow
        const double needed = listSize * static_cast<double>(valueSize);
        if (static_cast<double>(size - position) < needed)
        {
          return truncated();
        }
        if (property.IsCoordinate || property.IsFaceIndices)
        {
          for (long long k = 0; k < static_cast<long long>(listSize); ++k)
          {
            const double value =
              ReadPlyBinaryValue(bytes + position + k * valueSize, property.Type, bigEndian);
            if (property.IsCoordinate && !std::isfinite(value))
            {
              error = path + ": vertex " + std::to_string(item) + " has a coordinate that is " +
                "not finite";
              return false;
            }
            if (property.IsFaceIndices && (value < 0 || value >= static_cast<double>(vertexCount)))
            {
              error = path + ": face " + std::to_string(item) + " refers to vertex " +
                std::to_string(static_cast<long long>(value)) + " out of range (" +
                std::to_string(vertexCount) + " vertices)";
              return false;
            }
          }
        }
        position += static_cast<std::size_t>(needed);
      }
    }
  }
  return true;
}

} // namespace

// (vtkPLY's buffer is 4096 bytes, with room kept for its end)
constexpr std::size_t MaximumPlyLine = 4000;

bool CheckPlyFile(const std::string& contents, const std::string& path, long long& vertexCount,
  long long& faceCount, std::string& error, bool* ascii)
{
  LineCursor cursor{ contents };
  std::string_view line;
  if (!NextLine(cursor, line) || Trim(line) != "ply")
  {
    error = path + ": not a PLY file (it does not start with 'ply')";
    return false;
  }
  PlyEncoding encoding = PlyEncoding::None;
  std::vector<PlyElement> elements;
  if (!ParsePlyHeader(cursor, path, encoding, elements, error) ||
    !PlyCounts(elements, path, vertexCount, faceCount, error))
  {
    return false;
  }
  const auto& vertex = *std::find_if(elements.begin(), elements.end(),
    [](const PlyElement& element) { return element.Name == "vertex"; });
  const bool listed = std::any_of(vertex.Properties.begin(), vertex.Properties.end(),
    [](const PlyProperty& property) { return property.IsList; });
  if (encoding == PlyEncoding::Ascii && listed)
  {
    // (vtkPLY reads such a list past the end of what it stores the vertex in)
    error = path + ": a list property in the vertices of an ASCII PLY file is not read";
    return false;
  }
  // vtkPLY splits words at spaces and tabs only, and reads a line into a buffer of 4096 bytes:
  // another control character (a vertical tab) or a longer line would join or split words
  // there that this check reads otherwise
  if (ascii)
  {
    *ascii = encoding == PlyEncoding::Ascii;
  }
  const std::size_t text = encoding == PlyEncoding::Ascii ? contents.size() : cursor.Position;
  std::size_t lineStart = 0;
  for (std::size_t at = 0; at < text; ++at)
  {
    const auto c = static_cast<unsigned char>(contents[at]);
    const bool control = (c < 32 && c != '\t' && c != '\n' && c != '\r') || c == 127;
    if (control || at - lineStart >= MaximumPlyLine)
    {
      error = path + ": " +
        (control ? "a control character (code " + std::to_string(c) + ")"
                 : "a line longer than " + std::to_string(MaximumPlyLine) + " bytes") +
        " in the PLY " + (at < cursor.Position ? "header" : "text");
      return false;
    }
    lineStart = c == '\n' ? at + 1 : lineStart;
  }
  return encoding == PlyEncoding::Ascii
    ? CheckPlyAsciiBody(cursor, path, elements, vertexCount, error)
    : CheckPlyBinaryBody(contents, cursor.Position, encoding == PlyEncoding::Big, path, elements,
        vertexCount, error);
}

} // namespace pointdetail::io::detail
