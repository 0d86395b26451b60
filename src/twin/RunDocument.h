#pragma once
/// The JSON form of a run (twin/RunResults.h): one serializer per result type, used by the
/// project file's runs (src/workbench/Project.cpp) and by `rotortwin-cli modal|campbell|
/// critical-speeds|unbalance|simulate --json`, so a CLI result opens
/// as a run in the workbench and a run the workbench exports reads back in the CLI.
///
/// A run document is one JSON object:
///   { "format": "rotortwin-run", "schema_version": 1, "analysis": "campbell", ...fields }
/// with the result's fields at the top level beside those three (docs/run-format.md lists
/// them). Writers may add fields of their own (the CLI adds "model" and "warnings"); readers
/// ignore fields they do not know. Every field of the schema is required: a missing one is an
/// error naming it, never read as 0. A non-finite number is written as null (and a null read as
/// NaN, or as +infinity for the logarithmic decrement of an overdamped mode, zeta >= 1).
/// Numbers round-trip to the last bit (nlohmann writes the shortest exact form of a double).

#include "twin/RunResults.h"

#include <nlohmann/json.hpp>

#include <cstdint>

#include <stdexcept>
#include <string>

namespace rotortwin::twin
{

using RunJson = nlohmann::ordered_json;

inline constexpr const char* kRunDocumentFormat = "rotortwin-run";
/// The schema version this program writes and reads. Raise it when a field is renamed or its
/// meaning changes; a document of another version is refused with both versions named.
inline constexpr int kRunSchemaVersion = 1;

/// A document that cannot be read: what() names the field by its JSON path ("/modes/2/whirl")
/// and what is wrong with it, in the words of the file format.
class RunDocumentError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

void to_json(RunJson& j, const ModesRun& r);
void to_json(RunJson& j, const CampbellRun& r);
void to_json(RunJson& j, const CriticalSpeedsRun& r);
void to_json(RunJson& j, const UnbalanceRun& r);
void to_json(RunJson& j, const TimeResponseRun& r);
void to_json(RunJson& j, const SpeedControlRun& r);
/// Throw RunDocumentError naming the field (paths relative to `j`).
void from_json(const RunJson& j, ModesRun& r);
void from_json(const RunJson& j, CampbellRun& r);
void from_json(const RunJson& j, CriticalSpeedsRun& r);
void from_json(const RunJson& j, UnbalanceRun& r);
void from_json(const RunJson& j, TimeResponseRun& r);
void from_json(const RunJson& j, SpeedControlRun& r);

/// The whole document of a run: format, schema version, analysis and the result's fields.
RunJson writeRunDocument(const RunResult& result);

/// The result of a run document. Throws RunDocumentError: not a run document, a schema version
/// other than kRunSchemaVersion (older or newer, both named), an unknown analysis, or a field
/// missing or of the wrong kind (named by its path).
RunResult readRunDocument(const RunJson& document);

/// Parses `text` (a file's contents; `fileName` only names it in errors) and reads it as above;
/// every error, a JSON syntax error too, is a RunDocumentError starting with the file name.
RunResult readRunDocumentText(const std::string& text, const std::string& fileName);

/// The result of `analysis` from the fields of `body` (a document without the header, or the
/// "data" of a project run); RunDocumentError as above, paths prefixed with `path`.
RunResult readRunFields(const std::string& analysis, const RunJson& body, const std::string& path);

/// Memory a reader of a run document holds at most per byte of the file (JSON text or CBOR):
/// the file's bytes twice (as read, and as text for the parser), the library's tree and the
/// typed result. The tree is the large part: measured 13.4 bytes per byte for an array of
/// one-digit numbers (5 M of them, nlohmann 3.11, "0,1,...": 2 bytes of text and a 16-byte
/// value each, plus the array's growth), 1.1 for 17-digit numbers; the typed result takes
/// 8 bytes per number, at most 4 per byte of text.
inline constexpr double kRunDocumentReadBytesPerFileByte = 20.0;

/// Why a run document of `fileBytes` cannot be read on this machine ("the file is 96 GB;
/// reading it would need about 1.92 TB of memory; this machine has 24 GB ..."), checked from the
/// file's size before a byte of it is read; empty when it fits (model::fileSizeProblem).
std::string runDocumentSizeProblem(std::uintmax_t fileBytes);

/// "forward", "backward", "planar", "torsional".
std::string whirlName(sim::Whirl whirl);

} // namespace rotortwin::twin
