// Every editing operator on a patch of each real scan in ../shared/data: the edit runs, adds no
// fold-over to the scan's own triangles, and keeps the detail's magnitude (re-extracted over
// the edited base surface).
#include "FilterTestUtilities.h"

#include "DetailExtraction.h"
#include "FoldOverCount.h"
#include "vtkBaseSurfaceDirectFFD.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceStretch.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkDetailResample.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPatchPaste.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{
struct Scan
{
  const char* File;
  double SeedFraction;
  double RadiusFraction;
  // faces an edit may turn against the edited base surface on a low-poly scan whose base
  // curves more tightly than its detail is high (see the README's known limitations; the
  // least-squares levels follow the shape more closely than MBA's averages, and the twist turns
  // one of nefertiti's faces, where MBA's base turned none)
  Index KnownEditFolds = 0;
};

// a patch of the scan through the detail pipeline
struct DetailedPatch
{
  vtkSmartPointer<vtkPolyData> Model;
  double Diagonal = 0.0;
  vtkNew<vtkPointPatchSelection> Selection;
  vtkNew<vtkMeshlessParameterization> Parameterization;
  vtkNew<vtkMultilevelBSplineSurface> Fit;
  vtkNew<vtkGeometricDetailExtraction> Extraction;
  BSplineLattice Lattice;
  Points3 Points;
  Points2 UV;
  Points3 Detail;
  Vector3 Center; // the base surface at the middle of the domain
  Vector3 Normal; // and its normal there
  Vector2 Middle;

  // a patch of `scan` about its point at `SeedFraction` (or at `seed`), fitted with `levels`
  explicit DetailedPatch(
    const Scan& scan, std::optional<Vector3> seed = std::nullopt, int levels = 4)
  {
    this->Model = ReadSharedModel(scan.File);
    if (!this->Model)
    {
      return;
    }
    this->Diagonal = std::sqrt(this->Model->GetLength2());
    const auto seedId =
      static_cast<vtkIdType>(scan.SeedFraction * (this->Model->GetNumberOfPoints() - 1));
    this->Selection->SetInputData(this->Model);
    if (seed)
    {
      this->Selection->SetSeedPoint(seed->data());
    }
    else
    {
      this->Selection->SetSeedPoint(this->Model->GetPoint(seedId));
    }
    this->Selection->SetRadius(scan.RadiusFraction * this->Diagonal);
    this->Parameterization->SetInputConnection(this->Selection->GetOutputPort());
    this->Parameterization->SetSimplifiedPointCount(2000);
    this->Fit->SetInputConnection(this->Parameterization->GetOutputPort());
    this->Fit->SetNumberOfLevels(levels);
    this->Extraction->SetInputConnection(this->Parameterization->GetOutputPort());
    this->Extraction->SetLatticeConnection(this->Fit->GetOutputPort(0));
    this->Extraction->Update();
    std::string error;
    vtkPointDetailData::ReadLattice(this->Fit->GetOutput(0), this->Lattice, error);
    this->Points = GetPoints(this->Extraction->GetOutput());
    this->UV = GetVectors2(this->Extraction->GetOutput(), "UV");
    this->Detail = GetVectors(this->Extraction->GetOutput(), "Detail");
    const auto& b = this->Lattice.Bounds();
    this->Middle = Vector2(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]));
    const SurfaceSample at = this->Lattice.Sample(this->Middle.x(), this->Middle.y());
    this->Center = at.Position;
    this->Normal = at.Normal();
  }
};

struct EditCheck
{
  Index FlippedBefore = 0;
  Index FlippedAfter = 0;
  double DetailBefore = 0.0; // root mean square of the normal detail t
  double DetailAfter = 0.0;  // re-extracted over the edited base surface
  double Moved = 0.0;        // largest distance a point moved
};

