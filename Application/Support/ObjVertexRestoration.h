// PointDetail application support: giving an OBJ file's vertices back to what vtkOBJReader made
// of it.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace pointdetail::io::detail
{

// vtkOBJReader gives every face corner a point of its own when the file's texture coordinate
// or normal indices differ from its vertex indices (spot.obj: 2930 vertices become 17568
// points). A point set must keep the file's vertices: this maps the points back onto them by
// their coordinates and renumbers the cells. Each vertex takes the attributes of the first
// point on it, and its coordinates are the file's (in double). Returns nullptr when some point
// matches no vertex (then the reader's output is kept as it is).
vtkSmartPointer<vtkPolyData> RestoreObjVertices(
  vtkPolyData* split, const std::vector<double>& vertices);

} // namespace pointdetail::io::detail
