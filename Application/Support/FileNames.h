// PointDetail application support: the name and the extension in a path.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <string>

namespace pointdetail::io::detail
{

// The part of `path` after its last '/' (all of it when there is none).
std::string FileName(const std::string& path);

// ".ply" for "dir/a.b.PLY"; empty when the file name has no extension (".hidden" has none)
std::string Extension(const std::string& path);

} // namespace pointdetail::io::detail
