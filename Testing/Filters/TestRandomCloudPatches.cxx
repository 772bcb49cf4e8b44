// Patches around random seeds of the real scans taken as point clouds, judged by the scans' own
// faces, which the pipeline never sees: a parameterization without fold-overs keeps every face
// turning one way in UV. A handful of fixed test patches says little about a rim that winds
// (over the base of an ear, where the surface curls over); thirty random seeds per scan do.
// (Ogre is left out: as a cloud at this radius nearly all its patches are refused, with the
// reason, as no disk.)
#include "FilterTestUtilities.h"

#include "FoldOverCount.h"
#include "vtkMeshlessParameterization.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <iostream>
#include <random>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{

// The bounds are what was measured, with a little room. With the loop ordered by polar angle
// alone (ReconstructBoundary off) the same seeds fold far more: the bunny 424 faces in all, 400
// in one patch over the base of its ears; nefertiti 375, four patches over 20; homer 212, four
// over 20; spot 15. Solved over the points' own triangles, with the points beyond the final loop
// left out of the patch and its spikes into the patch cut, the bunny and spot fold none (9 each
// before), nefertiti 145 in 29 patches (274 in 28), 124 of them in one, homer 89 in 22 (68 in 21).
// Following the faces of a surface reconstructed through the points (ReconstructSurface): the
// bunny none in 29 patches, spot 1 in 30, nefertiti 53 in 30 (6 at worst), homer 77 in 30 (45 in
// one, a patch whose estimated normals follow a mirrored sheet joined at a neck).
struct SurveyCase
{
  const char* File;
  int Parameterized; // patches at least that are disk-like enough to parameterize
  int LargeFolds;    // patches at most with more than LargeFold faces folded
  Index WorstFold;   // folded faces at most in one patch
  Index TotalFolds;  // and in all
};

// Faces folded in one patch before anything is noticed by eye: a sliver or two along the rim
constexpr int LargeFold = 20;

struct PatchFolds
{
  Index Faces = 0;
  Index Folded = 0;
};

// The scan's faces among the patch points that turn against the majority in UV, leaving out
// those without an orientation to keep: the scan's own slivers and folds (their 3D orientation
// against the estimated normals is below the degenerate ratio or reversed), and faces with all
// corners on the loop (flat on the rectangle's side).
PatchFolds CountScanFolds(vtkPolyData* mesh, vtkPolyData* patch)
{
  const Points3 points = GetPoints(patch);
  const Points3 normals = GetVectors(patch, "Normals");
  const Points2 uv = GetVectors2(patch, "UV");
  auto* ids = vtkIdTypeArray::SafeDownCast(patch->GetPointData()->GetArray("OriginalIds"));
  auto* loop = patch->GetPointData()->GetArray("BoundaryIndex");
  std::vector<Index> position(static_cast<std::size_t>(mesh->GetNumberOfPoints()), -1);
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    position[static_cast<std::size_t>(ids->GetValue(i))] = i;
  }
  // the faces' 3D orientation against the normals
  std::vector<std::pair<double, std::array<Index, 3>>> faces;
  int facing = 0;
  for (const auto& f : vtkPointDetailData::FaceTriangles(mesh))
  {
    const std::array<Index, 3> t{ position[static_cast<std::size_t>(f[0])],
      position[static_cast<std::size_t>(f[1])], position[static_cast<std::size_t>(f[2])] };
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 ||
      (loop->GetTuple1(t[0]) >= 0 && loop->GetTuple1(t[1]) >= 0 && loop->GetTuple1(t[2]) >= 0))
    {
      continue;
    }
    const Vector3 e = points[t[1]] - points[t[0]];
    const Vector3 g = points[t[2]] - points[t[0]];
    const Vector3 reference = (normals[t[0]] + normals[t[1]] + normals[t[2]]).normalized();
    const double projected = e.cross(g).dot(reference) / (e.squaredNorm() + g.squaredNorm());
    faces.emplace_back(projected, t);
    facing += projected > 0 ? 1 : -1;
  }
  // the scan's winding against the normals is the majority's; faces facing the other way, or
  // too thin to face any, are the scan's own folds and slivers; the others must all turn one
  // way in UV
  const int winding = facing >= 0 ? 1 : -1;
  std::vector<std::array<Index, 3>> oriented;
  for (const auto& [projected, t] : faces)
  {
    if (winding * projected > DegenerateTriangleRatio)
    {
      oriented.push_back(t);
    }
  }
  const FoldOverReport turns = CountUVOrientationFlips(uv, oriented);
  return { turns.Triangles, turns.Flipped };
}

