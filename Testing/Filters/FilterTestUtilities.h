// PointDetail filter tests: building VTK inputs and reading outputs.
#pragma once

#include "SyntheticPatches.h"
#include "VtkMessageCapture.h"

#include "vtkGeometricDetailExtraction.h"
#include "vtkMultilevelBSplineSurface.h"

#include <vtkAlgorithm.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pointdetail::testing_vtk
{

/// Polydata with the given points (one vertex cell each), and optional UV and Normals arrays.
vtkSmartPointer<vtkPolyData> MakePolyData(
  const Points3& points, const Points2* uv = nullptr, const Points3* normals = nullptr);

Points3 GetPoints(vtkPolyData* data);
Points3 GetVectors(vtkPolyData* data, const char* name);
Points2 GetVectors2(vtkPolyData* data, const char* name);

/// A real scan from ../shared/data, its vertices as a point cloud (empty when missing).
vtkSmartPointer<vtkPolyData> ReadSharedModel(const std::string& file);
std::string SharedDataPath(const std::string& file);

/// The base surface of a patch with UV and the detail over it, as a pipeline: Fit's output 0
/// is the lattice, Extraction's output the detailed points.
struct FittedDetail
{
  vtkNew<vtkMultilevelBSplineSurface> Fit;
  vtkNew<vtkGeometricDetailExtraction> Extraction;

  explicit FittedDetail(vtkPolyData* input, int levels = 3, int initialLatticeSize = 4)
  {
    this->Fit->SetInputData(input);
    this->Fit->SetNumberOfLevels(levels);
    this->Fit->SetInitialLatticeSize(initialLatticeSize);
    this->Extraction->SetInputData(input);
    this->Extraction->SetLatticeConnection(this->Fit->GetOutputPort(0));
  }
};

/// Updates the algorithm with its errors captured (io::VtkMessageCapture); returns (succeeded,
/// its error messages).
std::pair<bool, std::string> UpdateCapturingErrors(vtkAlgorithm* algorithm);

} // namespace pointdetail::testing_vtk
