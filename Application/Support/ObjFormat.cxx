// PointDetail application support: OBJ files (see ObjFormat.h).
#include "ObjFormat.h"

#include "ObjFileCheck.h"
#include "ObjVertexRestoration.h"
#include "PointArrays.h"
#include "VtkReaderWriter.h"
#include "WholeFileReading.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <vector>

namespace pointdetail::io::detail
{
namespace
{

// vtkOBJWriter takes a u of exactly -1 for "no texture coordinates here" (for its materials) and
// leaves that point's 'vt' out, which misnumbers the texture indices of the faces after it: such a
// u is moved towards 0 by the least step (-1 still, once read back as float).
vtkSmartPointer<vtkDataArray> WithoutUOfMinusOne(vtkDataArray* tcoords)
{
  bool any = false;
  for (vtkIdType i = 0; tcoords && i < tcoords->GetNumberOfTuples() && !any; ++i)
  {
    any = tcoords->GetComponent(i, 0) == -1.0;
  }
  if (!any)
  {
    return tcoords;
  }
  auto moved = vtkSmartPointer<vtkDoubleArray>::New();
  moved->SetName(tcoords->GetName());
  moved->SetNumberOfComponents(tcoords->GetNumberOfComponents());
  moved->SetNumberOfTuples(tcoords->GetNumberOfTuples());
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < tcoords->GetNumberOfComponents(); ++c)
    {
      const double value = tcoords->GetComponent(i, c);
      moved->SetTypedComponent(i, c, c == 0 && value == -1.0 ? std::nextafter(-1.0, 0.0) : value);
    }
  }
  return moved;
}

// With the field array "MaterialNames" (as vtkOBJReader leaves it when the file has materials),
// vtkOBJWriter writes the faces material by material: it takes the cell array "MaterialIds" for a
// vtkIntArray with a value a polygon (else it dereferences a null pointer or reads past its end),
// writes the faces of each material in turn (losing those out of order, and every cell that is not
// a polygon), and takes the point array named after a material for its texture coordinates.
// Whether `data` fits that.
bool MaterialsFitTheWriter(vtkPolyData* data, vtkStringArray* materials)
{
  auto* ids = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray("MaterialIds"));
  const vtkIdType polygons = data->GetNumberOfPolys();
  if (!ids || ids->GetNumberOfComponents() != 1 || ids->GetNumberOfTuples() != polygons ||
    data->GetNumberOfCells() != polygons)
  {
    return false;
  }
  int previous = 0;
  for (vtkIdType f = 0; f < polygons; ++f)
  {
    const int id = ids->GetValue(f);
    if (id < previous || id >= materials->GetNumberOfTuples())
    {
      return false;
    }
    previous = id;
  }
  for (vtkIdType m = 0; m < materials->GetNumberOfTuples(); ++m)
  {
    vtkDataArray* tcoords = data->GetPointData()->GetArray(materials->GetValue(m).c_str());
    if (tcoords &&
      (tcoords->GetNumberOfComponents() != 2 ||
        tcoords->GetNumberOfTuples() != data->GetNumberOfPoints()))
    {
      return false;
    }
  }
  return true;
}

// The copy of `data` vtkOBJWriter is given. The writer takes the normals and the texture
// coordinates attributes as they are, reading 3 and 2 components for every point (3-component
// texture coordinates overran its buffer); they are left out unless they fit (FindNormals,
// FindTextureCoordinates). Materials that do not fit the writer are left out too.
vtkSmartPointer<vtkPolyData> ObjWriterInput(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(data);
  // setting nullptr unsets the attribute and removes its array
  copy->GetPointData()->SetNormals(FindNormals(data));

  auto* materials =
    vtkStringArray::SafeDownCast(copy->GetFieldData()->GetAbstractArray("MaterialNames"));
  if (materials && MaterialsFitTheWriter(data, materials))
  {
    // the texture coordinates are the materials' arrays, -1 where a point has none; the writer
    // reads the material of the face after the last: give it one that is none
    auto ids = vtkSmartPointer<vtkIntArray>::New();
    ids->DeepCopy(data->GetCellData()->GetArray("MaterialIds"));
    ids->SetName("MaterialIds");
    ids->InsertNextValue(-1);
    copy->GetCellData()->AddArray(ids);
    return copy;
  }
  if (materials)
  {
    // the faces are written as a whole
    copy->GetFieldData()->RemoveArray("MaterialNames");
  }
  copy->GetPointData()->SetTCoords(WithoutUOfMinusOne(FindTextureCoordinates(data)));
  return copy;
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadObj(const std::string& path, std::string& error)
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
  auto output = RunVtkReader<vtkOBJReader>(path, error);
  if (output && output->GetNumberOfPoints() != vertices)
  {
    if (auto restored = RestoreObjVertices(output, coordinates))
    {
      output = restored;
    }
  }
  return output;
}

bool WriteObj(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  auto copy = ObjWriterInput(data);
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

} // namespace pointdetail::io::detail
