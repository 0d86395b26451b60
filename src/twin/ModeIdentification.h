#pragma once
/// Use case "identify the modes of a hammer test", the one pipeline of rotortwin-cli identify
/// and the workbench's Modal panel.
///
/// Input: one or more rig logs of one test. Each log is an impact test (forceChannel names the
/// hammer), a free decay (time channels, no force), an FRF (complex spectra) or a magnitude
/// spectrum (linear or dB). Several logs count as repeated hits: every mode is reported as mean
/// and spread over the valid hits, invalid hits with the reason (signal::analyseHammerTest). For
/// spectra each log is one "hit" (signal::identifyFromSpectrum, matched over the logs by
/// signal::summariseOverHits).
///
/// Method: the one asked for, or what the data supports best: LSCF for an FRF or an impact test,
/// half-power bandwidth for a magnitude spectrum, the logarithmic decrement for a free decay.
/// Modes are ranked by the displacement they contribute (rankingDerivativeOrderOfUnit of the
/// first response channel's unit), so accelerometer data keeps its low modes.
///
/// With a mass m > 0 each mode also gives the equivalent single-degree-of-freedom stiffness
/// k = m (2 pi fn)^2 and damping c = 2 m zeta (2 pi fn) (signal::equivalentSdof).
///
/// Errors: std::invalid_argument (OptionError for an option out of range) naming the file and
/// the channel or option in the user's words; nothing is filled in.

#include "io/RigLog.h"
#include "signal/modal/HammerTestAnalysis.h"
#include "signal/modal/ModalIdentification.h"
#include "twin/JobControl.h"
#include "twin/OptionTable.h"

#include <optional>
#include <string>
#include <vector>

namespace rotortwin::twin
{

struct ModeIdentificationOptions
{
  /// Response channels (time channels or spectra); empty = every channel but the force and the
  /// keyphasor, or every spectrum.
  std::vector<std::string> channels;
  /// The hammer's force channel (an impact test); empty = no force (free decay or spectra).
  std::string forceChannel;
  /// "peak", "halfpower", "logdec", "fit", "lscf"; empty = what the data supports best.
  std::string method;
  /// Band searched [Hz]; 0 and 0 = the whole record.
  double bandLowHz = 0.0;
  double bandHighHz = 0.0;
  /// Modes at most (the strongest).
  int maxModes = 8;
  /// How far a peak must stand out [dB].
  double prominenceDb = 10.0;
  /// Time constant of an exponential window [s]; 0 = none.
  double exponentialTauS = 0.0;
  /// Smallest force peak that counts as a hit (force units); 0 = automatic.
  double minForcePeak = 0.0;
  /// Record length after each hit [s]; 0 = to the next hit.
  double recordLengthS = 0.0;
  /// Modal mass [kg] for the equivalent stiffness and damping; 0 = not reported.
  double massKg = 0.0;
};

/// The table every front end reads (OptionTable.h).
const OptionTable<ModeIdentificationOptions>& modeIdentificationOptionTable();

enum class HammerInput
{
  Impact,
  FreeDecay,
  Frf,
  MagnitudeSpectrum
};

/// "impact", "free_decay", "frf", "magnitude_spectrum".
std::string toString(HammerInput input);

/// One reported mode of a channel: the mean over the hits that showed it (the reference value
/// when none did), with the equivalent stiffness and damping when a mass was given.
struct IdentifiedModeRow
{
  double frequencyHz = 0.0;
  double dampingRatio = 0.0;   ///< NaN when the method gives none (peak picking)
  double amplitude = 0.0;      ///< in ChannelModes::amplitudeUnit
  double stiffnessNPerM = 0.0; ///< NaN without a mass
  double dampingNsPerM = 0.0;  ///< NaN without a mass or a damping ratio
};

/// What the identification looked at for one channel of the first log, for a plot: the
/// spectrum (|H| of the FRF, the magnitude spectrum, or the decay's spectrum) over the band, and
/// for LSCF on complex data the stabilisation diagram.
struct ChannelView
{
  std::string name;
  std::vector<double> frequencyHz;
  std::vector<double> magnitude;
  std::optional<signal::StabilisationDiagram> diagram;
};

struct ModeIdentificationResult
{
  HammerInput input = HammerInput::FreeDecay;
  signal::ModalMethod method = signal::ModalMethod::Lscf;
  std::vector<std::string> sources; ///< the logs, as errors name them
  double massKg = 0.0;
  signal::HammerTestResult test;
  /// Per channel of test.channels, its modes as reported (same order as ChannelModes::modes).
  std::vector<std::vector<IdentifiedModeRow>> rows;
  /// Per channel of test.channels, what the identification looked at.
  std::vector<ChannelView> views;
};

/// Identify the modes of `logs` (at least one, none null; all of one test; errors name them by
/// their sourcePath). Throws as stated above; control.checkCancel() is called between channels,
/// control.report() after each.
ModeIdentificationResult identifyModes(const std::vector<const io::RigLog*>& logs,
                                       const ModeIdentificationOptions& options,
                                       const JobControl& control = {});
/// The same for logs held by value.
ModeIdentificationResult identifyModes(const std::vector<io::RigLog>& logs,
                                       const ModeIdentificationOptions& options,
                                       const JobControl& control = {});

} // namespace rotortwin::twin
