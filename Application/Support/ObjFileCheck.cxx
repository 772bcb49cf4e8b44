// PointDetail application support: the check of an OBJ file (see ObjFileCheck.h).
#include "ObjFileCheck.h"

#include "TextParsing.h"

#include <cctype>
#include <string_view>

namespace pointdetail::io::detail
{
namespace
{

// One face/line/point corner "v", "v/t", "v/t/n" or "v//n"; zero parts mean "absent".
bool ParseObjCorner(std::string_view token, long long parts[3])
{
  parts[0] = parts[1] = parts[2] = 0;
  for (int part = 0; part < 3; ++part)
  {
    const auto slash = token.find('/');
    const std::string_view text = token.substr(0, slash);
    if (!text.empty())
    {
      if (!ParseInteger(text, parts[part]) || parts[part] == 0)
      {
        return false;
      }
    }
    else if (part == 0)
    {
      return false;
    }
    if (slash == std::string_view::npos)
    {
      return true;
    }
    token.remove_prefix(slash + 1);
  }
  return false; // more than two slashes
}

} // namespace

bool CheckObjFile(const std::string& contents, const std::string& path, long long& vertexCount,
  std::string& error, std::vector<double>* vertices)
{
  LineCursor cursor{ contents };
  std::string_view rawLine;
  std::string joined;
  std::vector<std::string_view> tokens;
  long long counts[3] = { 0, 0, 0 }; // v, vt, vn
  long long largest[3] = { 0, 0, 0 };
  std::size_t largestLine[3] = { 0, 0, 0 };
  const char* kinds[3] = { "vertex", "texture coordinate", "normal" };
  while (NextLine(cursor, rawLine))
  {
    const std::size_t lineNumber = cursor.LineNumber;
    std::string_view line = Trim(rawLine);
    // A backslash of its own at the end of a face, line or point statement continues it on the
    // next line, as vtkOBJReader reads it; elsewhere a line is a statement (a backslash joined
    // to an index is no continuation, and the reader refuses it, as this check does).
    const auto continues = [](std::string_view text) {
      return text.size() >= 2 && text.back() == '\\' &&
        std::isspace(static_cast<unsigned char>(text[text.size() - 2]));
    };
    const std::string_view first = line.substr(0, line.find_first_of(" \t"));
    if ((first == "f" || first == "l" || first == "p") && continues(line))
    {
      joined.assign(line.substr(0, line.size() - 1));
      while (NextLine(cursor, rawLine))
      {
        const std::string_view next = Trim(rawLine);
        if (continues(next))
        {
          joined.append(" ").append(next.substr(0, next.size() - 1));
          continue;
        }
        joined.append(" ").append(next);
        break;
      }
      line = joined;
    }
    const auto hash = line.find('#');
    if (hash != std::string_view::npos)
    {
      line = line.substr(0, hash);
    }
    Split(line, tokens);
    if (tokens.empty())
    {
      continue;
    }
    const std::string where = AtLine(path, lineNumber);
    const std::string_view keyword = tokens[0];
    const std::size_t values = tokens.size() - 1;
    if (keyword == "v" || keyword == "vn" || keyword == "vt")
    {
      const bool ok = keyword == "v" ? values >= 3
        : keyword == "vn"            ? values == 3
                                     : values >= 1 && values <= 3;
      if (!ok)
      {
        error = where + "wrong number of values for '" + std::string(keyword) + "' (" +
          std::to_string(values) + ")";
        return false;
      }
      for (std::size_t t = 1; t < tokens.size(); ++t)
      {
        double value;
        if (!ParseFinite(tokens[t], value))
        {
          error = where + Quote(tokens[t]) + " is not a finite number";
          return false;
        }
        if (vertices && keyword == "v" && t <= 3)
        {
          vertices->push_back(value);
        }
      }
      ++counts[keyword == "v" ? 0 : keyword == "vt" ? 1 : 2];
    }
    else if (keyword == "f" || keyword == "l" || keyword == "p")
    {
      const std::size_t needed = keyword == "f" ? 3 : keyword == "l" ? 2 : 1;
      if (values < needed)
      {
        error = where + "'" + std::string(keyword) + "' needs at least " + std::to_string(needed) +
          " vertices, found " + std::to_string(values);
        return false;
      }
      int form = -1; // which of texture coordinate and normal the face's corners give
      for (std::size_t t = 1; t < tokens.size(); ++t)
      {
        long long parts[3];
        if (!ParseObjCorner(tokens[t], parts))
        {
          error = where + Quote(tokens[t]) + " is not a valid vertex reference";
          return false;
        }
        // (vtkOBJReader reads a face whose corners differ past the ends of its lists)
        const int corner = (parts[1] != 0 ? 1 : 0) | (parts[2] != 0 ? 2 : 0);
        if (keyword == "f" && form >= 0 && corner != form)
        {
          error = where + "the corners of a face must all give a texture coordinate or none, " +
            "and a normal or none";
          return false;
        }
        form = corner;
        for (int k = 0; k < 3; ++k)
        {
          if (parts[k] < 0 && -parts[k] > counts[k])
          {
            error = where + "relative " + kinds[k] + " index " + std::to_string(parts[k]) +
              " refers before the first " + kinds[k];
            return false;
          }
          if (parts[k] > largest[k])
          {
            largest[k] = parts[k];
            largestLine[k] = lineNumber;
          }
        }
      }
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if (largest[k] > counts[k])
    {
      error = AtLine(path, largestLine[k]) + kinds[k] + " index " + std::to_string(largest[k]) +
        " out of range (" + std::to_string(counts[k]) + " in the file)";
      return false;
    }
  }
  vertexCount = counts[0];
  return true;
}

} // namespace pointdetail::io::detail
