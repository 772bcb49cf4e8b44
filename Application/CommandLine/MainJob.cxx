// `pointdetail run`: the whole pipeline on one model, with results, renderings and timings.
#include "CommandSupport.h"
#include "Commands.h"
#include "ImageWriter.h"
#include "ModelHelpers.h"
#include "ModelJobOptions.h"
#include "OffscreenRendering.h"
#include "StageReporter.h"
#include "XDisplay.h"

#include "vtkGeometricDetailBlend.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointPatchSelection.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace pointdetail::cli
{

namespace
{

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// An edit of the base surface: the control points near the middle of the parameter domain
// pushed out along the patch normal by a smooth (Gaussian) bump.
vtkSmartPointer<vtkPolyData> EditLattice(
  vtkPolyData* lattice, const std::array<double, 3>& normal, double amplitude)
{
  auto edited = vtkSmartPointer<vtkPolyData>::New();
  edited->DeepCopy(lattice);
  vtkDataArray* dims =
    edited->GetFieldData()->GetArray(vtkPointDetailArrays::LatticeDimensionsName());
  const int nu = static_cast<int>(dims->GetComponent(0, 0));
  const int nv = static_cast<int>(dims->GetComponent(0, 1));
  vtkPoints* points = edited->GetPoints();
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      // control point (i, j) sits at lattice parameter ((i - 1) / (nu - 3), (j - 1) / (nv - 3))
      const double u = (i - 1.0) / (nu - 3) - 0.5;
      const double v = (j - 1.0) / (nv - 3) - 0.5;
      const double g = amplitude * std::exp(-(u * u + v * v) / (2 * 0.18 * 0.18));
      double p[3];
      points->GetPoint(i + j * nu, p);
      points->SetPoint(
        i + j * nu, p[0] + g * normal[0], p[1] + g * normal[1], p[2] + g * normal[2]);
    }
  }
  return edited;
}

// A smooth second surface for the transfer: the dome z = h (1 - r^2 / R^2) over a square of
// side `size`, sampled on an n x n grid (even sampling, no detail of its own).
vtkSmartPointer<vtkPolyData> MakeDome(double size, int n)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const double half = 0.5 * size;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = -half + size * i / (n - 1);
      const double y = -half + size * j / (n - 1);
      points->InsertNextPoint(x, y, 0.25 * size * (1.0 - (x * x + y * y) / (2 * half * half)));
    }
  }
  auto dome = vtkSmartPointer<vtkPolyData>::New();
  dome->SetPoints(points);
  return dome;
}

struct Stage
{
  StageReporter& Reporter;

  void operator()(const std::string& name, vtkAlgorithm* algorithm, vtkIdType points) const
  {
    this->Reporter.Run(name, algorithm, points);
  }
};

// What the main job made, to write and to render.
struct Results
{
  vtkPolyData* Model;
  vtkPolyData* Patch;
  vtkPolyData* Parameterized;
  vtkPolyData* Lattice;
  vtkPolyData* BaseSurface;
  vtkPolyData* Detail;
  vtkPolyData* EditedLattice;
  vtkPolyData* EditedPatch;
  vtkPolyData* EditedModel;
  vtkPolyData* Transferred;
  std::array<double, 3> Normal; // the patch's mean normal
};

void WriteResults(const Results& r, const std::filesystem::path& out, const std::string& inputPath)
{
  auto path = [&](const char* name) { return (out / name).string(); };
  WriteOutput(r.Patch, path("patch.vtp"));
  WriteOutput(r.Parameterized, path("parameterized.vtp"));
  WriteOutput(r.Lattice, path("lattice.vtp"));
  WriteOutput(r.BaseSurface, path("base-surface.vtp"));
  WriteOutput(r.Detail, path("detail.vtp"));
  WriteOutput(r.EditedLattice, path("edited-lattice.vtp"));
  WriteOutput(r.EditedPatch, path("edited-patch.vtp"));
  WriteOutput(r.EditedModel, path("edited-model.ply"));
  if (const std::string extension = OwnFormatExtension(inputPath); !extension.empty())
  {
    WriteOutput(r.EditedModel, (out / ("edited-model" + extension)).string());
  }
  WriteOutput(r.Transferred, path("transferred.vtp"));
  WriteOutput(r.Transferred, path("transferred.ply"));
}

