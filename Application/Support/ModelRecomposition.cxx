#include "ModelRecomposition.h"

#include "PointGrid.h"
#include "vtkPointDetailArrays.h"

#include <vtkAbstractArray.h>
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
#include <cmath>
#include <functional>
#include <memory>
#include <tuple>

namespace pointdetail::io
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
        // summed in the order of their positions: the same mean for the points in any order
        std::sort(near.begin(), near.end(), [&](Index a, Index b) {
          const Vector3 pa = position(a), pb = position(b);
          return std::tie(pa.x(), pa.y(), pa.z()) < std::tie(pb.x(), pb.y(), pb.z());
        });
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

// The value of component `c` of added point `j` from the kept points of `out`: the nearest's
// for a class, the weighted mean for a measure (rounded and clamped for an integer type).
double ValueFromKept(
  vtkDataArray* out, bool isClass, const KeptNeighbours& neighbours, std::size_t j, int c)
{
  const vtkIdType nearest = neighbours.Nearest[j];
  if (isClass || nearest < 0)
  {
    return nearest >= 0 ? out->GetComponent(nearest, c) : 0.0;
  }
  double value = 0.0, weight = 0.0;
  for (const auto& [k, w] : neighbours.Weights[j])
  {
    value += w * out->GetComponent(k, c);
    weight += w;
  }
  value = weight > 0.0 ? value / weight : 0.0;
  const int type = out->GetDataType();
  if (type != VTK_FLOAT && type != VTK_DOUBLE)
  {
    value = std::clamp(std::round(value), out->GetDataTypeMin(), out->GetDataTypeMax());
  }
  return value;
}

// One of the model's arrays over `result`: a kept point keeps its value, an added point takes
// the one `added` gives it under the same name, or else one from the kept points near it.
vtkSmartPointer<vtkAbstractArray> CarriedArray(vtkAbstractArray* array, vtkPolyData* added,
  const std::vector<vtkIdType>& newIds, vtkIdType total,
  const std::function<const KeptNeighbours&()>& neighbours)
{
  const vtkIdType kept = total - added->GetNumberOfPoints();
  auto out = vtk::TakeSmartPointer(array->NewInstance());
  out->SetName(array->GetName());
  out->SetNumberOfComponents(array->GetNumberOfComponents());
  out->SetNumberOfTuples(total);
  for (std::size_t i = 0; i < newIds.size(); ++i)
  {
    if (newIds[i] >= 0)
      out->SetTuple(newIds[i], static_cast<vtkIdType>(i), array);
  }
  vtkAbstractArray* given = added->GetPointData()->GetAbstractArray(array->GetName());
  if (given && given->GetDataType() == array->GetDataType() &&
    given->GetNumberOfComponents() == array->GetNumberOfComponents() &&
    given->GetNumberOfTuples() == added->GetNumberOfPoints())
  {
    for (vtkIdType j = 0; j < added->GetNumberOfPoints(); ++j)
      out->SetTuple(kept + j, j, given);
    return out;
  }
  auto* values = vtkDataArray::SafeDownCast(out);
  const bool isClass = vtkPointDetailArrays::IsClassArray(out);
  for (vtkIdType j = 0; j < added->GetNumberOfPoints(); ++j)
  {
    const std::size_t at = static_cast<std::size_t>(j);
    if (!values) // (strings and the like: the nearest's)
    {
      const vtkIdType nearest = neighbours().Nearest[at];
      if (nearest >= 0)
        out->SetTuple(kept + j, nearest, out);
      continue;
    }
    for (int c = 0; c < values->GetNumberOfComponents(); ++c)
      values->SetComponent(kept + j, c, ValueFromKept(values, isClass, neighbours(), at, c));
  }
  return out;
}

// The model's own arrays (not the pipeline's stages) and field data over `result`.
void CarryModelArrays(
  vtkPolyData* model, vtkPolyData* added, const std::vector<vtkIdType>& newIds, vtkPolyData* result)
{
  const vtkIdType total = result->GetNumberOfPoints();
  std::unique_ptr<KeptNeighbours> found; // (found once, when an array needs them)
  const auto neighbours = [&]() -> const KeptNeighbours& {
    if (!found)
      found = std::make_unique<KeptNeighbours>(
        result->GetPoints(), total - added->GetNumberOfPoints(), added);
    return *found;
  };
  vtkPointData* in = model->GetPointData();
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = in->GetAbstractArray(a);
    if (!array || array->GetNumberOfTuples() != model->GetNumberOfPoints() ||
      vtkPointDetailArrays::IsStageArray(array->GetName()))
    {
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> out = CarriedArray(array, added, newIds, total, neighbours);
    result->GetPointData()->AddArray(out);
    if (array == in->GetScalars())
    {
      result->GetPointData()->SetScalars(vtkDataArray::SafeDownCast(out));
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

} // namespace pointdetail::io
