// `pointdetail gallery`: every editing operator on a patch of one model, rendered to PNG (the
// pictures of the README's editing section).
#include "CommandSupport.h"
#include "Commands.h"
#include "ImageWriter.h"
#include "ModelHelpers.h"
#include "ModelJobOptions.h"
#include "OffscreenRendering.h"
#include "StageReporter.h"
#include "XDisplay.h"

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
#include "vtkPointDetailArrays.h"
#include "vtkPointPatchSelection.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace pointdetail::cli
{

namespace
{
using Vec = std::array<double, 3>;

Vec Add(const Vec& a, const Vec& b, double s = 1.0)
{
  return { a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2] };
}

// the edited patch with a point array `Moved`: how far each point went
vtkSmartPointer<vtkPolyData> WithDisplacement(vtkPolyData* patch, vtkPolyData* mapped)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(mapped);
  vtkNew<vtkDoubleArray> moved;
  moved->SetName("Moved");
  moved->SetNumberOfValues(patch->GetNumberOfPoints());
  for (vtkIdType i = 0; i < patch->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    patch->GetPoint(i, a);
    mapped->GetPoint(i, b);
    moved->SetValue(i,
      std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2])));
  }
  result->GetPointData()->AddArray(moved);
  return result;
}

// the base surface point at the middle of the parameter domain
Vec MiddleOfTheSurface(vtkPolyData* baseAtPoints, vtkPolyData* parameterized)
{
  vtkDataArray* uv = parameterized->GetPointData()->GetArray(vtkPointDetailArrays::UVName());
  vtkIdType best = 0;
  double bestDistance = 1e300;
  for (vtkIdType i = 0; i < uv->GetNumberOfTuples(); ++i)
  {
    const double du = uv->GetComponent(i, 0) - 0.5, dv = uv->GetComponent(i, 1) - 0.5;
    if (du * du + dv * dv < bestDistance)
    {
      bestDistance = du * du + dv * dv;
      best = i;
    }
  }
  double p[3];
  baseAtPoints->GetPoint(best, p);
  return { p[0], p[1], p[2] };
}
// points (with a point array UV) for an operator's constraints or stroke
vtkSmartPointer<vtkPolyData> PointsAtParameters(
  const std::vector<Vec>& positions, const std::vector<std::array<double, 2>>& uv)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> parameters;
  parameters->SetName(vtkPointDetailArrays::UVName());
  parameters->SetNumberOfComponents(2);
  for (std::size_t k = 0; k < positions.size(); ++k)
  {
    points->InsertNextPoint(positions[k].data());
    parameters->InsertNextTuple2(uv[k][0], uv[k][1]);
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  result->GetPointData()->AddArray(parameters);
  return result;
}

// an operator of the gallery: the lattice it edits, how its picture looks, the patch it gives
struct Edit
{
  const char* Name;
  vtkAlgorithm* Lattice;
  bool FromTheSide;
  vtkSmartPointer<vtkPolyData> Edited;
};

