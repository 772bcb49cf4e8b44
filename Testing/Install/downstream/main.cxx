// A downstream program: the detail pipeline on a bumpy square through the installed filters;
// exit 0 when every stage ran and the arrays of the data contract are there.
#include <vtkGeometricDetailExtraction.h>
#include <vtkMeshlessParameterization.h>
#include <vtkMultilevelBSplineSurface.h>
#include <vtkPointDetailArrays.h>
#include <vtkPointPatchSelection.h>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkPoints> points;
  const int n = 60;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = double(i) / (n - 1), y = double(j) / (n - 1);
      const double r2 = ((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5)) / 0.04;
      points->InsertNextPoint(x, y, r2 < 1.0 ? 0.05 * std::pow(1.0 - r2, 3) : 0.0);
    }
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(cloud);
  selection->SetSeedPoint(0.5, 0.5, 0.0);
  selection->SetRadius(0.4);
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputConnection(selection->GetOutputPort());
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputConnection(parameterization->GetOutputPort());
  fit->SetNumberOfLevels(3);
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputConnection(parameterization->GetOutputPort());
  extraction->SetLatticeConnection(fit->GetOutputPort(0));
  extraction->Update();
  vtkPolyData* detail = extraction->GetOutput();
  const bool ok = detail->GetNumberOfPoints() > 1000 &&
    detail->GetPointData()->GetArray(vtkPointDetailArrays::UVName()) &&
    detail->GetPointData()->GetArray(vtkPointDetailArrays::DetailName());
  std::cout << "downstream: " << detail->GetNumberOfPoints() << " points with detail"
            << (ok ? "" : ": arrays missing") << "\n";
  return ok ? 0 : 1;
}
