// PointDetail application support: point set and mesh files (see PointSetIO.h).
//
// VTK's PLY and OBJ readers accept garbage silently and can crash on truncated or inconsistent
// files (vtkPLY asserts on a truncated ASCII body and reads past a bad header), so every file is
// checked here first: the PLY and OBJ checks walk the whole file without building anything, and
// the OFF and XYZ readers are our own. What any reader returns is then checked once more (cells
// must refer to existing points) before the caller sees it.
#include "PointSetIO.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <string_view>
#include <type_traits>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pointdetail::io
{
namespace
{

// ---------------------------------------------------------------------------------------------
// Small text utilities

std::string ToLower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string FileName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// ".ply" for "dir/a.b.PLY"; empty when the file name has no extension (".hidden" has none)
std::string Extension(const std::string& path)
{
  const std::string name = FileName(path);
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos || dot == 0)
  {
    return {};
  }
  return name.substr(dot);
}

std::string_view Trim(std::string_view text)
{
  const char* spaces = " \t\r\n\f\v";
  const auto first = text.find_first_not_of(spaces);
  if (first == std::string_view::npos)
  {
    return {};
  }
  const auto last = text.find_last_not_of(spaces);
  return text.substr(first, last - first + 1);
}

std::string Quote(std::string_view text)
{
  // long garbage (a binary file read as text) would swamp the message
  std::string shown(text.substr(0, 40));
  if (text.size() > 40)
  {
    shown += "...";
  }
  return "'" + shown + "'";
}

std::string SystemError()
{
  return std::strerror(errno);
}

std::string AtLine(const std::string& path, std::size_t line)
{
  return path + ":" + std::to_string(line) + ": ";
}

// Splits on white space (and on `extra` separators), appending to `tokens`.
void Split(std::string_view line, std::vector<std::string_view>& tokens, const char* extra = "")
{
  tokens.clear();
  std::size_t i = 0;
  auto isSeparator = [extra](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' ||
      (c != '\0' && std::strchr(extra, c) != nullptr);
  };
  while (i < line.size())
  {
    while (i < line.size() && isSeparator(line[i]))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !isSeparator(line[i]))
    {
      ++i;
    }
    if (i > start)
    {
      tokens.push_back(line.substr(start, i - start));
    }
  }
}

// Locale-independent (the editor's Qt may set a locale with decimal commas) and strict: the whole
// token must be the number.
bool ParseNumber(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last;
}

bool ParseFinite(std::string_view token, double& value)
{
  return ParseNumber(token, value) && std::isfinite(value);
}

bool ParseInteger(std::string_view token, long long& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last;
}

// Line-by-line walk over a file held in memory, counting lines for messages.
struct LineCursor
{
  std::string_view Text;
  std::size_t Position = 0;
  std::size_t LineNumber = 0;
};

bool NextLine(LineCursor& cursor, std::string_view& line)
{
  if (cursor.Position >= cursor.Text.size())
  {
    return false;
  }
  const auto end = cursor.Text.find('\n', cursor.Position);
  const std::size_t stop = end == std::string_view::npos ? cursor.Text.size() : end;
  line = cursor.Text.substr(cursor.Position, stop - cursor.Position);
  cursor.Position = end == std::string_view::npos ? cursor.Text.size() : end + 1;
  ++cursor.LineNumber;
  return true;
}

// The next line with something on it once a '#' comment is cut off, split into tokens.
bool NextSignificantLine(
  LineCursor& cursor, std::vector<std::string_view>& tokens, const char* extraSeparators = "")
{
  std::string_view line;
  while (NextLine(cursor, line))
  {
    const auto hash = line.find('#');
    if (hash != std::string_view::npos)
    {
      line = line.substr(0, hash);
    }
    Split(line, tokens, extraSeparators);
    if (!tokens.empty())
    {
      return true;
    }
  }
  return false;
}

bool ReadWholeFile(const std::string& path, std::string& contents, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open '" + path + "': " + SystemError();
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0)
  {
    error = "cannot read '" + path + "'";
    return false;
  }
  contents.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(contents.data(), size))
  {
    error = "cannot read '" + path + "': " + SystemError();
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// Catching VTK's messages instead of letting them go to the output window

// What VTK said while an algorithm ran.
struct VtkMessages
{
  std::string Errors;
  std::string Warnings;
  bool Failed = false; // the executive saw a request fail
};

void CollectVtkMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* messages = static_cast<VtkMessages*>(clientData);
  const char* text = static_cast<const char*>(callData);
  if (!messages || !text)
  {
    return;
  }
  // VTK prefixes "ERROR: In file, line N\nvtkClass (0x...): "; keep what follows
  std::string_view message(text);
  const auto start = message.find("): ");
  if (start != std::string_view::npos)
  {
    message = message.substr(start + 3);
  }
  message = Trim(message);
  // the executive's "Algorithm X returned failure for request: <dump>" says nothing more
  if (message.find("returned failure for request") != std::string_view::npos)
  {
    messages->Failed = true;
    return;
  }
  std::string& list = event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings;
  if (!message.empty())
  {
    list += (list.empty() ? "" : "; ") + std::string(message);
  }
}

// Collects the errors and warnings of an algorithm and of its executive.
vtkSmartPointer<vtkCallbackCommand> CatchMessages(vtkAlgorithm* algorithm, VtkMessages& messages)
{
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetCallback(CollectVtkMessage);
  callback->SetClientData(&messages);
  for (vtkObject* object :
    { static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive()) })
  {
    object->AddObserver(vtkCommand::ErrorEvent, callback);
    object->AddObserver(vtkCommand::WarningEvent, callback);
  }
  return callback;
}

// Warnings alone do not fail a read or write (vtkPLYReader warns "Could not open PLY file" and
// then fails its request), but they explain a failure.
bool Failed(const VtkMessages& messages, vtkAlgorithm* algorithm)
{
  return messages.Failed || !messages.Errors.empty() || algorithm->GetErrorCode() != 0;
}

std::string Describe(const VtkMessages& messages, const std::string& fallback)
{
  return !messages.Errors.empty() ? messages.Errors
    : !messages.Warnings.empty()  ? messages.Warnings
                                  : fallback;
}

// ---------------------------------------------------------------------------------------------
// Arrays by role

