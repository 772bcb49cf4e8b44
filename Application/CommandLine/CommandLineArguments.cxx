#include "CommandLineArguments.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace pointdetail::cli
{

CommandLineArguments::CommandLineArguments(const std::vector<std::string>& arguments,
  const std::set<std::string>& valued, const std::set<std::string>& flags)
{
  for (std::size_t i = 0; i < arguments.size(); ++i)
  {
    const std::string& argument = arguments[i];
    if (argument.rfind("--", 0) != 0)
    {
      throw UsageError("unexpected argument '" + argument + "' (options start with --)");
    }
    std::string name = argument.substr(2);
    std::string value;
    bool hasValue = false;
    const auto equals = name.find('=');
    if (equals != std::string::npos)
    {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
      hasValue = true;
    }
    if (flags.count(name))
    {
      if (hasValue)
      {
        throw UsageError("--" + name + " takes no value");
      }
      this->Values[name] = "1";
      continue;
    }
    if (!valued.count(name))
    {
      throw UsageError("unknown option --" + name);
    }
    if (!hasValue)
    {
      if (i + 1 >= arguments.size())
      {
        throw UsageError("--" + name + " needs a value");
      }
      value = arguments[++i];
    }
    this->Values[name] = value;
  }
}

bool CommandLineArguments::Has(const std::string& name) const
{
  return this->Values.count(name) > 0;
}

std::string CommandLineArguments::String(const std::string& name, const std::string& fallback) const
{
  const auto it = this->Values.find(name);
  return it == this->Values.end() ? fallback : it->second;
}

std::string CommandLineArguments::Required(const std::string& name) const
{
  const auto it = this->Values.find(name);
  if (it == this->Values.end() || it->second.empty())
  {
    throw UsageError("--" + name + " is required");
  }
  return it->second;
}

namespace
{
double ParseNumber(const std::string& name, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
  {
    throw UsageError("--" + name + ": '" + text + "' is not a finite number");
  }
  return value;
}
} // namespace

double CommandLineArguments::Number(const std::string& name, double fallback) const
{
  return this->Has(name) ? ParseNumber(name, this->String(name)) : fallback;
}

int CommandLineArguments::Integer(const std::string& name, int fallback) const
{
  if (!this->Has(name))
  {
    return fallback;
  }
  const double value = ParseNumber(name, this->String(name));
  if (value != std::floor(value) || std::abs(value) > 2e9)
  {
    throw UsageError("--" + name + ": '" + this->String(name) + "' is not an integer");
  }
  return static_cast<int>(value);
}

std::vector<double> CommandLineArguments::Numbers(const std::string& name, std::size_t count) const
{
  std::vector<double> values;
  std::stringstream stream(this->Required(name));
  std::string item;
  while (std::getline(stream, item, ','))
  {
    values.push_back(ParseNumber(name, item));
  }
  if (count > 0 && values.size() != count)
  {
    throw UsageError("--" + name + " needs " + std::to_string(count) + " comma-separated numbers");
  }
  return values;
}

} // namespace pointdetail::cli
