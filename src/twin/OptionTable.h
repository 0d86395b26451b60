#pragma once
/// The options-description convention of the twin use cases (docs/architecture.md, "Use-case
/// options"). Every use case has ONE options struct whose member initialisers are the single
/// definition of its defaults, and ONE table describing its fields for the front ends: the name
/// (the CLI's long option `--name` and the JSON key), a label and help text in the user's words,
/// the unit, and the valid range. The CLI binds its options to the table (help text, default
/// shown from a default-constructed struct); the GUI reads labels, ranges and defaults from it.
/// Nothing about an option is written twice.
///
///   struct MyOptions { double speedRpm = 0.0; int samplesPerRevolution = 128; };
///   inline const OptionTable<MyOptions>& myOptionTable() {
///     static const OptionTable<MyOptions> t{
///       { "rpm", "Speed", "shaft speed; 0 = from the keyphasor", "rpm", &MyOptions::speedRpm, 0.0,
///       1e6 }, { "samples-per-rev", ..., &MyOptions::samplesPerRevolution, 8, 4096 } };
///     return t; }
///
/// Values are read with setFromText (a number, a comma list of integers, true/false, a text) and
/// checked against the range; an error names the field by its label and says what is allowed.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rotortwin::twin
{

/// A value outside a field's range or text that is no value of its type. what() is a sentence
/// in the user's words naming the field ("Samples per revolution: 3 is below 8").
class OptionError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

template<class Options>
struct OptionField
{
  using Member = std::variant<double Options::*,
                              int Options::*,
                              bool Options::*,
                              std::string Options::*,
                              std::vector<int> Options::*>;
  std::string_view name;  ///< kebab-case: the CLI's --name; JSON key with '-' as '_'
  std::string_view label; ///< short label for a form or an error ("Samples per revolution")
  std::string_view help;  ///< one sentence for --help and tooltips
  std::string_view unit;  ///< "rpm", "%", "" for a plain number or a text
  Member member;
  double minimum = -std::numeric_limits<double>::infinity(); ///< numbers and list elements
  double maximum = std::numeric_limits<double>::infinity();
  /// For a text: its fixed values, '|'-separated ("peak|halfpower"), which the CLI shows as the
  /// value and its completion offers; empty for free text.
  std::string_view choices = {};
};

template<class Options>
using OptionTable = std::vector<OptionField<Options>>;

namespace detail
{
inline std::string numberText(double v)
{
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

inline double parseNumber(std::string_view label, std::string_view text)
{
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty())
    throw OptionError(std::string(label) + ": '" + std::string(text) + "' is not a number");
  return v;
}

inline void checkRange(std::string_view label, double v, double lo, double hi)
{
  if (!(v >= lo))
    throw OptionError(std::string(label) + ": " + numberText(v) + " is below " + numberText(lo));
  if (!(v <= hi))
    throw OptionError(std::string(label) + ": " + numberText(v) + " is above " + numberText(hi));
}
} // namespace detail

/// The field's value in `options` as text (a comma list for a list of integers).
// GCC 12 at -O2 warns (-Warray-bounds) in the std::visit below for an options struct smaller
// than a std::string (ModelUpdateOptions: one int): after inlining it checks the visitor's
// alternatives for member types the struct does not have, reads that the variant's index rules
// out at run time. The warning is off for these templates only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif

template<class Options>
std::string valueText(const Options& options, const OptionField<Options>& f)
{
  return std::visit(
    [&](auto member) -> std::string
    {
      const auto& v = options.*member;
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, bool>)
        return v ? "true" : "false";
      else if constexpr (std::is_same_v<T, std::string>)
        return v;
      else if constexpr (std::is_same_v<T, std::vector<int>>)
      {
        std::string s;
        for (int x : v)
          s += (s.empty() ? "" : ",") + std::to_string(x);
        return s;
      }
      else
        return detail::numberText(static_cast<double>(v));
    },
    f.member);
}

/// The default of a field: its value in a default-constructed Options.
template<class Options>
std::string defaultText(const OptionField<Options>& f)
{
  return valueText(Options{}, f);
}

/// Check one field of `options` against its range (numbers, and every element of a list).
template<class Options>
void checkField(const Options& options, const OptionField<Options>& f)
{
  std::visit(
    [&](auto member)
    {
      const auto& v = options.*member;
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int>)
        detail::checkRange(f.label, static_cast<double>(v), f.minimum, f.maximum);
      else if constexpr (std::is_same_v<T, std::vector<int>>)
      {
        if (v.empty())
          throw OptionError(std::string(f.label) + ": give at least one value");
        for (int x : v)
          detail::checkRange(f.label, x, f.minimum, f.maximum);
      }
    },
    f.member);
}

/// Check every field; throws OptionError for the first out of range.
template<class Options>
void checkOptions(const Options& options, const OptionTable<Options>& table)
{
  for (const auto& f : table)
    checkField(options, f);
}

/// Set a field from text as a user typed it and check its range.
template<class Options>
void setFromText(Options& options, const OptionField<Options>& f, std::string_view text)
{
  std::visit(
    [&](auto member)
    {
      auto& v = options.*member;
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, bool>)
      {
        if (text == "true" || text == "1" || text == "yes" || text == "on")
          v = true;
        else if (text == "false" || text == "0" || text == "no" || text == "off")
          v = false;
        else
          throw OptionError(std::string(f.label) + ": '" + std::string(text) +
                            "' is neither true nor false");
      }
      else if constexpr (std::is_same_v<T, std::string>)
        v = std::string(text);
      else if constexpr (std::is_same_v<T, std::vector<int>>)
      {
        T list;
        std::size_t start = 0;
        while (start <= text.size())
        {
          const std::size_t comma = std::min(text.find(',', start), text.size());
          const double x = detail::parseNumber(f.label, text.substr(start, comma - start));
          if (x != static_cast<double>(static_cast<int>(x)))
            throw OptionError(std::string(f.label) + ": " + detail::numberText(x) +
                              " is not a whole number");
          list.push_back(static_cast<int>(x));
          start = comma + 1;
        }
        v = list;
      }
      else if constexpr (std::is_same_v<T, int>)
      {
        const double x = detail::parseNumber(f.label, text);
        if (x != static_cast<double>(static_cast<long long>(x)) || std::abs(x) > 2e9)
          throw OptionError(std::string(f.label) + ": '" + std::string(text) +
                            "' is not a whole number");
        v = static_cast<int>(x);
      }
      else
        v = detail::parseNumber(f.label, text);
    },
    f.member);
  checkField(options, f);
}

/// The field named `name` (kebab-case) of a table; nullptr when there is none.
template<class Options>
const OptionField<Options>* findField(const OptionTable<Options>& table, std::string_view name)
{
  for (const auto& f : table)
    if (f.name == name)
      return &f;
  return nullptr;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

} // namespace rotortwin::twin
