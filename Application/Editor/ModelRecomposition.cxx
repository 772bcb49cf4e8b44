#include "ModelRecomposition.h"

#include "PointGrid.h"
#include "vtkPointDetailArrays.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <memory>

namespace pointdetail::editor
{

namespace
{
// Where an added point without a value of its own takes one from the kept points (the first
// `kept` of `result`): the nearest's, and the inverse-distance weights of those within twice
// its distance (ties by position, as the grid breaks them).
struct KeptNeighbours
{
  std::vector<vtkIdType> Nearest;
  std::vector<std::vector<std::pair<vtkIdType, double>>> Weights;

  KeptNeighbours(vtkPoints* points, vtkIdType kept, vtkPolyData* added)
  {
    const auto position = [points](std::size_t i) {
      Vector3 p;
      points->GetPoint(static_cast<vtkIdType>(i), p.data());
      return p;
    };
    PointGrid grid;
    grid.Build(static_cast<std::size_t>(kept), position);
    IndexList near;
    for (vtkIdType j = 0; j < added->GetNumberOfPoints(); ++j)
    {
      Vector3 q;
      added->GetPoint(j, q.data());
      const Index nearest = kept > 0 ? grid.Nearest(q, position) : -1;
      this->Nearest.push_back(nearest);
      auto& weights = this->Weights.emplace_back();
      const double reach = nearest >= 0 ? 2.0 * (position(nearest) - q).norm() : 0.0;
      if (nearest >= 0 && reach > 0.0)
      {
        grid.Within(q, reach, position, near);
        for (Index k : near)
          weights.emplace_back(k, 1.0 / std::max((position(k) - q).norm(), 1e-12 * reach));
      }
      else if (nearest >= 0)
      {
        weights.emplace_back(nearest, 1.0); // (on a kept point: its value)
      }
    }
  }
};

// The model's own arrays (not the pipeline's stages) over `result`: a kept point keeps its
// value, an added point takes the one `added` gives it under the same name, or else the nearest
// kept point's for a class and the kept points' weighted mean for a measure.
void CarryModelArrays(
  vtkPolyData* model, vtkPolyData* added, const std::vector<vtkIdType>& newIds, vtkPolyData* result)
{
  const vtkIdType total = result->GetNumberOfPoints();
  const vtkIdType kept = total - added->GetNumberOfPoints();
  vtkPointData* in = model->GetPointData();
  std::unique_ptr<KeptNeighbours> neighbours; // (found once, when an array needs them)
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = in->GetArray(a);
    const char* name = array ? array->GetName() : nullptr;
    if (!array || array->GetNumberOfTuples() != model->GetNumberOfPoints() ||
      vtkPointDetailArrays::IsStageArray(name))
    {
      continue;
    }
    auto out = vtk::TakeSmartPointer(array->NewInstance());
    out->SetName(name);
    out->SetNumberOfComponents(array->GetNumberOfComponents());
    out->SetNumberOfTuples(total);
    for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
    {
      if (newIds[static_cast<std::size_t>(i)] >= 0)
        out->SetTuple(newIds[static_cast<std::size_t>(i)], i, array);
    }
    vtkDataArray* given = added->GetPointData()->GetArray(name);
    if (given && given->GetNumberOfComponents() == array->GetNumberOfComponents() &&
      given->GetNumberOfTuples() == added->GetNumberOfPoints())
    {
      for (vtkIdType j = 0; j < added->GetNumberOfPoints(); ++j)
        out->SetTuple(kept + j, j, given);
    }
    else
    {
      if (!neighbours)
        neighbours = std::make_unique<KeptNeighbours>(result->GetPoints(), kept, added);
      const bool isClass = vtkPointDetailArrays::IsClassArray(out);
      for (vtkIdType j = 0; j < added->GetNumberOfPoints(); ++j)
      {
        const vtkIdType nearest = neighbours->Nearest[static_cast<std::size_t>(j)];
        const auto& weights = neighbours->Weights[static_cast<std::size_t>(j)];
        for (int c = 0; c < out->GetNumberOfComponents(); ++c)
        {
          double value = 0.0, weight = 0.0;
          if (isClass)
          {
            value = nearest >= 0 ? out->GetComponent(nearest, c) : 0.0;
            weight = 1.0;
          }
          else
          {
            for (const auto& [k, w] : weights)
            {
              value += w * out->GetComponent(k, c);
              weight += w;
            }
          }
          out->SetComponent(kept + j, c, weight > 0.0 ? value / weight : 0.0);
        }
      }
    }
    result->GetPointData()->AddArray(out);
    if (array == in->GetScalars())
    {
      result->GetPointData()->SetScalars(out);
    }
  }
  result->GetFieldData()->PassData(model->GetFieldData()); // (a scan's header rides on)
}
} // namespace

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
  CarryModelArrays(model, added, newIds, result);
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
