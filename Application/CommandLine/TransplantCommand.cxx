// `pointdetail transplant`: a patch of one model (the donor) replaces a region of another, its
// detail on the region's base surface with a blend at the rim; results and renderings. The
// README's transfer pictures are its output.
#include "CommandSupport.h"
#include "Commands.h"
#include "ImageWriter.h"
#include "ModelHelpers.h"
#include "OffscreenRendering.h"
#include "StageReporter.h"
#include "XDisplay.h"

#include "vtkGeometricDetailTransfer.h"
#include "vtkMeshlessParameterization.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace pointdetail::cli
{

namespace
{
using Vec = std::array<double, 3>;

struct TransplantOptions
{
  std::string Model, Donor, Output = "pointdetail-transplant";
  std::vector<double> Seed, DonorSeed;
  double Radius = 0.0, DonorRadius = 0.0; // 0: 0.2 of the model's diagonal
  int Levels = 3;
  double Smoothing = vtkNew<vtkGeometricDetailTransfer>()->GetSmoothing();
  double Belt = 0.15;
  int ImageSize = 500;
  bool NoRender = false, Quiet = false;
};

Vec Point(const std::vector<double>& p)
{
  return { p[0], p[1], p[2] };
}

double RadiusOn(vtkPolyData* model, double radius)
{
  return radius > 0.0 ? radius : 0.2 * Diagonal(model);
}

// the model's points outside the patch (by OriginalIds) with their arrays, the faces among them
// and the model's field data (a scan's fields and header)
vtkSmartPointer<vtkPolyData> Remainder(vtkPolyData* model, vtkPolyData* patch)
{
  const vtkIdType n = model->GetNumberOfPoints();
  std::vector<char> inPatch(static_cast<std::size_t>(n), 0);
  vtkDataArray* ids = patch->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  if (!ids)
  {
    throw CommandError("the patch has no OriginalIds");
  }
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    const double id = ids->GetTuple1(i);
    if (!(id >= 0 && id < static_cast<double>(n)))
    {
      throw CommandError("the patch's OriginalIds name a point the model does not have");
    }
    inPatch[static_cast<std::size_t>(id)] = 1;
  }
  IndexList kept;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!inPatch[static_cast<std::size_t>(i)])
    {
      kept.push_back(static_cast<Index>(i));
    }
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  vtkPointDetailData::ExtractPoints(model, kept, result);
  result->GetFieldData()->PassData(model->GetFieldData());
  return result;
}

