#include "HelpText.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#ifndef ROTORTWIN_VERSION
#define ROTORTWIN_VERSION "unknown"
#endif

namespace rotortwin::cli
{

namespace
{

const char* const kProgram = "rotortwin-cli";

/// The paragraphs shared by --help and the man page.
const char* const kDescription =
  "Each command prints a readable table, or with --json one JSON document on standard output; "
  "errors go to standard error with a non-zero exit code. A:B:N means N values from A to B "
  "inclusive.";
const char* const kExitStatus =
  "0 when the command succeeded, 1 when it failed (unreadable or invalid input; the message "
  "names the file and the place in it), 2 for a mistake in the command line.";

std::vector<std::string> splitWords(const std::string& text)
{
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;)
    words.push_back(w);
  return words;
}

bool isFixedChoice(const std::string& alternative)
{
  return !alternative.empty() &&
         std::none_of(alternative.begin(),
                      alternative.end(),
                      [](unsigned char c) { return std::isupper(c) || c == '.'; });
}

/// "peak|fit|lscf": every alternative is typed as it stands.
bool isChoiceList(const std::string& placeholder)
{
  if (placeholder.find('|') == std::string::npos)
    return false;
  std::istringstream alternatives(placeholder);
  for (std::string alt; std::getline(alternatives, alt, '|');)
    if (!isFixedChoice(alt))
      return false;
  return true;
}

/// Escape text for roff: backslashes, and dashes as minus signs (options are typed with ASCII
/// hyphen-minus, which groff would otherwise print as a hyphen).
std::string roff(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    if (c == '\\')
      out += "\\e";
    else if (c == '-')
      out += "\\-";
    else
      out += c;
  }
  // A line starting with '.' or '\'' would be read as a request.
  if (!out.empty() && (out[0] == '.' || out[0] == '\''))
    out.insert(0, "\\&");
  return out;
}

/// A synopsis in roff: the command and options bold, placeholders italic.
std::string roffSynopsis(const std::string& synopsis)
{
  std::string out;
  bool first = true;
  for (const std::string& word : splitWords(synopsis))
  {
    std::size_t begin = 0;
    while (begin < word.size() && (word[begin] == '[' || word[begin] == '('))
      ++begin;
    std::size_t end = word.size();
    while (end > begin && (word[end - 1] == ']' || word[end - 1] == ')'))
      --end;
    const std::string core = word.substr(begin, end - begin);
    const bool bold = first || core.rfind("--", 0) == 0 || isChoiceList(core);
    if (!out.empty())
      out += ' ';
    out += roff(word.substr(0, begin));
    out += bold ? "\\fB" : "\\fI";
    out += roff(core);
    out += "\\fR";
    out += roff(word.substr(end));
    first = false;
  }
  return out;
}

std::string manHeader(const std::string& title)
{
  std::string upper = title;
  std::transform(upper.begin(),
                 upper.end(),
                 upper.begin(),
                 [](unsigned char c) { return char(std::toupper(c)); });
  // Left-aligned and without hyphenation: option names must not be split across lines.
  return ".TH " + roff(upper) +
         " 1 \"\" \"RotorTwin " ROTORTWIN_VERSION "\" \"User Commands\"\n.ad l\n.nh\n";
}

/// Command names in the order --help lists them.
std::vector<const Command*> commands()
{
  std::vector<const Command*> list;
  for (const auto& [name, command] : CommandRegistry::instance().all())
    list.push_back(&command);
  return list;
}

/// A bash word list: names joined by spaces (names hold no quote or space).
std::string joined(const std::vector<std::string>& words)
{
  std::string out;
  for (const std::string& w : words)
    out += (out.empty() ? "" : " ") + w;
  return out;
}

} // namespace

std::vector<SynopsisOption> synopsisOptions(const Command& command)
{
  const auto parser = makeParser(command);
  std::vector<SynopsisOption> options;
  for (const CLI::Option* o : parser->get_options())
  {
    if (!o->get_positional() && o->get_lnames().front() == "help")
      continue;
    SynopsisOption option;
    option.positional = o->get_positional();
    option.name = option.positional ? o->get_name(true, false) : "--" + o->get_lnames().front();
    option.required = o->get_required();
    option.many = option.positional && o->get_expected_max() > 1;
    option.takesValue = !option.positional && o->get_expected_max() > 0;
    option.help = o->get_description();
    if (option.takesValue)
    {
      option.placeholder = o->get_type_name();
      std::istringstream alternatives(option.placeholder);
      for (std::string alt; std::getline(alternatives, alt, '|');)
      {
        if (isFixedChoice(alt) && option.placeholder.find('|') != std::string::npos)
          option.choices.push_back(alt);
        else if (alt.find("FILE") != std::string::npos || alt == "LOG" || alt == "MODEL" ||
                 alt == "MODEL2" || alt == "F" || alt.find(".json") != std::string::npos ||
                 alt.find(".csv") != std::string::npos)
          option.alsoFiles = true;
      }
    }
    options.push_back(option);
  }
  return options;
}