class RandomCloudPatches : public ::testing::TestWithParam<SurveyCase>
{
};

} // namespace

TEST_P(RandomCloudPatches, KeepTheScansFacesUnfolded)
{
  const SurveyCase survey = GetParam();
  auto mesh = ReadSharedModel(survey.File);
  ASSERT_TRUE(mesh) << "missing " << SharedDataPath(survey.File)
                    << ": ../shared/data must be beside the checkout";
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  const double diagonal = std::sqrt(mesh->GetLength2());
  std::mt19937 random(
    7); // (the seeds as libstdc++'s distribution draws them: the bounds are for those)
  std::uniform_int_distribution<vtkIdType> pick(0, mesh->GetNumberOfPoints() - 1);
  int parameterized = 0, large = 0, reconstructed = 0;
  Index worst = 0, total = 0;
  for (int k = 0; k < 30; ++k)
  {
    const vtkIdType seed = pick(random);
    vtkNew<vtkPointPatchSelection> selection;
    selection->SetInputData(cloud);
    selection->SetSeedPoint(mesh->GetPoint(seed));
    selection->SetRadius(0.12 * diagonal);
    vtkNew<vtkMeshlessParameterization> parameterization;
    parameterization->SetInputConnection(selection->GetOutputPort());
    parameterization->SetSimplifiedPointCount(2000);
    if (!UpdateCapturingErrors(parameterization).first)
    {
      continue; // refused with a message: not disk-like there (round the bunny's ear)
    }
    ++parameterized;
    vtkFieldData* selected = selection->GetOutput()->GetFieldData();
    reconstructed += selected->GetArray("SurfaceReconstructed")->GetTuple1(0) > 0 ||
        selected->GetArray("BoundaryReconstructed")->GetTuple1(0) > 0
      ? 1
      : 0;
    const PatchFolds folds = CountScanFolds(mesh, parameterization->GetOutput());
    ASSERT_GT(folds.Faces, parameterization->GetOutput()->GetNumberOfPoints() / 4)
      << survey.File << " seed " << seed;
    if (folds.Folded > 0)
    {
      std::cout << survey.File << " seed " << seed << ": " << folds.Folded << " of " << folds.Faces
                << " faces folded\n";
    }
    large += folds.Folded > LargeFold ? 1 : 0;
    worst = std::max(worst, folds.Folded);
    total += folds.Folded;
  }
  std::cout << survey.File << ": " << parameterized << " of 30 patches parameterized ("
            << reconstructed << " following a reconstructed surface or rim), " << large
            << " with more than " << LargeFold << " faces folded, " << total
            << " folded in all, at worst " << worst << "\n";
  EXPECT_GE(parameterized, survey.Parameterized) << survey.File;
  EXPECT_GE(reconstructed, parameterized * 3 / 4) << survey.File << ": the polar loop stayed";
  EXPECT_LE(large, survey.LargeFolds) << survey.File;
  EXPECT_LE(worst, survey.WorstFold) << survey.File;
  EXPECT_LE(total, survey.TotalFolds) << survey.File;
}

INSTANTIATE_TEST_SUITE_P(SharedData, RandomCloudPatches,
  ::testing::Values(SurveyCase{ "stanford-bunny.obj", 29, 0, 2, 5 },
    SurveyCase{ "nefertiti.obj", 29, 0, 10, 65 }, SurveyCase{ "homer.obj", 29, 1, 50, 90 },
    SurveyCase{ "spot.obj", 29, 0, 2, 5 }),
  [](const ::testing::TestParamInfo<SurveyCase>& info) {
    std::string name = info.param.File;
    name = name.substr(0, name.find('.'));
    return name == "stanford-bunny" ? std::string("bunny") : name;
  });
