// PointDetail application support: parsing text files held in memory.
//
// A line-by-line walk that counts lines for messages, strict and locale-independent number
// parsing, and the pieces of the messages that name a file and a line.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pointdetail::io::detail
{

// `text` in lower case (ASCII letters only).
std::string ToLower(std::string text);

// `text` without the white space at either end.
std::string_view Trim(std::string_view text);

// Splits on white space (and on `extra` separators), replacing the contents of `tokens`.
void Split(std::string_view line, std::vector<std::string_view>& tokens, const char* extra = "");

// Locale-independent (the editor's Qt may set a locale with decimal commas) and strict: the whole
// token must be the number. A leading '+' is allowed.
bool ParseNumber(std::string_view token, double& value);

// ParseNumber, and the number must be finite.
bool ParseFinite(std::string_view token, double& value);

// A whole token that is an integer (a leading '+' allowed).
bool ParseInteger(std::string_view token, long long& value);

// Line-by-line walk over a file held in memory, counting lines for messages.
struct LineCursor
{
  std::string_view Text;
  std::size_t Position = 0;
  std::size_t LineNumber = 0;
};

// The next line (without its '\n'); false at the end of the text.
bool NextLine(LineCursor& cursor, std::string_view& line);

// The next line with something on it once a '#' comment is cut off, split into tokens.
bool NextSignificantLine(
  LineCursor& cursor, std::vector<std::string_view>& tokens, const char* extraSeparators = "");

// Pieces of messages

// `text` in single quotes, cut short when long (a binary file read as text).
std::string Quote(std::string_view text);

// "path:line: ", the start of a message about a line of a file.
std::string AtLine(const std::string& path, std::size_t line);

// The message of the current errno.
std::string SystemError();

} // namespace pointdetail::io::detail