// the gallery's pictures: the model with its patch, the patch, each edit, the resampling and
// the paste
void WriteImages(const ImageWriter& png, vtkPolyData* model, vtkPolyData* patch, const Vec& normal,
  const std::vector<Edit>& edits, vtkPolyData* resample, vtkPolyData* hostOnTwist,
  vtkPolyData* pasted)
{
  std::string error;
  if (!render::EnsureDisplay(error))
  {
    throw CommandError("cannot render the PNG images: " + error);
  }
  render::RenderView front;
  front.ViewDirection = Vec{ -normal[0], -normal[1], -normal[2] };
  render::RenderView side;
  side.ViewDirection = SideDirection(normal);
  side.ViewUp = normal; // what is pulled out goes up
  render::RenderItem whole = render::Splats(model);
  render::RenderItem patchOnModel = render::Splats(patch, render::PatchColor);
  png("model-and-patch.png", { whole, patchOnModel }, front);
  render::RenderItem original = render::Splats(patch);
  png("original-front.png", { original }, front);
  png("original-side.png", { original }, side);
  for (const Edit& edit : edits)
  {
    render::RenderItem item = render::Splats(edit.Edited);
    item.ScalarArray = "Moved";
    item.Map = render::ColorMap::Viridis;
    render::RenderItem net{ vtkPolyData::SafeDownCast(edit.Lattice->GetOutputDataObject(0)) };
    net.Style = render::Representation::Wireframe;
    net.Color = { 0.1, 0.2, 0.7 };
    net.Opacity = 0.35;
    png(std::string(edit.Name) + ".png", { item, net }, edit.FromTheSide ? side : front);
  }
  render::RenderItem resampled{ resample };
  resampled.Style = render::Representation::Points;
  resampled.PointSize = 6.0;
  resampled.ScalarArray = vtkPointDetailArrays::InsertedName();
  resampled.Map = render::ColorMap::CoolToWarm;
  resampled.ScalarRange = std::array<double, 2>{ 0.0, 1.0 };
  png("resample.png", { resampled }, side);
  render::RenderItem host = render::Splats(hostOnTwist);
  render::RenderItem piece = render::Splats(pasted, render::PatchColor);
  png("paste.png", { host, piece }, front);
}

