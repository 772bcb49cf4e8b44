// PointDetail application support: the check of a PLY file before vtkPLYReader sees it.
//
// vtkPLY asserts on a truncated ASCII body and reads past a bad header, so the whole file is
// walked here first, header and body, without building anything.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <string>

namespace pointdetail::io::detail
{

// Checks the PLY file held in `contents` (the file vtkPLYReader will read): a known header, the
// vertices' x, y and z, finite coordinates, face indices in range, and a body (ASCII or binary)
// exactly as long as the header says. On success `vertexCount` and `faceCount` are the header's
// counts, and `ascii` (when given) whether the body is text; else false with `error` set
// ("path:line: ...").
bool CheckPlyFile(const std::string& contents, const std::string& path, long long& vertexCount,
  long long& faceCount, std::string& error, bool* ascii = nullptr);

} // namespace pointdetail::io::detail
