#include "model/JsonErrorText.h"

#include <cstddef>
#include <utility>

namespace rotortwin::model
{

namespace
{

/// 1-based line and column of byte `offset` of `text`.
std::pair<std::size_t, std::size_t> lineColumnOf(std::string_view text, std::size_t offset)
{
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
  {
    if (text[i] == '\n')
    {
      ++line;
      column = 1;
    }
    else
      ++column;
  }
  return { line, column };
}

/// "a number", "a string", ... for nlohmann's type names.
std::string withArticle(std::string_view type)
{
  if (type == "array" || type == "object")
    return "an " + std::string(type);
  if (type == "null")
    return "null";
  if (type == "boolean")
    return "true or false";
  return "a " + std::string(type);
}

bool startsWith(std::string_view s, std::string_view prefix)
{
  return s.substr(0, prefix.size()) == prefix;
}

/// Text between the first pair of single quotes after `from`, or empty.
std::string_view quoted(std::string_view s, std::size_t from = 0)
{
  const auto q1 = s.find('\'', from);
  if (q1 == std::string_view::npos)
    return {};
  const auto q2 = s.find('\'', q1 + 1);
  return q2 == std::string_view::npos ? std::string_view{} : s.substr(q1 + 1, q2 - q1 - 1);
}

} // namespace

std::string plainJsonError(std::string_view what, std::string_view jsonText)
{
  // "[json.exception.type_error.302] (/a/b) type must be number, but is string"
  std::string_view kind;
  if (startsWith(what, "[json.exception."))
  {
    const auto close = what.find("] ");
    if (close != std::string_view::npos)
    {
      kind = what.substr(16, close - 16); // "type_error.302"
      what.remove_prefix(close + 2);
    }
  }
  std::string pointer;
  if (startsWith(what, "("))
  {
    const auto close = what.find(") ");
    if (close != std::string_view::npos)
    {
      pointer = std::string(what.substr(1, close - 1));
      what.remove_prefix(close + 2);
    }
  }
  const std::string at = pointer.empty() ? std::string() : pointer + ": ";
  const std::string_view code = kind.size() >= 3 ? kind.substr(kind.size() - 3) : kind;

  if (startsWith(kind, "parse_error"))
  {
    // "parse error at line 1, column 11: syntax error while parsing value - unexpected '}'"
    std::string_view rest = what;
    std::string where;
    if (startsWith(rest, "parse error at "))
    {
      rest.remove_prefix(15);
      const auto colon = rest.find(": ");
      if (colon != std::string_view::npos)
      {
        where = std::string(rest.substr(0, colon)) + ": ";
        rest.remove_prefix(colon + 2);
      }
    }
    else if (startsWith(rest, "parse error: "))
      rest.remove_prefix(13);
    return where + "malformed JSON: " + std::string(rest);
  }
  if (code == "406")
  {
    // "number overflow parsing '1e400'": nlohmann gives no offset, so find the token.
    const std::string_view number = quoted(what);
    std::string where;
    if (!number.empty() && !jsonText.empty())
      if (const auto pos = jsonText.find(number); pos != std::string_view::npos)
      {
        const auto [line, column] = lineColumnOf(jsonText, pos);
        where = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
      }
    return where + at + "the number " + std::string(number) +
           " is too large for a double (numbers must be finite)";
  }
  if (code == "403")
  {
    // "key 'speeds_rpm' not found"
    const std::string key(quoted(what));
    return pointer.empty() ? "missing key \"" + key + "\" at the top level"
                           : at + "missing key \"" + key + "\"";
  }
  if (code == "401")
  {
    // "array index 5 is out of range"
    std::string_view rest = what;
    if (startsWith(rest, "array index "))
      rest.remove_prefix(12);
    const auto space = rest.find(' ');
    return (pointer.empty() ? std::string("the top-level list: ") : at) + "has no element " +
           std::string(rest.substr(0, space));
  }
  if (code == "302")
  {
    // "type must be number, but is string"
    std::string_view rest = what;
    if (startsWith(rest, "type must be "))
    {
      rest.remove_prefix(13);
      const auto but = rest.find(", but is ");
      if (but != std::string_view::npos)
        return (pointer.empty() ? std::string("the top-level value: ") : at) + "must be " +
               withArticle(rest.substr(0, but)) + ", not " + withArticle(rest.substr(but + 9));
    }
  }
  if (code == "304" || code == "305" || code == "306")
  {
    // "cannot use at() with array", "cannot use value() with array"
    const auto with = what.rfind(" with ");
    if (with != std::string_view::npos)
    {
      std::string_view type = what.substr(with + 6);
      if (const auto space = type.find(' '); space != std::string_view::npos)
        type = type.substr(0, space);
      return (pointer.empty() ? std::string("the top-level value: ") : at) + "is " +
             withArticle(type) + ", which does not fit here";
    }
  }
  if (code == "316")
    // "invalid UTF-8 byte at index 1: 0xFF"
    return at + "text that is not valid UTF-8 (" + std::string(what) + ")";
  return at + std::string(what);
}

} // namespace rotortwin::model
