#pragma once
/// Use case "measure the nx vectors of a log" at the model's probes, the one pipeline the CLI
/// (diagnose-twin, compare) and the workbench (Compare and Faults panels) share.
///
/// With a keyphasor: the log is resampled to `samplesPerRevolution` samples per shaft turn
/// between keyphasor pulses (signal::resampleSynchronous), each revolution's nx component is
/// taken by a one-revolution DFT and the vectors are averaged over all revolutions
/// (signal::trackVectors, vector mean). Phasors P = A e^{-i phi}: A zero-to-peak in metres,
/// phi the Bently phase lag from the pulse (core/Conventions.h). The channel's time offset
/// against the keyphasor channel is kept. Without a keyphasor: amplitudes only, the nx lines
/// of the channel's amplitude spectrum at the speed given (signal::diagnoseChannel), real and
/// positive (no phase).
///
/// Probes are found by name: the probe's mapped channel (ProbeChannel) when the caller gives
/// one, else a log channel named like the probe. A probe the log lacks, whose unit is not a
/// length (volts need a sensitivity first, see core/Conventions.h) or whose vector is not
/// finite is left out with a note; nothing is filled in. Throws std::runtime_error naming the
/// file and what is missing when no probe can be measured.

#include "io/RigLog.h"
#include "model/Rotor.h"
#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"
#include "twin/OptionTable.h"

#include <complex>
#include <string>
#include <vector>

namespace rotortwin::twin
{

/// The one definition of how nx vectors are measured, read by every front end (rotortwin-cli
/// vectors, compare, diagnose-twin; the workbench's Compare and Faults panels and its
/// measurement summary).
struct NxVectorOptions
{
  /// Orders n of the vectors (1 = 1x, the synchronous component). 1x and 2x by default: the
  /// orders the twin reads (unbalance and bow at 1x, misalignment and a breathing crack at 2x:
  /// twin/TwinDiagnosis.h, twin/FaultIdentification.h, the Compare panel).
  std::vector<int> orders{ 1, 2 };
  /// Synchronous samples per revolution (orders must stay below half of it). 128 resolves the
  /// orders up to 63x, far above the 2x..3x a rig log carries; more samples only interpolate
  /// the same log more finely (signal::resampleSynchronous).
  int samplesPerRevolution = 128;
  /// Keyphasor channel; empty = the one the log or its channel map names.
  std::string keyphasorChannel;
  /// Shaft speed [rpm]; 0 = the keyphasor's mean speed (required without a keyphasor).
  double speedRpm = 0.0;
};

/// The table every front end reads (OptionTable.h).
const OptionTable<NxVectorOptions>& nxVectorOptionTable();

/// Which log channel carries a model probe (the workbench's channel mapping).
struct ProbeChannel
{
  std::string probe;
  std::string channel;
};

/// One model probe's measured vectors.
struct ProbeVectors
{
  std::string probe;
  std::string channel; ///< the log channel measured ("" when left out)
  std::string unit;    ///< the channel's unit
  bool measured = false;
  /// phasorM[k] of order orders[k], zero-to-peak metres; NaN when not measured.
  std::vector<std::complex<double>> phasorM;
  /// Standard deviation of the 1x (first order) amplitude over the revolutions [m] (0 without a
  /// keyphasor).
  double firstOrderSpreadM = 0.0;
};

struct NxVectorResult
{
  std::string source; ///< the log's file or name, as errors name it
  double speedRpm = 0.0;
  std::string speedSource; ///< "keyphasor" or "entered"
  bool withPhase = false;  ///< complex vectors (a keyphasor), else amplitudes only
  std::size_t revolutions = 0;
  std::vector<int> orders;
  std::vector<ProbeVectors> probes; ///< in the model's probe order
  std::size_t measuredCount = 0;
  std::vector<std::string> notes; ///< what was left out, and why
};

/// Throws OptionError naming the field when a value is out of its row's range or an order is
/// not below half the samples per revolution.
void checkNxVectorOptions(const NxVectorOptions& options);

/// The step measureNxVectors takes for each probe with a keyphasor: `channel` resampled to
/// options.samplesPerRevolution samples per shaft turn between the `pulses` of `keyphasor`
/// (the channel's time offset against the keyphasor channel kept) and its nx components per
/// revolution at options.orders, in the channel's unit (signal::resampleSynchronous,
/// signal::trackVectors). Throws std::invalid_argument from the signal library.
signal::VectorTrack trackChannelVectors(const io::Channel& channel,
                                        const io::Channel& keyphasor,
                                        const signal::KeyphasorPulses& pulses,
                                        const NxVectorOptions& options);

/// Measure the nx vectors of `log` at every probe of `rotor`. `source` names the log in errors
/// (the file path in the CLI, the log's name in the workbench; empty = log.sourcePath).
NxVectorResult measureNxVectors(const io::RigLog& log,
                                const model::Rotor& rotor,
                                const NxVectorOptions& options,
                                const std::vector<ProbeChannel>& mapping = {},
                                std::string source = {});

} // namespace rotortwin::twin