// maps the patch's detail onto `edited` and measures
EditCheck Check(DetailedPatch& patch, vtkAlgorithm* edit)
{
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(patch.Extraction->GetOutputPort());
  mapping->SetLatticeConnection(edit->GetOutputPort(0));
  const auto [ok, message] = UpdateCapturingErrors(mapping);
  EXPECT_TRUE(ok) << message;
  EditCheck check;
  if (!ok)
  {
    return check;
  }
  BSplineLattice edited;
  std::string error;
  EXPECT_TRUE(vtkPointDetailData::ReadLattice(
    vtkPolyData::SafeDownCast(edit->GetOutputDataObject(0)), edited, error));
  const Points3 mapped = GetPoints(mapping->GetOutput());
  // a face folds over when it turns against its base surface: the sign of its normal along the
  // base's normal at its middle, before and after (faces too thin to have a side are left out)
  const auto triangles = vtkPointDetailData::FaceTriangles(patch.Selection->GetOutput());
  auto turnsAgainst = [&](const Points3& p, const BSplineLattice& base,
                        const std::array<Index, 3>& t) {
    const Vector3 e = p[t[1]] - p[t[0]], f = p[t[2]] - p[t[0]];
    const Vector2 middle = (patch.UV[t[0]] + patch.UV[t[1]] + patch.UV[t[2]]) / 3.0;
    const double side = e.cross(f).dot(base.Sample(middle.x(), middle.y()).Normal());
    return std::abs(side) > DegenerateTriangleRatio * (e.squaredNorm() + f.squaredNorm())
      ? (side < 0 ? 1 : 0)
      : -1;
  };
  for (const auto& t : triangles)
  {
    const int before = turnsAgainst(patch.Points, patch.Lattice, t);
    const int after = turnsAgainst(mapped, edited, t);
    if (before >= 0 && after >= 0)
    {
      check.FlippedBefore += before;
      check.FlippedAfter += after;
    }
  }
  const auto again = ExtractDetail(edited, patch.UV, mapped, {}, {});
  for (std::size_t i = 0; i < mapped.size(); ++i)
  {
    check.DetailBefore += patch.Detail[i].z() * patch.Detail[i].z();
    check.DetailAfter += again.Detail[i].z() * again.Detail[i].z();
    check.Moved = std::max(check.Moved, (mapped[i] - patch.Points[i]).norm());
  }
  check.DetailBefore = std::sqrt(check.DetailBefore / static_cast<double>(mapped.size()));
  check.DetailAfter = std::sqrt(check.DetailAfter / static_cast<double>(mapped.size()));
  return check;
}

void ExpectKept(
  const EditCheck& check, const char* what, const DetailedPatch& patch, Index known = 0)
{
  EXPECT_GT(check.Moved, 0.01 * patch.Diagonal) << what << ": the edit did nothing";
  EXPECT_LE(check.FlippedAfter, check.FlippedBefore + known)
    << what << ": the edit folded triangles over";
  EXPECT_NEAR(check.DetailAfter, check.DetailBefore, 0.02 * check.DetailBefore) << what;
  std::cout << what << ": moved " << check.Moved / patch.Diagonal << " diagonals, detail rms "
            << check.DetailBefore << " -> " << check.DetailAfter << ", flipped "
            << check.FlippedBefore << " -> " << check.FlippedAfter << "\n";
}

class RealScanEditing : public ::testing::TestWithParam<Scan>
{
};
} // namespace

