// PointDetail application support: Wavefront OBJ files, read by vtkOBJReader once checked (with
// the file's vertices restored), written by vtkOBJWriter.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pointdetail::io::detail
{

// Checks the OBJ file at `path` (ObjFileCheck.h) and reads it: points, normals, texture
// coordinates, faces, lines. The file's vertices are kept where vtkOBJReader splits them
// (ObjVertexRestoration.h). Returns nullptr with `error` set when it is malformed or the reader
// fails.
vtkSmartPointer<vtkPolyData> ReadObj(const std::string& path, std::string& error);

// Writes `data` as OBJ into the new file `temporaryPath` (messages name `path`): points, normals
// (FindNormals), 2-component texture coordinates, polygons (triangle strips as triangles) and
// lines; faces material by material when `data` has the materials vtkOBJReader leaves, and they
// fit. The file written is read back and checked (vtkOBJWriter does not report a short write).
bool WriteObj(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error);

} // namespace pointdetail::io::detail
