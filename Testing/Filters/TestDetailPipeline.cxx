// The fit / extract / map stages through their VTK interface.
#include "FilterTestUtilities.h"
#include "MultilevelBSplineFit.h"

#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointDetailData.h"

#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <limits>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{
const std::vector<synthetic::Bump> Bumps = { { 0.3, 0.3, 0.12, 0.02 }, { 0.7, 0.6, 0.15, -0.02 } };
}

TEST(DetailPipeline, FitExtractMapRoundTrip)
{
  const auto patch = synthetic::MakeBumpyGrid(40, Bumps);
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);

  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(input);
  fit->SetNumberOfLevels(4);
  fit->SetInitialLatticeSize(1, 2);
  vtkNew<vtkGeometricDetailExtraction> extract;
  extract->SetInputData(input);
  extract->SetLatticeConnection(fit->GetOutputPort(0));
  vtkNew<vtkGeometricDetailMapping> map;
  map->SetInputConnection(extract->GetOutputPort());
  map->SetLatticeConnection(fit->GetOutputPort(0));
  map->Update();

  vtkPolyData* lattice = fit->GetOutput(0);
  vtkDataArray* dims = lattice->GetFieldData()->GetArray("LatticeDimensions");
  ASSERT_NE(dims, nullptr);
  EXPECT_EQ(dims->GetComponent(0, 0), 1 * 8 + 3);
  EXPECT_EQ(dims->GetComponent(0, 1), 2 * 8 + 3);
  EXPECT_EQ(lattice->GetNumberOfPoints(), 11 * 19);
  EXPECT_EQ(lattice->GetNumberOfPolys(), 10 * 18);
  ASSERT_NE(lattice->GetFieldData()->GetArray("ParameterBounds"), nullptr);
  EXPECT_EQ(lattice->GetFieldData()->GetArray("LevelResiduals")->GetNumberOfTuples(), 4);
  EXPECT_EQ(fit->GetOutput(1)->GetNumberOfPoints(), input->GetNumberOfPoints());

  vtkPolyData* detail = extract->GetOutput();
  ASSERT_NE(detail->GetPointData()->GetArray("Detail"), nullptr);
  ASSERT_NE(detail->GetPointData()->GetArray("ParameterUV"), nullptr);
  ASSERT_NE(detail->GetPointData()->GetArray("DetailNormal"), nullptr);

  const Points3 original = GetPoints(input);
  const Points3 mapped = GetPoints(map->GetOutput());
  double diagonal = std::sqrt(input->GetLength2());
  for (std::size_t i = 0; i < original.size(); ++i)
  {
    ASSERT_LT((mapped[i] - original[i]).norm(), 1e-9 * diagonal);
  }
  const Points3 normals = GetVectors(map->GetOutput(), "Normals");
  for (std::size_t i = 0; i < original.size(); ++i)
  {
    ASSERT_LT((normals[i] - patch.Normals[i]).norm(), 1e-5); // float normals
  }
}

// FitMethod reaches the fit: the lattice is the core's fit by the method asked, the
// least-squares levels by default
TEST(DetailPipeline, TheFitMethodChoosesHowEachLevelIsFitted)
{
  const auto patch = synthetic::MakeBumpyGrid(40, Bumps);
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(input);
  fit->SetNumberOfLevels(3);
  EXPECT_EQ(fit->GetFitMethod(), vtkMultilevelBSplineSurface::AUTOMATIC);
  MultilevelFitOptions options;
  options.NumberOfLevels = 3;
  for (auto [method, core] :
    { std::pair{ vtkMultilevelBSplineSurface::AUTOMATIC, LevelFit::LeastSquares },
      std::pair{ vtkMultilevelBSplineSurface::LEAST_SQUARES, LevelFit::LeastSquares },
      std::pair{ vtkMultilevelBSplineSurface::APPROXIMATION, LevelFit::Approximation } })
  {
    fit->SetFitMethod(method);
    fit->Update();
    options.Method = core;
    const auto expected = FitMultilevelBSpline(patch.UV, patch.Points, {}, options).Lattice;
    const Points3 got = GetPoints(fit->GetOutput(0));
    ASSERT_EQ(got.size(), expected.Size());
    double worst = 0.0;
    for (std::size_t k = 0; k < got.size(); ++k)
      worst = std::max(worst, (got[k] - expected.Points()[k]).norm());
    EXPECT_LT(worst, 1e-12) << "method " << method;
  }
  // (and the two kinds of level differ here: the comparison above can tell them apart)
  options.Method = LevelFit::LeastSquares;
  const auto least = FitMultilevelBSpline(patch.UV, patch.Points, {}, options).Lattice;
  options.Method = LevelFit::Approximation;
  const auto mba = FitMultilevelBSpline(patch.UV, patch.Points, {}, options).Lattice;
  EXPECT_GT((least.Points()[least.Size() / 2] - mba.Points()[mba.Size() / 2]).norm(), 1e-4);
}

