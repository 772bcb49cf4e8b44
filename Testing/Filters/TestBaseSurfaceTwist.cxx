// vtkBaseSurfaceTwist through its VTK interface: the detail turns with the base; a handle off
// the patch is an error.
#include "FilterTestUtilities.h"

#include "vtkBaseSurfaceTwist.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMultilevelBSplineSurface.h"

#include <vtkFieldData.h>
#include <vtkNew.h>

#include <gtest/gtest.h>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

TEST(BaseSurfaceTwist, TheDetailTurnsWithTheBase)
{
  const std::vector<synthetic::Bump> bumps = { { 0.45, 0.5, 0.03, 0.01 },
    { 0.55, 0.5, 0.03, 0.01 } };
  const auto patch = synthetic::MakeBumpyGrid(100, bumps, 0.0);
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);
  FittedDetail detail(input);
  auto& fit = detail.Fit;
  auto& extraction = detail.Extraction;
  vtkNew<vtkBaseSurfaceTwist> twist;
  twist->SetInputConnection(fit->GetOutputPort(0));
  twist->SetHandlePoint(0.5, 0.5, 0.02);
  twist->SetAngle(90);
  twist->SetRadius(0.35);
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(extraction->GetOutputPort());
  mapping->SetLatticeConnection(twist->GetOutputPort());
  mapping->Update();
  const Points3 result = GetPoints(mapping->GetOutput());
  // where each bump went: the centroid of its upper half, and its height
  Vector3 center[2] = { Vector3::Zero(), Vector3::Zero() };
  double count[2] = { 0, 0 }, before[2] = { 0, 0 }, after[2] = { 0, 0 };
  for (std::size_t i = 0; i < result.size(); ++i)
  {
    for (int b = 0; b < 2; ++b)
    {
      if ((patch.UV[i] - Vector2(bumps[b].X, bumps[b].Y)).norm() < bumps[b].Radius)
      {
        before[b] = std::max(before[b], patch.Points[i].z());
        after[b] = std::max(after[b], result[i].z());
        if (patch.Points[i].z() > 0.5 * bumps[b].Height)
        {
          center[b] += result[i];
          count[b] += 1;
        }
      }
    }
  }
  const Vector2 direction = (center[1] / count[1] - center[0] / count[0]).head<2>().normalized();
  EXPECT_GT(std::abs(direction.y()), std::cos(5 * M_PI / 180)); // along x before, along y now
  for (int b = 0; b < 2; ++b)
  {
    EXPECT_NEAR(after[b], before[b], 0.02 * before[b]); // the flat base: heights are z
  }
  // the level was chosen for the falloff band (0.7 x 0.35 = 0.245: 4 spans of 1/16) and reported
  vtkDataArray* level = twist->GetOutput()->GetFieldData()->GetArray("EditLevel");
  ASSERT_NE(level, nullptr);
  EXPECT_EQ(level->GetTuple1(0), 0);
}

TEST(BaseSurfaceTwist, AHandleOffThePatchIsAnError)
{
  const auto patch = synthetic::MakeBumpyGrid(20, {});
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(MakePolyData(patch.Points, &patch.UV));
  vtkNew<vtkBaseSurfaceTwist> twist;
  twist->SetInputConnection(fit->GetOutputPort(0));
  twist->SetHandlePoint(0.5, 0.5, 3.0);
  twist->SetAngle(45);
  twist->SetRadius(0.2);
  auto [ok, message] = UpdateCapturingErrors(twist);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("not on the patch"), std::string::npos) << message;
  twist->SetHandlePoint(0.5, 0.5, 0.0);
  twist->SetRadius(0.0);
  std::tie(ok, message) = UpdateCapturingErrors(twist);
  EXPECT_FALSE(ok);
}
