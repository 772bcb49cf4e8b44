// PointDetail application support: the name and the extension in a path (see FileNames.h).
#include "FileNames.h"

namespace pointdetail::io::detail
{

std::string FileName(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Extension(const std::string& path)
{
  const std::string name = FileName(path);
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos || dot == 0)
  {
    return {};
  }
  return name.substr(dot);
}

} // namespace pointdetail::io::detail
