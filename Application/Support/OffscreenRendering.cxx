// PointDetail application support: PNG screenshots of point sets and meshes.
#include "OffscreenRendering.h"

#include "VtkMessageCapture.h"
#include "XDisplay.h"

#include "PointSetIO.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace pointdetail::render
{
namespace
{

// ---------------------------------------------------------------------------------------------
// Rendering pieces

// Opaque round splats shaded like spheres lit from the viewer (the default is a translucent
// Gaussian blob, nearly invisible on white).
const char* const SplatShader = "//VTK::Color::Impl\n"
                                "  float radius2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                                "  if (radius2 > 1.0) { discard; }\n"
                                "  float facing = sqrt(1.0 - radius2);\n"
                                "  ambientColor *= facing;\n"
                                "  diffuseColor *= 0.35 + 0.65 * facing;\n";

vtkSmartPointer<vtkColorTransferFunction> MakeColorMap(ColorMap map, double low, double high)
{
  auto colors = vtkSmartPointer<vtkColorTransferFunction>::New();
  auto at = [low, high](double t) { return low + t * (high - low); };
  switch (map)
  {
    case ColorMap::CoolToWarm:
      // Moreland's diverging map: the end colours, interpolated through white
      colors->SetColorSpaceToDiverging();
      colors->AddRGBPoint(at(0.0), 0.230, 0.299, 0.754);
      colors->AddRGBPoint(at(1.0), 0.706, 0.016, 0.150);
      break;
    case ColorMap::Viridis:
      colors->SetColorSpaceToRGB();
      colors->AddRGBPoint(at(0.00), 0.267, 0.005, 0.329);
      colors->AddRGBPoint(at(0.25), 0.229, 0.322, 0.546);
      colors->AddRGBPoint(at(0.50), 0.128, 0.567, 0.551);
      colors->AddRGBPoint(at(0.75), 0.369, 0.789, 0.383);
      colors->AddRGBPoint(at(1.00), 0.993, 0.906, 0.144);
      break;
    case ColorMap::Grayscale:
      colors->SetColorSpaceToRGB();
      colors->AddRGBPoint(at(0.0), 0.0, 0.0, 0.0);
      colors->AddRGBPoint(at(1.0), 1.0, 1.0, 1.0);
      break;
    case ColorMap::Rainbow:
    case ColorMap::Direct:
      colors->SetColorSpaceToHSV();
      colors->HSVWrapOff();
      colors->AddHSVPoint(at(0.0), 0.667, 1.0, 1.0);
      colors->AddHSVPoint(at(1.0), 0.0, 1.0, 1.0);
      break;
  }
  return colors;
}

bool IsDirectColorArray(vtkDataArray* array)
{
  return vtkUnsignedCharArray::SafeDownCast(array) &&
    (array->GetNumberOfComponents() == 3 || array->GetNumberOfComponents() == 4);
}

// Checks an item and finds its scalar array (nullptr when it is drawn in its solid colour).
bool CheckItem(const RenderItem& item, std::size_t index, vtkDataArray*& scalars, bool& onCells,
  std::string& error)
{
  const std::string which = "render item " + std::to_string(index);
  scalars = nullptr;
  onCells = false;
  if (!item.Data)
  {
    error = which + " has no data";
    return false;
  }
  if (item.Data->GetNumberOfPoints() == 0)
  {
    error = which + " has no points";
    return false;
  }
  if (!(item.Opacity >= 0.0 && item.Opacity <= 1.0))
  {
    error = which + ": the opacity must be in [0, 1]";
    return false;
  }
  if (item.ScalarArray.empty())
  {
    return true;
  }
  scalars = item.Data->GetPointData()->GetArray(item.ScalarArray.c_str());
  if (!scalars)
  {
    scalars = item.Data->GetCellData()->GetArray(item.ScalarArray.c_str());
    onCells = scalars != nullptr;
  }
  if (!scalars)
  {
    error = which + " has no point or cell array named '" + item.ScalarArray + "'";
    return false;
  }
  if (onCells && item.Style == Representation::Splats)
  {
    error = which + ": splats can only be coloured by a point array, '" + item.ScalarArray +
      "' is a cell array";
    return false;
  }
  if (item.Map == ColorMap::Direct && !IsDirectColorArray(scalars))
  {
    error = which + ": direct colours need an unsigned char array of 3 or 4 components, '" +
      item.ScalarArray + "' is not one";
    return false;
  }
  if (item.ScalarComponent >= scalars->GetNumberOfComponents() || item.ScalarComponent < -1)
  {
    error = which + ": array '" + item.ScalarArray + "' has no component " +
      std::to_string(item.ScalarComponent);
    return false;
  }
  return true;
}

// Sets up the mapper's colouring by `scalars`, or none.
void SetUpColors(
  vtkPolyDataMapper* mapper, const RenderItem& item, vtkDataArray* scalars, bool onCells)
{
  if (!scalars)
  {
    mapper->ScalarVisibilityOff();
    return;
  }
  mapper->ScalarVisibilityOn();
  if (onCells)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  else
  {
    mapper->SetScalarModeToUsePointFieldData();
  }
  mapper->SelectColorArray(item.ScalarArray.c_str());
  if (item.Map == ColorMap::Direct)
  {
    mapper->SetColorModeToDirectScalars();
    return;
  }
  const int component = scalars->GetNumberOfComponents() == 1 ? 0 : item.ScalarComponent;
  double range[2];
  if (item.ScalarRange)
  {
    range[0] = (*item.ScalarRange)[0];
    range[1] = (*item.ScalarRange)[1];
  }
  else
  {
    scalars->GetRange(range, component);
  }
  if (!(range[1] > range[0]))
  {
    // a constant array still needs an interval to map
    const double pad = std::max(1e-6, std::abs(range[0]) * 1e-6);
    range[0] -= pad;
    range[1] = range[0] + 2 * pad;
  }
  auto colors = MakeColorMap(item.Map, range[0], range[1]);
  if (component < 0)
  {
    colors->SetVectorModeToMagnitude();
  }
  else
  {
    colors->SetVectorModeToComponent();
    colors->SetVectorComponent(component);
  }
  mapper->SetColorModeToMapScalars();
  mapper->SetLookupTable(colors);
  mapper->UseLookupTableScalarRangeOn();
}

vtkSmartPointer<vtkActor> MakeActor(const RenderItem& item, vtkDataArray* scalars, bool onCells)
{
  vtkPolyData* data = item.Data;
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkProperty* property = actor->GetProperty();
  property->SetColor(item.Color[0], item.Color[1], item.Color[2]);
  property->SetOpacity(item.Opacity);

  if (item.Style == Representation::Splats)
  {
    double radius = item.SplatRadius;
    if (!(radius > 0.0))
    {
      // about the spacing of points spread over a surface as large as the bounding box
      const double diagonal = std::sqrt(data->GetLength2());
      radius = diagonal > 0.0
        ? 0.6 * diagonal / std::sqrt(static_cast<double>(data->GetNumberOfPoints()))
        : 0.01;
    }
    vtkNew<vtkPointGaussianMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetScaleFactor(radius);
    mapper->EmissiveOff();
    mapper->SetSplatShaderCode(SplatShader);
    SetUpColors(mapper, item, scalars, onCells);
    actor->SetMapper(mapper);
    return actor;
  }

  auto input = vtkSmartPointer<vtkPolyData>::New();
  input->ShallowCopy(data);
  const bool hasFaces = data->GetNumberOfPolys() + data->GetNumberOfStrips() > 0;
  if (item.Style == Representation::Points)
  {
    io::AddVertexCellsIfNone(input);
  }
  else if (hasFaces && !data->GetPointData()->GetNormals())
  {
    // smooth shading needs point normals; the point arrays pass through for colouring
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(input);
    normals->SplittingOff();
    normals->ComputeCellNormalsOff();
    normals->Update();
    input = normals->GetOutput();
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(input);
  SetUpColors(mapper, item, scalars, onCells);
  actor->SetMapper(mapper);
  switch (item.Style)
  {
    case Representation::Points:
      property->SetRepresentationToPoints();
      property->SetPointSize(static_cast<float>(item.PointSize));
      property->RenderPointsAsSpheresOn();
      break;
    case Representation::Wireframe:
      property->SetRepresentationToWireframe();
      property->SetLineWidth(static_cast<float>(item.LineWidth));
      break;
    case Representation::SurfaceWithEdges:
      property->SetRepresentationToSurface();
      property->EdgeVisibilityOn();
      property->SetEdgeColor(0.25, 0.25, 0.25);
      property->SetLineWidth(static_cast<float>(item.LineWidth));
      break;
    case Representation::Surface:
    case Representation::Splats:
      property->SetRepresentationToSurface();
      break;
  }
  return actor;
}

bool Normalize(const std::array<double, 3>& v, std::array<double, 3>& unit)
{
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  unit = { v[0] / length, v[1] / length, v[2] / length };
  return true;
}

bool SetUpCamera(vtkRenderer* renderer, const RenderView& view, std::string& error)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  if (view.ViewDirection)
  {
    std::array<double, 3> direction;
    if (!Normalize(*view.ViewDirection, direction))
    {
      error = "the view direction must be a non-zero finite vector";
      return false;
    }
    std::array<double, 3> up = std::abs(direction[1]) > 0.99 ? std::array<double, 3>{ 0, 0, 1 }
                                                             : std::array<double, 3>{ 0, 1, 0 };
    if (view.ViewUp)
    {
      std::array<double, 3> given;
      const double along = Normalize(*view.ViewUp, given)
        ? given[0] * direction[0] + given[1] * direction[1] + given[2] * direction[2]
        : 1.0;
      if (std::abs(along) > 0.999)
      {
        error = "the view up vector must be non-zero and not along the view direction";
        return false;
      }
      up = given;
    }
    double bounds[6];
    renderer->ComputeVisiblePropBounds(bounds);
    const double center[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 };
    camera->SetFocalPoint(center);
    camera->SetPosition(
      center[0] - direction[0], center[1] - direction[1], center[2] - direction[2]);
    camera->SetViewUp(up.data());
    camera->OrthogonalizeViewUp();
  }
  else if (view.ViewUp)
  {
    std::array<double, 3> up;
    if (!Normalize(*view.ViewUp, up) || std::abs(up[2]) > 0.999)
    {
      error = "the view up vector must be non-zero and not along the view direction";
      return false;
    }
    camera->SetViewUp(up.data());
  }
  renderer->ResetCamera();
  renderer->ResetCameraClippingRange();
  return true;
}

} // namespace

bool RenderToPNG(const std::vector<RenderItem>& items, const std::string& path, int width,
  int height, std::string& error, const RenderView& view)
{
  error.clear();
  const std::string failed = "cannot render '" + path + "': ";
  if (items.empty())
  {
    error = failed + "nothing to render";
    return false;
  }
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
  {
    error = failed + "the image size " + std::to_string(width) + " x " + std::to_string(height) +
      " is out of range (1 to 16384 pixels each way)";
    return false;
  }
  std::vector<vtkDataArray*> scalars(items.size());
  std::vector<bool> onCells(items.size());
  bool translucent = false;
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    bool cells = false;
    if (!CheckItem(items[i], i, scalars[i], cells, error))
    {
      error = failed + error;
      return false;
    }
    onCells[i] = cells;
    translucent |= items[i].Opacity < 1.0;
  }
  // VTK aborts the program when it cannot reach the X server: check first
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    error = failed +
      "no X display: DISPLAY is not set (call EnsureDisplay() first, or run "
      "under xvfb-run)";
    return false;
  }
  if (!CheckXDisplay(display, error))
  {
    error = failed + error;
    return false;
  }

  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  if (!window)
  {
    error = failed + "VTK has no OpenGL render window (VTK::RenderingOpenGL2 not initialised)";
    return false;
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkWindowToImageFilter> grab;
  const io::VtkMessageCapture messages({ window.Get(), renderer.Get(), grab.Get() });
  renderer->SetBackground(view.Background[0], view.Background[1], view.Background[2]);
  renderer->UseFXAAOn();
  if (translucent)
  {
    renderer->UseDepthPeelingOn();
    renderer->SetMaximumNumberOfPeels(20);
    renderer->SetOcclusionRatio(0.0);
    window->AlphaBitPlanesOn();
  }
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    renderer->AddActor(MakeActor(items[i], scalars[i], onCells[i]));
  }
  if (!SetUpCamera(renderer, view, error))
  {
    error = failed + error;
    return false;
  }
  window->Render();

  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dimensions[3];
  image->GetDimensions(dimensions);
  if (!messages.Errors().empty() || dimensions[0] != width || dimensions[1] != height)
  {
    error = failed +
      messages.Describe("the image read from the window is " + std::to_string(dimensions[0]) +
        " x " + std::to_string(dimensions[1]) + " pixels");
    return false;
  }

  return io::ReplaceFileSafely(
    path,
    [&](const std::string& temporaryPath, std::string& writeError) {
      vtkNew<vtkPNGWriter> writer;
      vtkNew<vtkPNGReader> reader; // libpng does not always report a short write: read it back
      const io::VtkMessageCapture fileMessages({ writer.Get(), reader.Get() });
      writer->SetInputData(image);
      writer->SetFileName(temporaryPath.c_str());
      writer->Write();
      int written[3] = { 0, 0, 0 };
      if (fileMessages.Errors().empty() && writer->GetErrorCode() == 0 &&
        reader->CanReadFile(temporaryPath.c_str()))
      {
        reader->SetFileName(temporaryPath.c_str());
        reader->Update();
        reader->GetOutput()->GetDimensions(written);
      }
      if (!fileMessages.Errors().empty() || written[0] != width || written[1] != height)
      {
        writeError =
          "cannot write '" + path + "': " + fileMessages.Describe("the file written is incomplete");
        return false;
      }
      return true;
    },
    error);
}

RenderItem Splats(vtkPolyData* data, const std::array<double, 3>& color)
{
  RenderItem item{ data };
  item.Style = Representation::Splats;
  item.Color = color;
  return item;
}

} // namespace pointdetail::render
