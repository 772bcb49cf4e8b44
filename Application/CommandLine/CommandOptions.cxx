#include "CommandOptions.h"

#include <cmath>
#include <cstdlib>

namespace pointdetail::cli
{

namespace
{
// (CLI11 converts with std::stod, which takes "nan" and "inf")
const CLI::Validator Finite(
  [](std::string& text) {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    {
      return "'" + text + "' is not a finite number";
    }
    return std::string();
  },
  "", "finite");
} // namespace

CLI::Option* AddFile(
  CLI::App& command, const std::string& name, std::string& path, const std::string& help)
{
  return AddOptionalFile(command, name, path, help)->required();
}

CLI::Option* AddOptionalFile(
  CLI::App& command, const std::string& name, std::string& path, const std::string& help)
{
  return command.add_option(name, path, help)->type_name("FILE");
}

CLI::Option* AddNumber(CLI::App& command, const std::string& name, double& value,
  const std::string& help, const std::string& typeName)
{
  return command.add_option(name, value, help)
    ->check(Finite)
    ->type_name(typeName)
    ->capture_default_str();
}

CLI::Option* AddInteger(CLI::App& command, const std::string& name, int& value,
  const std::string& help, const std::string& typeName)
{
  return command.add_option(name, value, help)->type_name(typeName)->capture_default_str();
}

CLI::Option* AddNumbers(CLI::App& command, const std::string& name, std::vector<double>& values,
  const std::string& typeName, const std::string& help, int count, int most)
{
  return command.add_option(name, values, help)
    ->delimiter(',')
    ->expected(count, std::max(count, most))
    ->check(Finite)
    ->type_name(typeName);
}

CLI::Option* AddQuiet(CLI::App& command, bool& quiet)
{
  return command.add_flag("--quiet", quiet, "no progress on stderr");
}

CLI::Option* AddImageSize(CLI::App& command, int& size)
{
  return AddInteger(
    command, "--image-size", size, "width and height of the images in pixels, 16 to 8192")
    ->check(CLI::Range(16, 8192).description(""));
}

} // namespace pointdetail::cli
