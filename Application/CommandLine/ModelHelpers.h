// PointDetail command line: what the whole-pipeline commands (run, gallery) need of a model:
// the default input, a seed, the patch normal, and the model with an edited patch put back.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkPolyData;

namespace pointdetail::cli
{

/// The Stanford bunny of CGAL's sample data (package libcgal-demo), which the build unpacks into
/// PointDetail's data directory; throws CommandError when it is not there.
std::string DefaultModel();

/// A seed on the model's widest side, half-way between its most prominent point and the centre.
std::array<double, 3> DefaultSeed(vtkPolyData* model);

/// The average unit normal of a data set's normals; +z when it has none.
std::array<double, 3> MeanNormal(vtkPolyData* data);

/// A direction across `normal` (unit), to look at a patch from the side.
std::array<double, 3> SideDirection(const std::array<double, 3>& normal);

/// The extension (".las", ".vtp"...) of `inputPath` when a model read from it is also to be
/// written in its own format: a scan's (its fields and header, every untouched point's record as
/// it was) or VTP's (every array); "" for the formats PLY already stands for.
std::string OwnFormatExtension(const std::string& inputPath);

/// The model with the patch's points replaced by `patch` (matched by OriginalIds).
vtkSmartPointer<vtkPolyData> ReplacePatch(vtkPolyData* model, vtkPolyData* patch);

} // namespace pointdetail::cli
