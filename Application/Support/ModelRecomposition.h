// PointDetail application support: a model after a paste, a transfer or a resampling changed
// which points it has; for the command line and the editor alike.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace pointdetail::io
{

/// `model` without its `dropped` points (a flag per model point) and with the points of `added`
/// appended; `added` gets an OriginalIds array of their ids in the result, and `newIds` gives
/// each model point its id there (-1 when dropped). The faces of the points that stay stay (a
/// mesh stays a mesh away from the change); normals are carried when both have them. The
/// model's own point arrays (a scan's Colors, Intensity, Classification, ...) and its field data
/// are carried: a kept point keeps its values, an added one takes those of `added` under the same
/// name, or else the nearest kept point's (a class) or an interpolation of the kept points near
/// it (a measure). Every point is a vertex cell.
vtkSmartPointer<vtkPolyData> RecomposeModel(vtkPolyData* model, vtkPolyData* added,
  const std::vector<char>& dropped, std::vector<vtkIdType>& newIds);

} // namespace pointdetail::io
