#pragma once
/// The subcommands of rotortwin-cli. Each command module (CommandsSim.cpp, CommandsSignal.cpp,
/// ...) registers its commands at static-initialisation time with a CommandRegistrar, so
/// adding a command never touches main.cpp.

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotortwin::cli
{

/// A mistake in the command line (exit code 2).
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Parsed command line of one subcommand: positionals in order, "--name value" options and
/// "--flag" switches. Which names take a value is declared by the command (valueOptions).
class Args
{
public:
  Args(const std::vector<std::string>& argv, const std::vector<std::string>& valueOptions);

  const std::vector<std::string>& positionals() const { return m_positionals; }
  /// The positional at index i; throws UsageError naming `what` when missing.
  const std::string& positional(std::size_t i, const std::string& what) const;
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  /// Value of a required option; throws UsageError when missing.
  std::string required(const std::string& name) const;
  /// Numeric option with a default; throws UsageError naming the option on bad text.
  double number(const std::string& name, double fallback) const;
  /// Every option or flag the user gave that the command did not declare, for an error.
  void rejectUnknown(const std::vector<std::string>& flags) const;

private:
  std::vector<std::string> m_positionals;
  std::map<std::string, std::string> m_values;
  std::vector<std::string> m_flags;
  std::vector<std::string> m_valueOptions;
};

/// Parse a number; throws UsageError naming `what` on bad text, NaN or infinity.
double parseNumber(const std::string& text, const std::string& what);
/// Parse "A:B:N" (N values from A to B inclusive; N >= 1, N = 1 means A only).
std::vector<double> parseRange(const std::string& text, const std::string& what);
/// The non-empty items of a comma-separated list ("X1,Y1,,X2" gives X1, Y1, X2).
std::vector<std::string> splitList(const std::string& text);

struct Command
{
  std::string name;
  std::string synopsis; ///< e.g. "modal MODEL [--speed-rpm S] [--modes N] [--json]"
  std::string summary;  ///< one line
  /// Runs the command; returns the process exit code. May throw (main prints the message to
  /// stderr and exits 1, or 2 for UsageError).
  std::function<int(const std::vector<std::string>& args)> run;
};

class CommandRegistry
{
public:
  static CommandRegistry& instance();
  void add(Command command);
  const Command* find(const std::string& name) const;
  const std::map<std::string, Command>& all() const { return m_commands; }

private:
  std::map<std::string, Command> m_commands;
};

/// Declare at namespace scope in a command module:
///   static CommandRegistrar reg{{"modal", "modal MODEL ...", "complex modes", &runModal}};
struct CommandRegistrar
{
  explicit CommandRegistrar(Command command)
  {
    CommandRegistry::instance().add(std::move(command));
  }
};

} // namespace rotortwin::cli
