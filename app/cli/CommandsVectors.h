#pragma once
/// The vector-table side of `rotortwin-cli vectors`: reading processed 1X/nX tables
/// (io/VectorTable.h) and writing the one RotorTwin reads back.

#include "CommandRegistry.h"
#include "io/VectorTable.h"

#include <optional>
#include <string>
#include <vector>

namespace rotortwin::cli
{

/// True when the command line asks for a vector table rather than a raw log: a --mapping is
/// given, or there is no --keyphasor and the file's header matches a shipped mapping.
bool isVectorTableCall(const Args& args);
/// The column mapping `--mapping NAME|FILE` names: a shipped mapping by name or a mapping file;
/// nullopt without the option. Throws UsageError when it is neither.
std::optional<io::VectorColumnMapping> vectorMappingOption(const Args& args);
/// `vectors TABLE [--mapping NAME|FILE] [--probe P] [--order N] [--rows] [--out FILE] [--json]`.
int runVectorTable(const Args& args);
/// A displacement unit of a rig-log channel ("m", "mm", "um", "mil"); throws a readable error
/// naming the channel for any other unit.
io::AmplitudeUnit displacementUnitOf(const std::string& channel, const std::string& unit);

} // namespace rotortwin::cli