// The pictures of each step: the patch on the model, its parameters, the base surface, the
// detail, the edit (from the side), the transfer and its blend weight.
void RenderResults(const Results& r, const ImageWriter& png)
{
  std::string error;
  if (!render::EnsureDisplay(error))
  {
    throw CommandError(
      "cannot render the PNG images: " + error + " (use --no-render to skip them)");
  }
  render::RenderView view;
  view.ViewDirection = std::array<double, 3>{ -r.Normal[0], -r.Normal[1], -r.Normal[2] };
  render::RenderItem whole = render::Splats(r.Model);
  render::RenderItem patchItem = render::Splats(r.Patch, render::PatchColor);
  png("1-model-and-patch.png", { whole, patchItem }, view);
  render::RenderItem uvItem = render::Splats(r.Parameterized);
  uvItem.ScalarArray = vtkPointDetailArrays::UVName();
  uvItem.ScalarComponent = 0;
  uvItem.Map = render::ColorMap::Viridis;
  png("2-parameterization-u.png", { uvItem }, view);
  render::RenderItem baseItem = render::Splats(r.BaseSurface);
  render::RenderItem net{ r.Lattice };
  net.Style = render::Representation::Wireframe;
  net.Color = { 0.1, 0.2, 0.7 };
  png("3-base-surface.png", { baseItem, net }, view);
  render::RenderItem detailItem = render::Splats(r.Detail);
  detailItem.ScalarArray = vtkPointDetailArrays::DetailName();
  detailItem.ScalarComponent = 2;
  png("4-detail-height.png", { detailItem }, view);
  render::RenderItem editedItem = render::Splats(r.EditedModel);
  render::RenderItem editedNet{ r.EditedLattice };
  editedNet.Style = render::Representation::Wireframe;
  editedNet.Color = { 0.1, 0.2, 0.7 };
  // from the side, where the edit's bulge shows
  render::RenderView side = view;
  side.ViewDirection = SideDirection(r.Normal);
  png("5-edited.png", { editedItem, editedNet }, side);
  render::RenderItem originalItem = render::Splats(r.Model);
  png("5-original-side.png", { originalItem }, side);
  render::RenderView oblique;
  oblique.ViewDirection = std::array<double, 3>{ 0.35, -0.55, -0.75 };
  render::RenderItem transferred = render::Splats(r.Transferred);
  transferred.ScalarArray = vtkPointDetailArrays::DetailName();
  transferred.ScalarComponent = 2;
  png("6-transferred.png", { transferred }, oblique);
  render::RenderView top;
  top.ViewDirection = std::array<double, 3>{ 0, 0, -1 };
  render::RenderItem weight = render::Splats(r.Transferred);
  weight.ScalarArray = vtkPointDetailArrays::BlendWeightName();
  weight.Map = render::ColorMap::Viridis;
  png("7-blend-weight.png", { weight }, top);
}

struct MainJobOptions
{
  ModelJobOptions Job;
  int Levels = 4;
  int Simplified = -1; // a fifth of the patch, at most 20000
  bool NoRender = false;
};

