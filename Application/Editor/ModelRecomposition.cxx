#include "ModelRecomposition.h"

#include "vtkPointDetailArrays.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

namespace pointdetail::editor
{

vtkSmartPointer<vtkPolyData> RecomposeModel(vtkPolyData* model, vtkPolyData* added,
  const std::vector<char>& dropped, std::vector<vtkIdType>& newIds)
{
  const vtkIdType n = model->GetNumberOfPoints();
  vtkDataArray* normals = model->GetPointData()->GetNormals();
  vtkDataArray* addedNormals = added->GetPointData()->GetArray(vtkPointDetailArrays::NormalsName());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> outNormals;
  outNormals->SetName(vtkPointDetailArrays::NormalsName());
  outNormals->SetNumberOfComponents(3);
  newIds.assign(static_cast<std::size_t>(n), -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!dropped[static_cast<std::size_t>(i)])
    {
      newIds[static_cast<std::size_t>(i)] = points->InsertNextPoint(model->GetPoint(i));
      if (normals && addedNormals)
      {
        outNormals->InsertNextTuple(normals->GetTuple(i));
      }
    }
  }
  vtkNew<vtkIdTypeArray> addedIds;
  addedIds->SetName(vtkPointDetailArrays::OriginalIdsName());
  for (vtkIdType i = 0; i < added->GetNumberOfPoints(); ++i)
  {
    addedIds->InsertNextValue(points->InsertNextPoint(added->GetPoint(i)));
    if (normals && addedNormals)
    {
      outNormals->InsertNextTuple(addedNormals->GetTuple(i));
    }
  }
  added->GetPointData()->AddArray(addedIds);
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  if (normals && addedNormals)
  {
    result->GetPointData()->SetNormals(outNormals);
  }
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  result->SetVerts(verts);
  // the faces of the points that stay (a mesh stays a mesh away from the change)
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> face;
  for (vtkIdType c = 0; model->GetPolys() && c < model->GetPolys()->GetNumberOfCells(); ++c)
  {
    model->GetPolys()->GetCellAtId(c, face);
    bool kept = true;
    for (vtkIdType k = 0; k < face->GetNumberOfIds() && kept; ++k)
    {
      const vtkIdType to = newIds[static_cast<std::size_t>(face->GetId(k))];
      kept = to >= 0;
      face->SetId(k, to);
    }
    if (kept)
    {
      polys->InsertNextCell(face);
    }
  }
  if (polys->GetNumberOfCells() > 0)
  {
    result->SetPolys(polys);
  }
  return result;
}

} // namespace pointdetail::editor
