// vtkMeshlessParameterization and vtkGeometricDetailBlend through their VTK interface.
#include "FilterTestUtilities.h"

#include "vtkGeometricDetailBlend.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkMeshlessParameterization.h"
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

// a disk patch as the selection stage delivers it: points, normals, BoundaryIndex
vtkSmartPointer<vtkPolyData> DiskPolyData(const synthetic::DiskPatch& patch)
{
  auto data = MakePolyData(patch.Points, nullptr, &patch.Normals);
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("BoundaryIndex");
  boundary->SetNumberOfValues(static_cast<vtkIdType>(patch.Points.size()));
  boundary->FillValue(-1);
  for (std::size_t k = 0; k < patch.Boundary.size(); ++k)
  {
    boundary->SetValue(patch.Boundary[k], static_cast<int>(k));
  }
  data->GetPointData()->AddArray(boundary);
  return data;
}

} // namespace

TEST(MeshlessParameterizationFilter, WritesUVOnTheRectangleWithoutFoldOvers)
{
  const auto patch = synthetic::MakeDisk(80, 200, synthetic::SphereCap(1.0));
  auto input = DiskPolyData(patch);
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(input);
  parameterization->SetSimplifiedPointCount(1500);
  parameterization->SetParameterBounds(0, 2, -1, 1);
  parameterization->ComputeFoldOversOn();
  parameterization->Update();
  vtkPolyData* output = parameterization->GetOutput();
  const Points2 uv = GetVectors2(output, "UV");
  ASSERT_EQ(uv.size(), patch.Points.size());
  // a double UV as texture coordinates would break vtkPLYWriter (it takes float ones only)
  EXPECT_EQ(output->GetPointData()->GetTCoords(), nullptr);
  for (Index b : patch.Boundary)
  {
    const Vector2& q = uv[b];
    const double side =
      std::min({ std::abs(q.x()), std::abs(q.x() - 2), std::abs(q.y() + 1), std::abs(q.y() - 1) });
    EXPECT_LT(side, 1e-12);
  }
  for (const auto& q : uv)
  {
    EXPECT_GE(q.x(), 0.0);
    EXPECT_LE(q.x(), 2.0);
    EXPECT_GE(q.y(), -1.0);
    EXPECT_LE(q.y(), 1.0);
  }
  vtkFieldData* fd = output->GetFieldData();
  ASSERT_NE(fd->GetArray("FoldOverCount"), nullptr);
  EXPECT_EQ(fd->GetArray("FoldOverCount")->GetComponent(0, 0), 0);
  EXPECT_GT(fd->GetArray("FoldOverTriangles")->GetComponent(0, 0),
    static_cast<double>(patch.Points.size()));
  EXPECT_EQ(fd->GetArray("Corners")->GetNumberOfTuples(), 4);
  const double solved = fd->GetArray("SolvedPointCount")->GetComponent(0, 0);
  EXPECT_LT(solved, patch.Points.size() / 2.0);
  vtkDataArray* simplified = output->GetPointData()->GetArray("Simplified");
  ASSERT_NE(simplified, nullptr);
  double marked = 0;
  for (vtkIdType i = 0; i < simplified->GetNumberOfTuples(); ++i)
  {
    marked += simplified->GetComponent(i, 0);
  }
  EXPECT_EQ(marked, solved);
}

TEST(MeshlessParameterizationFilter, BadInputFailsWithAClearError)
{
  const auto patch = synthetic::MakeDisk(20, 40, synthetic::BumpyPlane({}));
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(MakePolyData(patch.Points));
  auto [ok, message] = UpdateCapturingErrors(parameterization);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("BoundaryIndex"), std::string::npos) << message;

  auto twice = DiskPolyData(patch);
  auto* boundary = vtkIntArray::SafeDownCast(twice->GetPointData()->GetArray("BoundaryIndex"));
  boundary->SetValue(patch.Boundary[1], 0);
  parameterization->SetInputData(twice);
  std::tie(ok, message) = UpdateCapturingErrors(parameterization);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("same BoundaryIndex"), std::string::npos) << message;

  parameterization->SetInputData(DiskPolyData(patch));
  parameterization->SetCorners(0, 5, 10, 400);
  std::tie(ok, message) = UpdateCapturingErrors(parameterization);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("corner"), std::string::npos) << message;
}

