/// rotortwin-cli: the headless front end. Every subcommand lives in a Commands*.cpp module and
/// declares its arguments on a CLI11 parser (CommandRegistry.h); every form of the help (text,
/// man pages, bash completion) is written from those parsers (HelpText.h).
#include "CommandRegistry.h"
#include "HelpText.h"
#include "io/RigLogError.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

using rotortwin::cli::CommandRegistry;

namespace
{
void printUsage(std::ostream& out)
{
  out << rotortwin::cli::usageText();
}

/// The options that print help instead of running a command: --help, --version, and for the
/// build --man [COMMAND], --list-commands and --bash-completion. Returns the exit code, or -1
/// when `name` is none of them.
int runHelpOption(const std::string& name, const std::vector<std::string>& args)
{
  using namespace rotortwin::cli;
  if (name == "--help" || name == "-h" || name == "help")
  {
    if (!args.empty())
    {
      const auto* command = CommandRegistry::instance().find(args.front());
      if (!command)
      {
        std::cerr << "rotortwin-cli: unknown command '" << args.front() << "'\n";
        return 2;
      }
      std::cout << commandHelpText(*command);
      return 0;
    }
    printUsage(std::cout);
    return 0;
  }
  if (name == "--version")
  {
    std::cout << versionText();
    return 0;
  }
  if (name == "--list-commands")
  {
    for (const auto& [commandName, command] : CommandRegistry::instance().all())
      std::cout << commandName << "\n";
    return 0;
  }
  if (name == "--bash-completion")
  {
    std::cout << bashCompletionScript();
    return 0;
  }
  if (name == "--man")
  {
    if (args.empty())
    {
      std::cout << overviewManPage();
      return 0;
    }
    const auto* command = CommandRegistry::instance().find(args.front());
    if (!command)
    {
      std::cerr << "rotortwin-cli: unknown command '" << args.front() << "'\n";
      return 2;
    }
    std::cout << commandManPage(*command);
    return 0;
  }
  return -1;
}

/// What the user can do about a rig-log error, in terms of this program's options (the io
/// message itself names the file and what is wrong, never an option).
std::string rigLogHint(const rotortwin::io::RigLogError& e, const std::string& command)
{
  using rotortwin::io::RigLogProblem;
  switch (e.problem())
  {
    case RigLogProblem::SampleRateMissing:
      return "; give it with --rate HZ";
    case RigLogProblem::UnsupportedContent:
      return command == "info" ? "; --skip-unsupported skips such variables" : "";
    case RigLogProblem::Truncated:
      return "; nothing was read";
    case RigLogProblem::General:
      break;
  }
  return "";
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    printUsage(std::cerr);
    return 2;
  }
  std::string name = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  // `diagnose LOG --model MODEL` compares the log with the twin: the model-based diagnosis
  // (sim layer) is registered as `diagnose-twin`; plain `diagnose` is the signal-only one.
  const bool withModel =
    std::any_of(args.begin(),
                args.end(),
                [](const std::string& a) { return a == "--model" || a.rfind("--model=", 0) == 0; });
  if (name == "diagnose" && withModel && CommandRegistry::instance().find("diagnose-twin"))
    name = "diagnose-twin";
  if (const int code = runHelpOption(name, args); code >= 0)
    return code;
  const auto* command = CommandRegistry::instance().find(name);
  if (!command)
  {
    std::cerr << "rotortwin-cli: unknown command '" << name << "'\n";
    printUsage(std::cerr);
    return 2;
  }
  try
  {
    // The command's CLI11 parser reads its arguments; -h/--help anywhere shows its help.
    const auto parsed = rotortwin::cli::parseArgs(*command, args);
    if (!parsed)
    {
      std::cout << rotortwin::cli::commandHelpText(*command);
      return 0;
    }
    return command->run(*parsed);
  }
  catch (const rotortwin::cli::UsageError& e)
  {
    std::cerr << "rotortwin-cli " << name << ": " << e.what() << "\nusage: rotortwin-cli "
              << rotortwin::cli::synopsis(*command) << "\n(rotortwin-cli " << name
              << " --help lists every option)\n";
    return 2;
  }
  catch (const rotortwin::io::RigLogError& e)
  {
    std::cerr << "rotortwin-cli " << name << ": " << e.what() << rigLogHint(e, name) << "\n";
    return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "rotortwin-cli " << name << ": " << e.what() << "\n";
    return 1;
  }
}
