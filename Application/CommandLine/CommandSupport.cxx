#include "CommandSupport.h"

#include "PointSetIO.h"

#include <vtkPolyData.h>

#include <cmath>

namespace pointdetail::cli
{

vtkSmartPointer<vtkPolyData> ReadInput(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> data = pointdetail::io::ReadPointSet(path, error);
  if (!data)
  {
    throw CommandError(error);
  }
  return data;
}

void WriteOutput(vtkPolyData* data, const std::string& path)
{
  std::string error;
  if (!pointdetail::io::WritePointSet(data, path, error))
  {
    throw CommandError(error);
  }
}

double Diagonal(vtkPolyData* data)
{
  double b[6];
  data->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

} // namespace pointdetail::cli