std::string synopsis(const Command& command)
{
  std::string out = command.name;
  for (const SynopsisOption& o : synopsisOptions(command))
  {
    std::string word = o.name + (o.many ? "..." : "");
    if (o.takesValue)
      word += " " + o.placeholder;
    out += " " + (o.required ? word : "[" + word + "]");
  }
  return out;
}

std::string usageText()
{
  std::ostringstream out;
  out << "usage: " << kProgram << " COMMAND [ARGS...] [--json]\n\ncommands:\n";
  for (const Command* command : commands())
    out << "  " << synopsis(*command) << "\n      " << command->summary << "\n";
  out << "\n"
      << kDescription << "\n\n"
      << kProgram << " COMMAND --help shows one command; " << kProgram
      << " --version the version.\nexit status: " << kExitStatus << "\n";
  return out.str();
}

std::string commandHelpText(const Command& command)
{
  std::ostringstream out;
  out << "usage: " << kProgram << " " << synopsis(command) << "\n\n" << command.summary << "\n";
  if (!command.details.empty())
    out << "\n" << command.details << "\n";
  const auto options = synopsisOptions(command);
  auto section = [&](const char* title, bool positional)
  {
    bool any = false;
    for (const SynopsisOption& o : options)
    {
      if (o.positional != positional)
        continue;
      if (!any)
        out << "\n" << title << ":\n";
      any = true;
      std::string head = "  " + o.name + (o.many ? "..." : "");
      if (o.takesValue)
        head += " " + o.placeholder;
      if (o.required && !positional)
        head += " (required)";
      out << head;
      if (head.size() < 30)
        out << std::string(30 - head.size(), ' ');
      else
        out << "\n" << std::string(30, ' ');
      out << o.help << "\n";
    }
  };
  section("arguments", true);
  section("options", false);
  out << "  -h, --help                  show this help and exit\n";
  return out.str();
}

std::string versionText()
{
  return std::string(kProgram) + " (RotorTwin) " ROTORTWIN_VERSION "\n";
}

std::string overviewManPage()
{
  std::ostringstream out;
  out << manHeader(kProgram) << ".SH NAME\n"
      << roff(kProgram) << " \\- rotor models, simulations and rig-log analyses of RotorTwin\n"
      << ".SH SYNOPSIS\n"
      << ".B " << roff(kProgram) << "\n.I COMMAND\n[\\fIARGS\\fR...] [\\fB\\-\\-json\\fR]\n.br\n"
      << ".B " << roff(kProgram) << "\n.I COMMAND\n.B \\-\\-help\n.br\n"
      << ".B " << roff(kProgram) << "\n\\fB\\-\\-help\\fR | \\fB\\-\\-version\\fR\n"
      << ".SH DESCRIPTION\n"
      << roff(kProgram)
      << " is the headless front end of RotorTwin, the digital-twin workbench for rotor test "
         "rigs.\n.PP\n"
      << roff(kDescription) << "\n.SH COMMANDS\n";
  for (const Command* command : commands())
    out << ".TP\n"
        << roffSynopsis(synopsis(*command)) << "\n"
        << roff(command->summary) << ". See \\fB" << roff(kProgram) << "\\-" << roff(command->name)
        << "\\fR(1).\n";
  out << ".SH EXIT STATUS\n"
      << roff(kExitStatus) << "\n"
      << ".SH FILES\n.TP\n.I share/rotortwin/models\n"
      << "below the installation prefix (\\fI/usr\\fR for the Debian package): the shipped RK 4 "
         "models and a simulated sample log.\n"
      << ".SH SEE ALSO\n\\fBrotortwin\\fR(1), \\fBrotortwin\\-bench\\fR(1)";
  for (const Command* command : commands())
    out << ", \\fB" << roff(kProgram) << "\\-" << roff(command->name) << "\\fR(1)";
  out << "\n";
  return out.str();
}