// A user stops a long stage from a progress observer (AbortExecute, as a Cancel button does):
// the update fails without an error message (the user asked for it), and the next update runs.
// A point whose foot point lies a span and a half past the domain's edge: reached within the
// default margin; held at half a span, it keeps a tangential part, which the filter counts in
// `TangentialPoints` and warns about.
TEST(DetailPipeline, AFootPointBeyondTheMarginIsCountedAndWarned)
{
  auto lattice = vtkSmartPointer<vtkPolyData>::New();
  vtkPointDetailData::WriteLattice(synthetic::PlaneLattice(4), lattice);
  const Points2 start = { Vector2(0.5, 0.5), Vector2(0.99, 0.5) };
  auto points = MakePolyData({ Vector3(0.5, 0.5, 0.02), Vector3(1.375, 0.5, 0.01) }, &start);
  for (const double margin : { 2.0, 0.5 })
  {
    vtkNew<vtkGeometricDetailExtraction> extraction;
    extraction->SetInputData(points);
    extraction->SetLatticeData(lattice);
    extraction->SetDomainMargin(margin);
    const io::VtkMessageCapture messages(extraction);
    extraction->Update();
    const vtkIdType held = margin < 1.0 ? 1 : 0;
    EXPECT_EQ(
      extraction->GetOutput()->GetFieldData()->GetArray("TangentialPoints")->GetTuple1(0), held)
      << "margin " << margin;
    EXPECT_EQ(
      messages.Warnings().find("1 points keep a tangential part") != std::string::npos, held == 1)
      << messages.Warnings();
  }
}

