#include "OffFile.h"

#include "BinaryFile.h"
#include "Error.h"
#include "TextLines.h"

#include <algorithm>
#include <cmath>

namespace pointdetail::scan
{

namespace
{
// What the keyword's prefixes add to each vertex line.
struct OffLayout
{
  bool Texture = false, Colors = false, Normals = false;
};

// The next line that holds something (comments cut off), split; false at the end of the file.
bool NextFields(LineReader& lines, std::vector<std::string_view>& fields)
{
  std::string_view line;
  while (lines.Next(line))
  {
    SplitFields(line.substr(0, line.find('#')), fields);
    if (!fields.empty())
    {
      return true;
    }
  }
  return false;
}

OffLayout ParseKeyword(std::string_view keyword, LineReader& lines)
{
  OffLayout layout;
  std::string_view rest = keyword;
  if (rest.substr(0, 2) == "ST")
  {
    layout.Texture = true;
    rest.remove_prefix(2);
  }
  if (!rest.empty() && rest[0] == 'C')
  {
    layout.Colors = true;
    rest.remove_prefix(1);
  }
  if (!rest.empty() && rest[0] == 'N')
  {
    layout.Normals = true;
    rest.remove_prefix(1);
  }
  if (rest == "4OFF" || rest == "nOFF")
  {
    lines.Fail("'" + std::string(keyword) + "' (vertices of other than 3 coordinates) is not read");
  }
  if (rest != "OFF")
  {
    lines.Fail("not an OFF file: it starts with '" + std::string(keyword) + "', not OFF");
  }
  return layout;
}

std::int64_t Count(std::string_view field, const char* what, LineReader& lines)
{
  std::int64_t count = 0;
  if (!ParseInteger(field, count) || count < 0)
  {
    lines.Fail("'" + std::string(field) + "' is not a count of " + what);
  }
  return count;
}

void ReadVertices(LineReader& lines, const OffLayout& layout, PointTable& table,
  std::vector<std::string_view>& f, const ProgressFunction& progress)
{
  const std::size_t n = table.Size();
  PointColumn* normals =
    layout.Normals ? &table.AddColumn("Normals", ValueType::Float32, 3) : nullptr;
  std::vector<double> colors; // (as written: 0 to 1 or 0 to 255, told apart at the end)
  int colorComponents = 0;
  PointColumn* texture =
    layout.Texture ? &table.AddColumn("TextureCoordinates", ValueType::Float32, 2) : nullptr;
  const std::size_t least =
    3 + (layout.Normals ? 3 : 0) + (layout.Colors ? 3 : 0) + (layout.Texture ? 2 : 0);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!NextFields(lines, f))
      lines.Fail("the vertices end after " + std::to_string(i) + " of " + std::to_string(n));
    if (f.size() < least || f.size() > least + 1)
      lines.Fail(std::to_string(f.size()) + " values for a vertex of " + std::to_string(least));
    v.resize(f.size());
    for (std::size_t k = 0; k < f.size(); ++k)
      if (!ParseNumber(f[k], v[k]) || !std::isfinite(v[k]))
        lines.Fail("'" + std::string(f[k]) + "' is not a finite number");
    table.Positions[i] = Vector3(v[0], v[1], v[2]);
    std::size_t at = 3;
    for (int c = 0; normals && c < 3; ++c)
      normals->SetValue(i, c, v[at++]);
    if (layout.Colors)
    {
      const int components = f.size() == least + 1 ? 4 : 3; // (the fourth: alpha)
      if (colorComponents != 0 && components != colorComponents)
        lines.Fail("a vertex colour of " + std::to_string(components) + " values after ones of " +
          std::to_string(colorComponents));
      colorComponents = components;
      colors.insert(colors.end(), v.begin() + static_cast<std::ptrdiff_t>(at),
        v.begin() + static_cast<std::ptrdiff_t>(at + static_cast<std::size_t>(components)));
      at += static_cast<std::size_t>(components);
    }
    for (int c = 0; texture && c < 2; ++c)
      texture->SetValue(i, c, v[at++]);
    if (progress && i % 65536 == 0)
      progress(0.9 * lines.Fraction());
  }
  if (layout.Colors && n > 0)
  {
    // floats of 0 to 1 or integers of 0 to 255, as writers differ
    const bool unit = std::all_of(colors.begin(), colors.end(), [](double c) { return c <= 1.0; });
    PointColumn& out = table.AddColumn("Colors", ValueType::UInt8, colorComponents);
    for (std::size_t k = 0; k < colors.size(); ++k)
      out.SetValue(k / static_cast<std::size_t>(colorComponents),
        static_cast<int>(k % static_cast<std::size_t>(colorComponents)),
        unit ? 255.0 * colors[k] : colors[k]);
  }
}