int RunTransplant(const TransplantOptions& o)
{
  const double belt = o.Belt;
  if (!(belt > 0.0 && belt < 0.5))
  {
    throw UsageError("--belt must be a width in the parameter domain between 0 and 0.5");
  }
  const std::filesystem::path out = o.Output;
  std::filesystem::create_directories(out);
  StageReporter reporter(o.Quiet);
  const auto model = ReadInput(o.Model);
  const auto donor = ReadInput(o.Donor);

  auto parameterizedPatch = [&](vtkPolyData* from, const Vec& seed, double radius,
                              const std::string& name) {
    auto selection = vtkSmartPointer<vtkPointPatchSelection>::New();
    selection->SetInputData(from);
    selection->SetSeedPoint(seed.data());
    selection->SetRadius(radius);
    RunStage(reporter, "select " + name, selection, from);
    auto parameterization = vtkSmartPointer<vtkMeshlessParameterization>::New();
    parameterization->SetInputConnection(selection->GetOutputPort());
    const vtkIdType n = selection->GetOutput()->GetNumberOfPoints();
    parameterization->SetSimplifiedPointCount(n >= 5000 ? static_cast<int>(n / 5) : 0);
    RunStage(reporter, "parameterize " + name, parameterization, selection->GetOutput());
    auto result = vtkSmartPointer<vtkPolyData>::New();
    result->ShallowCopy(parameterization->GetOutput());
    return result;
  };
  const auto region = parameterizedPatch(model, Point(o.Seed), RadiusOn(model, o.Radius), "region");
  const auto piece =
    parameterizedPatch(donor, Point(o.DonorSeed), RadiusOn(donor, o.DonorRadius), "donor");

  vtkNew<vtkGeometricDetailTransfer> transfer;
  transfer->SetInputData(piece);
  transfer->SetTargetData(region);
  transfer->SetNumberOfLevels(o.Levels);
  transfer->SetSmoothing(o.Smoothing);
  transfer->UseBeltOn();
  transfer->SetEffectiveRegion(belt, 1 - belt, belt, 1 - belt);
  transfer->SetFilterRegion(0.02, 0.98, 0.02, 0.98);
  RunStage(reporter, "transfer with belt", transfer, piece);
  const auto rest = Remainder(model, region);
  WriteOutput(transfer->GetOutput(0), (out / "transplanted-region.vtp").string());
  WriteOutput(rest, (out / "model-without-region.ply").string());
  if (const std::string extension = OwnFormatExtension(o.Model); !extension.empty())
  {
    WriteOutput(rest, (out / ("model-without-region" + extension)).string()); // (every field)
  }

  if (!o.NoRender)
  {
    std::string error;
    if (!render::EnsureDisplay(error))
    {
      throw CommandError(
        "cannot render the PNG images: " + error + " (use --no-render to skip them)");
    }
    const Vec normal = MeanNormal(region);
    render::RenderView view;
    view.ViewDirection = Vec{ -normal[0], -normal[1], -normal[2] };
    const Vec donorNormal = MeanNormal(piece);
    render::RenderView donorView;
    donorView.ViewDirection = Vec{ -donorNormal[0], -donorNormal[1], -donorNormal[2] };
    const ImageWriter png{ out, o.ImageSize };
    render::RenderItem restItem = render::Splats(rest);
    render::RenderItem regionItem = render::Splats(region, render::PatchColor);
    png("region-before.png", { restItem, regionItem }, view);
    render::RenderItem donorItem = render::Splats(piece, render::OtherPatchColor);
    png("donor-patch.png", { donorItem }, donorView);
    render::RenderItem transplanted =
      render::Splats(transfer->GetOutput(0), render::OtherPatchColor);
    png("transplanted.png", { restItem, transplanted }, view);
    render::RenderItem alone = render::Splats(transfer->GetOutput(0));
    png("transplanted-region.png", { alone }, view);
    alone.ScalarArray = vtkPointDetailArrays::BlendWeightName();
    alone.Map = render::ColorMap::Viridis;
    png("blend-weight.png", { alone }, view);
  }
  std::cout << "PointDetail transplant: " << piece->GetNumberOfPoints()
            << " donor points onto a region of " << region->GetNumberOfPoints()
            << " points (detail scale "
            << transfer->GetOutput(0)
                 ->GetFieldData()
                 ->GetArray(vtkPointDetailArrays::DetailScaleName())
                 ->GetTuple1(0)
            << ")\n\n"
            << reporter.Table() << "\nresults in " << out.string() << "\n";
  return 0;
}

} // namespace

Runner DeclareTransplant(CLI::App& command)
{
  auto o = std::make_shared<TransplantOptions>();
  AddFile(command, "--model", o->Model, "the model whose region is replaced");
  AddNumbers(command, "--seed", o->Seed, "X,Y,Z", "the region's centre", 3)->required();
  command
    .add_option(
      "--radius", o->Radius, "geodesic radius of the region (default: 0.2 of the model's diagonal)")
    ->type_name("R")
    ->check(CLI::PositiveNumber.description(""));
  AddFile(command, "--donor", o->Donor, "the model the replacing patch comes from");
  AddNumbers(command, "--donor-seed", o->DonorSeed, "X,Y,Z", "the patch's centre", 3)->required();
  command
    .add_option("--donor-radius", o->DonorRadius,
      "geodesic radius of the patch (default: 0.2 of the donor's diagonal)")
    ->type_name("R")
    ->check(CLI::PositiveNumber.description(""));
  command.add_option("--output", o->Output, "the folder results and renderings go to")
    ->type_name("DIR")
    ->capture_default_str();
  Bounded(
    AddInteger(command, "--levels", o->Levels, "levels of the base surfaces: finer detail moves"),
    1, 12);
  Bounded(AddNumber(command, "--smoothing", o->Smoothing,
            "of both base surfaces: a bump narrower than a span then moves whole", "S"),
    0, 1e6);
  AddNumber(command, "--belt", o->Belt,
    "width of the blending belt in the parameter domain, between 0 and 0.5", "B");
  AddImageSize(command, o->ImageSize);
  command.add_flag("--no-render", o->NoRender, "skip the PNG renderings");
  AddQuiet(command, o->Quiet);
  return [o] { return RunTransplant(*o); };
}

} // namespace pointdetail::cli
