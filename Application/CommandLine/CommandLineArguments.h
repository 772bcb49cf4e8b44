// PointDetail command line: the options of one subcommand, `--name value` or `--name=value`,
// checked against the names the subcommand declares.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pointdetail::cli
{

/// A usage error: wrong option, missing or malformed value. Its message is shown to the user.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class CommandLineArguments
{
public:
  /// `valued`: options that take a value; `flags`: options that do not.
  CommandLineArguments(const std::vector<std::string>& arguments,
    const std::set<std::string>& valued, const std::set<std::string>& flags);

  bool Has(const std::string& name) const;
  std::string String(const std::string& name, const std::string& fallback = "") const;
  /// The value, or a UsageError naming the option when it is missing.
  std::string Required(const std::string& name) const;
  double Number(const std::string& name, double fallback) const;
  int Integer(const std::string& name, int fallback) const;
  /// Comma-separated numbers; exactly `count` of them unless count is 0.
  std::vector<double> Numbers(const std::string& name, std::size_t count) const;

private:
  std::map<std::string, std::string> Values;
};

} // namespace pointdetail::cli