std::string commandManPage(const Command& command)
{
  const std::string page = std::string(kProgram) + "-" + command.name;
  std::ostringstream out;
  out << manHeader(page) << ".SH NAME\n"
      << roff(page) << " \\- " << roff(command.summary) << "\n"
      << ".SH SYNOPSIS\n"
      << "\\fB" << roff(kProgram) << "\\fR " << roffSynopsis(synopsis(command)) << "\n"
      << ".SH DESCRIPTION\n"
      << roff(command.summary) << ".\n.PP\n";
  if (!command.details.empty())
    out << roff(command.details) << "\n.PP\n";
  out << roff(kDescription) << "\n";
  const auto options = synopsisOptions(command);
  // Each argument and option with its text, as the parser declares them.
  auto section = [&](const char* title, bool positional)
  {
    bool any = false;
    for (const SynopsisOption& o : options)
    {
      if (o.positional != positional)
        continue;
      if (!any)
        out << ".SH " << title << "\n";
      any = true;
      out << ".TP\n"
          << (positional ? "\\fI" : "\\fB") << roff(o.name) << "\\fR" << (o.many ? "..." : "");
      if (o.takesValue)
        out << " " << (isChoiceList(o.placeholder) ? "\\fB" : "\\fI") << roff(o.placeholder)
            << "\\fR";
      out << "\n" << roff(o.help) << (o.required && !positional ? " (required)" : "") << "\n";
    }
  };
  section("ARGUMENTS", true);
  section("OPTIONS", false);
  out << ".SH EXIT STATUS\n"
      << roff(kExitStatus) << "\n"
      << ".SH SEE ALSO\n\\fB" << roff(kProgram) << "\\fR(1)\n";
  return out.str();
}

std::string bashCompletionScript()
{
  std::vector<std::string> names;
  for (const Command* command : commands())
    names.push_back(command->name);
  std::ostringstream out;
  out << "# bash completion for rotortwin-cli -*- shell-script -*-\n"
         "# Generated by `rotortwin-cli --bash-completion` from the program's own command list;\n"
         "# do not edit.\n\n"
         "_rotortwin_cli()\n{\n"
         "    local cur prev\n"
         "    cur=${COMP_WORDS[COMP_CWORD]}\n"
         "    prev=${COMP_WORDS[COMP_CWORD-1]}\n"
         "    if [[ $COMP_CWORD -eq 1 ]]; then\n"
         "        COMPREPLY=($(compgen -W \""
      << joined(names)
      << " --help --version\" -- \"$cur\"))\n"
         "        return\n"
         "    fi\n"
         "    local options=\"\" choices=\"\" files=1\n"
         "    case ${COMP_WORDS[1]} in\n";
  for (const Command* command : commands())
  {
    const auto options = synopsisOptions(*command);
    std::vector<std::string> optionNames{ "--help" };
    for (const SynopsisOption& o : options)
      if (!o.positional)
        optionNames.push_back(o.name);
    out << "        " << command->name << ")\n"
        << "            options=\"" << joined(optionNames) << "\"\n";
    // Options with a value: complete the value (its fixed choices, and files where it may be
    // one), never an option name after them.
    bool anyValue = false;
    for (const SynopsisOption& o : options)
      if (o.takesValue)
      {
        if (!anyValue)
          out << "            case $prev in\n";
        anyValue = true;
        out << "                " << o.name << ") choices=\"" << joined(o.choices)
            << "\"; files=" << (o.alsoFiles ? 1 : 0) << "; options=\"\" ;;\n";
      }
    if (anyValue)
      out << "            esac\n";
    out << "            ;;\n";
  }
  out << "    esac\n"
         "    if [[ -n $options && $cur == -* ]]; then\n"
         "        COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
         "        return\n"
         "    fi\n"
         "    COMPREPLY=($(compgen -W \"$choices\" -- \"$cur\"))\n"
         "    if [[ $files -eq 1 ]]; then\n"
         "        local IFS=$'\\n'\n"
         "        COMPREPLY+=($(compgen -f -- \"$cur\"))\n"
         "        compopt -o filenames 2>/dev/null\n"
         "    fi\n"
         "}\n"
         "complete -F _rotortwin_cli rotortwin-cli\n";
  return out.str();
}

} // namespace rotortwin::cli
