#pragma once
/// The measured side of model-vs-measurement: from a loaded log with a keyphasor, the shaft
/// speed and the 1x and 2x vectors of every probe channel (signal::detectKeyphasor,
/// resampleSynchronous, trackVectors: Bently phase-lag convention, the same as the model's), and
/// each channel's amplitude spectrum. Logs without a keyphasor give spectra only.

#include "signal/Keyphasor.h"
#include "twin/NxVectors.h"
#include "twin/TwinDiagnosis.h"
#include "workbench/ProjectDocument.h"

#include <complex>
#include <string>
#include <vector>

namespace rotortwin::workbench
{

struct MeasuredProbe
{
  std::string channel; ///< channel name in the mapped log (= the probe name for probes)
  std::string probe;   ///< model probe name ("" for channels not mapped to a probe)
  std::string unit;
  /// Mean 1x and 2x vectors over all revolutions: phasor A e^{-i phi}, A zero-to-peak in `unit`.
  std::complex<double> oneX;
  std::complex<double> twoX;
  /// Amplitude spread of 1x over revolutions (standard deviation) in `unit`.
  double oneXSpread = 0.0;
};

struct MeasurementSummary
{
  bool hasKeyphasor = false;
  /// The keyphasor pulses (times from the keyphasor channel's first sample) when hasKeyphasor.
  signal::KeyphasorPulses pulses;
  double speedRpm = 0.0;
  std::size_t revolutions = 0;
  std::vector<MeasuredProbe> probes;
  /// Why the vectors are missing (no keyphasor, too few pulses), empty when they are present.
  std::string note;
};

MeasurementSummary summariseMeasurement(const LoadedLog& log);

/// The probe-to-channel mapping of a loaded log (its Probe rows), as the twin's use cases take
/// it (twin/NxVectors.h).
std::vector<twin::ProbeChannel> probeChannelsOf(const LoadedLog& log);

/// The twin diagnosis' input for a loaded log and a model, as the Faults panel passes it
/// (the log named "log 'NAME'"); both must outlive the input.
twin::TwinDiagnosisInput twinDiagnosisInputOf(const LoadedLog& log, const model::Rotor& rotor);

/// Factor converting a value in `unit` to metres from the one unit table
/// (rotortwin::metresPerUnit, core/Conventions.h); 0 when not a length (volts included).
double metresPerUnit(const std::string& unit);

} // namespace rotortwin::workbench
