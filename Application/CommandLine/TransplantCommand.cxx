// `pointdetail transplant`: a patch of one model (the donor) replaces a region of another, its
// detail on the region's base surface with a blend at the rim; results and renderings. The
// README's transfer pictures are its output.
#include "CommandLineArguments.h"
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

namespace pointdetail::cli
{

namespace
{
using Vec = std::array<double, 3>;

Vec Point(const CommandLineArguments& args, const std::string& name)
{
  const auto p = args.Numbers(name, 3);
  return { p[0], p[1], p[2] };
}

// the model's points outside the patch (by OriginalIds), as a point cloud
vtkSmartPointer<vtkPolyData> Remainder(vtkPolyData* model, vtkPolyData* patch)
{
  std::vector<char> inPatch(static_cast<std::size_t>(model->GetNumberOfPoints()), 0);
  vtkDataArray* ids = patch->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  if (!ids)
  {
    throw CommandError("the patch has no OriginalIds");
  }
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    inPatch[static_cast<std::size_t>(ids->GetTuple1(i))] = 1;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    if (!inPatch[static_cast<std::size_t>(i)])
    {
      points->InsertNextPoint(model->GetPoint(i));
    }
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  result->SetVerts(verts);
  return result;
}
} // namespace

int RunTransplant(const Arguments& arguments)
{
  const CommandLineArguments args(arguments,
    { "model", "seed", "radius", "donor", "donor-seed", "donor-radius", "output", "levels", "belt",
      "image-size" },
    { "no-render", "quiet" });
  const int imageSize = ImageSizeOption(args, 500);
  const double belt = args.Number("belt", 0.15);
  if (!(belt > 0.0 && belt < 0.5))
  {
    throw UsageError("--belt must be a width in the parameter domain between 0 and 0.5");
  }
  const std::filesystem::path out = args.String("output", "pointdetail-transplant");
  std::filesystem::create_directories(out);
  StageReporter reporter(args.Has("quiet"));
  const auto model = ReadInput(args.Required("model"));
  const auto donor = ReadInput(args.Required("donor"));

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
  const auto region = parameterizedPatch(
    model, Point(args, "seed"), args.Number("radius", 0.2 * Diagonal(model)), "region");
  const auto piece = parameterizedPatch(
    donor, Point(args, "donor-seed"), args.Number("donor-radius", 0.2 * Diagonal(donor)), "donor");

  vtkNew<vtkGeometricDetailTransfer> transfer;
  transfer->SetInputData(piece);
  transfer->SetTargetData(region);
  transfer->SetNumberOfLevels(args.Integer("levels", 3));
  transfer->UseBeltOn();
  transfer->SetEffectiveRegion(belt, 1 - belt, belt, 1 - belt);
  transfer->SetFilterRegion(0.02, 0.98, 0.02, 0.98);
  RunStage(reporter, "transfer with belt", transfer, piece);
  const auto rest = Remainder(model, region);
  WriteOutput(transfer->GetOutput(0), (out / "transplanted-region.vtp").string());
  WriteOutput(rest, (out / "model-without-region.ply").string());

  if (!args.Has("no-render"))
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
    const ImageWriter png{ out, imageSize };
    render::RenderItem restItem{ rest };
    restItem.Style = render::Representation::Splats;
    render::RenderItem regionItem{ region };
    regionItem.Style = render::Representation::Splats;
    regionItem.Color = { 0.9, 0.45, 0.2 };
    png("region-before.png", { restItem, regionItem }, view);
    render::RenderItem donorItem{ piece };
    donorItem.Style = render::Representation::Splats;
    donorItem.Color = { 0.3, 0.55, 0.9 };
    png("donor-patch.png", { donorItem }, donorView);
    render::RenderItem transplanted{ transfer->GetOutput(0) };
    transplanted.Style = render::Representation::Splats;
    transplanted.Color = { 0.3, 0.55, 0.9 };
    png("transplanted.png", { restItem, transplanted }, view);
    render::RenderItem alone{ transfer->GetOutput(0) };
    alone.Style = render::Representation::Splats;
    png("transplanted-region.png", { alone }, view);
    alone.ScalarArray = vtkPointDetailArrays::BlendWeightName();
    alone.Map = render::ColorMap::Viridis;
    png("blend-weight.png", { alone }, view);
  }
  std::cout << "PointDetail transplant: " << piece->GetNumberOfPoints()
            << " donor points onto a region of " << region->GetNumberOfPoints()
            << " points (detail scale "
            << transfer->GetOutput(0)->GetFieldData()->GetArray("DetailScale")->GetTuple1(0)
            << ")\n\n"
            << reporter.Table() << "\nresults in " << out.string() << "\n";
  return 0;
}

} // namespace pointdetail::cli