TEST_P(RealScanEditing, EveryOperatorKeepsTheDetailWithoutFoldOvers)
{
  DetailedPatch patch(GetParam());
  ASSERT_TRUE(patch.Model) << "missing " << SharedDataPath(GetParam().File);
  const double d = patch.Diagonal;
  const Vector3 lift = patch.Center + 0.03 * d * patch.Normal;

  // direct FFD: the middle of the patch lifted along its normal
  const Points2 where = { patch.Middle };
  vtkNew<vtkBaseSurfaceDirectFFD> ffd;
  ffd->SetInputConnection(patch.Fit->GetOutputPort(0));
  ffd->SetConstraintsData(MakePolyData({ lift }, &where));
  ExpectKept(Check(patch, ffd), "direct FFD", patch, GetParam().KnownEditFolds);

  // sculpt: a stroke across the middle
  const auto& b = patch.Lattice.Bounds();
  const Points2 strokeUV = { Vector2(b[0] + 0.3 * (b[1] - b[0]), patch.Middle.y()), patch.Middle,
    Vector2(b[0] + 0.7 * (b[1] - b[0]), patch.Middle.y()) };
  Points3 strokePoints;
  for (const auto& q : strokeUV)
  {
    strokePoints.push_back(patch.Lattice.Evaluate(q.x(), q.y()));
  }
  vtkNew<vtkBaseSurfaceSculpt> sculpt;
  sculpt->SetInputConnection(patch.Fit->GetOutputPort(0));
  sculpt->SetStrokeData(MakePolyData(strokePoints, &strokeUV));
  sculpt->SetStrength(0.02 * d);
  sculpt->SetWidth(0.1 * d);
  ExpectKept(Check(patch, sculpt), "sculpt", patch, GetParam().KnownEditFolds);

  // twist: 45 degrees about the normal at the middle
  vtkNew<vtkBaseSurfaceTwist> twist;
  twist->SetInputConnection(patch.Fit->GetOutputPort(0));
  twist->SetHandlePoint(patch.Center.data());
  twist->SetAngle(45);
  twist->SetRadius(0.1 * d);
  ExpectKept(Check(patch, twist), "twist", patch, GetParam().KnownEditFolds);

  // stretch: the middle pulled out along the normal
  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputConnection(patch.Fit->GetOutputPort(0));
  stretch->SetHandlePoint(patch.Center.data());
  const Vector3 move = 0.04 * d * patch.Normal;
  stretch->SetMove(move.data());
  stretch->SetRadius(0.1 * d);
  ExpectKept(Check(patch, stretch), "stretch", patch, GetParam().KnownEditFolds);

  // resample after the stretch: an exact undo of the kept points
  vtkNew<vtkDetailResample> resample;
  resample->SetInputConnection(patch.Extraction->GetOutputPort());
  resample->SetOriginalLatticeConnection(patch.Fit->GetOutputPort(0));
  resample->SetDeformedLatticeConnection(stretch->GetOutputPort());
  vtkNew<vtkGeometricDetailMapping> undo;
  undo->SetInputConnection(resample->GetOutputPort());
  undo->SetLatticeConnection(patch.Fit->GetOutputPort(0));
  auto [ok, message] = UpdateCapturingErrors(undo);
  ASSERT_TRUE(ok) << message;
  const Points3 back = GetPoints(undo->GetOutput());
  vtkDataArray* ids = resample->GetOutput()->GetPointData()->GetArray("InputIds");
  double worst = 0.0;
  for (vtkIdType k = 0; k < resample->GetOutput()->GetNumberOfPoints(); ++k)
  {
    const auto id = static_cast<vtkIdType>(ids->GetTuple1(k));
    if (id >= 0)
    {
      worst = std::max(worst,
        (back[static_cast<std::size_t>(k)] - patch.Points[static_cast<std::size_t>(id)]).norm());
    }
  }
  EXPECT_LT(worst, 1e-9 * d);
  std::cout << "resample: "
            << resample->GetOutput()->GetFieldData()->GetArray("InsertedPoints")->GetTuple1(0)
            << " inserted, "
            << resample->GetOutput()->GetFieldData()->GetArray("ThinnedPoints")->GetTuple1(0)
            << " thinned\n";

  // paste: a piece of the scan (its points near the middle, lifted off the surface a little)
  // pasted onto the patch rides on the twist
  Points3 piecePoints;
  for (const auto& p : patch.Points)
  {
    if ((p - patch.Center).norm() < 0.05 * d)
    {
      piecePoints.push_back(p + 0.002 * d * patch.Normal);
    }
  }
  ASSERT_GT(piecePoints.size(), 10u);
  auto piece = MakePolyData(piecePoints);
  vtkNew<vtkPatchPaste> paste;
  paste->SetInputData(piece);
  paste->SetHostConnection(patch.Extraction->GetOutputPort());
  paste->SetLatticeConnection(patch.Fit->GetOutputPort(0));
  vtkNew<vtkGeometricDetailMapping> pasted;
  pasted->SetInputConnection(paste->GetOutputPort(0));
  pasted->SetLatticeConnection(twist->GetOutputPort());
  std::tie(ok, message) = UpdateCapturingErrors(pasted);
  ASSERT_TRUE(ok) << message;
  EXPECT_GT(paste->GetOutput(0)->GetFieldData()->GetArray("CoveredHostPoints")->GetTuple1(0), 0);
  BSplineLattice twisted;
  std::string error;
  ASSERT_TRUE(vtkPointDetailData::ReadLattice(twist->GetOutput(), twisted, error));
  const Points3 pieceDetail = GetVectors(paste->GetOutput(0), "Detail");
  const auto again = ExtractDetail(
    twisted, GetVectors2(paste->GetOutput(0), "UV"), GetPoints(pasted->GetOutput()), {}, {});
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < pieceDetail.size(); ++i)
  {
    before += pieceDetail[i].z() * pieceDetail[i].z();
    after += again.Detail[i].z() * again.Detail[i].z();
  }
  EXPECT_NEAR(std::sqrt(after), std::sqrt(before), 0.02 * std::sqrt(before))
    << "the pasted piece's detail";
}