int RunMainJob(const MainJobOptions& o)
{
  const std::string inputPath = o.Job.InputPath();
  const std::filesystem::path out = o.Job.Output;
  std::filesystem::create_directories(out);
  StageReporter reporter(o.Job.Quiet);
  const Stage run{ reporter };
  auto path = [&](const char* name) { return (out / name).string(); };

  auto start = Clock::now();
  const auto model = ReadInput(inputPath);
  reporter.Record("read " + std::filesystem::path(inputPath).filename().string(),
    SecondsSince(start), model->GetNumberOfPoints());

  // 1. the patch
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(model);
  const auto seed = o.Job.SeedOn(model);
  selection->SetSeedPoint(seed[0], seed[1], seed[2]);
  selection->SetRadius(o.Job.RadiusOn(model));
  run("select patch", selection, model->GetNumberOfPoints());
  vtkPolyData* patch = selection->GetOutput();
  const vtkIdType n = patch->GetNumberOfPoints();

  // 2. parameterization, hybrid
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputConnection(selection->GetOutputPort());
  const vtkIdType defaultSubset = n >= 5000 ? std::min<vtkIdType>(20000, n / 5) : 0;
  parameterization->SetSimplifiedPointCount(
    o.Simplified >= 0 ? o.Simplified : static_cast<int>(defaultSubset));
  run("parameterize", parameterization, n);

  // 3. base surface, 4. detail
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputConnection(parameterization->GetOutputPort());
  fit->SetNumberOfLevels(o.Levels);
  run("fit base surface", fit, n);
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputConnection(parameterization->GetOutputPort());
  extraction->SetLatticeConnection(fit->GetOutputPort(0));
  run("extract detail", extraction, n);

  // 5. an edit of the base surface, the detail carried along
  const std::array<double, 3> normal = MeanNormal(patch);
  const auto edited = EditLattice(fit->GetOutput(0), normal, 0.15 * Diagonal(patch));
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputConnection(extraction->GetOutputPort());
  mapping->SetLatticeData(edited);
  run("map onto edited base", mapping, n);
  vtkNew<vtkGeometricDetailMapping> editedBase;
  editedBase->SetInputConnection(extraction->GetOutputPort());
  editedBase->SetLatticeData(edited);
  editedBase->SetDetailScale(0.0);
  run("edited base surface", editedBase, n);
  const auto editedModel = ReplacePatch(model, mapping->GetOutput());

  // 6. transfer the patch's detail onto a smooth second surface: a dome
  start = Clock::now();
  const double size = Diagonal(patch);
  const auto dome = MakeDome(size, 300);
  reporter.Record("make target dome", SecondsSince(start), dome->GetNumberOfPoints());
  vtkNew<vtkPointPatchSelection> targetSelection;
  targetSelection->SetInputData(dome);
  targetSelection->SetSeedPoint(0, 0, 0.25 * size);
  targetSelection->SetRadius(0.45 * size);
  run("select target patch", targetSelection, dome->GetNumberOfPoints());
  const vtkIdType targetCount = targetSelection->GetOutput()->GetNumberOfPoints();
  vtkNew<vtkMeshlessParameterization> targetParameterization;
  targetParameterization->SetInputConnection(targetSelection->GetOutputPort());
  targetParameterization->SetSimplifiedPointCount(targetCount >= 5000 ? targetCount / 5 : 0);
  run("parameterize target", targetParameterization, targetCount);
  vtkNew<vtkMultilevelBSplineSurface> targetFit;
  targetFit->SetInputConnection(targetParameterization->GetOutputPort());
  targetFit->SetNumberOfLevels(4);
  run("fit target base", targetFit, targetCount);
  vtkNew<vtkGeometricDetailExtraction> targetExtraction;
  targetExtraction->SetInputConnection(targetParameterization->GetOutputPort());
  targetExtraction->SetLatticeConnection(targetFit->GetOutputPort(0));
  run("extract target detail", targetExtraction, targetCount);
  vtkNew<vtkGeometricDetailBlend> blend;
  blend->SetInputConnection(targetExtraction->GetOutputPort());
  blend->SetSourceDetailConnection(extraction->GetOutputPort());
  blend->SetLatticeConnection(targetFit->GetOutputPort(0));
  blend->SetSourceDetailScale(Diagonal(targetSelection->GetOutput()) / Diagonal(patch));
  blend->SetRegionShapeToDisk();
  blend->SetCenter(0.5, 0.5);
  blend->SetEffectiveRadius(0.3);
  blend->SetFilterRadius(0.45);
  run("transfer and blend", blend, targetCount);

  // results
  const Results results{ model, patch, parameterization->GetOutput(), fit->GetOutput(0),
    fit->GetOutput(1), extraction->GetOutput(), edited, mapping->GetOutput(), editedModel,
    blend->GetOutput(), normal };
  start = Clock::now();
  WriteResults(results, out, inputPath);
  reporter.Record("write results", SecondsSince(start), -1);
  if (!o.NoRender)
  {
    start = Clock::now();
    RenderResults(results, ImageWriter{ out, o.Job.ImageSize });
    reporter.Record("render PNG images", SecondsSince(start), -1);
  }

  const std::string table = reporter.Table();
  std::ofstream(path("timings.txt")) << table;
  std::cout << "PointDetail main job on " << inputPath << "\n"
            << "patch: " << n << " points; base surface: " << fit->GetNumberOfLevels()
            << " levels; transfer target: " << targetCount << " points\n\n"
            << table << "\nresults in " << out.string() << "\n";
  return 0;
}

} // namespace

Runner DeclareMainJob(CLI::App& command)
{
  auto o = std::make_shared<MainJobOptions>();
  o->Job.Output = "pointdetail-run";
  o->Job.ImageSize = 800;
  o->Job.Declare(command, "the model");
  Bounded(AddInteger(command, "--levels", o->Levels, "levels of the base surface"), 1, 16);
  NotNegative(command
                .add_option("--simplified", o->Simplified,
                  "points solved by the hybrid parameterization, the rest embedded (default: a "
                  "fifth of the patch, at most 20000; 0: all)")
                ->type_name("N"));
  command.add_flag("--no-render", o->NoRender, "skip the PNG renderings");
  return [o] { return RunMainJob(*o); };
}

} // namespace pointdetail::cli
