#pragma once
/// Every form of rotortwin-cli's help, made from one source: the synopsis and summary each
/// command registers (CommandRegistry). `--help` prints it as text, `--man` as roff man pages
/// and `--bash-completion` as a bash completion script, so the installed man pages and
/// completion cannot drift from what the program itself says.

#include "CommandRegistry.h"

#include <string>
#include <vector>

namespace rotortwin::cli
{

/// One option read from a synopsis such as "[--modes N | --full]": its name with the dashes,
/// whether it takes a value, and the fixed choices offered for that value
/// ("--method peak|fit" gives peak and fit; placeholders such as FILE are not choices).
struct SynopsisOption
{
  std::string name;
  bool takesValue = false;
  std::string placeholder; ///< the value as written ("N", "peak|fit", "FILE|digest")
  std::vector<std::string> choices;
  bool alsoFiles = false; ///< the value may be a file name (placeholder mentions FILE, LOG, ...)
};

/// The options of a command in the order its synopsis gives them (each name once).
std::vector<SynopsisOption> synopsisOptions(const Command& command);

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
