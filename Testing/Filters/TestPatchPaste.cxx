// vtkPatchPaste through its VTK interface: a pasted patch rides on an edit of the host's base
// surface with its own detail; the host's covered points leave its second output; a patch off
// the host, or a host without parameters, is a clear error.
#include "FilterTestUtilities.h"

#include "vtkBaseSurfaceStretch.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPatchPaste.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{
// points of a finer bumpy grid within 0.15 of (0.5, 0.5)
Points3 BumpyDisk(const synthetic::Bump& bump)
{
  const auto grid = synthetic::MakeBumpyGrid(121, { bump }, 0.3, 5);
  Points3 disk;
  for (std::size_t i = 0; i < grid.Points.size(); ++i)
  {
    if ((grid.UV[i] - Vector2(0.5, 0.5)).norm() <= 0.15)
    {
      disk.push_back(grid.Points[i]);
    }
  }
  return disk;
}
} // namespace

TEST(PatchPaste, ThePastedPatchRidesOnAStretchOfTheHost)
{
  const auto host = synthetic::MakeBumpyGrid(80, {});
  FittedDetail detail(MakePolyData(host.Points, &host.UV, &host.Normals));
  auto& fit = detail.Fit;
  auto& hostDetail = detail.Extraction;
  const synthetic::Bump bump{ 0.5, 0.5, 0.06, 0.02 };
  const Points3 disk = BumpyDisk(bump);
  vtkNew<vtkPatchPaste> paste;
  // the piece comes with a DetailNormal over its own old base (it has no normals now): not passed
  // on
  auto piece = MakePolyData(disk);
  vtkNew<vtkDoubleArray> stale;
  stale->SetName("DetailNormal");
  stale->SetNumberOfComponents(3);
  stale->SetNumberOfTuples(piece->GetNumberOfPoints());
  stale->Fill(1.0);
  piece->GetPointData()->AddArray(stale);
  // and its own fields and its ids in the model it was cut from
  vtkNew<vtkDoubleArray> intensity;
  intensity->SetName("Intensity");
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("OriginalIds");
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    intensity->InsertNextValue(0.5 * static_cast<double>(i));
    ids->InsertNextValue(1000 + i);
  }
  piece->GetPointData()->AddArray(intensity);
  piece->GetPointData()->AddArray(ids);
  vtkNew<vtkDoubleArray> header;
  header->SetName("LASHeader");
  header->InsertNextValue(7.0);
  hostDetail->Update();
  vtkNew<vtkPolyData> hostWithHeader;
  hostWithHeader->ShallowCopy(hostDetail->GetOutput());
  hostWithHeader->GetFieldData()->AddArray(header);
  paste->SetInputData(piece);
  paste->SetHostData(hostWithHeader);
  paste->SetLatticeConnection(fit->GetOutputPort(0));
  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputConnection(fit->GetOutputPort(0));
  stretch->SetHandlePoint(0.5, 0.5, 0.0);
  stretch->SetMove(0.0, 0.0, 0.2);
  stretch->SetRadius(0.45);
  vtkNew<vtkGeometricDetailMapping> patchMapping;
  patchMapping->SetInputConnection(paste->GetOutputPort(0));
  patchMapping->SetLatticeConnection(stretch->GetOutputPort());
  vtkNew<vtkGeometricDetailMapping> hostMapping;
  hostMapping->SetInputConnection(paste->GetOutputPort(1));
  hostMapping->SetLatticeConnection(stretch->GetOutputPort());
  patchMapping->Update();
  hostMapping->Update();

  vtkPolyData* pasted = paste->GetOutput(0);
  const vtkIdType covered =
    static_cast<vtkIdType>(pasted->GetFieldData()->GetArray("CoveredHostPoints")->GetTuple1(0));
  // pi 0.15^2 of the host's 80 x 80 points per unit area, within the rim's row
  EXPECT_NEAR(static_cast<double>(covered), M_PI * 0.15 * 0.15 * 79 * 79, 2 * M_PI * 0.15 * 79);
  EXPECT_EQ(
    paste->GetOutput(1)->GetNumberOfPoints(), static_cast<vtkIdType>(host.Points.size()) - covered);
  ASSERT_NE(pasted->GetPointData()->GetArray("Detail"), nullptr);
  EXPECT_EQ(pasted->GetPointData()->GetArray("DetailNormal"), nullptr);
  // the pasted points keep their fields; their ids are their source's, under another name; the
  // host keeps its header
  vtkDataArray* pastedIntensity = pasted->GetPointData()->GetArray("Intensity");
  ASSERT_NE(pastedIntensity, nullptr);
  EXPECT_EQ(pastedIntensity->GetComponent(7, 0), 3.5);
  EXPECT_EQ(pasted->GetPointData()->GetArray("OriginalIds"), nullptr);
  vtkDataArray* sourceIds = pasted->GetPointData()->GetArray("SourceOriginalIds");
  ASSERT_NE(sourceIds, nullptr);
  EXPECT_EQ(sourceIds->GetComponent(7, 0), 1007.0);
  EXPECT_NE(paste->GetOutput(1)->GetFieldData()->GetArray("LASHeader"), nullptr);

  // the bump's top went up with the handle, its height kept (the normal there stays z)
  const Points3 after = GetPoints(patchMapping->GetOutput());
  std::size_t top = 0;
  for (std::size_t i = 0; i < disk.size(); ++i)
  {
    if (disk[i].z() > disk[top].z())
    {
      top = i;
    }
  }
  EXPECT_LT((after[top] - disk[top] - Vector3(0, 0, 0.2)).norm(), 0.02 * bump.Height);
  // the host's remaining points moved as the host's own detail: near the rim they rose too
  const Points3 hostAfter = GetPoints(hostMapping->GetOutput());
  const Points3 hostBefore = GetPoints(paste->GetOutput(1));
  double rimLift = 0.0;
  for (std::size_t i = 0; i < hostAfter.size(); ++i)
  {
    if ((hostBefore[i].head<2>() - Vector2(0.5, 0.5)).norm() < 0.17)
    {
      rimLift = std::max(rimLift, hostAfter[i].z() - hostBefore[i].z());
    }
  }
  EXPECT_GT(rimLift, 0.1);
}

TEST(PatchPaste, APatchOffTheHostOrAHostWithoutParametersIsAnError)
{
  const auto host = synthetic::MakeBumpyGrid(40, {});
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(MakePolyData(host.Points, &host.UV));
  Points3 far = BumpyDisk({ 0.5, 0.5, 0.06, 0.02 });
  for (auto& p : far)
  {
    p.x() += 10.0;
  }
  vtkNew<vtkPatchPaste> paste;
  paste->SetInputData(MakePolyData(far));
  paste->SetHostData(MakePolyData(host.Points, &host.UV));
  paste->SetLatticeConnection(fit->GetOutputPort(0));
  auto [ok, message] = UpdateCapturingErrors(paste);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("does not lie over the host"), std::string::npos) << message;
  paste->SetInputData(MakePolyData(BumpyDisk({ 0.5, 0.5, 0.06, 0.02 })));
  paste->SetHostData(MakePolyData(host.Points));
  std::tie(ok, message) = UpdateCapturingErrors(paste);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("UV"), std::string::npos) << message;
}
