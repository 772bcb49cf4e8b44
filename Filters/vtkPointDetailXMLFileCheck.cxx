#include "vtkPointDetailXMLFileCheck.h"

#include <vtkXMLDataElement.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <utility>
#include <vector>

namespace
{

double Attribute(vtkXMLDataElement* element, const char* name, double fallback)
{
  const char* text = element->GetAttribute(name);
  return text ? std::strtod(text, nullptr) : fallback;
}

bool Is(const char* text, const char* expected)
{
  return text && std::strcmp(text, expected) == 0;
}

std::string Damaged(vtkXMLDataElement* element, const std::string& what)
{
  return std::string("<") + element->GetName() + "> " + what + ": the file is damaged";
}

// The word types vtkXMLDataElement::GetWordTypeAttribute knows (VTK dereferences the missing
// array of any other)
bool KnownWordType(const char* type)
{
  static const char* const known[] = { "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16",
    "Int32", "UInt32", "Int64", "UInt64", "String", "Bit" };
  for (const char* name : known)
  {
    if (Is(type, name))
    {
      return true;
    }
  }
  return false;
}

// `element` and the elements in it: counts that are negative or stand for more values than
// `capacity`, arrays of an unknown type or without components. `tuples`: the tuples an array
// here has unless it says (a piece's points for point data, its cells for cell data).
std::string DeclaredTooMuch(vtkXMLDataElement* element, double capacity, double tuples)
{
  // (the values each unit of a count stands for: a point's three coordinates, a cell's offset)
  const std::pair<const char*, double> counts[] = { { "NumberOfPoints", 3.0 },
    { "NumberOfVerts", 1.0 }, { "NumberOfLines", 1.0 }, { "NumberOfStrips", 1.0 },
    { "NumberOfPolys", 1.0 }, { "NumberOfCells", 1.0 }, { "NumberOfTuples", 1.0 } };
  for (const auto& [name, values] : counts)
  {
    const double count = Attribute(element, name, 0.0);
    if (count < 0.0 || count * values > capacity)
    {
      return Damaged(element,
        std::string("declares ") + name + "=\"" + element->GetAttribute(name) + "\", " +
          (count < 0.0 ? "a negative count" : "more than a file of its size can hold"));
    }
  }
  const char* name = element->GetName();
  if (Is(name, "DataArray") || Is(name, "Array"))
  {
    const double components = Attribute(element, "NumberOfComponents", 1.0);
    const char* format = element->GetAttribute("format");
    if (!Is(format, "ascii") && !Is(format, "binary") && !Is(format, "appended"))
    {
      // (VTK reads an array of another format as inline binary: any bytes there)
      return Damaged(
        element, std::string("has the unknown format \"") + (format ? format : "") + "\"");
    }
    if (!KnownWordType(element->GetAttribute("type")))
    {
      const char* type = element->GetAttribute("type");
      return Damaged(element, std::string("has the unknown type \"") + (type ? type : "") + "\"");
    }
    const double perByte = Is(element->GetAttribute("type"), "Bit") ? 8.0 : 1.0;
    if (!(components >= 1.0) ||
      Attribute(element, "NumberOfTuples", tuples) * components > perByte * capacity)
    {
      return Damaged(element,
        components >= 1.0 ? "declares more values than a file of its size can hold"
                          : "declares fewer than one component");
    }
  }
  if (Is(name, "Piece"))
  {
    const double points = Attribute(element, "NumberOfPoints", 0.0);
    const double cells = Attribute(element, "NumberOfVerts", 0.0) +
      Attribute(element, "NumberOfLines", 0.0) + Attribute(element, "NumberOfStrips", 0.0) +
      Attribute(element, "NumberOfPolys", 0.0) + Attribute(element, "NumberOfCells", 0.0);
    for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
    {
      vtkXMLDataElement* part = element->GetNestedElement(i);
      const bool byPoint = Is(part->GetName(), "PointData") || Is(part->GetName(), "Points");
      const std::string message = DeclaredTooMuch(part, capacity,
        byPoint                             ? points
          : Is(part->GetName(), "CellData") ? cells
                                            : 0.0);
      if (!message.empty())
      {
        return message;
      }
    }
    return {};
  }
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    const std::string message = DeclaredTooMuch(element->GetNestedElement(i), capacity, tuples);
    if (!message.empty())
    {
      return message;
    }
  }
  return {};
}

