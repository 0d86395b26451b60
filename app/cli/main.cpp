/// rotortwin-cli: the headless front end. Every subcommand lives in a Commands*.cpp module.
#include "CommandRegistry.h"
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
  out << "usage: rotortwin-cli COMMAND [ARGS...] [--json]\n\ncommands:\n";
  for (const auto& [name, command] : CommandRegistry::instance().all())
    out << "  " << command.synopsis << "\n      " << command.summary << "\n";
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
  if (name == "--help" || name == "-h" || name == "help")
  {
    printUsage(std::cout);
    return 0;
  }
  const auto* command = CommandRegistry::instance().find(name);
  if (!command)
  {
    std::cerr << "rotortwin-cli: unknown command '" << name << "'\n";
    printUsage(std::cerr);
    return 2;
  }
  try
  {
    return command->run(args);
  }
  catch (const rotortwin::cli::UsageError& e)
  {
    std::cerr << "rotortwin-cli " << name << ": " << e.what() << "\nusage: " << command->synopsis
              << "\n";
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
