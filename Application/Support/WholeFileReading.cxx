// PointDetail application support: reading a whole file into memory (see WholeFileReading.h).
#include "WholeFileReading.h"

#include "TextParsing.h"

#include <fstream>
#include <ios>

namespace pointdetail::io::detail
{

bool ReadWholeFile(const std::string& path, std::string& contents, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open '" + path + "': " + SystemError();
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0)
  {
    error = "cannot read '" + path + "'";
    return false;
  }
  contents.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(contents.data(), size))
  {
    error = "cannot read '" + path + "': " + SystemError();
    return false;
  }
  return true;
}

} // namespace pointdetail::io::detail
