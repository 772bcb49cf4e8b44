// PointDetail application support: parsing text files held in memory (see TextParsing.h).
#include "TextParsing.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

namespace pointdetail::io::detail
{

std::string ToLower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string_view Trim(std::string_view text)
{
  const char* spaces = " \t\r\n\f\v";
  const auto first = text.find_first_not_of(spaces);
  if (first == std::string_view::npos)
  {
    return {};
  }
  const auto last = text.find_last_not_of(spaces);
  return text.substr(first, last - first + 1);
}

// Splits on white space (and on `extra` separators), appending to `tokens`.
void Split(std::string_view line, std::vector<std::string_view>& tokens, const char* extra)
{
  tokens.clear();
  std::size_t i = 0;
  auto isSeparator = [extra](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' ||
      (c != '\0' && std::strchr(extra, c) != nullptr);
  };
  while (i < line.size())
  {
    while (i < line.size() && isSeparator(line[i]))
    {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !isSeparator(line[i]))
    {
      ++i;
    }
    if (i > start)
    {
      tokens.push_back(line.substr(start, i - start));
    }
  }
}

// Locale-independent (the editor's Qt may set a locale with decimal commas) and strict: the whole
// token must be the number.
bool ParseNumber(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last;
}

bool ParseFinite(std::string_view token, double& value)
{
  return ParseNumber(token, value) && std::isfinite(value);
}

bool ParseInteger(std::string_view token, long long& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  return result.ec == std::errc() && result.ptr == last;
}

bool NextLine(LineCursor& cursor, std::string_view& line)
{
  if (cursor.Position >= cursor.Text.size())
  {
    return false;
  }
  const auto end = cursor.Text.find('\n', cursor.Position);
  const std::size_t stop = end == std::string_view::npos ? cursor.Text.size() : end;
  line = cursor.Text.substr(cursor.Position, stop - cursor.Position);
  cursor.Position = end == std::string_view::npos ? cursor.Text.size() : end + 1;
  ++cursor.LineNumber;
  return true;
}

// The next line with something on it once a '#' comment is cut off, split into tokens.
bool NextSignificantLine(
  LineCursor& cursor, std::vector<std::string_view>& tokens, const char* extraSeparators)
{
  std::string_view line;
  while (NextLine(cursor, line))
  {
    const auto hash = line.find('#');
    if (hash != std::string_view::npos)
    {
      line = line.substr(0, hash);
    }
    Split(line, tokens, extraSeparators);
    if (!tokens.empty())
    {
      return true;
    }
  }
  return false;
}

std::string Quote(std::string_view text)
{
  // long garbage (a binary file read as text) would swamp the message
  std::string shown(text.substr(0, 40));
  if (text.size() > 40)
  {
    shown += "...";
  }
  return "'" + shown + "'";
}

std::string SystemError()
{
  return std::strerror(errno);
}

std::string AtLine(const std::string& path, std::size_t line)
{
  return path + ":" + std::to_string(line) + ": ";
}

} // namespace pointdetail::io::detail
