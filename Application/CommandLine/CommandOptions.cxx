#include "CommandOptions.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <utility>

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

const CLI::Validator VtpFile(
  [](std::string& path) {
    const auto dot = path.rfind('.');
    std::string extension = dot == std::string::npos ? "" : path.substr(dot);
    for (char& c : extension)
    {
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (extension != ".vtp")
    {
      return "'" + path +
        "': this file carries arrays (UV, Detail, a lattice) that only VTP holds; write a .vtp";
    }
    return std::string();
  },
  "", "vtp");

std::string Number(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}
// a check of the number a value holds: `accept` takes it, or `refusal` says why not
CLI::Validator NumberCheck(std::function<bool(double)> accept, std::string refusal)
{
  return CLI::Validator(
    [accept = std::move(accept), refusal = std::move(refusal)](std::string& text) {
      const double value = std::strtod(text.c_str(), nullptr);
      return accept(value) ? std::string() : "'" + text + "' " + refusal;
    },
    "", "number");
}
} // namespace

CLI::Option* AddDataFile(CLI::App& command, const std::string& name, std::string& path,
  const std::string& help, bool required)
{
  CLI::Option* option = AddOptionalFile(command, name, path, help + " (VTP)")->check(VtpFile);
  return required ? option->required() : option;
}

void AddModelWriteBack(CLI::App& command, std::string& model, std::string& output)
{
  CLI::Option* in = AddOptionalFile(
    command, "--model", model, "the model the patch was cut from (its OriginalIds)");
  CLI::Option* out = AddOptionalFile(command, "--model-output", output,
    "the model with the result in the patch's place; in the model's own format it keeps every "
    "untouched point's record");
  in->needs(out);
  out->needs(in);
}

CLI::Option* Bounded(CLI::Option* option, double low, double high)
{
  option->description(option->get_description() + " (" + Number(low) + " to " + Number(high) + ")");
  return option->check(
    NumberCheck([low, high](double value) { return value >= low && value <= high; },
      "is not between " + Number(low) + " and " + Number(high)));
}

CLI::Option* NotNegative(CLI::Option* option)
{
  return option->check(NumberCheck([](double value) { return value >= 0.0; }, "is negative"));
}

CLI::Option* AtLeast(CLI::Option* option, double low)
{
  std::ostringstream message;
  message << "is below " << low;
  return option->check(NumberCheck([low](double value) { return value >= low; }, message.str()));
}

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
  return Bounded(
    AddInteger(command, "--image-size", size, "width and height of the images in pixels"), 16,
    8192);
}

} // namespace pointdetail::cli