void ReadFaces(
  LineReader& lines, std::int64_t faces, PointTable& table, std::vector<std::string_view>& f)
{
  const std::int64_t n = static_cast<std::int64_t>(table.Size());
  for (std::int64_t e = 0; e < faces; ++e)
  {
    if (!NextFields(lines, f))
      lines.Fail("the faces end after " + std::to_string(e) + " of " + std::to_string(faces));
    const std::int64_t corners = Count(f[0], "corners", lines);
    if (corners < 3 || static_cast<std::size_t>(corners) + 1 > f.size())
      lines.Fail("a face of " + std::string(f[0]) + " corners gives " +
        std::to_string(f.size() - 1) + " indices (a face has 3 or more)");
    table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
    for (std::int64_t k = 1; k <= corners; ++k)
    {
      std::int64_t index = 0;
      if (!ParseInteger(f[static_cast<std::size_t>(k)], index) || index < 0 || index >= n)
        lines.Fail("face " + std::to_string(e) + " uses the vertex " +
          std::string(f[static_cast<std::size_t>(k)]) + ", which the file does not have (" +
          std::to_string(n) + " vertices)");
      table.FaceIndices.push_back(index);
    }
  }
  if (!table.FaceOffsets.empty())
  {
    table.FaceOffsets.push_back(static_cast<std::int64_t>(table.FaceIndices.size()));
  }
}
} // namespace

PointTable ReadOff(const std::string& path, const ProgressFunction& progress)
{
  InputFile file(path);
  LineReader lines(file);
  std::vector<std::string_view> f;
  if (!NextFields(lines, f))
  {
    throw Error("'" + path + "' is not an OFF file: it is empty");
  }
  const OffLayout layout = ParseKeyword(f[0], lines);
  if (f.size() > 1 && Lowered(f[1]) == "binary")
  {
    lines.Fail("binary OFF is not read: write it as text");
  }
  std::vector<std::string> kept(f.begin() + 1, f.end()); // (the views die with the line)
  if (kept.empty())
  {
    if (!NextFields(lines, f))
      lines.Fail("the file ends before the counts of vertices and faces");
    kept.assign(f.begin(), f.end());
  }
  if (kept.size() < 2)
  {
    lines.Fail("the counts line needs the numbers of vertices and faces");
  }
  const std::int64_t vertices = Count(kept[0], "vertices", lines);
  const std::int64_t faces = Count(kept[1], "faces", lines);
  // before anything is allocated: every vertex and face takes a line of two bytes at least
  const std::uint64_t left = file.Size() - std::min(file.Size(), lines.Offset());
  if (static_cast<double>(vertices) + static_cast<double>(faces) > 0.5 * static_cast<double>(left))
  {
    throw Error("'" + path + "' is truncated: it declares " + std::to_string(vertices) +
      " vertices and " + std::to_string(faces) + " faces, more than its " + std::to_string(left) +
      " bytes can hold");
  }
  PointTable table;
  table.Positions.resize(static_cast<std::size_t>(vertices));
  ReadVertices(lines, layout, table, f, progress);
  ReadFaces(lines, faces, table, f);
  return table;
}

} // namespace pointdetail::scan
