// vtkBaseSurfaceDirectFFD through its VTK interface: targets met, detail carried along, errors.
#include "FilterTestUtilities.h"

#include "BSplineLattice.h"
#include "vtkBaseSurfaceDirectFFD.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMultilevelBSplineSurface.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{
BSplineLattice ToLattice(vtkPolyData* data)
{
  vtkDataArray* dims = data->GetFieldData()->GetArray("LatticeDimensions");
  vtkDataArray* bounds = data->GetFieldData()->GetArray("ParameterBounds");
  BSplineLattice lattice(static_cast<int>(dims->GetComponent(0, 0)) - 3,
    static_cast<int>(dims->GetComponent(0, 1)) - 3,
    { bounds->GetComponent(0, 0), bounds->GetComponent(0, 1), bounds->GetComponent(0, 2),
      bounds->GetComponent(0, 3) });
  lattice.Points() = GetPoints(data);
  return lattice;
}
} // namespace

TEST(BaseSurfaceDirectFFD, MovesTheBaseSurfaceThroughTheTargets)
{
  const auto patch = synthetic::MakeBumpyGrid(50, { { 0.5, 0.5, 0.1, 0.02 } });
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(input);
  fit->SetNumberOfLevels(3);
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputData(input);
  extraction->SetLatticeConnection(fit->GetOutputPort(0));

  const Points2 where = { Vector2(0.5, 0.5), Vector2(0.2, 0.8) };
  const Points3 targets = { Vector3(0.5, 0.5, 0.3), Vector3(0.2, 0.8, 0.0) };
  auto constraints = MakePolyData(targets, &where);
  vtkNew<vtkIntArray> pinned;
  pinned->SetName("Pinned");
  pinned->InsertNextValue(0);
  pinned->InsertNextValue(1);
  constraints->GetPointData()->AddArray(pinned);

  vtkNew<vtkBaseSurfaceDirectFFD> ffd;
  ffd->SetInputConnection(fit->GetOutputPort(0));
  ffd->SetConstraintsData(constraints);
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(extraction->GetOutputPort());
  mapping->SetLatticeConnection(ffd->GetOutputPort());
  mapping->Update();

  const BSplineLattice before = ToLattice(fit->GetOutput(0));
  const BSplineLattice after = ToLattice(ffd->GetOutput());
  const double diagonal = std::sqrt(input->GetLength2());
  EXPECT_LT((after.Evaluate(0.5, 0.5) - targets[0]).norm(), 1e-9 * diagonal);
  EXPECT_LT(
    (after.Evaluate(0.2, 0.8) - before.Evaluate(0.2, 0.8)).norm(), 1e-9 * diagonal); // pinned
  EXPECT_LT(
    ffd->GetOutput()->GetFieldData()->GetArray("MaximumConstraintError")->GetComponent(0, 0),
    1e-9 * diagonal);
  // the detail rides on the edit: the bump's top rose with the base to the target (to a tenth
  // of the bump's height, which the base of 8 spans mostly holds; unedited, the top is at 0.02)
  const Points3 mapped = GetPoints(mapping->GetOutput());
  double top = -1.0;
  for (const auto& p : mapped)
  {
    top = std::max(top, p.z());
  }
  EXPECT_NEAR(top, 0.3, 0.1 * 0.02);
}

TEST(BaseSurfaceDirectFFD, BadConstraintsFailWithAClearError)
{
  const auto patch = synthetic::MakeBumpyGrid(20, {});
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(MakePolyData(patch.Points, &patch.UV));
  vtkNew<vtkBaseSurfaceDirectFFD> ffd;
  ffd->SetInputConnection(fit->GetOutputPort(0));
  ffd->SetConstraintsData(vtkSmartPointer<vtkPolyData>::New());
  auto [ok, message] = UpdateCapturingErrors(ffd);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("no constraints"), std::string::npos) << message;

  const Points2 outside = { Vector2(2.0, 0.5) };
  ffd->SetConstraintsData(MakePolyData({ Vector3(0, 0, 1) }, &outside));
  std::tie(ok, message) = UpdateCapturingErrors(ffd);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("outside the parameter domain"), std::string::npos) << message;

  const Points2 same = { Vector2(0.5, 0.5), Vector2(0.5, 0.5) };
  ffd->SetConstraintsData(MakePolyData({ Vector3(0, 0, 1), Vector3(0, 0, 2) }, &same));
  std::tie(ok, message) = UpdateCapturingErrors(ffd);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("contradict"), std::string::npos) << message;

  ffd->SetConstraintsData(MakePolyData({ Vector3(0, 0, 1) })); // no UV
  std::tie(ok, message) = UpdateCapturingErrors(ffd);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("UV"), std::string::npos) << message;
}
