// PointDetail application support: rendering point sets and meshes to PNG without a screen.
//
// This VTK renders through GLX only, so even an offscreen render window needs an X server
// (EnsureDisplay, XDisplay.h, starts a private Xvfb when there is none); RenderToPNG draws into
// an offscreen window and saves a screenshot.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

class vtkPolyData;

namespace pointdetail::render
{

/// How an item is drawn.
enum class Representation
{
  Points,          ///< one round point per vertex, PointSize pixels across (spheres)
  Splats,          ///< one shaded disc per point (vtkPointGaussianMapper), SplatRadius across
  Surface,         ///< polygons shaded (smooth normals are computed when there are none)
  Wireframe,       ///< the edges of the polygons, LineWidth pixels wide
  SurfaceWithEdges ///< Surface with its edges in dark grey
};

/// How scalars are turned into colours.
enum class ColorMap
{
  CoolToWarm, ///< diverging blue - white - red: signed values such as detail heights
  Viridis,    ///< perceptually uniform dark blue - green - yellow
  Grayscale,  ///< black - white
  Rainbow,    ///< blue - cyan - green - yellow - red
  Direct      ///< the array holds unsigned char RGB or RGBA colours, used as they are
};

/// One thing to draw. The data is not owned: it must live until RenderToPNG returns.
struct RenderItem
{
  vtkPolyData* Data = nullptr;
  Representation Style = Representation::Surface;
  std::array<double, 3> Color{ { 0.75, 0.75, 0.75 } }; ///< RGB in [0, 1], without scalars
  double Opacity = 1.0;
  double PointSize = 4.0;   ///< pixels, for Points
  double SplatRadius = 0.0; ///< world units, for Splats; 0 picks one from the point density
  double LineWidth = 1.0;   ///< pixels, for Wireframe

  /// Colour by this array (point data first, then cell data); empty: the solid Color.
  std::string ScalarArray;
  int ScalarComponent = -1; ///< -1: the magnitude of a vector array
  ColorMap Map = ColorMap::CoolToWarm;
  /// The values mapped to the two ends of the colour map; default: the array's range.
  std::optional<std::array<double, 2>> ScalarRange;
};

/// The points of `data` as splats, of one colour.
RenderItem Splats(vtkPolyData* data, const std::array<double, 3>& color = { { 0.75, 0.75, 0.75 } });
/// The colours the renderings mark a patch with: on its model, and coming from another.
constexpr std::array<double, 3> PatchColor{ { 0.9, 0.45, 0.2 } };
constexpr std::array<double, 3> OtherPatchColor{ { 0.3, 0.55, 0.9 } };

/// Camera and background. The camera always fits the whole scene.
struct RenderView
{
  /// The direction the camera looks in (from the camera to the scene); default: VTK's, -z.
  std::optional<std::array<double, 3>> ViewDirection;
  /// Up in the image; default: +y, or +z when looking along y.
  std::optional<std::array<double, 3>> ViewUp;
  std::array<double, 3> Background{ { 1.0, 1.0, 1.0 } };
};

/// Renders the items into an offscreen window of width x height pixels and saves it as an RGB
/// PNG at `path` (through a temporary file, so an existing file survives a failure). Needs an
/// X display (see EnsureDisplay); fails with a message, never aborts, when there is none, when
/// an item has no data or names an array it does not have, or when the file cannot be written.
bool RenderToPNG(const std::vector<RenderItem>& items, const std::string& path, int width,
  int height, std::string& error, const RenderView& view = RenderView());

} // namespace pointdetail::render
