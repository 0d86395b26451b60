#pragma once
/// One way for every reader of a JSON file or payload to parse it: whatever the JSON library
/// (nlohmann::json) throws while parsing becomes the reader's own error, said in plain words
/// (JsonErrorText.h), so no library exception escapes a reader (issue 13: nlohmann's
/// out_of_range for {"channels": 1e400} escaped the channel map reader).
///
/// Header-only and free of the library's header: the reader includes nlohmann/json.hpp (with
/// its own JSON_DIAGNOSTICS setting) and names its JSON type.

#include "model/JsonErrorText.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rotortwin::model
{

/// Why a JSON text did not parse.
struct JsonParseFailure
{
  /// A syntax error (the library's parse_error); otherwise an error while parsing a value that
  /// is well-formed, such as a number too large for a double (out_of_range).
  bool syntax = false;
  /// Of a syntax error: the byte offset the library gives (1-based, the byte it stopped at).
  std::size_t byte = 0;
  /// plainJsonError of the library's text and the document (with line and column).
  std::string message;
};

/// `text` parsed as a `Json` (nlohmann::json or ordered_json). Every exception of the library
/// while parsing is handed to `fail`, which throws the reader's own error; should it return,
/// std::runtime_error with the plain message is thrown.
template<class Json, class Fail>
Json parseJsonOrFail(std::string_view text, Fail&& fail)
{
  JsonParseFailure failure;
  try
  {
    return Json::parse(text.begin(), text.end());
  }
  catch (const typename Json::parse_error& e)
  {
    failure = { true, e.byte, plainJsonError(e.what(), text) };
  }
  catch (const typename Json::exception& e)
  {
    failure = { false, 0, plainJsonError(e.what(), text) };
  }
  fail(failure);
  throw std::runtime_error(failure.message);
}

} // namespace rotortwin::model
