#include "ModelHelpers.h"

#include "CommandSupport.h"
#include "PatchWriteBack.h"
#include "PointSetIO.h"
#include "vtkPointDetailArrays.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace pointdetail::cli
{

// The default model: the Stanford bunny of CGAL's sample data (package libcgal-demo), which
// the build unpacks into PointDetail's data directory.
std::string DefaultModel()
{
  std::vector<std::string> directories;
  if (const char* dir = std::getenv("POINTDETAIL_DATA_DIR"))
  {
    directories.emplace_back(dir);
  }
  directories.emplace_back(POINTDETAIL_INSTALLED_DATA_DIR);
  directories.emplace_back(POINTDETAIL_BUILD_DATA_DIR);
  for (const auto& dir : directories)
  {
    const std::string path = dir + "/bunny00.off";
    if (std::filesystem::exists(path))
    {
      return path;
    }
  }
  throw CommandError("the default model bunny00.off is not installed (it comes from the Debian "
                     "package libcgal-demo; run setup.sh) and no --input was given");
}

// A seed on the model's most prominent side: the point farthest from the centroid along the
// direction of the bounding box's largest extent, then moved half-way back to the centre, so
// that the patch sits on the surface's flank rather than on a tip.
std::array<double, 3> DefaultSeed(vtkPolyData* model)
{
  double b[6];
  model->GetBounds(b);
  const double center[3] = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
  // the side view of the second-largest extent: for upright scans, the front or the back
  int order[3] = { 0, 1, 2 };
  std::sort(order, order + 3,
    [&](int x, int y) { return b[2 * x + 1] - b[2 * x] > b[2 * y + 1] - b[2 * y]; });
  const int axis = order[2]; // the thinnest direction: looking along it shows the widest side
  vtkIdType best = 0;
  double bestValue = -1e300;
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    double p[3];
    model->GetPoint(i, p);
    // most extreme along the thin axis, near the centre of the other two
    const double off = std::hypot(p[order[0]] - center[order[0]], p[order[1]] - center[order[1]]);
    const double value = p[axis] - center[axis] - 0.5 * off;
    if (value > bestValue)
    {
      bestValue = value;
      best = i;
    }
  }
  double p[3];
  model->GetPoint(best, p);
  return { p[0], p[1], p[2] };
}

// The average unit normal of a data set's "Normals" array.
std::array<double, 3> MeanNormal(vtkPolyData* data)
{
  std::array<double, 3> sum{ 0, 0, 0 };
  if (vtkDataArray* normals = data->GetPointData()->GetNormals())
  {
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += normals->GetComponent(i, c);
      }
    }
  }
  const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
  if (length == 0)
  {
    return { 0, 0, 1 };
  }
  return { sum[0] / length, sum[1] / length, sum[2] / length };
}

std::array<double, 3> SideDirection(const std::array<double, 3>& normal)
{
  // normal x up, up being z unless the normal is nearly z
  const double up[3] = { std::abs(normal[2]) < 0.9 ? 0.0 : 1.0, 0.0,
    std::abs(normal[2]) < 0.9 ? 1.0 : 0.0 };
  return { normal[1] * up[2] - normal[2] * up[1], normal[2] * up[0] - normal[0] * up[2],
    normal[0] * up[1] - normal[1] * up[0] };
}

std::string OwnFormatExtension(const std::string& inputPath)
{
  const io::FileFormat format = io::FormatFromPath(inputPath);
  if (format != io::FileFormat::Scan && format != io::FileFormat::XYZ &&
    format != io::FileFormat::VTP)
  {
    return "";
  }
  std::string extension = std::filesystem::path(inputPath).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// The model with the patch's points replaced by `patch` (matched by OriginalIds).
vtkSmartPointer<vtkPolyData> ReplacePatch(vtkPolyData* model, vtkPolyData* patch)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(model);
  std::string error;
  if (!io::WritePatchBack(patch, result->GetPoints(), error))
  {
    throw CommandError(error);
  }
  result->GetPointData()->SetNormals(nullptr); // stale for the moved points
  return result;
}

} // namespace pointdetail::cli
