// PointDetail application support: OFF files (see OffFormat.h).
#include "OffFormat.h"

#include "PointArrays.h"
#include "TextFileWriting.h"
#include "TextParsing.h"
#include "WholeFileReading.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

namespace pointdetail::io::detail
{

namespace
{
// The header of an OFF file: its keyword's prefixes ([ST][C][N]) and its counts.
struct OffHeader
{
  std::string Keyword;
  bool Texture = false, Color = false, Normal = false;
  long long Vertices = -1, Faces = -1;
};

bool ReadOffHeader(
  LineCursor& cursor, const std::string& path, OffHeader& header, std::string& error)
{
  std::vector<std::string_view> tokens;
  if (!NextSignificantLine(cursor, tokens))
  {
    error = path + ": empty file, expected an OFF header";
    return false;
  }
  std::string where = AtLine(path, cursor.LineNumber);
  // [ST][C][N][4][n]OFF: texture coordinates, colours, normals, 4D, nD
  header.Keyword = std::string(tokens[0]);
  std::string_view keyword = header.Keyword;
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
  {
    error =
      where + "expected an OFF header (OFF, NOFF, COFF, CNOFF, STOFF...), found " + Quote(keyword);
    return false;
  }
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.substr(0, 2) == "ST")
  {
    header.Texture = true;
    prefix.remove_prefix(2);
  }
  if (!prefix.empty() && prefix.front() == 'C')
  {
    header.Color = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && prefix.front() == 'N')
  {
    header.Normal = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty())
  {
    error = where + Quote(keyword) + " files are not supported (4D and nD OFF are not)";
    return false;
  }
  std::vector<std::string_view> countTokens(tokens.begin() + 1, tokens.end());
  if (!countTokens.empty() && countTokens[0] == "BINARY")
  {
    error = where + "binary OFF files are not supported";
    return false;
  }
  if (countTokens.empty())
  {
    if (!NextSignificantLine(cursor, tokens))
    {
      error = path + ": truncated: no vertex and face counts after the OFF header";
      return false;
    }
    where = AtLine(path, cursor.LineNumber);
    countTokens = tokens;
  }
  long long numberOfEdges = 0;
  if (countTokens.size() < 2 || countTokens.size() > 3 ||
    !ParseInteger(countTokens[0], header.Vertices) || !ParseInteger(countTokens[1], header.Faces) ||
    (countTokens.size() == 3 && !ParseInteger(countTokens[2], numberOfEdges)) ||
    header.Vertices < 0 || header.Faces < 0)
  {
    error = where + "expected the counts 'vertices faces [edges]'";
    return false;
  }
  return true;
}

// The faces of an OFF file, by their sizes into vertices, lines and polygons (face colours are
// checked, not kept).
bool ReadOffFaces(LineCursor& cursor, const std::string& path, long long vertexCount,
  long long faceCount, vtkCellArray* verts, vtkCellArray* lines, vtkCellArray* polys,
  std::string& error)
{
  std::vector<std::string_view> tokens;
  std::string where;
  std::vector<vtkIdType> ids;
  for (long long f = 0; f < faceCount; ++f)
  {
    if (!NextSignificantLine(cursor, tokens))
    {
      error = AtLine(path, cursor.LineNumber) + "unexpected end of file: expected " +
        std::to_string(faceCount) + " faces, found " + std::to_string(f);
      return false;
    }
    where = AtLine(path, cursor.LineNumber);
    long long size;
    if (!ParseInteger(tokens[0], size) || size < 1)
    {
      error = where + "a face must start with its number of vertices, found " + Quote(tokens[0]);
      return false;
    }
    if (tokens.size() < static_cast<std::size_t>(size) + 1 ||
      tokens.size() > static_cast<std::size_t>(size) + 5)
    {
      error = where + "a face of " + std::to_string(size) + " vertices needs " +
        std::to_string(size) + " indices (and at most a colour), found " +
        std::to_string(tokens.size() - 1) + " values";
      return false;
    }
    ids.resize(static_cast<std::size_t>(size));
    for (long long k = 0; k < size; ++k)
    {
      long long index;
      if (!ParseInteger(tokens[k + 1], index))
      {
        error = where + Quote(tokens[k + 1]) + " is not a vertex index";
        return false;
      }
      if (index < 0 || index >= vertexCount)
      {
        error = where + "vertex index " + std::to_string(index) + " out of range (" +
          std::to_string(vertexCount) + " vertices)";
        return false;
      }
      ids[k] = static_cast<vtkIdType>(index);
    }
    for (std::size_t t = static_cast<std::size_t>(size) + 1; t < tokens.size(); ++t)
    {
      double ignored; // face colours are not kept
      if (!ParseNumber(tokens[t], ignored))
      {
        error = where + Quote(tokens[t]) + " is not a number";
        return false;
      }
    }
    vtkCellArray* target = size >= 3 ? polys : size == 2 ? lines : verts;
    target->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  return true;
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadOff(const std::string& path, std::string& error)
{
  std::string contents;
  if (!ReadWholeFile(path, contents, error))
  {
    return nullptr;
  }
  LineCursor cursor{ contents };
  OffHeader header;
  if (!ReadOffHeader(cursor, path, header, error))
  {
    return nullptr;
  }
  const bool hasTexture = header.Texture, hasColor = header.Color, hasNormal = header.Normal;
  const std::string& keyword = header.Keyword;
  const long long numberOfVertices = header.Vertices;
  std::vector<std::string_view> tokens;
  std::string where;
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
      error = where + "a vertex of a " + keyword + " file needs " +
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
  if (!ReadOffFaces(cursor, path, numberOfVertices, header.Faces, verts, lines, polys, error))
  {
    return nullptr;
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
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        AppendPointAndNormal(out, data, i, normals, normalsAreFloat);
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

} // namespace pointdetail::io::detail