TEST(GeometricDetailBlendFilter, TakesTheSourceInsideAndTheTargetOutside)
{
  // target: small bumps; source: a large bump in the middle. Same grid, same parameters.
  const auto target =
    synthetic::MakeBumpyGrid(60, { { 0.2, 0.2, 0.1, 0.01 }, { 0.8, 0.8, 0.1, 0.01 } });
  const auto source = synthetic::MakeBumpyGrid(45, { { 0.5, 0.5, 0.2, 0.05 } });
  auto targetData = MakePolyData(target.Points, &target.UV, &target.Normals);
  auto sourceData = MakePolyData(source.Points, &source.UV, &source.Normals);
  vtkNew<vtkMultilevelBSplineSurface> targetFit;
  targetFit->SetInputData(targetData);
  targetFit->SetNumberOfLevels(2);
  vtkNew<vtkMultilevelBSplineSurface> sourceFit;
  sourceFit->SetInputData(sourceData);
  sourceFit->SetNumberOfLevels(2);
  vtkNew<vtkGeometricDetailExtraction> targetDetail;
  targetDetail->SetInputData(targetData);
  targetDetail->SetLatticeConnection(targetFit->GetOutputPort(0));
  targetDetail->ProjectToBaseSurfaceOff(); // keep the grid parameters, to compare point by point
  vtkNew<vtkGeometricDetailExtraction> sourceDetail;
  sourceDetail->SetInputData(sourceData);
  sourceDetail->SetLatticeConnection(sourceFit->GetOutputPort(0));
  sourceDetail->ProjectToBaseSurfaceOff();
  vtkNew<vtkGeometricDetailBlend> blend;
  blend->SetInputConnection(targetDetail->GetOutputPort());
  blend->SetSourceDetailConnection(sourceDetail->GetOutputPort());
  blend->SetLatticeConnection(targetFit->GetOutputPort(0));
  blend->SetRegionShapeToDisk();
  blend->SetCenter(0.5, 0.5);
  blend->SetEffectiveRadius(0.25);
  blend->SetFilterRadius(0.4);
  blend->Update();

  vtkPolyData* output = blend->GetOutput();
  const Points3 result = GetPoints(output);
  const Points3 blended = GetVectors(output, "Detail");
  const Points3 own = GetVectors(output, "TargetDetail");
  vtkDataArray* weight = output->GetPointData()->GetArray("BlendWeight");
  ASSERT_NE(weight, nullptr);
  double topInside = 0.0;
  for (std::size_t i = 0; i < result.size(); ++i)
  {
    const double r = (target.UV[i] - Vector2(0.5, 0.5)).norm();
    const double f = weight->GetComponent(static_cast<vtkIdType>(i), 0);
    if (r > 0.4)
    {
      // outside the filter region: the target exactly
      EXPECT_EQ(f, 0.0);
      EXPECT_LT((result[i] - target.Points[i]).norm(), 1e-12);
    }
    if (r < 0.25)
    {
      EXPECT_EQ(f, 1.0);
      topInside = std::max(topInside, blended[i].z());
    }
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    // the blend is a convex combination of the two details: it leaves the target's own by at
    // most its weight times their difference (the details are under 0.06, the bump's 0.05 and
    // what the bases leave)
    EXPECT_LE((blended[i] - own[i]).norm(), f * 0.12) << i;
  }
  // the source's big bump arrived: inside, the detail is the source's (the part of its 0.05
  // bump that the source's base of 4 spans does not hold)
  const Points3 sourceOwn = GetVectors(sourceDetail->GetOutput(), "Detail");
  double sourceTop = 0.0;
  for (std::size_t i = 0; i < sourceOwn.size(); ++i)
  {
    if ((source.UV[i] - Vector2(0.5, 0.5)).norm() < 0.25)
      sourceTop = std::max(sourceTop, sourceOwn[i].z());
  }
  EXPECT_NEAR(topInside, sourceTop, 0.05 * sourceTop);
  EXPECT_GT(sourceTop, 0.25 * 0.05);

  // SourceDetailScale scales what is blended in, nothing else
  blend->SetSourceDetailScale(2.0);
  blend->Update();
  const Points3 doubled = GetVectors(blend->GetOutput(), "Detail");
  for (std::size_t i = 0; i < doubled.size(); ++i)
  {
    const double r = (target.UV[i] - Vector2(0.5, 0.5)).norm();
    if (r < 0.25)
    {
      EXPECT_LT((doubled[i] - 2.0 * blended[i]).norm(), 1e-12);
    }
    if (r > 0.4)
    {
      EXPECT_EQ(doubled[i], blended[i]);
    }
  }
}

TEST(GeometricDetailBlendFilter, BadRegionsFailWithAClearError)
{
  const auto grid = synthetic::MakeBumpyGrid(10, {});
  auto data = MakePolyData(grid.Points, &grid.UV);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(data);
  vtkNew<vtkGeometricDetailExtraction> detail;
  detail->SetInputData(data);
  detail->SetLatticeConnection(fit->GetOutputPort(0));
  vtkNew<vtkGeometricDetailBlend> blend;
  blend->SetInputConnection(detail->GetOutputPort());
  blend->SetSourceDetailConnection(detail->GetOutputPort());
  blend->SetLatticeConnection(fit->GetOutputPort(0));
  blend->SetEffectiveRegion(0.2, 0.8, 0.2, 0.8);
  blend->SetFilterRegion(0.2, 0.9, 0.1, 0.9);
  auto [ok, message] = UpdateCapturingErrors(blend);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("belt"), std::string::npos) << message;
  blend->SetFilterRegion(0.1, 0.9, 0.1, 0.9);
  blend->SetSourceDetailData(data); // no Detail array
  std::tie(ok, message) = UpdateCapturingErrors(blend);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("Detail"), std::string::npos) << message;
}
