#pragma once
/// Parsing a JSON side file (channel map, measured vectors) into a RigLogError: a syntax error
/// names the file and the byte the parser stopped at, any other error of the JSON library while
/// parsing (a number too large for a double: {"channels": 1e400}) the file alone.

#include "io/RigLogError.h"
#include "model/JsonParse.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace rotortwin::io
{

/// `jsonText` of the side file `file` parsed as a `Json` (model::parseJsonOrFail).
template<class Json>
Json parseJsonSideFile(std::string_view jsonText, const std::string& file)
{
  return model::parseJsonOrFail<Json>(jsonText,
                                      [&file](const model::JsonParseFailure& f)
                                      {
                                        RigLogError::Location where;
                                        if (f.syntax)
                                          where.byteOffset = static_cast<std::int64_t>(f.byte);
                                        throw RigLogError(file, f.message, where);
                                      });
}

} // namespace rotortwin::io
