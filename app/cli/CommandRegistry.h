#pragma once
/// The subcommands of rotortwin-cli. Each command module (CommandsModal.cpp, CommandsSignal.cpp,
/// ...) registers its commands at static-initialisation time with a CommandRegistrar, so
/// adding a command never touches main.cpp.
///
/// A command declares its arguments and options once, on a CLI11 parser (CommandLine); that
/// parser reads the command line, and the usage line, `COMMAND --help`, the man pages and the
/// bash completion are all written from it (HelpText.h), so the help cannot drift from what the
/// program accepts.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI
{
class App;
class Option;
} // namespace CLI

namespace rotortwin::cli
{

/// A mistake in the command line (exit code 2).
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// How many values a positional argument takes.
enum class Arity
{
  One,       ///< exactly one, required (MODEL)
  OneOrMore, ///< one or more (LOG...)
  Optional,  ///< zero or one
};

/// What a command declares on its parser: positional arguments in order, "--name VALUE" options
/// and "--flag" switches, each with the text its help shows. Names are given without dashes.
/// Values are kept as the user typed them; the command checks them and says what is wrong in
/// its own words (Args::number, parseRange, ...).
class CommandLine
{
public:
  explicit CommandLine(CLI::App& app)
    : m_app(app)
  {
  }

  CommandLine& positional(const std::string& name, const std::string& help, Arity = Arity::One);
  /// An option taking a value shown as `placeholder` ("N", "A:B:N", "peak|fit"; a list of
  /// lower-case words separated by | is offered as its choices by the completion).
  CommandLine& value(const std::string& name,
                     const std::string& placeholder,
                     const std::string& help);
  /// An option the command cannot run without.
  CommandLine& requiredValue(const std::string& name,
                             const std::string& placeholder,
                             const std::string& help);
  CommandLine& flag(const std::string& name, const std::string& help);
  /// The --json switch every command with a JSON form has.
  CommandLine& json();

private:
  CLI::Option& addValue(const std::string& name,
                        const std::string& placeholder,
                        const std::string& help);
  CLI::App& m_app;
};

/// The parsed command line of one subcommand: positionals in order, option values and flags.
class Args
{
public:
  Args() = default;
  Args(std::vector<std::string> positionals,
       std::map<std::string, std::string> values,
       std::vector<std::string> flags);

  const std::vector<std::string>& positionals() const { return m_positionals; }
  /// The positional at index i; throws UsageError naming `what` when missing.
  const std::string& positional(std::size_t i, const std::string& what) const;
  bool flag(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  /// Value of a required option; throws UsageError when missing.
  std::string required(const std::string& name) const;
  /// Numeric option with a default; throws UsageError naming the option on bad text.
  double number(const std::string& name, double fallback) const;
  /// Whole-number option with a default, from `min` to `max` (both whole, |max| <= 2^53):
  /// checked as a number before any conversion, so that a negative, fractional or huge value
  /// is a UsageError naming the option and its range ("--samples must be a whole number from 1
  /// to 1000000 (it is -1)"), never an integer wrapped by an out-of-range cast.
  double wholeNumber(const std::string& name, double fallback, double min, double max) const;

private:
  std::vector<std::string> m_positionals;
  std::map<std::string, std::string> m_values;
  std::vector<std::string> m_flags;
};

/// The largest seed a command takes: 2^53, the largest whole number a double holds exactly.
inline constexpr double kMaxExactSeed = 9007199254740992.0;

/// Parse a number; throws UsageError naming `what` on bad text, NaN or infinity.
double parseNumber(const std::string& text, const std::string& what);
/// Parse "A:B:N" (N values from A to B inclusive; N >= 1, N = 1 means A only).
std::vector<double> parseRange(const std::string& text, const std::string& what);
/// A default for a help text, as short as it reads ("60", "0.01", "1e+09"): help texts state the
/// defaults of the use cases' options structs through it instead of restating them.
std::string shortNumber(double value);
/// The non-empty items of a comma-separated list ("X1,Y1,,X2" gives X1, Y1, X2).
std::vector<std::string> splitList(const std::string& text);
/// Harmonic orders "1,2,3" (whole numbers from 1 to 100, at least one); throws UsageError
/// naming `what` ("--orders") and the item that is wrong.
std::vector<int> parseOrderList(const std::string& text, const std::string& what);

struct Command
{
  std::string name;
  std::string summary; ///< one line
  /// Declares the arguments and options (see CommandLine).
  std::function<void(CommandLine&)> declare;
  /// Runs the command; returns the process exit code. May throw (main prints the message to
  /// stderr and exits 1, or 2 for UsageError).
  std::function<int(const Args& args)> run;
  /// An optional paragraph for the help and the man page (forms of the command, defaults).
  std::string details = {};
};

/// The CLI11 parser of a command, as declared by it (with -h/--help).
std::unique_ptr<CLI::App> makeParser(const Command& command);
/// Parses a command's arguments (everything after the command name). Throws UsageError with
/// the mistake in the user's words ("unknown option --x", "option --rate needs a value",
/// "missing argument MODEL", "missing required option --speeds-rpm"). Returns nullopt when the
/// user asked for the command's help (-h, --help).
std::optional<Args> parseArgs(const Command& command, const std::vector<std::string>& argv);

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
///   const CommandRegistrar reg{ { "modal", "complex modes", &declareModal, &runModal } };
struct CommandRegistrar
{
  explicit CommandRegistrar(Command command)
  {
    CommandRegistry::instance().add(std::move(command));
  }
};

} // namespace rotortwin::cli