// Every point's detail is a height over its foot point (r = s = 0), so that a base surface
// scaled twice its size carries every point at the same height: a tangential part would be
// scaled with the base's frame and move the point off its foot point.
void ExpectEveryDetailAHeight(DetailedPatch& patch, const char* what)
{
  double tangential = 0.0, tallest = 0.0;
  for (std::size_t i = 0; i < patch.Detail.size(); ++i)
  {
    const SurfaceSample at = patch.Lattice.Sample(patch.UV[i].x(), patch.UV[i].y());
    tangential =
      std::max(tangential, (patch.Detail[i].x() * at.Du + patch.Detail[i].y() * at.Dv).norm());
    tallest = std::max(tallest, std::abs(patch.Detail[i].z()));
  }
  EXPECT_LT(tangential, 1e-9 * patch.Diagonal) << what << ": a point kept tangential detail";

  BSplineLattice scaled = patch.Lattice;
  for (auto& c : scaled.Points())
  {
    c = patch.Center + 2.0 * (c - patch.Center);
  }
  auto scaledData = vtkSmartPointer<vtkPolyData>::New();
  vtkPointDetailData::WriteLattice(scaled, scaledData);
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(patch.Extraction->GetOutputPort());
  mapping->SetLatticeData(scaledData);
  const auto [ok, message] = UpdateCapturingErrors(mapping);
  ASSERT_TRUE(ok) << message;
  const auto again = ExtractDetail(scaled, patch.UV, GetPoints(mapping->GetOutput()), {}, {});
  double worst = 0.0;
  for (std::size_t i = 0; i < patch.Detail.size(); ++i)
  {
    worst = std::max(worst, std::abs(again.Detail[i].z() - patch.Detail[i].z()));
  }
  EXPECT_LT(worst, 1e-6 * tallest) << what << ": a height changed when the base was scaled";
  std::cout << what << ": tangential " << tangential / patch.Diagonal
            << " diagonals, heights over the doubled base off by " << worst / tallest
            << " of the tallest\n";
}

TEST_P(RealScanEditing, EveryDetailIsAHeightThatScalingTheBaseKeeps)
{
  DetailedPatch patch(GetParam());
  ASSERT_TRUE(patch.Model) << "missing " << SharedDataPath(GetParam().File);
  ExpectEveryDetailAHeight(patch, GetParam().File);
}

// the patch where Gauss-Newton's steps left a point beyond a centre of curvature of the coarse
// base short of its foot point (1.7e-4 of the parameter off at 12 iterations)
TEST(RealScanDetail, AFarPointOverACoarseCurvedBaseReachesItsFootPoint)
{
  DetailedPatch patch(Scan{ "nefertiti.obj", 0.0, 0.25 }, Vector3(4.95434, -178.217, 1.38828), 3);
  ASSERT_TRUE(patch.Model) << "missing " << SharedDataPath("nefertiti.obj");
  ASSERT_GT(patch.Points.size(), 8000u);
  ExpectEveryDetailAHeight(patch, "nefertiti's front at 3 levels");
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealScanEditing,
  ::testing::Values(Scan{ "stanford-bunny.obj", 0.3, 0.15 }, Scan{ "nefertiti.obj", 0.5, 0.15, 1 },
    Scan{ "ogre.obj", 0.6, 0.12 }, Scan{ "homer.obj", 0.8, 0.12, 1 },
    Scan{ "spot.obj", 0.8, 0.15 }),
  [](const ::testing::TestParamInfo<Scan>& info) {
    std::string name = info.param.File;
    return name.substr(0, name.find('.')) == "stanford-bunny" ? std::string("bunny")
                                                              : name.substr(0, name.find('.'));
  });
