// The whole detail pipeline on the real scans of ../shared/data: every point comes back through
// extraction and mapping, and the fold-overs of the scan's own triangles in UV are counted.
#include "FilterTestUtilities.h"

#include "FoldOverCount.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{

struct ScanCase
{
  const char* File;
  double SeedFraction;   // the seed is the point at this fraction of the point list
  double RadiusFraction; // of the bounding box diagonal
  double
    FlippedFraction; // the fold-overs against the estimated normals measured so far (see below)
  double CloudFoldFraction; // of the scan's own faces folded when it is taken as a point cloud (see
                            // below)
};

class RealScan : public ::testing::TestWithParam<ScanCase>
{
protected:
  // the scan's patch (a geodesic disk around its seed) and its parameterization
  void Parameterize(vtkPolyData* model)
  {
    const ScanCase scan = GetParam();
    const vtkIdType seedId =
      static_cast<vtkIdType>(scan.SeedFraction * (model->GetNumberOfPoints() - 1));
    this->Selection->SetInputData(model);
    this->Selection->SetSeedPoint(model->GetPoint(seedId));
    this->Selection->SetRadius(scan.RadiusFraction * std::sqrt(model->GetLength2()));
    this->Parameterization->SetInputConnection(this->Selection->GetOutputPort());
    this->Parameterization->SetSimplifiedPointCount(2000);
  }

  vtkNew<vtkPointPatchSelection> Selection;
  vtkNew<vtkMeshlessParameterization> Parameterization;
};

} // namespace

TEST_P(RealScan, RoundTripAndFoldOvers)
{
  const ScanCase scan = GetParam();
  auto model = ReadSharedModel(scan.File);
  ASSERT_TRUE(model) << "missing " << SharedDataPath(scan.File)
                     << ": ../shared/data must be beside the checkout";
  const double diagonal = std::sqrt(model->GetLength2());
  this->Parameterize(model);
  vtkMeshlessParameterization* parameterization = this->Parameterization;
  vtkPointPatchSelection* selection = this->Selection;
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputConnection(parameterization->GetOutputPort());
  fit->SetNumberOfLevels(4);
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputConnection(parameterization->GetOutputPort());
  extraction->SetLatticeConnection(fit->GetOutputPort(0));
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(extraction->GetOutputPort());
  mapping->SetLatticeConnection(fit->GetOutputPort(0));
  const auto [ok, message] = UpdateCapturingErrors(mapping);
  ASSERT_TRUE(ok) << message;

  vtkPolyData* patch = selection->GetOutput();
  ASSERT_GT(patch->GetNumberOfPoints(), 200);
  const Points3 original = GetPoints(patch);
  const Points3 mapped = GetPoints(mapping->GetOutput());
  double worst = 0.0;
  for (std::size_t i = 0; i < original.size(); ++i)
  {
    worst = std::max(worst, (mapped[i] - original[i]).norm());
  }
  EXPECT_LT(worst, 1e-9 * diagonal) << scan.File;

  // the scan's own triangles, all kept in UV orientation
  const Points2 uv = GetVectors2(parameterization->GetOutput(), "UV");
  const Points3 normals = GetVectors(patch, "Normals");
  const auto triangles = vtkPointDetailData::FaceTriangles(patch);
  ASSERT_GT(triangles.size(), original.size() / 4);
  const FoldOverReport report = CountFoldOvers(original, normals, uv, triangles);
  // the scans' meshes are wound consistently: their faces must all turn one way in UV, which
  // needs no (estimated) normals
  const FoldOverReport turns = CountUVOrientationFlips(uv, triangles);
  std::cout << scan.File << ": " << original.size() << " points, " << report.Flipped << " of "
            << report.Triangles << " triangles flipped against the normals (" << report.Degenerate
            << " degenerate), " << turns.Flipped << " turning against the others in UV\n";
  // Against the estimated normals a triangle or two of the denser scans still counts as flipped
  // where the faces turn consistently in UV: slivers whose estimated normals disagree with the
  // mesh's winding (a limit of the normals, not a fold of the map). Bounded at what is measured.
  EXPECT_LE(report.Flipped, scan.FlippedFraction * report.Triangles) << scan.File;
  EXPECT_EQ(turns.Flipped, 0) << scan.File << ": faces folded over in UV";
}

