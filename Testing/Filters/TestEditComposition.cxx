// The editing operators compose: several edits in a row, then mapping, give what one combined
// edit gives (direct FFD steps add up to one FFD, two twists about one axis to one twist, two
// strokes to one), and a mapping filter updated incrementally through the chain ends where a
// fresh mapping onto the combined lattice is.
#include "FilterTestUtilities.h"

#include "vtkBaseSurfaceDirectFFD.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkPointDetailData.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{
// the surface point at (0.5, 0.5) raised by `lift`, the one at (0.2, 0.8) pinned
vtkSmartPointer<vtkPolyData> Lift(double lift)
{
  const Points2 where = { Vector2(0.5, 0.5), Vector2(0.2, 0.8) };
  auto constraints = MakePolyData({ Vector3(0.5, 0.5, lift), Vector3(0.2, 0.8, 0.0) }, &where);
  vtkNew<vtkIntArray> pinned;
  pinned->SetName("Pinned");
  pinned->InsertNextValue(0);
  pinned->InsertNextValue(1);
  constraints->GetPointData()->AddArray(pinned);
  return constraints;
}

// a stroke across the patch at v = 0.7, pushing by `amount` along z
vtkSmartPointer<vtkPolyData> Stroke(double amount)
{
  const Points2 uv = { Vector2(0.2, 0.7), Vector2(0.5, 0.7), Vector2(0.8, 0.7) };
  auto stroke =
    MakePolyData({ Vector3(0.2, 0.7, 0), Vector3(0.5, 0.7, 0), Vector3(0.8, 0.7, 0) }, &uv);
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  for (int k = 0; k < 3; ++k)
  {
    displacement->InsertNextTuple3(0.0, 0.0, amount);
  }
  stroke->GetPointData()->AddArray(displacement);
  return stroke;
}

vtkSmartPointer<vtkAlgorithm> Then(vtkAlgorithm* previous, vtkSmartPointer<vtkAlgorithm> edit)
{
  edit->SetInputConnection(0, previous->GetOutputPort(0));
  return edit;
}

vtkSmartPointer<vtkAlgorithm> FFD(double lift)
{
  auto ffd = vtkSmartPointer<vtkBaseSurfaceDirectFFD>::New();
  ffd->SetConstraintsData(Lift(lift));
  return ffd;
}

// about the surface point `handle`: a turn about a point on the surface leaves it where it is,
// so the second twist turns about the same point as the first
vtkSmartPointer<vtkAlgorithm> Twist(double degrees, const Vector3& handle)
{
  auto twist = vtkSmartPointer<vtkBaseSurfaceTwist>::New();
  twist->SetHandlePoint(handle.data());
  twist->SetAngle(degrees);
  twist->SetRadius(0.5); // the handle's support (two spans of 1/16) turns rigidly: it stays put
  twist->SetFalloff(0.5);
  twist->SetAxis(0, 0, 1);
  twist->SetLevel(0);
  return twist;
}

vtkSmartPointer<vtkAlgorithm> Sculpt(double amount)
{
  auto sculpt = vtkSmartPointer<vtkBaseSurfaceSculpt>::New();
  sculpt->SetStrokeData(Stroke(amount));
  sculpt->SetLevel(1);
  return sculpt;
}
} // namespace

TEST(EditComposition, SeveralEditsEqualOneCombinedEdit)
{
  const auto patch =
    synthetic::MakeBumpyGrid(60, { { 0.5, 0.5, 0.06, 0.01 }, { 0.3, 0.3, 0.05, 0.01 } });
  FittedDetail detail(MakePolyData(patch.Points, &patch.UV, &patch.Normals));
  const double diagonal = std::sqrt(3.0);
  // the twists' handle: the surface point at (0.3, 0.3) after the lift
  auto lifted = Then(detail.Fit, FFD(0.12));
  lifted->Update();
  BSplineLattice afterLift;
  std::string error;
  ASSERT_TRUE(vtkPointDetailData::ReadLattice(
    vtkPolyData::SafeDownCast(lifted->GetOutputDataObject(0)), afterLift, error));
  const Vector3 handle = afterLift.Evaluate(0.3, 0.3);

  // in a row: two FFD steps, two twists, two strokes, the mapping updated after each
  vtkNew<vtkGeometricDetailMapping> incremental;
  incremental->SetInputConnection(detail.Extraction->GetOutputPort());
  std::vector<vtkSmartPointer<vtkAlgorithm>> chain;
  vtkAlgorithm* last = detail.Fit;
  for (auto edit :
    { FFD(0.05), FFD(0.12), Twist(30, handle), Twist(50, handle), Sculpt(0.02), Sculpt(0.04) })
  {
    chain.push_back(Then(last, edit));
    last = chain.back();
    incremental->SetLatticeConnection(last->GetOutputPort(0));
    incremental->Update();
  }
  // combined: one of each
  std::vector<vtkSmartPointer<vtkAlgorithm>> combined;
  last = detail.Fit;
  for (auto edit : { FFD(0.12), Twist(80, handle), Sculpt(0.06) })
  {
    combined.push_back(Then(last, edit));
    last = combined.back();
  }
  vtkNew<vtkGeometricDetailMapping> once;
  once->SetInputConnection(detail.Extraction->GetOutputPort());
  once->SetLatticeConnection(last->GetOutputPort(0));
  once->Update();

  const Points3 inARow = GetPoints(vtkPolyData::SafeDownCast(chain.back()->GetOutputDataObject(0)));
  const Points3 inOne = GetPoints(vtkPolyData::SafeDownCast(last->GetOutputDataObject(0)));
  ASSERT_EQ(inARow.size(), inOne.size());
  double lattice = 0.0;
  for (std::size_t c = 0; c < inOne.size(); ++c)
  {
    lattice = std::max(lattice, (inARow[c] - inOne[c]).norm());
  }
  EXPECT_LT(lattice, 1e-12 * diagonal);

  const Points3 mapped = GetPoints(incremental->GetOutput());
  const Points3 expected = GetPoints(once->GetOutput());
  const Points3 original = GetPoints(detail.Extraction->GetOutput());
  double worst = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    worst = std::max(worst, (mapped[i] - expected[i]).norm());
    moved = std::max(moved, (expected[i] - original[i]).norm());
  }
  EXPECT_LT(worst, 1e-12 * diagonal);
  EXPECT_GT(moved, 0.1); // the edits did something
}
