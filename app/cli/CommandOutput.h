#pragma once
/// What the commands print, written once: numbers in a table, numbers in a JSON document, the
/// document itself on stdout.

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <string>

namespace rotortwin::cli
{

/// A number formatted with a printf format ("%.4g"); "-" for NaN or infinity (a value the
/// analysis could not give), so a table never shows "nan".
std::string fmt(const char* format, double value);

/// A number in a JSON document: null for NaN or infinity (JSON has no such numbers). Inline like
/// printJson: some command files build with nlohmann's diagnostics (another ABI namespace).
inline nlohmann::ordered_json jsonNumber(double value)
{
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

/// How a document is laid out on stdout: indented for reading, compact (one line) for a stream
/// of records.
enum class JsonLayout
{
  Indented,
  Compact
};

/// Prints the document and a newline on stdout. Text that is not valid UTF-8 (a channel name
/// read from a file) is replaced, never a reason to fail after the work is done.
template<class Json>
void printJson(const Json& document, JsonLayout layout = JsonLayout::Indented)
{
  std::cout << document.dump(layout == JsonLayout::Indented ? 2 : -1,
                             ' ',
                             false,
                             nlohmann::json::error_handler_t::replace)
            << "\n";
}

} // namespace rotortwin::cli
