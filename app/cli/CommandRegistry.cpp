#include "CommandRegistry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rotortwin::cli
{

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& valueOptions)
  : m_valueOptions(valueOptions)
{
  for (std::size_t i = 0; i < argv.size(); ++i)
  {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0)
    {
      std::string name = a.substr(2);
      std::optional<std::string> inlineValue;
      if (const auto eq = name.find('='); eq != std::string::npos)
      {
        inlineValue = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      const bool takesValue =
        std::find(valueOptions.begin(), valueOptions.end(), name) != valueOptions.end();
      if (takesValue)
      {
        if (inlineValue)
          m_values[name] = *inlineValue;
        else if (i + 1 < argv.size())
          m_values[name] = argv[++i];
        else
          throw UsageError("option --" + name + " needs a value");
      }
      else
      {
        if (inlineValue)
          throw UsageError("option --" + name + " takes no value");
        m_flags.push_back(name);
      }
    }
    else
    {
      m_positionals.push_back(a);
    }
  }
}

const std::string& Args::positional(std::size_t i, const std::string& what) const
{
  if (i >= m_positionals.size())
    throw UsageError("missing argument " + what);
  return m_positionals[i];
}

bool Args::flag(const std::string& name) const
{
  return std::find(m_flags.begin(), m_flags.end(), name) != m_flags.end();
}

std::optional<std::string> Args::value(const std::string& name) const
{
  if (const auto it = m_values.find(name); it != m_values.end())
    return it->second;
  return std::nullopt;
}

std::string Args::required(const std::string& name) const
{
  if (auto v = value(name))
    return *v;
  throw UsageError("missing required option --" + name);
}

double Args::number(const std::string& name, double fallback) const
{
  if (auto v = value(name))
    return parseNumber(*v, "--" + name);
  return fallback;
}

void Args::rejectUnknown(const std::vector<std::string>& flags) const
{
  for (const auto& f : m_flags)
    if (std::find(flags.begin(), flags.end(), f) == flags.end())
      throw UsageError("unknown option --" + f);
}

std::vector<std::string> splitList(const std::string& text)
{
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty())
      out.push_back(item);
  return out;
}

double parseNumber(const std::string& text, const std::string& what)
{
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double v = 0.0;
  in >> v;
  if (in.fail() || !in.eof() || !std::isfinite(v))
    throw UsageError(what + ": '" + text + "' is not a finite number");
  return v;
}

std::vector<double> parseRange(const std::string& text, const std::string& what)
{
  const auto a = text.find(':');
  const auto b = a == std::string::npos ? a : text.find(':', a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw UsageError(what + ": '" + text + "' is not A:B:N");
  const double from = parseNumber(text.substr(0, a), what + " (start)");
  const double to = parseNumber(text.substr(a + 1, b - a - 1), what + " (end)");
  const double countValue = parseNumber(text.substr(b + 1), what + " (count)");
  if (countValue < 1 || countValue != std::floor(countValue) || countValue > 1e7)
    throw UsageError(what + ": count must be a whole number >= 1");
  const auto count = static_cast<std::size_t>(countValue);
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i)
    values[i] = count == 1
                  ? from
                  : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
  return values;
}

CommandRegistry& CommandRegistry::instance()
{
  static CommandRegistry registry;
  return registry;
}

void CommandRegistry::add(Command command)
{
  const std::string name = command.name;
  m_commands[name] = std::move(command);
}

const Command* CommandRegistry::find(const std::string& name) const
{
  if (const auto it = m_commands.find(name); it != m_commands.end())
    return &it->second;
  return nullptr;
}

} // namespace rotortwin::cli
