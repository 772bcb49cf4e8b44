#include "ObjFile.h"

#include "BinaryFile.h"
#include "Error.h"
#include "TextLines.h"

#include <algorithm>
#include <cmath>

namespace pointdetail::scan
{

namespace
{
// What the file gives before the faces are known for its vertices.
struct ObjContents
{
  std::vector<float> Normals;         // 3 a normal
  std::vector<float> Texture;         // 2 a coordinate
  std::vector<double> Colors;         // 3 a vertex, 0 to 1
  std::vector<std::int64_t> Normal;   // a vertex's normal (-1: none yet)
  std::vector<std::int64_t> TexCoord; // a vertex's texture coordinate (-1: none yet)
};

std::vector<double> Numbers(
  const std::vector<std::string_view>& f, std::size_t least, std::size_t most, LineReader& lines)
{
  if (f.size() - 1 < least || f.size() - 1 > most)
  {
    lines.Fail("'" + std::string(f[0]) + "' with " + std::to_string(f.size() - 1) + " values");
  }
  std::vector<double> v(f.size() - 1);
  for (std::size_t k = 1; k < f.size(); ++k)
  {
    if (!ParseNumber(f[k], v[k - 1]) || !std::isfinite(v[k - 1]))
      lines.Fail("'" + std::string(f[k]) + "' is not a finite number");
  }
  return v;
}

// Index `text` (1-based, or negative from the end) of `count` read so far, 0-based.
std::int64_t IndexOf(std::string_view text, std::size_t count, const char* what, LineReader& lines)
{
  std::int64_t index = 0;
  if (!ParseInteger(text, index) || index == 0)
  {
    lines.Fail("'" + std::string(text) + "' is not an index of " + what);
  }
  const std::int64_t n = static_cast<std::int64_t>(count);
  const std::int64_t at = index > 0 ? index - 1 : n + index;
  if (at < 0 || at >= n)
  {
    lines.Fail("the " + std::string(what) + " " + std::string(text) + " is not among the " +
      std::to_string(n) + " read so far");
  }
  return at;
}

// One corner "v[/vt][/vn]": its vertex; the vertex takes the corner's normal and coordinates
// when it has none yet.
std::int64_t Corner(
  std::string_view corner, PointTable& table, ObjContents& contents, LineReader& lines)
{
  // v, v/vt, v//vn or v/vt/vn
  const std::size_t first = corner.find('/');
  const std::size_t second = first == std::string_view::npos ? first : corner.find('/', first + 1);
  const std::string_view vertex = corner.substr(0, first);
  const std::string_view texture = first == std::string_view::npos
    ? std::string_view()
    : corner.substr(first + 1, second == std::string_view::npos ? second : second - first - 1);
  const std::string_view normal =
    second == std::string_view::npos ? std::string_view() : corner.substr(second + 1);
  const std::int64_t v = IndexOf(vertex, table.Size(), "vertex", lines);
  const std::size_t at = static_cast<std::size_t>(v);
  if (!texture.empty() && contents.TexCoord[at] < 0)
  {
    contents.TexCoord[at] =
      IndexOf(texture, contents.Texture.size() / 2, "texture coordinate", lines);
  }
  if (!normal.empty() && contents.Normal[at] < 0)
  {
    contents.Normal[at] = IndexOf(normal, contents.Normals.size() / 3, "normal", lines);
  }
  return v;
}

// Column `name` of `components` floats for the vertices `index` gives a tuple of `values` (none
// when it gives none)
void AddIndexedColumn(PointTable& table, const char* name, int components,
  const std::vector<float>& values, const std::vector<std::int64_t>& index)
{
  const std::size_t n = table.Size();
  if (std::none_of(index.begin(), index.begin() + static_cast<std::ptrdiff_t>(n),
        [](std::int64_t k) { return k >= 0; }))
  {
    return;
  }
  PointColumn& column = table.AddColumn(name, ValueType::Float32, components);
  const std::size_t size = static_cast<std::size_t>(components);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < size && index[i] >= 0; ++c)
      column.SetValue(
        i, static_cast<int>(c), values[size * static_cast<std::size_t>(index[i]) + c]);
}

// The normals, texture coordinates and colours of the vertices as columns (of those there are).
void AddVertexColumns(const ObjContents& contents, PointTable& table)
{
  AddIndexedColumn(table, "Normals", 3, contents.Normals, contents.Normal);
  AddIndexedColumn(table, "TextureCoordinates", 2, contents.Texture, contents.TexCoord);
  const std::size_t n = table.Size();
  if (contents.Colors.size() == 3 * n && n > 0)
  {
    PointColumn& colors = table.AddColumn("Colors", ValueType::UInt8, 3);
    for (std::size_t k = 0; k < 3 * n; ++k)
      colors.SetValue(k / 3, static_cast<int>(k % 3), 255.0 * contents.Colors[k]);
  }
}
} // namespace

PointTable ReadObj(const std::string& path, const ProgressFunction& progress)
{
  InputFile file(path);
  LineReader lines(file);
  PointTable table;
  ObjContents contents;
  std::vector<std::string_view> f;
  std::string_view line;
  while (lines.Next(line))
  {
    SplitFields(line.substr(0, line.find('#')), f);
    if (f.empty())
      continue;
    if (f[0] == "v")
    {
      const std::vector<double> v = Numbers(f, 3, 7, lines);
      table.Positions.emplace_back(v[0], v[1], v[2]);
      contents.Normal.push_back(-1);
      contents.TexCoord.push_back(-1);
      if (v.size() >= 6) // x y z r g b
        contents.Colors.insert(contents.Colors.end(), v.begin() + 3, v.begin() + 6);
    }
    else if (f[0] == "vn")
    {
      const std::vector<double> v = Numbers(f, 3, 3, lines);
      contents.Normals.insert(contents.Normals.end(), v.begin(), v.end());
    }
    else if (f[0] == "vt")
    {
      const std::vector<double> v = Numbers(f, 1, 3, lines);
      contents.Texture.push_back(static_cast<float>(v[0]));
      contents.Texture.push_back(static_cast<float>(v.size() > 1 ? v[1] : 0.0));
    }
    else if (f[0] == "f")
    {
      if (f.size() < 4)
        lines.Fail("a face of " + std::to_string(f.size() - 1) + " corners (a face has 3 or more)");
      table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
      for (std::size_t k = 1; k < f.size(); ++k)
        table.FaceIndices.push_back(Corner(f[k], table, contents, lines));
    }
    if (progress && table.Size() % 65536 == 0)
      progress(0.9 * lines.Fraction());
  }
  if (!table.FaceOffsets.empty())
  {
    table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
  }
  AddVertexColumns(contents, table);
  return table;
}

} // namespace pointdetail::scan
