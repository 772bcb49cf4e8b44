// PointDetail application support: checks of the data read and to be written (see
// PointSetChecks.h).
#include "PointSetChecks.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>

#include <cmath>

namespace pointdetail::io::detail
{
namespace
{

bool CheckCells(vtkCellArray* cells, const char* kind, vtkIdType numberOfPoints,
  const std::string& path, std::string& error)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return true;
  }
  if (!cells->IsValid())
  {
    error = path + ": the " + kind + " are inconsistent (bad offsets)";
    return false;
  }
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  if (connectivity->GetNumberOfTuples() == 0)
  {
    return true;
  }
  double range[2];
  connectivity->GetRange(range, 0);
  if (range[0] < 0 || range[1] >= static_cast<double>(numberOfPoints))
  {
    error = path + ": the " + kind + " refer to point " +
      std::to_string(static_cast<long long>(range[0] < 0 ? range[0] : range[1])) +
      ", but there are " + std::to_string(numberOfPoints) + " points";
    return false;
  }
  return true;
}

} // namespace

bool CheckReadData(vtkPolyData* data, const std::string& path, std::string& error)
{
  if (!data || !data->GetPoints() || data->GetNumberOfPoints() == 0)
  {
    error = path + ": the file contains no points";
    return false;
  }
  const vtkIdType n = data->GetNumberOfPoints();
  return CheckCells(data->GetVerts(), "vertex cells", n, path, error) &&
    CheckCells(data->GetLines(), "lines", n, path, error) &&
    CheckCells(data->GetPolys(), "polygons", n, path, error) &&
    CheckCells(data->GetStrips(), "triangle strips", n, path, error);
}

bool CheckWritableData(vtkPolyData* data, const std::string& path, std::string& error)
{
  if (!data)
  {
    error = path + ": no data to write";
    return false;
  }
  if (!data->GetPoints() || data->GetNumberOfPoints() == 0)
  {
    error = path + ": the data has no points to write";
    return false;
  }
  double p[3];
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      error = path + ": point " + std::to_string(i) +
        " has a coordinate that is not a finite number; nothing written";
      return false;
    }
  }
  return CheckCells(data->GetVerts(), "vertex cells", data->GetNumberOfPoints(), path, error) &&
    CheckCells(data->GetLines(), "lines", data->GetNumberOfPoints(), path, error) &&
    CheckCells(data->GetPolys(), "polygons", data->GetNumberOfPoints(), path, error) &&
    CheckCells(data->GetStrips(), "triangle strips", data->GetNumberOfPoints(), path, error);
}

} // namespace pointdetail::io::detail
