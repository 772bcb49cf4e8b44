// PointDetail command line: the options of the subcommands, declared on CLI11 (Debian's
// libcli11-dev), so that parsing, checking and `--help` all come from one declaration. The
// helpers here give every subcommand the same conventions: files as FILE, points and rectangles
// as comma-separated numbers, finite numbers only, defaults shown in the help.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pointdetail::cli
{

/// A usage error found after parsing (options that exclude or need each other). Its message is
/// shown to the user with a pointer to the subcommand's help; exit code 2, as CLI11's own.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// What a subcommand runs once its options are parsed; returns the exit code.
using Runner = std::function<int()>;

/// A required file (`--input FILE`).
CLI::Option* AddFile(
  CLI::App& command, const std::string& name, std::string& path, const std::string& help);
/// A file that may be left out.
CLI::Option* AddOptionalFile(
  CLI::App& command, const std::string& name, std::string& path, const std::string& help);
/// A finite number; its initial value is the default the help shows.
CLI::Option* AddNumber(CLI::App& command, const std::string& name, double& value,
  const std::string& help, const std::string& typeName = "X");
/// A whole number; its initial value is the default.
CLI::Option* AddInteger(CLI::App& command, const std::string& name, int& value,
  const std::string& help, const std::string& typeName = "N");
/// Comma-separated finite numbers (`--seed X,Y,Z`): `count` of them, or between `count` and
/// `most` when `most` is larger.
CLI::Option* AddNumbers(CLI::App& command, const std::string& name, std::vector<double>& values,
  const std::string& typeName, const std::string& help, int count, int most = 0);
/// A file that carries the arrays the next stage reads (UV, Detail, a lattice's): VTP, the one
/// format of the tool that holds them.
CLI::Option* AddDataFile(CLI::App& command, const std::string& name, std::string& path,
  const std::string& help, bool required = true);
/// --model FILE and --model-output FILE, given together or not at all: the model a patch was cut
/// from, and where to write it with the stage's result in the patch's place.
void AddModelWriteBack(CLI::App& command, std::string& model, std::string& output);
/// The option's value must lie in [low, high] (the help says so).
CLI::Option* Bounded(CLI::Option* option, double low, double high);
/// The option's value must not be negative.
CLI::Option* NotNegative(CLI::Option* option);
/// The option's value must be at least `low`.
CLI::Option* AtLeast(CLI::Option* option, double low);
/// --quiet: no progress on stderr (every subcommand has it).
CLI::Option* AddQuiet(CLI::App& command, bool& quiet);
/// --image-size N: width and height of renderings in pixels, 16 to 8192.
CLI::Option* AddImageSize(CLI::App& command, int& size);

/// Whether the option was on the command line.
inline bool Given(const CLI::Option* option)
{
  return option && option->count() > 0;
}

} // namespace pointdetail::cli
