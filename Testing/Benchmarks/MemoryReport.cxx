// Peak memory of the detail pipeline through the VTK filters on a synthetic patch, in bytes
// per point: the input patch is built, then parameterize (hybrid), fit, extract and map run,
// and the growth of the peak resident set over the input is reported. Usage:
//   PointDetailMemoryReport [points]        (default 1000000)
#include "SyntheticPatches.h"

#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace
{
double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}
} // namespace

int main(int argc, char* argv[])
{
  using namespace pointdetail;
  const long points = argc > 1 ? std::atol(argv[1]) : 1000000;
  const int n = static_cast<int>(std::sqrt(points / (M_PI / 4.0)));
  auto patch = synthetic::MakeDisk(n, static_cast<int>(M_PI * n), synthetic::SphereCap(1.5));

  // the patch as vtkPointPatchSelection delivers it: points, normals, boundary index
  vtkNew<vtkPolyData> input;
  {
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    p->SetNumberOfPoints(static_cast<vtkIdType>(patch.Points.size()));
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(p->GetNumberOfPoints());
    vtkNew<vtkIntArray> boundary;
    boundary->SetName("BoundaryIndex");
    boundary->SetNumberOfValues(p->GetNumberOfPoints());
    boundary->FillValue(-1);
    for (std::size_t i = 0; i < patch.Points.size(); ++i)
    {
      p->SetPoint(static_cast<vtkIdType>(i), patch.Points[i].data());
      normals->SetTuple(static_cast<vtkIdType>(i), patch.Normals[i].data());
    }
    for (std::size_t k = 0; k < patch.Boundary.size(); ++k)
    {
      boundary->SetValue(patch.Boundary[k], static_cast<int>(k));
    }
    input->SetPoints(p);
    input->GetPointData()->SetNormals(normals);
    input->GetPointData()->AddArray(boundary);
  }
  const std::size_t count = patch.Points.size();
  patch = synthetic::DiskPatch(); // only the VTK copy remains
  const double before = PeakMegabytes();
  const auto start = std::chrono::steady_clock::now();

  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(input);
  parameterization->SetSimplifiedPointCount(10000);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputConnection(parameterization->GetOutputPort());
  fit->SetNumberOfLevels(8);
  fit->SetInitialLatticeSize(1);
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputConnection(parameterization->GetOutputPort());
  extraction->SetLatticeConnection(fit->GetOutputPort(0));
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(extraction->GetOutputPort());
  mapping->SetLatticeConnection(fit->GetOutputPort(0));
  mapping->Update();

  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double after = PeakMegabytes();

  // an interactive edit through the filter: one control point moved, the mapping re-run
  vtkNew<vtkPolyData> lattice;
  lattice->DeepCopy(fit->GetOutput(0));
  mapping->SetLatticeData(lattice);
  mapping->Update();
  double edit = 0.0;
  const int edits = 10;
  for (int k = 0; k < edits; ++k)
  {
    double p[3];
    const vtkIdType c = lattice->GetNumberOfPoints() / 2 + k;
    lattice->GetPoints()->GetPoint(c, p);
    p[2] += 0.01;
    lattice->GetPoints()->SetPoint(c, p);
    lattice->GetPoints()->Modified();
    lattice->Modified();
    const auto begin = std::chrono::steady_clock::now();
    mapping->Update();
    edit += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  std::cout << "points: " << count << "\n"
            << "input (points, normals, boundary index): " << before
            << " MB peak before the pipeline\n"
            << "pipeline peak: " << after << " MB, growth " << (after - before)
            << " MB = " << (after - before) * 1024.0 * 1024.0 / count << " bytes per point\n"
            << "whole process: " << after * 1024.0 * 1024.0 / count << " bytes per point\n"
            << "time (parameterize, fit 8 levels, extract, map): " << seconds << " s\n"
            << "one control point moved, vtkGeometricDetailMapping updated: "
            << 1000.0 * edit / edits << " ms per edit\n";
  return 0;
}
