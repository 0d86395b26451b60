#pragma once
/// Reading a log for the project: io::readRigLog with the user's channel mapping turned into an
/// io::ChannelMap, so scaling, renaming to probe names and the keyphasor are applied by the io
/// layer exactly as the CLI would apply them. A log is either loaded completely with its mapping
/// or not at all (an exception leaves the project untouched).

#include "io/ChannelMap.h"
#include "io/RigLog.h"
#include "io/RigLogReader.h"
#include "workbench/ProjectDocument.h"

#include <QString>

#include <exception>
#include <optional>
#include <string>

namespace rotortwin::workbench
{

/// The io channel map equivalent to a log reference's mapping: probe channels are renamed to
/// their probe name, unused channels keep their name, scale multiplies.
io::ChannelMap channelMapFor(const LogReference& reference);

/// Read the raw file (no mapping), for the import preview. Throws io::RigLogError.
io::RigLog readRawLog(const QString& path, double sampleRateHz = 0.0);
/// The same with the progress callback and cancel flag of `streaming` (LogReadJob's worker).
io::RigLog readRawLog(const QString& path, double sampleRateHz, const io::ReadOptions& streaming);

/// Apply a reference's mapping to a raw log already read (throws io::RigLogError when the
/// mapping does not fit, e.g. two channels mapped to one probe).
LoadedLog mapLog(const io::RigLog& raw, const LogReference& reference);

/// Read and map in one step (reopening a project). Throws io::RigLogError.
LoadedLog loadLog(const LogReference& reference);

/// Check a mapping before it is applied: every probe role names a probe of the rotor, no probe
/// is used twice, at most one keyphasor, scales finite and non-zero. Returns one message per
/// problem, naming the channel (empty when the mapping is fine).
QStringList mappingProblems(const LogReference& reference, const model::Rotor& rotor);

/// Where a log-reading error is shown, so that the hint on how to fix it names what the user
/// can do there.
enum class LogErrorPlace
{
  /// The Import panel, which has a sample-rate field.
  ImportPanel,
  /// Anywhere else (a log given on the command line, a project reopened).
  Elsewhere,
};

/// The shipped vector-table layout (io::detectVectorMapping) whose columns the header of the
/// CSV file `path` holds, if any: the file is a table of synchronous vectors, not a time log.
std::optional<std::string> vectorTableLayoutOf(const QString& path);

/// The text to show for an error from reading or mapping a log: the io message (file, place,
/// what is wrong) and, by its kind, what to do about it in the window, in the user's words.
QString logErrorText(const std::exception& error, LogErrorPlace place);

/// A default mapping for a raw log: channels whose name equals a probe name map to it, a
/// channel named like a keyphasor ("KP", "Keyphasor", "key*", "tach*") to the keyphasor.
QVector<ChannelMapping> guessMapping(const io::RigLog& raw, const model::Rotor& rotor);

} // namespace rotortwin::workbench
