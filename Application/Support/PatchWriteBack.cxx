// PointDetail application support: a patch's points back into its model (see PatchWriteBack.h).
#include "PatchWriteBack.h"

#include "ModelRecomposition.h"
#include "vtkPointDetailArrays.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <vector>

namespace pointdetail::io
{

namespace
{
// The OriginalIds of `data` (named `what` in a message), each one of the model's `m` points, or
// -1 where `inserted` samples may be.
bool ModelIds(vtkPolyData* data, const std::string& what, vtkIdType m, bool inserted,
  std::vector<vtkIdType>& ids, std::string& error)
{
  vtkDataArray* array = data->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  if (!array || array->GetNumberOfTuples() != data->GetNumberOfPoints())
  {
    error = "the " + what + " has no " + vtkPointDetailArrays::OriginalIdsName() +
      " (one per point): it is not known where its points go in the model";
    return false;
  }
  ids.resize(static_cast<std::size_t>(data->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    const double id = array->GetComponent(i, 0);
    if (!(id >= 0 && id < static_cast<double>(m)) && !(inserted && id == -1))
    {
      error = "the " + what + "'s point " + std::to_string(i) + " has " +
        vtkPointDetailArrays::OriginalIdsName() + " " + std::to_string(id) +
        ", which is no point of the model (" + std::to_string(m) + " points)";
      return false;
    }
    ids[static_cast<std::size_t>(i)] = static_cast<vtkIdType>(id);
  }
  return true;
}
} // namespace

bool WritePatchBack(vtkPolyData* patch, vtkPoints* model, std::string& error)
{
  const vtkIdType n = patch->GetNumberOfPoints(), m = model->GetNumberOfPoints();
  auto* to = vtkDoubleArray::SafeDownCast(model->GetData());
  auto* from =
    patch->GetPoints() ? vtkDoubleArray::SafeDownCast(patch->GetPoints()->GetData()) : nullptr;
  auto* idList = vtkIdTypeArray::SafeDownCast(
    patch->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName()));
  if (to && from && idList && idList->GetNumberOfTuples() == n)
  {
    // (the editor's path on every drag: the ids checked on their own memory, then copied)
    const vtkIdType* id = idList->GetPointer(0);
    if (std::all_of(id, id + n, [m](vtkIdType k) { return k >= 0 && k < m; }))
    {
      double* out = to->GetPointer(0);
      const double* in = from->GetPointer(0);
      for (vtkIdType i = 0; i < n; ++i)
        std::copy(in + 3 * i, in + 3 * i + 3, out + 3 * id[i]);
      model->Modified();
      return true;
    }
  }
  std::vector<vtkIdType> ids;
  if (!ModelIds(patch, "patch", m, false, ids, error))
  {
    return false;
  }
  for (vtkIdType i = 0; i < n; ++i)
    model->SetPoint(ids[static_cast<std::size_t>(i)], patch->GetPoint(i));
  model->Modified();
  return true;
}

vtkSmartPointer<vtkPolyData> WriteResampledPatchBack(
  vtkPolyData* model, vtkPolyData* patch, vtkPolyData* resampled, std::string& error)
{
  const vtkIdType m = model->GetNumberOfPoints();
  std::vector<vtkIdType> before, after;
  if (!ModelIds(patch, "patch", m, false, before, error) ||
    !ModelIds(resampled, "resampled patch", m, true, after, error))
  {
    return nullptr;
  }
  std::vector<char> dropped(static_cast<std::size_t>(m), 0);
  for (vtkIdType id : before)
    dropped[static_cast<std::size_t>(id)] = 1;
  for (vtkIdType id : after)
  {
    if (id >= 0 && !dropped[static_cast<std::size_t>(id)])
    {
      error = "the resampled patch keeps the model's point " + std::to_string(id) +
        ", which is not one of the patch's points (or keeps it twice): was it resampled from "
        "another patch?";
      return nullptr;
    }
    if (id >= 0)
      dropped[static_cast<std::size_t>(id)] = 0;
  }

  // the kept points moved in a copy of the model's points (and normals: stale otherwise)
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->ShallowCopy(model);
  vtkNew<vtkPoints> points;
  points->DeepCopy(model->GetPoints());
  moved->SetPoints(points);
  vtkDataArray* normals = model->GetPointData()->GetNormals();
  vtkDataArray* resampledNormals = resampled->GetPointData()->GetNormals();
  vtkSmartPointer<vtkDataArray> movedNormals;
  if (normals && resampledNormals)
  {
    movedNormals = vtk::TakeSmartPointer(normals->NewInstance());
    movedNormals->DeepCopy(normals);
  }
  moved->GetPointData()->SetNormals(movedNormals);
  vtkNew<vtkPolyData> inserted;
  vtkNew<vtkPoints> insertedPoints;
  inserted->GetPointData()->CopyAllocate(resampled->GetPointData());
  for (vtkIdType i = 0; i < resampled->GetNumberOfPoints(); ++i)
  {
    const vtkIdType id = after[static_cast<std::size_t>(i)];
    if (id < 0)
    {
      inserted->GetPointData()->CopyData(
        resampled->GetPointData(), i, insertedPoints->InsertNextPoint(resampled->GetPoint(i)));
      continue;
    }
    points->SetPoint(id, resampled->GetPoint(i));
    if (movedNormals)
      movedNormals->SetTuple(id, i, resampledNormals);
  }
  inserted->SetPoints(insertedPoints);
  std::vector<vtkIdType> newIds;
  return RecomposeModel(moved, inserted, dropped, newIds);
}

} // namespace pointdetail::io
