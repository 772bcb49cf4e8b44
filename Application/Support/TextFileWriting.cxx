// PointDetail application support: writing text files (see TextFileWriting.h).
#include "TextFileWriting.h"

#include "TextParsing.h"

#include <vtkDataArray.h>
#include <vtkPointSet.h>

#include <charconv>
#include <cstdio>

namespace pointdetail::io::detail
{
namespace
{

// Writes the buffer once it holds a block (or when forced); FILE* rather than ofstream so that
// errno says what went wrong.
bool WriteBlock(
  std::FILE* file, std::string& buffer, bool force, const std::string& path, std::string& error)
{
  if (buffer.empty() || (!force && buffer.size() < (1u << 20)))
  {
    return true;
  }
  if (std::fwrite(buffer.data(), 1, buffer.size(), file) != buffer.size())
  {
    error = "cannot write '" + path + "': " + SystemError();
    return false;
  }
  buffer.clear();
  return true;
}

} // namespace

void AppendNumber(std::string& out, double value, bool asFloat)
{
  char buffer[64];
  const auto result = asFloat
    ? std::to_chars(buffer, buffer + sizeof(buffer), static_cast<float>(value))
    : std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

bool WriteTextFile(const std::string& temporaryPath, const std::string& path,
  const std::function<bool(std::string& buffer, const std::function<bool()>& flush)>& produce,
  std::string& error)
{
  std::FILE* file = std::fopen(temporaryPath.c_str(), "wb");
  if (!file)
  {
    error = "cannot write '" + path + "': " + SystemError();
    return false;
  }
  std::string buffer;
  bool ok = produce(buffer, [&]() { return WriteBlock(file, buffer, false, path, error); }) &&
    WriteBlock(file, buffer, true, path, error);
  if (ok && std::fflush(file) != 0)
  {
    error = "cannot write '" + path + "': " + SystemError();
    ok = false;
  }
  if (std::fclose(file) != 0 && ok)
  {
    error = "cannot write '" + path + "': " + SystemError();
    ok = false;
  }
  return ok;
}

void AppendPointAndNormal(
  std::string& out, vtkPointSet* data, vtkIdType i, vtkDataArray* normals, bool normalsAreFloat)
{
  double p[3];
  data->GetPoint(i, p);
  AppendNumber(out, p[0], false);
  out += ' ';
  AppendNumber(out, p[1], false);
  out += ' ';
  AppendNumber(out, p[2], false);
  if (normals)
  {
    double n[3];
    normals->GetTuple(i, n);
    for (double v : n)
    {
      out += ' ';
      AppendNumber(out, v, normalsAreFloat);
    }
  }
}

} // namespace pointdetail::io::detail
