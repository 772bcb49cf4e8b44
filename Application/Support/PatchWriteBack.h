// PointDetail application support: an edited patch's points written back into the model it was
// cut from, matched by the patch's OriginalIds (vtkPointDetailArrays); for the command line and
// the editor alike.
#pragma once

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

} // namespace pointdetail::io
