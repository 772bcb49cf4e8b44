// PointDetail filter tests: building VTK inputs and reading outputs.
#pragma once

#include "SyntheticPatches.h"

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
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

/// Collects the error messages an algorithm emits during an update, instead of printing them.
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override;
  bool HasError() const { return !this->Messages.empty(); }
  std::string Messages;
};

/// Updates the algorithm with its errors captured; returns (succeeded, messages).
std::pair<bool, std::string> UpdateCapturingErrors(vtkAlgorithm* algorithm);

} // namespace pointdetail::testing_vtk
