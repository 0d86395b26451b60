#pragma once
/// Plain-words text for the exceptions of the JSON library (nlohmann::json), so that a reader
/// of any JSON side file (channel map, vectors, Monte Carlo spec, load cases, measured
/// targets, shards) says what is wrong and where without the library's "[json.exception...]"
/// codes.
///
/// The readers of side files define JSON_DIAGNOSTICS=1 before including the library, so its
/// type and range errors carry the JSON pointer of the value at fault ("(/parameters/0/sigma)
/// type must be number, but is string"); this turns that into "/parameters/0/sigma: must be a
/// number, not a string".

#include <string>
#include <string_view>

namespace rotortwin::model
{

/// `what` is the exception's what() text; `jsonText` (optional) is the document that was
/// parsed, used to give the line and column of a number too large for a double.
std::string plainJsonError(std::string_view what, std::string_view jsonText = {});

} // namespace rotortwin::model