TEST(DetailPipeline, AStageItsUserStopsFailsWithoutAnError)
{
  const auto patch = synthetic::MakeBumpyGrid(40, Bumps);
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(input);
  fit->SetNumberOfLevels(4);
  vtkNew<vtkCallbackCommand> stop; // (once, as a button pressed once)
  int presses = 0;
  stop->SetClientData(&presses);
  stop->SetCallback([](vtkObject* caller, unsigned long, void* pressed, void*) {
    if ((*static_cast<int*>(pressed))++ == 0)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  const unsigned long observer = fit->AddObserver(vtkCommand::ProgressEvent, stop);
  {
    // the filter says nothing of its own; its executive reports the failed request
    const io::VtkMessageCapture messages(fit);
    EXPECT_EQ(fit->GetExecutive()->Update(), 0);
    EXPECT_EQ(messages.Errors(), "");
    EXPECT_TRUE(messages.RequestFailed());
  }
  EXPECT_EQ(fit->GetOutput(0)->GetNumberOfPoints(), 0);

  fit->RemoveObserver(observer);
  fit->Modified();
  const auto [ran, none] = UpdateCapturingErrors(fit);
  EXPECT_TRUE(ran) << none;
  EXPECT_GT(fit->GetOutput(0)->GetNumberOfPoints(), 0);
}

TEST(DetailPipeline, IncrementalMappingFollowsAnEditedLattice)
{
  const auto patch = synthetic::MakeBumpyGrid(60, Bumps);
  auto input = MakePolyData(patch.Points, &patch.UV, &patch.Normals);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputData(input);
  fit->SetNumberOfLevels(5);
  fit->Update();
  auto lattice = vtkSmartPointer<vtkPolyData>::New();
  lattice->DeepCopy(fit->GetOutput(0));

  vtkNew<vtkGeometricDetailExtraction> extract;
  extract->SetInputData(input);
  extract->SetLatticeData(lattice);
  extract->Update();
  auto detail = vtkSmartPointer<vtkPolyData>::New();
  detail->ShallowCopy(extract->GetOutput());

  vtkNew<vtkGeometricDetailMapping> map;
  map->SetInputData(detail);
  map->SetLatticeData(lattice);
  map->Update();
  EXPECT_EQ(map->GetOutput()->GetFieldData()->GetArray("UpdatedPointCount")->GetComponent(0, 0),
    input->GetNumberOfPoints());

  // move one control point, as a widget would
  double p[3];
  lattice->GetPoints()->GetPoint(200, p);
  p[2] += 0.2;
  lattice->GetPoints()->SetPoint(200, p);
  lattice->Modified();
  map->Update();
  const double updated =
    map->GetOutput()->GetFieldData()->GetArray("UpdatedPointCount")->GetComponent(0, 0);
  EXPECT_GT(updated, 0);
  EXPECT_LT(updated, input->GetNumberOfPoints() / 10);
  const Points3 incremental = GetPoints(map->GetOutput());

  vtkNew<vtkGeometricDetailMapping> full;
  full->SetInputData(detail);
  full->SetLatticeData(lattice);
  full->IncrementalUpdateOff();
  full->Update();
  const Points3 expected = GetPoints(full->GetOutput());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    ASSERT_EQ(incremental[i], expected[i]);
    moved += (expected[i] - patch.Points[i]).norm() > 1e-12;
  }
  EXPECT_EQ(static_cast<double>(moved) <= updated, true);
  EXPECT_GT(moved, 0u);
}

TEST(DetailPipeline, BadInputFailsWithAClearError)
{
  vtkNew<vtkMultilevelBSplineSurface> fit;
  // empty input
  fit->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto [ok, message] = UpdateCapturingErrors(fit);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("no points"), std::string::npos) << message;

  // missing UV
  const auto patch = synthetic::MakeBumpyGrid(10, {});
  fit->SetInputData(MakePolyData(patch.Points));
  std::tie(ok, message) = UpdateCapturingErrors(fit);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("UV"), std::string::npos) << message;

  // NaN coordinate
  Points3 bad = patch.Points;
  bad[5].y() = std::numeric_limits<double>::quiet_NaN();
  fit->SetInputData(MakePolyData(bad, &patch.UV));
  std::tie(ok, message) = UpdateCapturingErrors(fit);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("NaN"), std::string::npos) << message;

  // infinite parameter
  Points2 badUV = patch.UV;
  badUV[3].x() = std::numeric_limits<double>::infinity();
  fit->SetInputData(MakePolyData(patch.Points, &badUV));
  std::tie(ok, message) = UpdateCapturingErrors(fit);
  EXPECT_FALSE(ok);

  // one point: its parameters span no area
  const Points2 single{ Vector2(0.5, 0.5) };
  fit->SetInputData(MakePolyData({ Vector3(0, 0, 0) }, &single));
  std::tie(ok, message) = UpdateCapturingErrors(fit);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("no area"), std::string::npos) << message;

  // a lattice input that is not a lattice, and a lattice of the wrong point count
  auto points = MakePolyData(patch.Points, &patch.UV);
  vtkNew<vtkGeometricDetailExtraction> extract;
  extract->SetInputData(points);
  extract->SetLatticeData(points);
  std::tie(ok, message) = UpdateCapturingErrors(extract);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("LatticeDimensions"), std::string::npos) << message;

  fit->SetInputData(points);
  fit->Update();
  auto lattice = vtkSmartPointer<vtkPolyData>::New();
  lattice->DeepCopy(fit->GetOutput(0));
  lattice->GetPoints()->SetNumberOfPoints(lattice->GetNumberOfPoints() - 1);
  extract->SetLatticeData(lattice);
  std::tie(ok, message) = UpdateCapturingErrors(extract);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("control points"), std::string::npos) << message;

  // mapping without Detail
  vtkNew<vtkGeometricDetailMapping> map;
  map->SetInputData(points);
  map->SetLatticeConnection(fit->GetOutputPort(0));
  std::tie(ok, message) = UpdateCapturingErrors(map);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("Detail"), std::string::npos) << message;

  // the mapping reads a double Detail where it is: a NaN in it is still refused, naming it
  Points3 detail(patch.Points.size(), Vector3(0.0, 0.0, 0.01));
  detail[7].z() = std::numeric_limits<double>::quiet_NaN();
  auto withDetail = MakePolyData(patch.Points, &patch.UV);
  withDetail->GetPointData()->AddArray(
    vtkPointDetailData::MakeArray(vtkPointDetailArrays::DetailName(), detail));
  map->SetInputData(withDetail);
  std::tie(ok, message) = UpdateCapturingErrors(map);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("\"Detail\" has a NaN or infinite value at point 7"), std::string::npos)
    << message;

  // a float Detail is read as a converted copy and gives the same points as doubles
  detail[7].z() = 0.01;
  withDetail->GetPointData()->AddArray(
    vtkPointDetailData::MakeArray(vtkPointDetailArrays::DetailName(), detail));
  map->SetInputData(withDetail);
  ASSERT_TRUE(UpdateCapturingErrors(map).first);
  const Points3 fromDoubles = GetPoints(map->GetOutput());
  auto withFloats = MakePolyData(patch.Points, &patch.UV);
  withFloats->GetPointData()->AddArray(
    vtkPointDetailData::MakeFloatArray(vtkPointDetailArrays::DetailName(), detail));
  map->SetInputData(withFloats);
  ASSERT_TRUE(UpdateCapturingErrors(map).first);
  const Points3 fromFloats = GetPoints(map->GetOutput());
  ASSERT_EQ(fromFloats.size(), fromDoubles.size());
  for (std::size_t i = 0; i < fromDoubles.size(); ++i)
  {
    EXPECT_LT((fromFloats[i] - fromDoubles[i]).norm(), 1e-9);
  }
}