// the same scans as point clouds (their faces dropped), judged by the faces they no longer have.
// Nefertiti's scan mesh has obtuse caps (an angle near 160 degrees, the apex a tenth of the long
// edge off it) that any triangulation but its own crosses; 16 of them (of 11,586) turn over in
// the map of the points' own triangles, 12 when every point is solved. Bounded at that. Solved
// over the faces of the surface reconstructed through the points, homer's patch turns one face
// of its 637: a face on the loop's edge between two loop points whose third corner lies beyond
// that edge on the scan's surface but inside it on the reconstructed one (a notch of the scan's
// rim the reconstruction does not have).
TEST_P(RealScan, AsPointCloudsWithoutFoldOvers)
{
  const ScanCase scan = GetParam();
  auto mesh = ReadSharedModel(scan.File);
  ASSERT_TRUE(mesh) << "missing " << SharedDataPath(scan.File);
  vtkNew<vtkPolyData> model;
  model->SetPoints(mesh->GetPoints());
  this->Parameterize(model);
  const auto [ok, message] = UpdateCapturingErrors(this->Parameterization);
  ASSERT_TRUE(ok) << message;
  vtkPolyData* patch = this->Parameterization->GetOutput();
  const Points3 points = GetPoints(patch);
  const Points3 normals = GetVectors(patch, "Normals");
  const Points2 uv = GetVectors2(patch, "UV");
  // the triangles across the rectangle's corners, far apart on the surface, say nothing
  ASSERT_TRUE(patch->GetFieldData()->GetArray("FoldedFacesBefore"));
  // the selection reconstructed a surface through the points, and the parameterization solved
  // over its faces
  for (const char* name : { "SurfaceReconstructed", "SolvedOverFaces" })
  {
    ASSERT_TRUE(patch->GetFieldData()->GetArray(name)) << name;
    EXPECT_EQ(patch->GetFieldData()->GetArray(name)->GetTuple1(0), 1.0)
      << scan.File << ": " << name;
  }
  // (the Delaunay triangulation of UV against the normals: a proxy, printed for comparison)
  const FoldOverReport report =
    CountFoldOvers(points, normals, uv, 0.05 * std::sqrt(patch->GetLength2()));
  std::cout << scan.File << " as a point cloud: " << points.size() << " points, "
            << patch->GetFieldData()->GetArray("FoldedFacesBefore")->GetTuple1(0)
            << " triangles folded before untangling, "
            << patch->GetFieldData()->GetArray("FoldedFacesAfter")->GetTuple1(0)
            << " after as it counts them, " << report.Flipped << " of " << report.Triangles
            << " Delaunay triangles of UV against the normals (" << report.Degenerate
            << " degenerate)\n";
  // the ground truth: the scan's own faces among the patch points (not all on the loop) must
  // all turn one way in UV (the scans are wound consistently)
  auto* ids = vtkIdTypeArray::SafeDownCast(patch->GetPointData()->GetArray("OriginalIds"));
  auto* loop = patch->GetPointData()->GetArray("BoundaryIndex");
  ASSERT_TRUE(ids && loop);
  std::vector<Index> position(static_cast<std::size_t>(mesh->GetNumberOfPoints()), -1);
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    position[static_cast<std::size_t>(ids->GetValue(i))] = i;
  }
  std::vector<std::array<Index, 3>> faces;
  for (const auto& f : vtkPointDetailData::FaceTriangles(mesh))
  {
    const std::array<Index, 3> t{ position[static_cast<std::size_t>(f[0])],
      position[static_cast<std::size_t>(f[1])], position[static_cast<std::size_t>(f[2])] };
    if (t[0] >= 0 && t[1] >= 0 && t[2] >= 0 &&
      !(loop->GetTuple1(t[0]) >= 0 && loop->GetTuple1(t[1]) >= 0 && loop->GetTuple1(t[2]) >= 0))
    {
      faces.push_back(t);
    }
  }
  ASSERT_GT(faces.size(), points.size() / 4);
  const FoldOverReport truth = CountUVOrientationFlips(uv, faces);
  std::cout << scan.File << " as a point cloud: " << truth.Flipped << " of its " << faces.size()
            << " own faces turn against the others in UV\n";
  EXPECT_LE(truth.Flipped, scan.CloudFoldFraction * static_cast<double>(faces.size())) << scan.File;
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealScan,
  ::testing::Values(ScanCase{ "stanford-bunny.obj", 0.3, 0.15, 0.0004, 0.0 },
    ScanCase{ "nefertiti.obj", 0.5, 0.15, 0.0002, 0.0014 },
    ScanCase{ "ogre.obj", 0.6, 0.12, 0.0, 0.0 }, ScanCase{ "homer.obj", 0.8, 0.12, 0.0, 0.002 },
    ScanCase{ "spot.obj", 0.8, 0.15, 0.0, 0.0 }),
  [](const ::testing::TestParamInfo<ScanCase>& info) {
    std::string name = info.param.File;
    return name.substr(0, name.find('.')) == "stanford-bunny" ? std::string("bunny")
                                                              : name.substr(0, name.find('.'));
  });

// Around this seed of ogre.obj taken as a point cloud, the geodesic disk takes in the teeth
// behind the lips (separate parts of the model a spacing away): no parameterization lays that
// flat, and after untangling a quarter of its triangles stay folded. The update fails and says
// why, instead of giving the folded parameters.
TEST(RealScanPointCloud, APatchFoldedOverItselfIsRefused)
{
  auto mesh = ReadSharedModel("ogre.obj");
  ASSERT_TRUE(mesh) << "missing " << SharedDataPath("ogre.obj");
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(cloud);
  selection->SetSeedPoint(mesh->GetPoint(9886));
  selection->SetRadius(0.12 * std::sqrt(mesh->GetLength2()));
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputConnection(selection->GetOutputPort());
  parameterization->SetSimplifiedPointCount(2000);
  const auto [ok, message] = UpdateCapturingErrors(parameterization);
  EXPECT_GT(selection->GetOutput()->GetNumberOfPoints(), 20000);
  EXPECT_FALSE(ok);
  // (with the loop of the reconstructed rim the patch loses the rim points outside that loop,
  // and one point is then cut off from the rest in the parameterization's neighbourhoods:
  // refused first for that)
  EXPECT_TRUE(message.find("the patch is no disk") != std::string::npos ||
    message.find("the patch falls apart") != std::string::npos)
    << message;
  EXPECT_EQ(parameterization->GetOutput()->GetNumberOfPoints(), 0);
}
