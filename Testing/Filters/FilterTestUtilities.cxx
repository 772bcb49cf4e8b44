#include "FilterTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkOBJReader.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <cstdlib>
#include <fstream>

namespace pointdetail::testing_vtk
{

vtkSmartPointer<vtkPolyData> MakePolyData(
  const Points3& points, const Points2* uv, const Points3* normals)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  for (const auto& q : points)
  {
    const vtkIdType id = p->InsertNextPoint(q.x(), q.y(), q.z());
    verts->InsertNextCell(1, &id);
  }
  data->SetPoints(p);
  data->SetVerts(verts);
  if (uv)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName("UV");
    a->SetNumberOfComponents(2);
    for (const auto& q : *uv)
    {
      a->InsertNextTuple2(q.x(), q.y());
    }
    data->GetPointData()->AddArray(a);
  }
  if (normals)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName("Normals");
    a->SetNumberOfComponents(3);
    for (const auto& q : *normals)
    {
      a->InsertNextTuple3(q.x(), q.y(), q.z());
    }
    data->GetPointData()->SetNormals(a);
  }
  return data;
}

Points3 GetPoints(vtkPolyData* data)
{
  Points3 result(static_cast<std::size_t>(data->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, result[static_cast<std::size_t>(i)].data());
  }
  return result;
}

Points3 GetVectors(vtkPolyData* data, const char* name)
{
  Points3 result;
  vtkDataArray* a = data->GetPointData()->GetArray(name);
  if (!a)
  {
    return result;
  }
  result.resize(static_cast<std::size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    a->GetTuple(i, result[static_cast<std::size_t>(i)].data());
  }
  return result;
}

Points2 GetVectors2(vtkPolyData* data, const char* name)
{
  Points2 result;
  vtkDataArray* a = data->GetPointData()->GetArray(name);
  if (!a)
  {
    return result;
  }
  result.resize(static_cast<std::size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    result[static_cast<std::size_t>(i)] = Vector2(a->GetComponent(i, 0), a->GetComponent(i, 1));
  }
  return result;
}

std::string SharedDataPath(const std::string& file)
{
  const char* dir = std::getenv("POINTDETAIL_SHARED_DATA_DIR");
  return std::string(dir ? dir : POINTDETAIL_SHARED_DATA_DIR) + "/" + file;
}

vtkSmartPointer<vtkPolyData> ReadSharedModel(const std::string& file)
{
  const std::string path = SharedDataPath(file);
  if (!std::ifstream(path))
  {
    return nullptr;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(reader->GetOutput());
  return result;
}

std::pair<bool, std::string> UpdateCapturingErrors(vtkAlgorithm* algorithm)
{
  const io::VtkMessageCapture messages(algorithm);
  const bool ok = algorithm->GetExecutive()->Update() != 0 && !messages.Failed(algorithm);
  return { ok, messages.Errors() };
}

} // namespace pointdetail::testing_vtk
