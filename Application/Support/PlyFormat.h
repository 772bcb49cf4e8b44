// PointDetail application support: Stanford PLY files, read by vtkPLYReader once checked, written
// (binary) by vtkPLYWriter.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pointdetail::io::detail
{

// Checks the PLY file at `path` (PlyFileCheck.h) and reads it: points (float), normals, colours,
// texture coordinates, faces. Returns nullptr with `error` set when it is malformed or the reader
// fails.
vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path, std::string& error);

// Writes `data` as binary PLY into the new file `temporaryPath` (messages name `path`): points,
// normals (FindNormals) and 2-component texture coordinates, all as float whatever their type,
// uchar colours, and polygons. The file written is read back and checked (vtkPLY does not check
// its writes).
bool WritePly(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error);

} // namespace pointdetail::io::detail
