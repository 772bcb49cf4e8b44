// PointDetail application support: a patch's points back into its model (see PatchWriteBack.h).
#include "PatchWriteBack.h"

#include "vtkPointDetailArrays.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>

namespace pointdetail::io
{

bool WritePatchBack(vtkPolyData* patch, vtkPoints* model, std::string& error)
{
  vtkDataArray* ids = patch->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  if (!ids || ids->GetNumberOfTuples() != patch->GetNumberOfPoints())
  {
    error = std::string("the patch has no ") + vtkPointDetailArrays::OriginalIdsName() +
      " (one per point): it is not known where its points go in the model";
    return false;
  }
  const vtkIdType n = patch->GetNumberOfPoints(), m = model->GetNumberOfPoints();
  auto offModel = [&](vtkIdType i, double id) {
    error = std::string("the patch's point ") + std::to_string(i) + " has " +
      vtkPointDetailArrays::OriginalIdsName() + " " + std::to_string(id) +
      ", which is no point of the model (" + std::to_string(m) + " points)";
    return false;
  };
  auto* to = vtkDoubleArray::SafeDownCast(model->GetData());
  auto* from =
    patch->GetPoints() ? vtkDoubleArray::SafeDownCast(patch->GetPoints()->GetData()) : nullptr;
  auto* idList = vtkIdTypeArray::SafeDownCast(ids);
  if (to && from && idList)
  {
    // (the editor's path on every drag: the ids checked on their own memory, then copied)
    const vtkIdType* id = idList->GetPointer(0);
    const auto bad = std::find_if(id, id + n, [m](vtkIdType k) { return k < 0 || k >= m; });
    if (bad != id + n)
    {
      return offModel(bad - id, static_cast<double>(*bad));
    }
    double* out = to->GetPointer(0);
    const double* in = from->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      std::copy(in + 3 * i, in + 3 * i + 3, out + 3 * id[i]);
    }
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double id = ids->GetComponent(i, 0);
      if (!(id >= 0 && id < static_cast<double>(m)))
      {
        return offModel(i, id);
      }
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      model->SetPoint(static_cast<vtkIdType>(ids->GetComponent(i, 0)), patch->GetPoint(i));
    }
  }
  model->Modified();
  return true;
}

} // namespace pointdetail::io
