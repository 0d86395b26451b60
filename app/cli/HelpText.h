#pragma once
/// Every form of rotortwin-cli's help, made from one source: the CLI11 parser each command
/// declares (CommandRegistry.h), with its summary. `--help` prints it as text, `--man` as roff
/// man pages and `--bash-completion` as a bash completion script, so the help, the installed
/// man pages and the completion cannot drift from what the program accepts.

#include "CommandRegistry.h"

#include <string>
#include <vector>

namespace rotortwin::cli
{

/// One argument or option of a command as its parser declares it: its name (with the dashes
/// for an option), whether it takes a value, and the fixed choices offered for that value
/// ("--method peak|fit" gives peak and fit; placeholders such as FILE are not choices).
struct SynopsisOption
{
  std::string name;
  bool positional = false;
  bool required = false;
  bool many = false; ///< a positional taking one or more values (LOG...)
  bool takesValue = false;
  std::string placeholder; ///< the value as declared ("N", "peak|fit", "FILE|digest")
  std::string help;
  std::vector<std::string> choices;
  bool alsoFiles = false; ///< the value may be a file name (placeholder mentions FILE, LOG, ...)
};

/// The positionals and options of a command in the order it declares them (without --help).
std::vector<SynopsisOption> synopsisOptions(const Command& command);
/// "modal MODEL [--speed-rpm S] [--modes N] [--json]", written from the parser.
std::string synopsis(const Command& command);

/// `rotortwin-cli --help`: usage and every command with its summary.
std::string usageText();
/// `rotortwin-cli COMMAND --help`: the command's usage and summary.
std::string commandHelpText(const Command& command);
/// `rotortwin-cli --version`.
std::string versionText();

/// The man page rotortwin-cli(1) (every command) in roff.
std::string overviewManPage();
/// The man page rotortwin-cli-COMMAND(1) in roff.
std::string commandManPage(const Command& command);
/// A bash completion script for the commands, their options and the options' fixed choices.
std::string bashCompletionScript();

} // namespace rotortwin::cli
