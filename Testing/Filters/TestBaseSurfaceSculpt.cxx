// vtkBaseSurfaceSculpt through its VTK interface: the stroke bends the base, the detail rides.
#include "FilterTestUtilities.h"

#include "vtkBaseSurfaceSculpt.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMultilevelBSplineSurface.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>

#include <gtest/gtest.h>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

TEST(BaseSurfaceSculpt, TheStrokeRaisesWhatIsUnderItAndNothingFar)
{
  const std::vector<synthetic::Bump> bumps = { { 0.5, 0.5, 0.06, 0.01 },
    { 0.5, 0.06, 0.05, 0.01 } };
  const auto patch = synthetic::MakeBumpyGrid(70, bumps);
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(input);
  fit->SetNumberOfLevels(4);
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputData(input);
  extraction->SetLatticeConnection(fit->GetOutputPort(0));
  // a stroke drawn on the surface, in 3D: it is projected onto the base surface
  auto stroke =
    MakePolyData({ Vector3(0.2, 0.5, 0.0), Vector3(0.5, 0.5, 0.01), Vector3(0.8, 0.5, 0.0) });
  vtkNew<vtkBaseSurfaceSculpt> sculpt;
  sculpt->SetInputConnection(fit->GetOutputPort(0));
  sculpt->SetStrokeData(stroke);
  sculpt->SetStrength(0.05);
  sculpt->SetLevel(1);
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(extraction->GetOutputPort());
  mapping->SetLatticeConnection(sculpt->GetOutputPort());
  mapping->Update();
  EXPECT_EQ(sculpt->GetOutput()->GetFieldData()->GetArray("SculptLevel")->GetComponent(0, 0), 1);

  const Points3 result = GetPoints(mapping->GetOutput());
  double top = 0.0, far = 0.0;
  for (std::size_t i = 0; i < result.size(); ++i)
  {
    if ((patch.UV[i] - Vector2(0.5, 0.5)).norm() < 0.01)
    {
      top = std::max(top, result[i].z());
    }
    if (patch.UV[i].y() < 0.11)
    {
      far = std::max(far, (result[i] - patch.Points[i]).norm());
    }
  }
  EXPECT_NEAR(top, 0.01 + 0.05, 0.05 * 0.05); // the bump top rose by the stroke's strength
  EXPECT_LT(far, 1e-10); // outside the stroke's support nothing moved (but rounding)
}

TEST(BaseSurfaceSculpt, BadStrokesFailWithAClearError)
{
  const auto patch = synthetic::MakeBumpyGrid(20, {});
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(MakePolyData(patch.Points, &patch.UV));
  vtkNew<vtkBaseSurfaceSculpt> sculpt;
  sculpt->SetInputConnection(fit->GetOutputPort(0));
  sculpt->SetStrokeData(MakePolyData({ Vector3(0.5, 0.5, 0) }));
  auto [ok, message] = UpdateCapturingErrors(sculpt);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("two points"), std::string::npos) << message;
  sculpt->SetStrokeData(MakePolyData({ Vector3(0.2, 0.5, 0), Vector3(0.8, 0.5, 0) }));
  sculpt->SetWidth(0.0);
  std::tie(ok, message) = UpdateCapturingErrors(sculpt);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("Width"), std::string::npos) << message;
  sculpt->SetStrokeData(MakePolyData({ Vector3(0.5, 0.5, 0), Vector3(0.5, 0.5, 0) }));
  sculpt->SetLevel(1);
  std::tie(ok, message) = UpdateCapturingErrors(sculpt);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("zero length"), std::string::npos) << message;
}
