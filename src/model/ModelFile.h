#pragma once
/// Reading, writing and validating `*.rotor.json` files ("format": "rotortwin-model",
/// "version": 1). The format is documented in docs/model-format.md.

#include "model/Rotor.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace rotortwin::model
{

/// One problem found in a model, located by its JSON path (for instance
/// "/bearings/1/position_m") and, when read from a file, the file name.
struct ModelIssue
{
  std::string jsonPath;
  std::string message;
};

/// Thrown when a model cannot be read or is invalid. what() gives every issue, one per line,
/// as "FILE: /json/path: message".
class ModelError : public std::runtime_error
{
public:
  ModelError(std::string fileName, std::vector<ModelIssue> issues);
  const std::vector<ModelIssue>& issues() const { return m_issues; }
  const std::string& fileName() const { return m_fileName; }

private:
  std::string m_fileName;
  std::vector<ModelIssue> m_issues;
};

/// Every problem of a rotor built in memory (the GUI's edits, a parsed file): negative or zero
/// lengths and masses, positions outside the shaft, unknown materials, NaN, ... Empty if valid.
std::vector<ModelIssue> validate(const Rotor& rotor);

/// Parse a model from JSON text; fileName is used in error messages only. Throws ModelError.
Rotor readModelJson(const std::string& jsonText, const std::string& fileName = "<memory>");
/// Memory the model reader holds at most per byte of the file: the text, nlohmann's tree (13.4
/// bytes per byte measured for an array of one-digit numbers, kRunDocumentReadBytesPerFileByte
/// in twin/RunDocument.h says how) and the rotor parsed from it (at most 4 per byte).
inline constexpr double kModelReadBytesPerFileByte = 20.0;

/// Read a model file. Throws ModelError (also for a missing or unreadable file, and for one too
/// large for this machine's memory, model::fileSizeProblem, refused before it is read).
Rotor readModelFile(const std::string& path);
/// Serialise to JSON text (pretty-printed, SI units, stable key order).
std::string writeModelJson(const Rotor& rotor);
/// Write atomically (model/AtomicFile.h): to a temporary file beside `path`, then rename, so a
/// failed write never destroys the previous file. Throws FileWriteError (a std::runtime_error)
/// naming the file and the system's reason, or std::runtime_error naming the field of a value
/// that cannot be written (NaN, infinity).
void writeModelFile(const Rotor& rotor, const std::string& path);

} // namespace rotortwin::model
