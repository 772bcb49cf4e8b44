// PointDetail application support: reading a whole file into memory, for the checks and the
// readers that walk it.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <string>

namespace pointdetail::io::detail
{

// Reads the file at `path` into `contents` (bytes, unchanged). False with `error` set ("cannot
// open 'path': reason") when it cannot be opened or read.
bool ReadWholeFile(const std::string& path, std::string& contents, std::string& error);

} // namespace pointdetail::io::detail
