// PointDetail application support: an edited patch's points written back into the model it was
// cut from, matched by the patch's OriginalIds (vtkPointDetailArrays); for the command line and
// the editor alike.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkPoints;
class vtkPolyData;

namespace pointdetail::io
{

/// Sets the points of `model` at the patch's OriginalIds to the patch's points (in place, without
/// a copy when both are double precision and the ids vtkIdType, as the pipeline makes them);
/// false with a message when the patch has no OriginalIds or names a point the model lacks
/// (then `model` is unchanged).
bool WritePatchBack(vtkPolyData* patch, vtkPoints* model, std::string& error);

/// `model` with a resampled patch written back (RecomposeModel): the points of `patch` (the
/// resampling's input) that `resampled` kept move to their places there and keep their records
/// (normals taken from `resampled` when both have them), those it thinned out leave, and its
/// inserted samples (OriginalIds -1) are appended with the arrays the resampling interpolated
/// for them (the model's others from the kept points near them). Null with a message when an id
/// is not one of the model's or `resampled` keeps a point `patch` does not have.
vtkSmartPointer<vtkPolyData> WriteResampledPatchBack(
  vtkPolyData* model, vtkPolyData* patch, vtkPolyData* resampled, std::string& error);

} // namespace pointdetail::io