int RunGallery(const ModelJobOptions& o)
{
  const std::string inputPath = o.InputPath();
  const std::filesystem::path out = o.Output;
  std::filesystem::create_directories(out);
  StageReporter reporter(o.Quiet);
  const auto model = ReadInput(inputPath);
  const double diagonal = Diagonal(model);

  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(model);
  const Vec seed = o.SeedOn(model);
  selection->SetSeedPoint(seed.data());
  selection->SetRadius(o.RadiusOn(model));
  RunStage(reporter, "select patch", selection, model);
  vtkPolyData* patch = selection->GetOutput();
  const double size = Diagonal(patch);
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputConnection(selection->GetOutputPort());
  parameterization->SetSimplifiedPointCount(
    patch->GetNumberOfPoints() >= 5000 ? patch->GetNumberOfPoints() / 5 : 0);
  RunStage(reporter, "parameterize", parameterization, patch);
  vtkNew<vtkMultilevelBSplineSurface> fit;
  fit->SetInputConnection(parameterization->GetOutputPort());
  fit->SetNumberOfLevels(4);
  RunStage(reporter, "fit base surface", fit, patch);
  vtkNew<vtkGeometricDetailExtraction> extraction;
  extraction->SetInputConnection(parameterization->GetOutputPort());
  extraction->SetLatticeConnection(fit->GetOutputPort(0));
  RunStage(reporter, "extract detail", extraction, patch);
  const Vec normal = MeanNormal(patch);
  const Vec middle = MiddleOfTheSurface(fit->GetOutput(1), parameterization->GetOutput());

  // the operators, each on the fitted lattice
  vtkNew<vtkBaseSurfaceDirectFFD> ffd;
  ffd->SetInputConnection(fit->GetOutputPort(0));
  ffd->SetConstraintsData(
    PointsAtParameters({ Add(middle, normal, 0.2 * size) }, { { 0.5, 0.5 } }));

  vtkNew<vtkBaseSurfaceSculpt> sculpt;
  sculpt->SetInputConnection(fit->GetOutputPort(0));
  // (a stroke across the middle, placed by its parameters)
  sculpt->SetStrokeData(
    PointsAtParameters({ middle, middle, middle }, { { 0.2, 0.5 }, { 0.5, 0.5 }, { 0.8, 0.5 } }));
  sculpt->SetStrength(0.1 * size);
  sculpt->SetWidth(0.25 * size);

  vtkNew<vtkBaseSurfaceTwist> twist;
  twist->SetInputConnection(fit->GetOutputPort(0));
  twist->SetHandlePoint(middle.data());
  twist->SetAngle(60);
  twist->SetRadius(0.35 * size);

  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputConnection(fit->GetOutputPort(0));
  stretch->SetHandlePoint(middle.data());
  const Vec move = Add({ 0, 0, 0 }, normal, 0.25 * size);
  stretch->SetMove(move.data());
  stretch->SetRadius(0.35 * size);

  vtkNew<vtkDetailResample> resample;
  resample->SetInputConnection(extraction->GetOutputPort());
  resample->SetOriginalLatticeConnection(fit->GetOutputPort(0));
  resample->SetDeformedLatticeConnection(stretch->GetOutputPort());

  // paste: a piece of the patch's own rim region, moved onto its middle, rides on the twist
  vtkNew<vtkPointPatchSelection> pieceSelection;
  pieceSelection->SetInputData(model);
  pieceSelection->SetSeedPoint(middle.data());
  pieceSelection->SetRadius(0.12 * size);
  vtkNew<vtkPatchPaste> paste;
  paste->SetInputConnection(pieceSelection->GetOutputPort());
  paste->SetHostConnection(extraction->GetOutputPort());
  paste->SetLatticeConnection(fit->GetOutputPort(0));
  vtkNew<vtkGeometricDetailMapping> pastedOnTwist;
  pastedOnTwist->SetInputConnection(paste->GetOutputPort(0));
  pastedOnTwist->SetLatticeConnection(twist->GetOutputPort());
  vtkNew<vtkGeometricDetailMapping> hostOnTwist;
  hostOnTwist->SetInputConnection(paste->GetOutputPort(1));
  hostOnTwist->SetLatticeConnection(twist->GetOutputPort());

  std::vector<Edit> edits = { { "ffd", ffd, true, nullptr }, { "sculpt", sculpt, true, nullptr },
    { "twist", twist, false, nullptr }, { "stretch", stretch, true, nullptr } };
  std::vector<vtkSmartPointer<vtkGeometricDetailMapping>> mappings;
  for (auto& edit : edits)
  {
    auto mapping = vtkSmartPointer<vtkGeometricDetailMapping>::New();
    mapping->SetInputConnection(extraction->GetOutputPort());
    mapping->SetLatticeConnection(edit.Lattice->GetOutputPort(0));
    RunStage(reporter, edit.Name, mapping, patch);
    mappings.push_back(mapping);
    edit.Edited = WithDisplacement(patch, mapping->GetOutput());
  }
  RunStage(reporter, "resample after stretch", resample, patch);
  RunStage(reporter, "paste, then twist", pastedOnTwist, patch);
  RunStage(reporter, "host, then twist", hostOnTwist, patch);

  WriteImages(ImageWriter{ out, o.ImageSize }, model, patch, normal, edits, resample->GetOutput(),
    hostOnTwist->GetOutput(), pastedOnTwist->GetOutput());

  vtkFieldData* fd = resample->GetOutput()->GetFieldData();
  std::cout << "PointDetail gallery on " << inputPath << ": patch of " << patch->GetNumberOfPoints()
            << " points; resampling after the stretch inserted "
            << fd->GetArray(vtkPointDetailArrays::InsertedPointsName())->GetTuple1(0)
            << " and thinned "
            << fd->GetArray(vtkPointDetailArrays::ThinnedPointsName())->GetTuple1(0)
            << "; the pasted piece covers "
            << paste->GetOutput(0)
                 ->GetFieldData()
                 ->GetArray(vtkPointDetailArrays::CoveredHostPointsName())
                 ->GetTuple1(0)
            << " host points\n\n"
            << reporter.Table() << "\nimages in " << out.string() << "\n";
  return 0;
}

} // namespace

Runner DeclareGallery(CLI::App& command)
{
  auto o = std::make_shared<ModelJobOptions>();
  o->Output = "pointdetail-gallery";
  o->Declare(command, "the model");
  return [o] { return RunGallery(*o); };
}

} // namespace pointdetail::cli
