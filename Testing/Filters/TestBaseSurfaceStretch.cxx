// vtkBaseSurfaceStretch through its VTK interface: by a vector, along a path, and errors.
#include "FilterTestUtilities.h"

#include "vtkBaseSurfaceStretch.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMultilevelBSplineSurface.h"

#include <vtkNew.h>

#include <gtest/gtest.h>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

TEST(BaseSurfaceStretch, TheHandleAndItsDetailMove)
{
  const auto patch = synthetic::MakeBumpyGrid(60, { { 0.5, 0.5, 0.05, 0.01 } });
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);
  FittedDetail detail(input);
  auto& fit = detail.Fit;
  auto& extraction = detail.Extraction;
  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputConnection(fit->GetOutputPort(0));
  stretch->SetHandlePoint(0.5, 0.5, 0.0);
  stretch->SetRadius(0.3);
  auto path =
    MakePolyData({ Vector3(0.5, 0.5, 0.0), Vector3(0.5, 0.5, 0.1), Vector3(0.52, 0.5, 0.15) });
  stretch->SetPathData(path);
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(extraction->GetOutputPort());
  mapping->SetLatticeConnection(stretch->GetOutputPort());
  mapping->Update();
  const Points3 result = GetPoints(mapping->GetOutput());
  double top = 0.0;
  for (std::size_t i = 0; i < result.size(); ++i)
  {
    top = std::max(top, result[i].z());
  }
  EXPECT_NEAR(top, 0.15 + 0.01, 0.05 * 0.15); // dragged up the path, the bump on top

  // without a path: by the vector
  vtkNew<vtkBaseSurfaceStretch> byVector;
  byVector->SetInputConnection(fit->GetOutputPort(0));
  byVector->SetHandlePoint(0.5, 0.5, 0.0);
  byVector->SetRadius(0.3);
  byVector->SetMove(0, 0, -0.1);
  mapping->SetLatticeConnection(byVector->GetOutputPort());
  mapping->Update();
  double bottom = 1.0;
  for (const auto& p : GetPoints(mapping->GetOutput()))
  {
    bottom = std::min(bottom, p.z());
  }
  EXPECT_NEAR(bottom, -0.1, 0.05 * 0.1);
}

TEST(BaseSurfaceStretch, BadInputFailsWithAClearError)
{
  const auto patch = synthetic::MakeBumpyGrid(20, {});
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(MakePolyData(patch.Points, &patch.UV));
  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputConnection(fit->GetOutputPort(0));
  stretch->SetHandlePoint(5, 5, 5);
  stretch->SetRadius(0.2);
  auto [ok, message] = UpdateCapturingErrors(stretch);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("not on the patch"), std::string::npos) << message;
  stretch->SetHandlePoint(0.5, 0.5, 0);
  stretch->SetPathData(MakePolyData({ Vector3(0.5, 0.5, 0) }));
  std::tie(ok, message) = UpdateCapturingErrors(stretch);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("two points"), std::string::npos) << message;
}