int Base64Value(int c)
{
  if (c >= 'A' && c <= 'Z')
  {
    return c - 'A';
  }
  if (c >= 'a' && c <= 'z')
  {
    return c - 'a' + 26;
  }
  if (c >= '0' && c <= '9')
  {
    return c - '0' + 52;
  }
  return c == '+' ? 62 : c == '/' ? 63 : -1;
}

// How the binary data of the file is laid out: its header words and their encoding, and how
// much its compressor can shrink a block at most.
struct Layout
{
  int WordSize = 4; // header_type UInt32 (the default) or UInt64
  bool BigEndian = false;
  double Ratio = 1.0;
};

// `count` bytes from the current position of `file`: raw, or decoded from base64 (whitespace
// skipped). False when the file ends first or the base64 is broken.
bool ReadBytes(std::istream& file, bool base64, std::size_t count, std::vector<unsigned char>& out)
{
  out.clear();
  if (!base64)
  {
    out.resize(count);
    return count == 0 ||
      static_cast<bool>(
        file.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(count)));
  }
  int group[4];
  int filled = 0;
  int padding = 0; // '=' in the group: the header's own base64 ends there
  while (out.size() < count)
  {
    const int c = file.get();
    if (c == EOF)
    {
      return false;
    }
    if (std::isspace(c))
    {
      continue;
    }
    group[filled] = c == '=' && filled >= 2 ? 0 : Base64Value(c);
    padding += c == '=' ? 1 : 0;
    if (group[filled] < 0 || (padding > 0 && c != '='))
    {
      return false;
    }
    if (++filled == 4)
    {
      const unsigned bits = (unsigned(group[0]) << 18) | (unsigned(group[1]) << 12) |
        (unsigned(group[2]) << 6) | unsigned(group[3]);
      const unsigned char decoded[3] = { static_cast<unsigned char>(bits >> 16),
        static_cast<unsigned char>(bits >> 8), static_cast<unsigned char>(bits) };
      out.insert(out.end(), decoded, decoded + 3 - padding);
      if (padding > 0)
      {
        break;
      }
      filled = 0;
    }
  }
  if (out.size() < count)
  {
    return false;
  }
  out.resize(count);
  return true;
}

std::uint64_t Word(const unsigned char* bytes, const Layout& layout)
{
  std::uint64_t value = 0;
  for (int b = 0; b < layout.WordSize; ++b)
  {
    const int at = layout.BigEndian ? b : layout.WordSize - 1 - b;
    value = (value << 8) | bytes[at];
  }
  return value;
}

// The header of the compressed array whose data begins at `position`: [blocks, block size,
// last block size, stored size of each block]; empty message when it fits the file.
std::string CheckBlockHeader(std::istream& file, std::streamoff position, bool base64,
  const Layout& layout, double bytes, const char* name)
{
  const std::string which = std::string("the compressed array '") + (name ? name : "") + "'";
  file.clear();
  file.seekg(position);
  std::vector<unsigned char> words;
  const std::size_t ws = static_cast<std::size_t>(layout.WordSize);
  if (!file || !ReadBytes(file, base64, 3 * ws, words))
  {
    return which + " has no block header: the file ends first; the file is damaged";
  }
  const std::uint64_t blocks = Word(&words[0], layout);
  const std::uint64_t blockSize = Word(&words[ws], layout);
  const std::uint64_t lastSize = Word(&words[2 * ws], layout);
  // (VTK divides by the block size; with no blocks it takes a last one of lastSize bytes)
  if (blockSize == 0 || lastSize > blockSize || (blocks == 0 && lastSize != 0))
  {
    return which + " declares blocks of " + std::to_string(blockSize) + " bytes, the last of " +
      std::to_string(lastSize) + ": the file is damaged";
  }
  if (static_cast<double>(blocks) * static_cast<double>(ws) > bytes)
  {
    return which + " declares " + std::to_string(blocks) +
      " blocks, more than the file holds: the file is damaged";
  }
  file.clear();
  file.seekg(position);
  if (!ReadBytes(file, base64, (3 + blocks) * ws, words))
  {
    return which + "'s block header runs past the end of the file: the file is damaged";
  }
  double stored = 0.0;
  for (std::uint64_t b = 0; b < blocks; ++b)
  {
    const std::uint64_t size = Word(&words[(3 + b) * ws], layout);
    const std::uint64_t uncompressed = b + 1 == blocks && lastSize != 0 ? lastSize : blockSize;
    stored += static_cast<double>(size);
    // (the slack lets a tiny block of zeros compress as well as its compressor does it)
    if (stored > bytes ||
      static_cast<double>(uncompressed) > layout.Ratio * (static_cast<double>(size) + 1.0))
    {
      std::ostringstream message;
      message << which << " declares a block of " << uncompressed << " bytes stored in " << size
              << (stored > bytes ? ", beyond the end of the file"
                                 : ", more than compression can give")
              << ": the file is damaged";
      return message.str();
    }
  }
  return {};
}

