// PointDetail application support: XYZ point files ("x y z" or "x y z nx ny nz" a line), read and
// written here.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pointdetail::io::detail
{

// Reads an XYZ file: points (double) and, with six columns, normals (float "Normals"). Values may
// be separated by commas too; '#' starts a comment. Returns nullptr with `error` set
// ("path:line: ...") when malformed; a file without points gives points-less data.
vtkSmartPointer<vtkPolyData> ReadXyz(const std::string& path, std::string& error);

// Writes the points of `data`, and its normals if any, into the new file `temporaryPath`
// (messages name `path`).
bool WriteXyz(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error);

} // namespace pointdetail::io::detail
