#pragma once
/// A use case's option table (twin/OptionTable.h) bound to a command's parser: one `--name VALUE`
/// per row, its help the row's help with the unit and the default read from a
/// default-constructed options struct, its value read with the row's own parser and range check.
/// A command that binds a table never restates a default, range or help text of it, so
/// `COMMAND --help`, the man page and the completion cannot drift from the use case.

#include "CommandRegistry.h"
#include "twin/OptionTable.h"

#include <cctype>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace rotortwin::cli
{

/// What `--help` shows as the value of a row: N for a whole number, N,N,... for a list, the
/// unit in capitals for a number with a plain unit ("HZ", "S", "DB"), X otherwise, a text's
/// fixed values ("peak|halfpower|...", which the completion offers) or TEXT for free text.
template<class Options>
std::string placeholderOf(const twin::OptionField<Options>& field)
{
  return std::visit(
    [&](auto member) -> std::string
    {
      using T = std::decay_t<decltype(Options{}.*member)>;
      if constexpr (std::is_same_v<T, bool>)
        return "true|false";
      else if constexpr (std::is_same_v<T, std::string>)
        return field.choices.empty() ? std::string("TEXT") : std::string(field.choices);
      else if constexpr (std::is_same_v<T, std::vector<int>>)
        return "N,N,...";
      else if constexpr (std::is_same_v<T, int>)
        return "N";
      else
      {
        std::string unit;
        for (char c : field.unit)
        {
          if (!std::isalpha(static_cast<unsigned char>(c)))
            return "X";
          unit += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        }
        return unit.empty() ? "X" : unit;
      }
    },
    field.member);
}

/// The row's help as `--help` shows it: the unit after the first clause ("lower end of the band
/// searched [Hz]"), then the default unless it is empty text ("; default 0").
template<class Options>
std::string helpOf(const twin::OptionField<Options>& field)
{
  std::string help(field.help);
  if (!field.unit.empty())
  {
    const std::size_t clause = help.find("; ");
    help.insert(clause == std::string::npos ? help.size() : clause,
                " [" + std::string(field.unit) + "]");
  }
  const std::string fallback = twin::defaultText(field);
  if (!fallback.empty())
    help += "; default " + fallback;
  return help;
}

/// Declares every row of `table` as an option of the command.
template<class Options>
void declareOptions(CommandLine& line, const twin::OptionTable<Options>& table)
{
  for (const auto& field : table)
    line.value(std::string(field.name), placeholderOf(field), helpOf(field));
}

/// Sets the fields the user gave on the command line (the others keep their value in `options`)
/// and checks their ranges; a bad value is a UsageError naming the option and the field.
template<class Options>
void readOptions(const Args& args, const twin::OptionTable<Options>& table, Options& options)
{
  for (const auto& field : table)
    if (const auto text = args.value(std::string(field.name)))
    {
      try
      {
        twin::setFromText(options, field, *text);
      }
      catch (const twin::OptionError& e)
      {
        throw UsageError("--" + std::string(field.name) + ": " + e.what());
      }
    }
}

/// The row of `table` named `name` (a command that takes only some rows of a table).
template<class Options>
const twin::OptionField<Options>& fieldNamed(const twin::OptionTable<Options>& table,
                                             std::string_view name)
{
  for (const auto& field : table)
    if (field.name == name)
      return field;
  throw std::logic_error("no option row '" + std::string(name) + "'");
}

/// Declares the row `name` of `table` as an option of the command.
template<class Options>
void declareOption(CommandLine& line,
                   const twin::OptionTable<Options>& table,
                   std::string_view name)
{
  const auto& field = fieldNamed(table, name);
  line.value(std::string(field.name), placeholderOf(field), helpOf(field));
}

/// Sets the field of row `name` when the user gave it (readOptions for one row).
template<class Options>
void readOption(const Args& args,
                const twin::OptionTable<Options>& table,
                std::string_view name,
                Options& options)
{
  const auto& field = fieldNamed(table, name);
  if (const auto text = args.value(std::string(field.name)))
  {
    try
    {
      twin::setFromText(options, field, *text);
    }
    catch (const twin::OptionError& e)
    {
      throw UsageError("--" + std::string(field.name) + ": " + e.what());
    }
  }
}

} // namespace rotortwin::cli