vtkDataArray* FindNormals(vtkPolyData* data)
{
  vtkPointData* pd = data->GetPointData();
  vtkDataArray* normals = pd->GetNormals();
  if (!normals)
  {
    normals = pd->GetArray("Normals");
  }
  if (normals &&
    (normals->GetNumberOfComponents() != 3 ||
      normals->GetNumberOfTuples() != data->GetNumberOfPoints()))
  {
    normals = nullptr;
  }
  return normals;
}

// An unsigned char RGB or RGBA point array: the scalars, else one with a colour's name.
vtkUnsignedCharArray* FindColors(vtkPolyData* data)
{
  vtkPointData* pd = data->GetPointData();
  auto isColor = [data](vtkDataArray* array) {
    auto* colors = vtkUnsignedCharArray::SafeDownCast(array);
    return colors &&
      (colors->GetNumberOfComponents() == 3 || colors->GetNumberOfComponents() == 4) &&
      colors->GetNumberOfTuples() == data->GetNumberOfPoints();
  };
  if (isColor(pd->GetScalars()))
  {
    return vtkUnsignedCharArray::SafeDownCast(pd->GetScalars());
  }
  for (const char* name : { "RGB", "RGBA", "Colors", "Color", "colors" })
  {
    if (isColor(pd->GetArray(name)))
    {
      return vtkUnsignedCharArray::SafeDownCast(pd->GetArray(name));
    }
  }
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// Checks of what a reader returns and of what is to be written

bool CheckCells(vtkCellArray* cells, const char* kind, vtkIdType numberOfPoints,
  const std::string& path, std::string& error)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return true;
  }
  if (!cells->IsValid())
  {
    error = path + ": the " + kind + " are inconsistent (bad offsets)";
    return false;
  }
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  if (connectivity->GetNumberOfTuples() == 0)
  {
    return true;
  }
  double range[2];
  connectivity->GetRange(range, 0);
  if (range[0] < 0 || range[1] >= static_cast<double>(numberOfPoints))
  {
    error = path + ": the " + kind + " refer to point " +
      std::to_string(static_cast<long long>(range[0] < 0 ? range[0] : range[1])) +
      ", but there are " + std::to_string(numberOfPoints) + " points";
    return false;
  }
  return true;
}

bool CheckReadData(vtkPolyData* data, const std::string& path, std::string& error)
{
  if (!data || !data->GetPoints() || data->GetNumberOfPoints() == 0)
  {
    error = path + ": the file contains no points";
    return false;
  }
  const vtkIdType n = data->GetNumberOfPoints();
  return CheckCells(data->GetVerts(), "vertex cells", n, path, error) &&
    CheckCells(data->GetLines(), "lines", n, path, error) &&
    CheckCells(data->GetPolys(), "polygons", n, path, error) &&
    CheckCells(data->GetStrips(), "triangle strips", n, path, error);
}

bool CheckWritableData(vtkPolyData* data, const std::string& path, std::string& error)
{
  if (!data)
  {
    error = path + ": no data to write";
    return false;
  }
  if (!data->GetPoints() || data->GetNumberOfPoints() == 0)
  {
    error = path + ": the data has no points to write";
    return false;
  }
  double p[3];
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      error = path + ": point " + std::to_string(i) +
        " has a coordinate that is not a finite number; nothing written";
      return false;
    }
  }
  return CheckCells(data->GetVerts(), "vertex cells", data->GetNumberOfPoints(), path, error) &&
    CheckCells(data->GetLines(), "lines", data->GetNumberOfPoints(), path, error) &&
    CheckCells(data->GetPolys(), "polygons", data->GetNumberOfPoints(), path, error) &&
    CheckCells(data->GetStrips(), "triangle strips", data->GetNumberOfPoints(), path, error);
}

// ---------------------------------------------------------------------------------------------
// PLY: a walk over the whole file checking the header and that the body matches it

enum class PlyType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

bool PlyTypeFromName(std::string_view name, PlyType& type)
{
  static const std::pair<const char*, PlyType> names[] = { { "char", PlyType::Int8 },
    { "int8", PlyType::Int8 }, { "uchar", PlyType::UInt8 }, { "uint8", PlyType::UInt8 },
    { "short", PlyType::Int16 }, { "int16", PlyType::Int16 }, { "ushort", PlyType::UInt16 },
    { "uint16", PlyType::UInt16 }, { "int", PlyType::Int32 }, { "int32", PlyType::Int32 },
    { "uint", PlyType::UInt32 }, { "uint32", PlyType::UInt32 }, { "float", PlyType::Float32 },
    { "float32", PlyType::Float32 }, { "double", PlyType::Float64 },
    { "float64", PlyType::Float64 } };
  for (const auto& [typeName, value] : names)
  {
    if (name == typeName)
    {
      type = value;
      return true;
    }
  }
  return false;
}

