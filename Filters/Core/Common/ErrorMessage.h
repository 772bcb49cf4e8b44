// PointDetail core, patch selection: the text of an Error, put together from its parts.
#pragma once

#include <sstream>
#include <string>

namespace pointdetail::patch
{

/// The parts streamed one after the other, so that numbers print as an ostream prints them.
template <typename... Parts>
std::string Message(const Parts&... parts)
{
  std::ostringstream stream;
  (stream << ... << parts);
  return stream.str();
}

} // namespace pointdetail::patch
