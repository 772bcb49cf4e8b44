// PointDetail application support: the check of an OBJ file before vtkOBJReader sees it.
//
// vtkOBJReader accepts garbage silently and can crash on inconsistent files, so the whole file is
// walked here first, without building anything.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <string>
#include <vector>

namespace pointdetail::io::detail
{

// Checks the OBJ file held in `contents`: the numbers of its 'v', 'vt' and 'vn' statements, and
// that the vertex, texture coordinate and normal indices of its faces, lines and points exist.
// On success `vertexCount` is the number of 'v' statements; else false with `error` set
// ("path:line: ..."). Also collects the coordinates of the 'v' statements into `vertices`
// (x, y, z, x, ...) if given.
bool CheckObjFile(const std::string& contents, const std::string& path, long long& vertexCount,
  std::string& error, std::vector<double>* vertices = nullptr);

} // namespace pointdetail::io::detail