// Where the inline data of `element` begins: after its start tag and the blanks that follow.
std::streamoff InlineDataPosition(std::istream& file, vtkXMLDataElement* element)
{
  file.clear();
  file.seekg(element->GetXMLByteIndex());
  int c = 0;
  while ((c = file.get()) != EOF && c != '>')
  {
  }
  while ((c = file.peek()) != EOF && std::isspace(c))
  {
    file.get();
  }
  return file ? static_cast<std::streamoff>(file.tellg()) : -1;
}

vtkXMLDataElement* Nested(vtkXMLDataElement* element, const char* name)
{
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    if (Is(element->GetNestedElement(i)->GetName(), name))
    {
      return element->GetNestedElement(i);
    }
  }
  return nullptr;
}

struct ArrayWalk
{
  std::istream& File;
  double Bytes;
  Layout Words;
  vtkTypeInt64 Appended;
  bool AppendedBase64;

  std::string Check(vtkXMLDataElement* element) const
  {
    if (Is(element->GetName(), "DataArray") || Is(element->GetName(), "Array"))
    {
      const char* format = element->GetAttribute("format");
      std::string error;
      if (Is(format, "binary"))
      {
        const std::streamoff at = InlineDataPosition(this->File, element);
        error = at < 0 ? "an inline array's data is missing: the file is damaged"
                       : CheckBlockHeader(this->File, at, true, this->Words, this->Bytes,
                           element->GetAttribute("Name"));
      }
      else if (Is(format, "appended"))
      {
        const double offset = Attribute(element, "offset", -1.0);
        if (this->Appended < 0 || !(offset >= 0.0) || offset > this->Bytes)
        {
          return "an appended array's offset is outside the appended data: the file is damaged";
        }
        error = CheckBlockHeader(this->File,
          static_cast<std::streamoff>(this->Appended) + static_cast<std::streamoff>(offset),
          this->AppendedBase64, this->Words, this->Bytes, element->GetAttribute("Name"));
      }
      if (!error.empty())
      {
        return error;
      }
    }
    for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
    {
      const std::string error = this->Check(element->GetNestedElement(i));
      if (!error.empty())
      {
        return error;
      }
    }
    return {};
  }
};

} // namespace

namespace vtkPointDetailXMLFileCheck
{

double MostCompression(const char* compressor)
{
  // (the largest ratio each of VTK's compressors reaches, on a block of zeros)
  if (!compressor)
  {
    return 1.0;
  }
  if (std::strcmp(compressor, "vtkLZ4DataCompressor") == 0)
  {
    return 256.0;
  }
  return std::strcmp(compressor, "vtkLZMADataCompressor") == 0 ? 8000.0 : 1032.0; // zlib's
}

std::string DeclaredCounts(vtkXMLDataElement* primary, double bytes, const char* compressor)
{
  return DeclaredTooMuch(primary, bytes * MostCompression(compressor), 0.0);
}

std::string CompressedBlocks(
  std::istream& file, double bytes, vtkXMLDataElement* root, vtkTypeInt64 appendedPosition)
{
  if (!root || !root->GetAttribute("compressor"))
  {
    return {};
  }
  Layout words;
  words.WordSize = Is(root->GetAttribute("header_type"), "UInt64") ? 8 : 4;
  words.BigEndian = Is(root->GetAttribute("byte_order"), "BigEndian");
  words.Ratio = MostCompression(root->GetAttribute("compressor"));
  vtkXMLDataElement* appended = Nested(root, "AppendedData");
  const bool base64 = !appended || !Is(appended->GetAttribute("encoding"), "raw");
  const ArrayWalk walk{ file, bytes, words, appended ? appendedPosition : -1, base64 };
  return walk.Check(root);
}

} // namespace vtkPointDetailXMLFileCheck
