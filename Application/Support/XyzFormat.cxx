// PointDetail application support: XYZ files (see XyzFormat.h).
#include "XyzFormat.h"

#include "PointArrays.h"
#include "TextFileWriting.h"
#include "TextParsing.h"
#include "WholeFileReading.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <string_view>
#include <vector>

namespace pointdetail::io::detail
{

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
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        AppendPointAndNormal(out, data, i, normals, normalsAreFloat);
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

} // namespace pointdetail::io::detail
