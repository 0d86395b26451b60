#pragma once
/// Use case "diagnose a log against the twin", the one pipeline of `rotortwin-cli
/// diagnose-twin` and the workbench's Faults > Diagnosis page.
///
/// 1. Speed: the keyphasor's mean speed; without a keyphasor the speed entered, else the one
///    the file states (a scalar named ...RPM, as the CWRU files' X105RPM).
/// 2. Residual monitor (sim/faults/ResidualMonitor.h): the measured nx vectors at the model's
///    probes (twin::measureNxVectors, complex with a keyphasor, amplitudes only without)
///    against the twin's unbalance response at that speed (sim::faults::faultResponse with the
///    model's own unbalances), per probe and order. Thresholds are learned from a healthy
///    reference log when one is given (both logs must have a keyphasor or both not), else
///    `relativeThresholdPercent` of the twin amplitude (at least 2 um) and 30 degrees. A probe
///    the log lacks is compared as equal to the twin (no evidence either way) and named in the
///    notes. Differences are measured minus twin (core/Conventions.h). When no model probe is in
///    the log, the monitor is skipped with a note and only the signal rules run.
/// 3. Spectral rules (signal::diagnoseChannel, with the bearing's envelope analysis when a
///    bearing geometry is given) on each probe channel measured, or on `channel` only; when the
///    monitor is skipped, on every sampled channel but the keyphasor.
/// 4. Probe pairs (twin/ProbeStations.h, the one pairing rule): whirl direction and orbit shape
///    from the full spectrum of the orthogonal x, y (signal::toOrthogonal, diagnoseProbePair).
/// Findings of all four come most confident first, equal confidences in the order above.
///
/// Bad input: a log with neither a keyphasor nor model probes needs a bearing geometry (there
/// is nothing else to diagnose) and a speed; errors name the log and what is missing.

#include "io/RigLog.h"
#include "model/Rotor.h"
#include "signal/BearingGeometry.h"
#include "signal/Diagnosis.h"
#include "signal/Finding.h"
#include "sim/faults/ResidualMonitor.h"
#include "twin/JobControl.h"
#include "twin/NxVectors.h"
#include "twin/OptionTable.h"

#include <optional>
#include <string>
#include <vector>

namespace rotortwin::twin
{

struct TwinDiagnosisOptions
{
  /// Unlearned thresholds: this share of the twin's amplitude [%] (at least 2 um).
  double relativeThresholdPercent = 25.0;
  /// Spectral rules on this channel only; empty = every probe channel.
  std::string channel;
  /// Rolling elements of the bearing to check (0 = no bearing rules) and its geometry.
  int bearingElements = 0;
  double bearingElementDiameter = 0.0; ///< any length unit, the same as the pitch diameter
  double bearingPitchDiameter = 0.0;
  double bearingContactAngleDeg = 0.0;
  /// The measurement (orders, samples per revolution, keyphasor, speed): NxVectors.h.
  NxVectorOptions vectors;
};

/// The rows of TwinDiagnosisOptions; its `vectors` member has nxVectorOptionTable().
const OptionTable<TwinDiagnosisOptions>& twinDiagnosisOptionTable();

/// The log(s) to diagnose and the model.
struct TwinDiagnosisInput
{
  const io::RigLog* log = nullptr;
  std::string logName; ///< as errors and the result name it (file path or workbench name)
  const io::RigLog* reference = nullptr; ///< healthy reference for learned thresholds, or null
  std::string referenceName;
  const model::Rotor* rotor = nullptr;
  std::vector<ProbeChannel> mapping; ///< probe -> channel (the workbench's channel mapping)
};

/// A finding and the rule family it came from.
enum class FindingSource
{
  TwinResidual,    ///< the residual monitor
  Spectrum,        ///< signal::diagnoseChannel's spectral rules
  BearingEnvelope, ///< its bearing envelope rules (kind "bearing_...")
  ProbePair        ///< orbit / full spectrum of a probe station
};

const char* toString(FindingSource s); ///< "twin residual", "spectrum", ...

struct SourcedFinding
{
  signal::Finding finding;
  FindingSource source = FindingSource::Spectrum;
};

/// What the spectral rules saw on one channel (for reports and the CLI's "channels").
struct ChannelRuleSummary
{
  std::string channel;
  std::optional<signal::Zone> zone;
  std::optional<double> rmsVelocityMmPerS;
  std::optional<signal::Band> envelopeBand; ///< with bearing rules
};

struct TwinDiagnosisResult
{
  std::string logName;
  double speedRpm = 0.0;
  std::string speedSource; ///< "keyphasor", "entered" or "file variable NAME"
  bool monitorRan = false;
  bool withPhase = false; ///< complex residuals (a keyphasor)
  std::string thresholds; ///< how the thresholds were set, in words
  std::vector<int> orders;
  std::vector<sim::faults::ProbeOrderResidual> residuals;
  /// The measured vectors the monitor compared (when it ran).
  std::optional<NxVectorResult> measured;
  std::vector<SourcedFinding> findings; ///< most confident first
  std::vector<ChannelRuleSummary> channels;
  std::vector<std::string> notes;
};

/// The checks that need no computing, for a front end to refuse at once what cannot run: the
/// options' ranges, the bearing geometry, a keyphasor or a model probe channel or a bearing,
/// and a speed without a keyphasor. Throws (std::invalid_argument, std::runtime_error) with a
/// sentence naming the log or the field. diagnoseAgainstTwin calls it first.
void checkDiagnosisInput(const TwinDiagnosisInput& input, const TwinDiagnosisOptions& options);

TwinDiagnosisResult diagnoseAgainstTwin(const TwinDiagnosisInput& input,
                                        const TwinDiagnosisOptions& options,
                                        const JobControl& job = {});

/// The shaft speed a file states (a scalar named ...RPM or ...rpm, as the CWRU files'
/// X105RPM) and its name; {0, ""} when none.
std::pair<double, std::string> statedSpeedRpm(const io::RigLog& log);

} // namespace rotortwin::twin