std::size_t PlyTypeSize(PlyType type)
{
  switch (type)
  {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

bool PlyTypeIsInteger(PlyType type)
{
  return type != PlyType::Float32 && type != PlyType::Float64;
}

double ReadPlyBinaryValue(const unsigned char* bytes, PlyType type, bool bigEndian)
{
  unsigned char buffer[8];
  const std::size_t size = PlyTypeSize(type);
  static const bool hostIsBig = [] {
    const std::uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 0;
  }();
  for (std::size_t i = 0; i < size; ++i)
  {
    buffer[i] = bigEndian != hostIsBig ? bytes[size - 1 - i] : bytes[i];
  }
  switch (type)
  {
    case PlyType::Int8:
    {
      std::int8_t v;
      std::memcpy(&v, buffer, 1);
      return v;
    }
    case PlyType::UInt8:
      return buffer[0];
    case PlyType::Int16:
    {
      std::int16_t v;
      std::memcpy(&v, buffer, 2);
      return v;
    }
    case PlyType::UInt16:
    {
      std::uint16_t v;
      std::memcpy(&v, buffer, 2);
      return v;
    }
    case PlyType::Int32:
    {
      std::int32_t v;
      std::memcpy(&v, buffer, 4);
      return v;
    }
    case PlyType::UInt32:
    {
      std::uint32_t v;
      std::memcpy(&v, buffer, 4);
      return v;
    }
    case PlyType::Float32:
    {
      float v;
      std::memcpy(&v, buffer, 4);
      return v;
    }
    case PlyType::Float64:
    {
      double v;
      std::memcpy(&v, buffer, 8);
      return v;
    }
  }
  return 0;
}

struct PlyProperty
{
  std::string Name;
  bool IsList = false;
  PlyType CountType = PlyType::UInt8;
  PlyType ValueType = PlyType::Float32;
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

// Checks the file vtkPLYReader will read; on success `vertexCount` and `faceCount` are the
// header's counts.
bool CheckPlyFile(const std::string& contents, const std::string& path, long long& vertexCount,
  long long& faceCount, std::string& error)
{
  LineCursor cursor{ contents };
  std::string_view line;
  std::vector<std::string_view> tokens;
  if (!NextLine(cursor, line) || Trim(line) != "ply")
  {
    error = path + ": not a PLY file (it does not start with 'ply')";
    return false;
  }
  enum class Encoding
  {
    None,
    Ascii,
    Little,
    Big
  } encoding = Encoding::None;
  std::vector<PlyElement> elements;
  bool ended = false;
  while (!ended && NextLine(cursor, line))
  {
    Split(line, tokens);
    const std::string where = AtLine(path, cursor.LineNumber);
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info")
    {
      continue;
    }
    if (tokens[0] == "format")
    {
      if (tokens.size() != 3 || tokens[2] != "1.0")
      {
        error = where + "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'";
        return false;
      }
      if (tokens[1] == "ascii")
      {
        encoding = Encoding::Ascii;
      }
      else if (tokens[1] == "binary_little_endian")
      {
        encoding = Encoding::Little;
      }
      else if (tokens[1] == "binary_big_endian")
      {
        encoding = Encoding::Big;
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
        ok = PlyTypeFromName(tokens[2], property.CountType) &&
          PlyTypeFromName(tokens[3], property.ValueType) && PlyTypeIsInteger(property.CountType);
      }
      else if (tokens.size() == 3)
      {
        property.Name = std::string(tokens[2]);
        ok = PlyTypeFromName(tokens[1], property.ValueType);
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
      if (property.IsFaceIndices && !PlyTypeIsInteger(property.ValueType))
      {
        error = where + "the face indices must have an integer type";
        return false;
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
  if (encoding == Encoding::None)
  {
    error = path + ": the PLY header has no 'format' line";
    return false;
  }
  vertexCount = -1;
  faceCount = 0;
  for (const PlyElement& element : elements)
  {
    if (element.Name == "vertex")
    {
      int coordinates = 0;
      for (const PlyProperty& property : element.Properties)
      {
        coordinates += property.IsCoordinate ? 1 : 0;
      }
      if (coordinates != 3)
      {
        error = path + ": the PLY vertices need the properties x, y and z";
        return false;
      }
      vertexCount = element.Count;
    }
    else if (element.Name == "face")
    {
      faceCount = element.Count;
    }
  }
  if (vertexCount < 0)
  {
    error = path + ": the PLY file has no 'vertex' element";
    return false;
  }

  // the body, element by element
  if (encoding == Encoding::Ascii)
  {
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
            const bool isInteger = PlyTypeIsInteger(property.ValueType);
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

  const bool bigEndian = encoding == Encoding::Big;
  const auto* bytes = reinterpret_cast<const unsigned char*>(contents.data());
  const std::size_t size = contents.size();
  std::size_t position = cursor.Position;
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
          const std::size_t countSize = PlyTypeSize(property.CountType);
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
        const std::size_t valueSize = PlyTypeSize(property.ValueType);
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
              ReadPlyBinaryValue(bytes + position + k * valueSize, property.ValueType, bigEndian);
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

// ---------------------------------------------------------------------------------------------
// OBJ: a walk over the whole file checking numbers and indices

// One face/line/point corner "v", "v/t", "v/t/n" or "v//n"; zero parts mean "absent".
bool ParseObjCorner(std::string_view token, long long parts[3])
{
  parts[0] = parts[1] = parts[2] = 0;
  for (int part = 0; part < 3; ++part)
  {
    const auto slash = token.find('/');
    const std::string_view text = token.substr(0, slash);
    if (!text.empty())
    {
      if (!ParseInteger(text, parts[part]) || parts[part] == 0)
      {
        return false;
      }
    }
    else if (part == 0)
    {
      return false;
    }
    if (slash == std::string_view::npos)
    {
      return true;
    }
    token.remove_prefix(slash + 1);
  }
  return false; // more than two slashes
}

// Also collects the coordinates of the 'v' statements into `vertices` (x, y, z, x, ...) if given.
bool CheckObjFile(const std::string& contents, const std::string& path, long long& vertexCount,
  std::string& error, std::vector<double>* vertices = nullptr)
{
  LineCursor cursor{ contents };
  std::string_view rawLine;
  std::string joined;
  std::vector<std::string_view> tokens;
  long long counts[3] = { 0, 0, 0 }; // v, vt, vn
  long long largest[3] = { 0, 0, 0 };
  std::size_t largestLine[3] = { 0, 0, 0 };
  const char* kinds[3] = { "vertex", "texture coordinate", "normal" };
  while (NextLine(cursor, rawLine))
  {
    const std::size_t lineNumber = cursor.LineNumber;
    std::string_view line = Trim(rawLine);
    // a trailing backslash continues the statement on the next line
    if (!line.empty() && line.back() == '\\')
    {
      joined.assign(line.substr(0, line.size() - 1));
      while (NextLine(cursor, rawLine))
      {
        const std::string_view next = Trim(rawLine);
        if (!next.empty() && next.back() == '\\')
        {
          joined.append(" ").append(next.substr(0, next.size() - 1));
          continue;
        }
        joined.append(" ").append(next);
        break;
      }
      line = joined;
    }
    const auto hash = line.find('#');
    if (hash != std::string_view::npos)
    {
      line = line.substr(0, hash);
    }
    Split(line, tokens);
    if (tokens.empty())
    {
      continue;
    }
    const std::string where = AtLine(path, lineNumber);
    const std::string_view keyword = tokens[0];
    const std::size_t values = tokens.size() - 1;
    if (keyword == "v" || keyword == "vn" || keyword == "vt")
    {
      const bool ok = keyword == "v" ? values >= 3
        : keyword == "vn"            ? values == 3
                                     : values >= 1 && values <= 3;
      if (!ok)
      {
        error = where + "wrong number of values for '" + std::string(keyword) + "' (" +
          std::to_string(values) + ")";
        return false;
      }
      for (std::size_t t = 1; t < tokens.size(); ++t)
      {
        double value;
        if (!ParseFinite(tokens[t], value))
        {
          error = where + Quote(tokens[t]) + " is not a finite number";
          return false;
        }
        if (vertices && keyword == "v" && t <= 3)
        {
          vertices->push_back(value);
        }
      }
      ++counts[keyword == "v" ? 0 : keyword == "vt" ? 1 : 2];
    }
    else if (keyword == "f" || keyword == "l" || keyword == "p")
    {
      const std::size_t needed = keyword == "f" ? 3 : keyword == "l" ? 2 : 1;
      if (values < needed)
      {
        error = where + "'" + std::string(keyword) + "' needs at least " + std::to_string(needed) +
          " vertices, found " + std::to_string(values);
        return false;
      }
      for (std::size_t t = 1; t < tokens.size(); ++t)
      {
        long long parts[3];
        if (!ParseObjCorner(tokens[t], parts))
        {
          error = where + Quote(tokens[t]) + " is not a valid vertex reference";
          return false;
        }
        for (int k = 0; k < 3; ++k)
        {
          if (parts[k] < 0 && -parts[k] > counts[k])
          {
            error = where + "relative " + kinds[k] + " index " + std::to_string(parts[k]) +
              " refers before the first " + kinds[k];
            return false;
          }
          if (parts[k] > largest[k])
          {
            largest[k] = parts[k];
            largestLine[k] = lineNumber;
          }
        }
      }
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if (largest[k] > counts[k])
    {
      error = AtLine(path, largestLine[k]) + kinds[k] + " index " + std::to_string(largest[k]) +
        " out of range (" + std::to_string(counts[k]) + " in the file)";
      return false;
    }
  }
  vertexCount = counts[0];
  return true;
}

// vtkOBJReader gives every face corner a point of its own when the file's texture coordinate
// or normal indices differ from its vertex indices (spot.obj: 2930 vertices become 17568
// points). A point set must keep the file's vertices: this maps the points back onto them by
// their coordinates and renumbers the cells. Each vertex takes the attributes of the first
// point on it, and its coordinates are the file's (in double). Returns nullptr when some point
// matches no vertex (then the reader's output is kept as it is).
vtkSmartPointer<vtkPolyData> RestoreObjVertices(
  vtkPolyData* split, const std::vector<double>& vertices)
{
  const vtkIdType numberOfVertices = static_cast<vtkIdType>(vertices.size() / 3);
  // compared in float: the reader stores split points as float
  auto key = [](const double* p) {
    return std::array<float, 3>{ { static_cast<float>(p[0]), static_cast<float>(p[1]),
      static_cast<float>(p[2]) } };
  };
  std::map<std::array<float, 3>, vtkIdType> byPosition;
  for (vtkIdType v = numberOfVertices - 1; v >= 0; --v)
  {
    // backwards, so that coincident vertices map to the first of them
    byPosition[key(vertices.data() + 3 * v)] = v;
  }
  const vtkIdType numberOfPoints = split->GetNumberOfPoints();
  std::vector<vtkIdType> vertexOf(static_cast<std::size_t>(numberOfPoints));
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    double p[3];
    split->GetPoint(i, p);
    const auto found = byPosition.find(key(p));
    if (found == byPosition.end())
    {
      return nullptr;
    }
    vertexOf[static_cast<std::size_t>(i)] = found->second;
  }

  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numberOfVertices);
  for (vtkIdType v = 0; v < numberOfVertices; ++v)
  {
    points->SetPoint(v, vertices.data() + 3 * v);
  }
  output->SetPoints(points);
  auto renumber = [&vertexOf](vtkCellArray* cells) {
    vtkNew<vtkCellArray> result;
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; cells && c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, cell);
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      {
        cell->SetId(k, vertexOf[static_cast<std::size_t>(cell->GetId(k))]);
      }
      result->InsertNextCell(cell);
    }
    return result;
  };
  output->SetVerts(renumber(split->GetVerts()));
  output->SetLines(renumber(split->GetLines()));
  output->SetPolys(renumber(split->GetPolys()));
  output->SetStrips(renumber(split->GetStrips()));
  output->GetCellData()->ShallowCopy(split->GetCellData());

  // the point arrays, first point on a vertex wins; vertices no face uses get zeros
  vtkPointData* from = split->GetPointData();
  vtkPointData* to = output->GetPointData();
  to->CopyAllocate(from, numberOfVertices);
  std::vector<bool> taken(static_cast<std::size_t>(numberOfVertices), false);
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    if (vtkDataArray* array = to->GetArray(a))
    {
      array->SetNumberOfTuples(numberOfVertices);
      array->Fill(0.0);
    }
  }
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    const vtkIdType v = vertexOf[static_cast<std::size_t>(i)];
    if (!taken[static_cast<std::size_t>(v)])
    {
      taken[static_cast<std::size_t>(v)] = true;
      to->CopyData(from, i, v);
    }
  }
  return output;
}

// ---------------------------------------------------------------------------------------------
// OFF (own reader and writer)

vtkSmartPointer<vtkPolyData> ReadOff(const std::string& path, std::string& error)
{
  std::string contents;
  if (!ReadWholeFile(path, contents, error))
  {
    return nullptr;
  }
  LineCursor cursor{ contents };
  std::vector<std::string_view> tokens;
  if (!NextSignificantLine(cursor, tokens))
  {
    error = path + ": empty file, expected an OFF header";
    return nullptr;
  }
  std::string where = AtLine(path, cursor.LineNumber);
  // [ST][C][N][4][n]OFF: texture coordinates, colours, normals, 4D, nD
  std::string_view keyword = tokens[0];
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
  {
    error =
      where + "expected an OFF header (OFF, NOFF, COFF, CNOFF, STOFF...), found " + Quote(keyword);
    return nullptr;
  }
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  bool hasTexture = false, hasColor = false, hasNormal = false;
  if (prefix.substr(0, 2) == "ST")
  {
    hasTexture = true;
    prefix.remove_prefix(2);
  }
  if (!prefix.empty() && prefix.front() == 'C')
  {
    hasColor = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && prefix.front() == 'N')
  {
    hasNormal = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty())
  {
    error = where + Quote(keyword) + " files are not supported (4D and nD OFF are not)";
    return nullptr;
  }
  std::vector<std::string_view> countTokens(tokens.begin() + 1, tokens.end());
  if (!countTokens.empty() && countTokens[0] == "BINARY")
  {
    error = where + "binary OFF files are not supported";
    return nullptr;
  }
  if (countTokens.empty())
  {
    if (!NextSignificantLine(cursor, tokens))
    {
      error = path + ": truncated: no vertex and face counts after the OFF header";
      return nullptr;
    }
    where = AtLine(path, cursor.LineNumber);
    countTokens = tokens;
  }
  long long numberOfVertices = -1, numberOfFaces = -1, numberOfEdges = 0;
  if (countTokens.size() < 2 || countTokens.size() > 3 ||
    !ParseInteger(countTokens[0], numberOfVertices) ||
    !ParseInteger(countTokens[1], numberOfFaces) ||
    (countTokens.size() == 3 && !ParseInteger(countTokens[2], numberOfEdges)) ||
    numberOfVertices < 0 || numberOfFaces < 0)
  {
    error = where + "expected the counts 'vertices faces [edges]'";
    return nullptr;
  }

  // a bogus count must not reserve gigabytes: each vertex takes at least 6 characters
  const auto reserve = [&contents](long long count) {
    return static_cast<vtkIdType>(std::min<long long>(count, contents.size() / 6 + 1));
  };
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->Allocate(reserve(numberOfVertices));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> texture;
  texture->SetName("TextureCoordinates");
  texture->SetNumberOfComponents(2);
  std::vector<unsigned char> colors;
  bool anyAlpha = false;

  const std::size_t base = 3 + (hasNormal ? 3 : 0);
  const std::size_t textureCount = hasTexture ? 2 : 0;
  for (long long i = 0; i < numberOfVertices; ++i)
  {
    if (!NextSignificantLine(cursor, tokens))
    {
      error = AtLine(path, cursor.LineNumber) + "unexpected end of file: expected " +
        std::to_string(numberOfVertices) + " vertices, found " + std::to_string(i);
      return nullptr;
    }
    where = AtLine(path, cursor.LineNumber);
    const std::size_t colorCount =
      tokens.size() >= base + textureCount ? tokens.size() - base - textureCount : 0;
    const bool countOk = tokens.size() >= base + textureCount &&
      (hasColor ? colorCount == 3 || colorCount == 4 : colorCount == 0);
    if (!countOk)
    {
      error = where + "a vertex of a " + std::string(keyword) + " file needs " +
        std::to_string(base + textureCount) +
        (hasColor ? " numbers plus 3 or 4 colour values" : " numbers") + ", found " +
        std::to_string(tokens.size());
      return nullptr;
    }
    double values[12];
    for (std::size_t t = 0; t < tokens.size(); ++t)
    {
      if (!ParseFinite(tokens[t], values[t]))
      {
        error = where + Quote(tokens[t]) + " is not a finite number";
        return nullptr;
      }
    }
    points->InsertNextPoint(values);
    if (hasNormal)
    {
      normals->InsertNextTuple(values + 3);
    }
    if (hasColor)
    {
      // integers are 0..255, numbers with a point 0..1 (Geomview writes floats, others bytes)
      bool fractional = false;
      for (std::size_t c = 0; c < colorCount; ++c)
      {
        fractional |= tokens[base + c].find_first_of(".eE") != std::string_view::npos;
      }
      unsigned char rgba[4] = { 0, 0, 0, 255 };
      for (std::size_t c = 0; c < colorCount; ++c)
      {
        const double v = values[base + c] * (fractional ? 255.0 : 1.0);
        rgba[c] = static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
      }
      anyAlpha |= colorCount == 4;
      colors.insert(colors.end(), rgba, rgba + 4);
    }
    if (hasTexture)
    {
      texture->InsertNextTuple(values + base + colorCount);
    }
  }

  vtkNew<vtkCellArray> verts, lines, polys;
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < numberOfFaces; ++f)
  {
    if (!NextSignificantLine(cursor, tokens))
    {
      error = AtLine(path, cursor.LineNumber) + "unexpected end of file: expected " +
        std::to_string(numberOfFaces) + " faces, found " + std::to_string(f);
      return nullptr;
    }
    where = AtLine(path, cursor.LineNumber);
    long long size;
    if (!ParseInteger(tokens[0], size) || size < 1)
    {
      error = where + "a face must start with its number of vertices, found " + Quote(tokens[0]);
      return nullptr;
    }
    if (tokens.size() < static_cast<std::size_t>(size) + 1 ||
      tokens.size() > static_cast<std::size_t>(size) + 5)
    {
      error = where + "a face of " + std::to_string(size) + " vertices needs " +
        std::to_string(size) + " indices (and at most a colour), found " +
        std::to_string(tokens.size() - 1) + " values";
      return nullptr;
    }
    ids.resize(static_cast<std::size_t>(size));
    for (long long k = 0; k < size; ++k)
    {
      long long index;
      if (!ParseInteger(tokens[k + 1], index))
      {
        error = where + Quote(tokens[k + 1]) + " is not a vertex index";
        return nullptr;
      }
      if (index < 0 || index >= numberOfVertices)
      {
        error = where + "vertex index " + std::to_string(index) + " out of range (" +
          std::to_string(numberOfVertices) + " vertices)";
        return nullptr;
      }
      ids[k] = static_cast<vtkIdType>(index);
    }
    for (std::size_t t = static_cast<std::size_t>(size) + 1; t < tokens.size(); ++t)
    {
      double ignored; // face colours are not kept
      if (!ParseNumber(tokens[t], ignored))
      {
        error = where + Quote(tokens[t]) + " is not a number";
        return nullptr;
      }
    }
    vtkCellArray* target = size >= 3 ? polys.Get() : size == 2 ? lines.Get() : verts.Get();
    target->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }

  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetLines(lines);
  output->SetPolys(polys);
  if (hasNormal)
  {
    output->GetPointData()->SetNormals(normals);
  }
  if (hasTexture)
  {
    output->GetPointData()->SetTCoords(texture);
  }
  if (hasColor)
  {
    vtkNew<vtkUnsignedCharArray> colorArray;
    const int components = anyAlpha ? 4 : 3;
    colorArray->SetName(anyAlpha ? "RGBA" : "RGB");
    colorArray->SetNumberOfComponents(components);
    colorArray->SetNumberOfTuples(points->GetNumberOfPoints());
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      for (int c = 0; c < components; ++c)
      {
        colorArray->SetTypedComponent(i, c, colors[4 * i + c]);
      }
    }
    output->GetPointData()->SetScalars(colorArray);
  }
  return output;
}

// ---------------------------------------------------------------------------------------------
// Text output shared by the OFF and XYZ writers

// Shortest text that reads back to the same value. Normals (float arrays) are printed as float,
// "0.1" rather than a 17-digit expansion, as they are read back into float. Points are always
// printed as double: they are read back as double, and a float's shortest text can be off by
// half a float step (3e-5 at 1000).
void AppendNumber(std::string& out, double value, bool asFloat)
{
  char buffer[64];
  const auto result = asFloat
    ? std::to_chars(buffer, buffer + sizeof(buffer), static_cast<float>(value))
    : std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

// Writes the buffer once it holds a block (or when forced); FILE* rather than ofstream so that
// errno says what went wrong.
bool WriteBlock(
  std::FILE* file, std::string& buffer, bool force, const std::string& path, std::string& error)
{
  if (buffer.empty() || (!force && buffer.size() < (1u << 20)))
  {
    return true;
  }
  if (std::fwrite(buffer.data(), 1, buffer.size(), file) != buffer.size())
  {
    error = "cannot write '" + path + "': " + SystemError();
    return false;
  }
  buffer.clear();
  return true;
}

bool WriteTextFile(const std::string& temporaryPath, const std::string& path,
  const std::function<bool(std::string& buffer, const std::function<bool()>& flush)>& produce,
  std::string& error)
{
  std::FILE* file = std::fopen(temporaryPath.c_str(), "wb");
  if (!file)
  {
    error = "cannot write '" + path + "': " + SystemError();
    return false;
  }
  std::string buffer;
  bool ok = produce(buffer, [&]() { return WriteBlock(file, buffer, false, path, error); }) &&
    WriteBlock(file, buffer, true, path, error);
  if (ok && std::fflush(file) != 0)
  {
    error = "cannot write '" + path + "': " + SystemError();
    ok = false;
  }
  if (std::fclose(file) != 0 && ok)
  {
    error = "cannot write '" + path + "': " + SystemError();
    ok = false;
  }
  return ok;
}

bool WriteOff(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  vtkDataArray* normals = FindNormals(data);
  vtkUnsignedCharArray* colors = FindColors(data);
  const bool normalsAreFloat = normals && normals->GetDataType() == VTK_FLOAT;

  // polygons, and triangle strips as triangles (OFF has no strips)
  std::vector<std::vector<vtkIdType>> strips;
  vtkNew<vtkIdList> cell;
  vtkCellArray* stripCells = data->GetStrips();
  for (vtkIdType s = 0; stripCells && s < stripCells->GetNumberOfCells(); ++s)
  {
    stripCells->GetCellAtId(s, cell);
    for (vtkIdType k = 0; k + 2 < cell->GetNumberOfIds(); ++k)
    {
      // every other triangle of a strip is reversed to keep the orientation
      if (k % 2 == 0)
      {
        strips.push_back({ cell->GetId(k), cell->GetId(k + 1), cell->GetId(k + 2) });
      }
      else
      {
        strips.push_back({ cell->GetId(k + 1), cell->GetId(k), cell->GetId(k + 2) });
      }
    }
  }
  vtkCellArray* polys = data->GetPolys();
  const vtkIdType numberOfPolys = polys ? polys->GetNumberOfCells() : 0;

  return WriteTextFile(
    temporaryPath, path,
    [&](std::string& out, const std::function<bool()>& flush) {
      out += colors ? "C" : "";
      out += normals ? "NOFF\n" : "OFF\n";
      out += std::to_string(data->GetNumberOfPoints()) + " " +
        std::to_string(numberOfPolys + static_cast<vtkIdType>(strips.size())) + " 0\n";
      double p[3], n[3];
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        data->GetPoint(i, p);
        AppendNumber(out, p[0], false);
        out += ' ';
        AppendNumber(out, p[1], false);
        out += ' ';
        AppendNumber(out, p[2], false);
        if (normals)
        {
          normals->GetTuple(i, n);
          for (double v : n)
          {
            out += ' ';
            AppendNumber(out, v, normalsAreFloat);
          }
        }
        if (colors)
        {
          for (int c = 0; c < colors->GetNumberOfComponents(); ++c)
          {
            out += ' ';
            out += std::to_string(colors->GetTypedComponent(i, c));
          }
        }
        out += '\n';
        if (!flush())
        {
          return false;
        }
      }
      for (vtkIdType f = 0; f < numberOfPolys; ++f)
      {
        polys->GetCellAtId(f, cell);
        out += std::to_string(cell->GetNumberOfIds());
        for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
        {
          out += ' ';
          out += std::to_string(cell->GetId(k));
        }
        out += '\n';
        if (!flush())
        {
          return false;
        }
      }
      for (const auto& triangle : strips)
      {
        out += "3 " + std::to_string(triangle[0]) + " " + std::to_string(triangle[1]) + " " +
          std::to_string(triangle[2]) + "\n";
      }
      return true;
    },
    error);
}

// ---------------------------------------------------------------------------------------------
// XYZ (own reader and writer)

vtkSmartPointer<vtkPolyData> ReadXyz(const std::string& path, std::string& error)
{
  std::string contents;
  if (!ReadWholeFile(path, contents, error))
  {
    return nullptr;
  }
  LineCursor cursor{ contents };
  std::vector<std::string_view> tokens;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  std::size_t columns = 0;
  std::size_t firstLine = 0;
  // commas too, for files exported as "x, y, z"
  while (NextSignificantLine(cursor, tokens, ","))
  {
    const std::string where = AtLine(path, cursor.LineNumber);
    if (columns == 0)
    {
      if (tokens.size() != 3 && tokens.size() != 6)
      {
        error = where + "expected 'x y z' or 'x y z nx ny nz', found " +
          std::to_string(tokens.size()) + " values";
        return nullptr;
      }
      columns = tokens.size();
      firstLine = cursor.LineNumber;
    }
    else if (tokens.size() != columns)
    {
      error = where + "expected " + std::to_string(columns) + " values like line " +
        std::to_string(firstLine) + ", found " + std::to_string(tokens.size());
      return nullptr;
    }
    double values[6];
    for (std::size_t t = 0; t < columns; ++t)
    {
      if (!ParseFinite(tokens[t], values[t]))
      {
        error = where + Quote(tokens[t]) + " is not a finite number";
        return nullptr;
      }
    }
    points->InsertNextPoint(values);
    if (columns == 6)
    {
      normals->InsertNextTuple(values + 3);
    }
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  if (columns == 6)
  {
    output->GetPointData()->SetNormals(normals);
  }
  return output;
}

bool WriteXyz(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  vtkDataArray* normals = FindNormals(data);
  const bool normalsAreFloat = normals && normals->GetDataType() == VTK_FLOAT;
  return WriteTextFile(
    temporaryPath, path,
    [&](std::string& out, const std::function<bool()>& flush) {
      double p[3], n[3];
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        data->GetPoint(i, p);
        AppendNumber(out, p[0], false);
        out += ' ';
        AppendNumber(out, p[1], false);
        out += ' ';
        AppendNumber(out, p[2], false);
        if (normals)
        {
          normals->GetTuple(i, n);
          for (double v : n)
          {
            out += ' ';
            AppendNumber(out, v, normalsAreFloat);
          }
        }
        out += '\n';
        if (!flush())
        {
          return false;
        }
      }
      return true;
    },
    error);
}

// ---------------------------------------------------------------------------------------------
// The VTK readers and writers

template <typename Reader>
vtkSmartPointer<vtkPolyData> RunVtkReader(const std::string& path, std::string& error)
{
  VtkMessages messages;
  vtkNew<Reader> reader;
  auto catcher = CatchMessages(reader, messages);
  if constexpr (std::is_base_of_v<vtkXMLReader, Reader>)
  {
    // the XML parser reports syntax errors itself, not through the reader
    reader->SetParserErrorObserver(catcher);
    reader->SetReaderErrorObserver(catcher);
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  if (Failed(messages, reader))
  {
    error = path + ": " + Describe(messages, "the reader failed");
    return nullptr;
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(reader->GetOutput());
  return output;
}

// A shallow copy whose normals are set as the normals attribute, which the writers look for.
vtkSmartPointer<vtkPolyData> WithNormalsAttribute(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(data);
  if (vtkDataArray* normals = FindNormals(data))
  {
    copy->GetPointData()->SetNormals(normals);
  }
  return copy;
}

template <typename Writer>
bool RunVtkWriter(Writer* writer, vtkPolyData* data, const std::string& path, std::string& error)
{
  VtkMessages messages;
  auto catcher = CatchMessages(writer, messages);
  writer->SetInputData(data);
  if (writer->Write() != 1 || Failed(messages, writer))
  {
    error = "cannot write '" + path + "': " + Describe(messages, SystemError());
    return false;
  }
  return true;
}

bool WritePly(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  auto copy = WithNormalsAttribute(data);
  vtkNew<vtkPLYWriter> writer;
  writer->SetFileName(temporaryPath.c_str());
  writer->SetFileTypeToBinary();
  if (vtkUnsignedCharArray* colors = FindColors(data))
  {
    if (!colors->GetName() || !*colors->GetName())
    {
      // the writer finds its colours by name
      auto named = vtkSmartPointer<vtkUnsignedCharArray>::New();
      named->ShallowCopy(colors);
      named->SetName(colors->GetNumberOfComponents() == 4 ? "RGBA" : "RGB");
      copy->GetPointData()->AddArray(named);
      colors = named;
    }
    writer->SetColorModeToDefault();
    writer->SetArrayName(colors->GetName());
    writer->SetEnableAlpha(colors->GetNumberOfComponents() == 4);
  }
  else
  {
    writer->SetColorModeToOff();
  }
  if (!RunVtkWriter(writer.Get(), copy, path, error))
  {
    return false;
  }
  // vtkPLY does not check its fwrite calls: read the file back to catch a short write
  std::string contents;
  long long vertices = 0, faces = 0;
  if (!ReadWholeFile(temporaryPath, contents, error) ||
    !CheckPlyFile(contents, path, vertices, faces, error) || vertices != data->GetNumberOfPoints())
  {
    error = "cannot write '" + path + "': the file written is incomplete" +
      (error.empty() ? std::string() : " (" + error + ")");
    return false;
  }
  return true;
}

bool WriteObj(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  auto copy = WithNormalsAttribute(data);
  vtkNew<vtkOBJWriter> writer;
  writer->SetFileName(temporaryPath.c_str());
  if (!RunVtkWriter(writer.Get(), copy, path, error))
  {
    return false;
  }
  // the OBJ writer does not report a short write either
  std::string contents;
  long long vertices = 0;
  if (!ReadWholeFile(temporaryPath, contents, error) ||
    !CheckObjFile(contents, path, vertices, error) || vertices != data->GetNumberOfPoints())
  {
    error = "cannot write '" + path + "': the file written is incomplete" +
      (error.empty() ? std::string() : " (" + error + ")");
    return false;
  }
  return true;
}

bool WriteVtp(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(temporaryPath.c_str());
  writer->SetDataModeToAppended();
  // the XML writer checks its stream and reports a short write itself
  return RunVtkWriter(writer.Get(), data, path, error);
}

} // namespace

// -----------------------------------------------------------------------------------------------
// Public functions

FileFormat FormatFromPath(const std::string& path)
{
  const std::string extension = ToLower(Extension(path));
  if (extension == ".ply")
  {
    return FileFormat::PLY;
  }
  if (extension == ".obj")
  {
    return FileFormat::OBJ;
  }
  if (extension == ".off")
  {
    return FileFormat::OFF;
  }
  if (extension == ".xyz")
  {
    return FileFormat::XYZ;
  }
  if (extension == ".vtp")
  {
    return FileFormat::VTP;
  }
  return FileFormat::Unknown;
}

std::vector<std::string> SupportedExtensions()
{
  return { ".ply", ".obj", ".off", ".xyz", ".vtp" };
}

namespace
{
std::string UnknownExtensionMessage(const std::string& path)
{
  const std::string extension = Extension(path);
  std::string known;
  for (const std::string& e : SupportedExtensions())
  {
    known += (known.empty() ? "" : ", ") + e;
  }
  return path + ": " +
    (extension.empty() ? std::string("no file extension")
                       : "unknown file extension " + Quote(extension)) +
    " (known: " + known + ")";
}
} // namespace

void AddVertexCellsIfNone(vtkPolyData* data)
{
  if (!data || data->GetNumberOfCells() > 0 || data->GetNumberOfPoints() == 0)
  {
    return;
  }
  const vtkIdType n = data->GetNumberOfPoints();
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  data->SetVerts(verts);
}

vtkSmartPointer<vtkPolyData> ReadPointSet(const std::string& path, std::string& error)
{
  error.clear();
  const FileFormat format = FormatFromPath(path);
  if (format == FileFormat::Unknown)
  {
    error = UnknownExtensionMessage(path);
    return nullptr;
  }
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
  {
    error =
      path + ": " + (errno == ENOENT ? std::string("the file does not exist") : SystemError());
    return nullptr;
  }
  if (!S_ISREG(info.st_mode))
  {
    error = path + ": not a regular file";
    return nullptr;
  }

  vtkSmartPointer<vtkPolyData> output;
  switch (format)
  {
    case FileFormat::PLY:
    {
      std::string contents;
      long long vertices = 0, faces = 0;
      if (!ReadWholeFile(path, contents, error) ||
        !CheckPlyFile(contents, path, vertices, faces, error))
      {
        return nullptr;
      }
      contents = std::string(); // the reader reads the file again
      output = RunVtkReader<vtkPLYReader>(path, error);
      break;
    }
    case FileFormat::OBJ:
    {
      std::string contents;
      long long vertices = 0;
      std::vector<double> coordinates;
      if (!ReadWholeFile(path, contents, error) ||
        !CheckObjFile(contents, path, vertices, error, &coordinates))
      {
        return nullptr;
      }
      contents = std::string(); // the reader reads the file again
      output = RunVtkReader<vtkOBJReader>(path, error);
      if (output && output->GetNumberOfPoints() != vertices)
      {
        if (auto restored = RestoreObjVertices(output, coordinates))
        {
          output = restored;
        }
      }
      break;
    }
    case FileFormat::OFF:
      output = ReadOff(path, error);
      break;
    case FileFormat::XYZ:
      output = ReadXyz(path, error);
      break;
    case FileFormat::VTP:
      output = RunVtkReader<vtkXMLPolyDataReader>(path, error);
      break;
    case FileFormat::Unknown:
      break;
  }
  if (!output || !CheckReadData(output, path, error))
  {
    return nullptr;
  }
  AddVertexCellsIfNone(output);
  return output;
}

bool WritePointSet(vtkPolyData* data, const std::string& path, std::string& error)
{
  error.clear();
  const FileFormat format = FormatFromPath(path);
  if (format == FileFormat::Unknown)
  {
    error = UnknownExtensionMessage(path);
    return false;
  }
  if (!CheckWritableData(data, path, error))
  {
    return false;
  }
  return ReplaceFileSafely(
    path,
    [&](const std::string& temporaryPath, std::string& writeError) {
      switch (format)
      {
        case FileFormat::PLY:
          return WritePly(data, temporaryPath, path, writeError);
        case FileFormat::OBJ:
          return WriteObj(data, temporaryPath, path, writeError);
        case FileFormat::OFF:
          return WriteOff(data, temporaryPath, path, writeError);
        case FileFormat::XYZ:
          return WriteXyz(data, temporaryPath, path, writeError);
        case FileFormat::VTP:
          return WriteVtp(data, temporaryPath, path, writeError);
        case FileFormat::Unknown:
          break;
      }
      return false;
    },
    error);
}

bool ReplaceFileSafely(const std::string& path,
  const std::function<bool(const std::string& temporaryPath, std::string& error)>& writeTemporary,
  std::string& error)
{
  error.clear();
  if (path.empty())
  {
    error = "no file name given";
    return false;
  }
  // replace the file a symbolic link points to, not the link
  std::string target = path;
  struct stat info;
  if (lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode))
  {
    if (char* resolved = realpath(path.c_str(), nullptr))
    {
      target = resolved;
      std::free(resolved);
    }
  }
  bool exists = false;
  mode_t mode = 0;
  if (stat(target.c_str(), &info) == 0)
  {
    if (!S_ISREG(info.st_mode))
    {
      error = path + ": exists and is not a regular file; not replaced";
      return false;
    }
    exists = true;
    mode = info.st_mode & 07777;
  }

  const auto slash = target.find_last_of('/');
  const std::string directory =
    slash == std::string::npos ? "." : (slash == 0 ? "/" : target.substr(0, slash));
  const std::string name = FileName(target);
  static std::atomic<unsigned> counter{ 0 };
  std::string temporaryPath;
  for (int attempt = 0;; ++attempt)
  {
    // hidden, unique to this process, and ending in the target's extension in lower case:
    // vtkPLYWriter appends ".ply" to a name that does not end in ".ply"
    temporaryPath = directory + "/." + name + ".tmp-" + std::to_string(getpid()) + "-" +
      std::to_string(counter++) + ToLower(Extension(target));
    const int fd = open(temporaryPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0)
    {
      close(fd);
      break;
    }
    if (errno != EEXIST || attempt >= 100)
    {
      error = path + ": cannot create a temporary file in '" + directory + "': " + SystemError();
      return false;
    }
  }
  if (exists)
  {
    chmod(temporaryPath.c_str(), mode); // best effort: a failure only changes the permissions
  }

  std::string writeError;
  bool ok = false;
  try
  {
    ok = writeTemporary(temporaryPath, writeError);
  }
  catch (const std::exception& exception)
  {
    writeError = std::string("cannot write '") + path + "': " + exception.what();
  }
  if (!ok)
  {
    unlink(temporaryPath.c_str());
    error = writeError.empty() ? "cannot write '" + path + "'" : writeError;
    return false;
  }
  // on disk before the rename, so that a crash leaves the old file or the complete new one
  const int fd = open(temporaryPath.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || fsync(fd) != 0)
  {
    error = "cannot write '" + path + "': " + SystemError();
    if (fd >= 0)
    {
      close(fd);
    }
    unlink(temporaryPath.c_str());
    return false;
  }
  close(fd);
  if (rename(temporaryPath.c_str(), target.c_str()) != 0)
  {
    error = "cannot replace '" + path + "': " + SystemError();
    unlink(temporaryPath.c_str());
    return false;
  }
  const int directoryFd = open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directoryFd >= 0)
  {
    fsync(directoryFd); // best effort: makes the rename itself durable
    close(directoryFd);
  }
  return true;
}

} // namespace pointdetail::io
