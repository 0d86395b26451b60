#include "CommandRegistry.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rotortwin::cli
{

Args::Args(std::vector<std::string> positionals,
           std::map<std::string, std::string> values,
           std::vector<std::string> flags)
  : m_positionals(std::move(positionals))
  , m_values(std::move(values))
  , m_flags(std::move(flags))
{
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

double Args::wholeNumber(const std::string& name, double fallback, double min, double max) const
{
  const double v = number(name, fallback);
  if (!(v >= min && v <= max && v == std::floor(v)))
  {
    char range[96];
    std::snprintf(range, sizeof range, "from %.17g to %.17g", min, max);
    throw UsageError("--" + name + " must be a whole number " + range + " (it is " +
                     value(name).value_or(shortNumber(v)) + ")");
  }
  return v;
}

std::string shortNumber(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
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

std::vector<int> parseOrderList(const std::string& text, const std::string& what)
{
  std::vector<int> orders;
  for (const auto& item : splitList(text))
  {
    const double v = parseNumber(item, what);
    if (v < 1 || v != std::floor(v) || v > 100)
      throw UsageError(what + ": '" + item + "' is not a whole order from 1 to 100");
    orders.push_back(static_cast<int>(v));
  }
  if (orders.empty())
    throw UsageError(what + ": give at least one order, e.g. 1,2,3");
  return orders;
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
  // Each speed of a range is one solution (a modal analysis or a harmonic solve, milliseconds
  // on the shipped models): 1e7 of them ran for hours without a word (issue 13). 1e5 speeds
  // are minutes; a finer grid than 1e5 points over any speed range says nothing more.
  constexpr double kMaxSpeeds = 1e5;
  if (countValue < 1 || countValue != std::floor(countValue))
    throw UsageError(what + ": count must be a whole number >= 1");
  if (countValue > kMaxSpeeds)
    throw UsageError(what + ": " + text.substr(b + 1) +
                     " speeds would be as many solutions, hours of work; at most 100000");
  const auto count = static_cast<std::size_t>(countValue);
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i)
    values[i] = count == 1
                  ? from
                  : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
  return values;
}

CLI::Option& CommandLine::addValue(const std::string& name,
                                   const std::string& placeholder,
                                   const std::string& help)
{
  CLI::Option* o = m_app.add_option("--" + name, help);
  o->type_name(placeholder);
  // A repeated option keeps its last value (as "--out a --out b" always did).
  o->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  return *o;
}

CommandLine& CommandLine::positional(const std::string& name, const std::string& help, Arity arity)
{
  CLI::Option* o = m_app.add_option(name, help);
  o->type_name("");
  if (arity == Arity::OneOrMore)
    o->expected(1, CLI::detail::expected_max_vector_size)->allow_extra_args();
  if (arity != Arity::Optional)
    o->required();
  return *this;
}

CommandLine& CommandLine::value(const std::string& name,
                                const std::string& placeholder,
                                const std::string& help)
{
  addValue(name, placeholder, help);
  return *this;
}

CommandLine& CommandLine::requiredValue(const std::string& name,
                                        const std::string& placeholder,
                                        const std::string& help)
{
  addValue(name, placeholder, help).required();
  return *this;
}

CommandLine& CommandLine::flag(const std::string& name, const std::string& help)
{
  m_app.add_flag("--" + name, help);
  return *this;
}

CommandLine& CommandLine::json()
{
  return flag("json", "print one JSON document on standard output instead of the table");
}

std::unique_ptr<CLI::App> makeParser(const Command& command)
{
  auto app = std::make_unique<CLI::App>(command.summary, command.name);
  app->set_help_flag("-h,--help", "show this help and exit");
  // Mistakes are reported by parseArgs in the program's own words.
  app->allow_extras(false);
  CommandLine line(*app);
  if (command.declare)
    command.declare(line);
  return app;
}

namespace
{
/// The dashed name of an option, or the name of a positional.
std::string displayName(const CLI::Option& o)
{
  return o.get_positional() ? o.get_name(true, false) : "--" + o.get_lnames().front();
}

std::string userWordsOf(const CLI::ParseError& e, const CLI::App& app)
{
  // An option the command does not have is the mistake to name first, whatever else is
  // missing (CLI11 checks the required options before the extras).
  for (const std::string& extra : app.remaining())
    if (extra.size() > 1 && extra.front() == '-')
      return "unknown option " + extra.substr(0, extra.find('='));
  if (dynamic_cast<const CLI::ExtrasError*>(&e))
  {
    const auto rest = app.remaining();
    return rest.empty() ? std::string(e.what()) : "unexpected argument '" + rest.front() + "'";
  }
  if (dynamic_cast<const CLI::RequiredError*>(&e))
    for (const CLI::Option* o : app.get_options())
      if (o->get_required() && o->count() == 0)
        return o->get_positional() ? "missing argument " + displayName(*o)
                                   : "missing required option " + displayName(*o);
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e))
  {
    // "--rate: 1 required HZ missing": the option given without its value.
    const std::string what = e.what();
    const std::string name = what.substr(0, what.find(':'));
    if (name.rfind("--", 0) == 0)
      return "option " + name + " needs a value";
  }
  return e.what();
}
} // namespace

std::optional<Args> parseArgs(const Command& command, const std::vector<std::string>& argv)
{
  const auto app = makeParser(command);
  // CLI11 takes the arguments in reverse order.
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());
  try
  {
    app->parse(reversed);
  }
  catch (const CLI::CallForHelp&)
  {
    return std::nullopt;
  }
  catch (const CLI::ParseError& e)
  {
    throw UsageError(userWordsOf(e, *app));
  }
  std::vector<std::string> positionals, flags;
  std::map<std::string, std::string> values;
  for (const CLI::Option* o : app->get_options())
  {
    if (o->count() == 0)
      continue;
    if (o->get_positional())
    {
      for (const std::string& v : o->results())
        positionals.push_back(v);
      continue;
    }
    const std::string name = o->get_lnames().front();
    if (o->get_expected_max() == 0)
    {
      // A switch: "--json=false" or "--json=1" would silently mean something; refuse a value.
      for (const std::string& v : o->results())
        if (v != "true")
          throw UsageError("option --" + name + " takes no value");
      flags.push_back(name);
    }
    else
    {
      values[name] = o->results().back();
    }
  }
  return Args(std::move(positionals), std::move(values), std::move(flags));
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
