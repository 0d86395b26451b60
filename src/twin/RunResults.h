#pragma once
/// The typed results of the analyses both front ends run on a model: modes at a speed, the
/// Campbell diagram with its critical speeds, the critical speeds alone, the unbalance (1x)
/// response sweep, the time response at constant speed (with its loads: unbalance, weight, a
/// force from a rig log, a breathing crack) and the time response with speed control. A run
/// is one of them
/// (twin::RunResult); twin/RunDocument.h writes and reads each as JSON, the one form used by
/// the project file's runs and by `rotortwin-cli ... --json`.
///
/// Units are SI with the unit in the name (Hz, rpm, m, N m, s); phasors follow
/// core/Conventions.h (P = A e^{-i phi}, phi the phase lag). Whirl is sim::Whirl. Values that
/// a result does not know are NaN (written as JSON null), never 0: only results converted from
/// project files of version 1 have them (that version did not keep every field).

#include "sim/ModalAnalysis.h"

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace rotortwin::twin
{

/// One complex mode (sim::ComplexMode) with its shape per node of the mesh: the x and y
/// translations, scaled as the sim library scales them (largest lateral translation 1 + 0i).
struct RunMode
{
  double naturalFrequencyHz = 0.0;
  double dampedFrequencyHz = 0.0;
  double dampingRatio = 0.0;
  /// 2 pi zeta / sqrt(1 - zeta^2); +infinity for an overdamped mode.
  double logDecrement = 0.0;
  sim::Whirl whirl = sim::Whirl::Planar;
  double whirlIndex = 0.0;
  bool overdamped = false;
  /// A 0 Hz mode of a laterally free rotor (its damping ratio is round-off).
  bool rigidBody = false;
  std::complex<double> eigenvalue;
  std::vector<std::complex<double>> shapeX; ///< per node, empty when shapes were not asked
  std::vector<std::complex<double>> shapeY;
  bool operator==(const RunMode&) const = default;
};

/// Analysis "modes": the complex modes at one speed.
struct ModesRun
{
  double speedRpm = 0.0;
  std::string solver = "reduced"; ///< "full" or "reduced" (sim::ModalSolver)
  std::size_t dofs = 0;           ///< degrees of freedom of the assembled model
  std::vector<double> nodePositionsM;
  std::vector<RunMode> modes;
  double computeMs = 0.0; ///< wall time of the computation
  bool operator==(const ModesRun&) const = default;
};

/// A critical speed (sim::CriticalSpeed): a tracked mode's damped frequency meets the n x line.
struct RunCriticalSpeed
{
  double speedRpm = 0.0;
  int order = 1;         ///< n of the n x line
  std::size_t track = 0; ///< 0-based Campbell track (written 1-based as "mode")
  sim::Whirl whirl = sim::Whirl::Planar;
  double dampedFrequencyHz = 0.0;
  double dampingRatio = 0.0;
  double logDecrement = 0.0;
  /// True when the speed is the full model's; unknown for project files of version 1.
  std::optional<bool> refinedOnFullModel;
  bool operator==(const RunCriticalSpeed&) const = default;
};

/// One MAC-tracked mode of a Campbell diagram (sim::CampbellTrack), one value per speed.
struct RunCampbellTrack
{
  sim::Whirl whirl = sim::Whirl::Planar; ///< at the last speed of the range
  std::vector<double> naturalFrequencyHz;
  std::vector<double> dampedFrequencyHz;
  std::vector<double> dampingRatio;
  std::vector<double> logDecrement;
  std::vector<sim::Whirl> whirlPerSpeed;
  bool operator==(const RunCampbellTrack&) const = default;
};

/// Analysis "campbell": the diagram over speedsRpm and the critical speeds of `orders` in it.
struct CampbellRun
{
  std::vector<double> speedsRpm;
  std::vector<int> orders;
  std::vector<RunCampbellTrack> tracks;
  std::vector<RunCriticalSpeed> criticalSpeeds;
  double computeMs = 0.0;
  bool operator==(const CampbellRun&) const = default;
};

/// Analysis "critical-speeds": the critical speeds of `orders` from minRpm to maxRpm.
struct CriticalSpeedsRun
{
  double minRpm = 0.0;
  double maxRpm = 0.0;
  std::vector<int> orders;
  std::vector<RunCriticalSpeed> criticalSpeeds;
  double computeMs = 0.0;
  bool operator==(const CriticalSpeedsRun&) const = default;
};

/// One probe's 1x response over the sweep's speeds.
struct RunProbeResponse
{
  std::string name;
  std::vector<double> amplitudeM;        ///< zero-to-peak, one per speed
  std::vector<double> phaseLagDeg;       ///< 0..360, one per speed
  std::complex<double> operatingPhasorM; ///< the reading phasor at the operating speed
  bool operator==(const RunProbeResponse&) const = default;
};

/// Analysis "unbalance": the 1x response of every probe to the model's unbalances.
struct UnbalanceRun
{
  std::vector<double> speedsRpm;
  std::vector<RunProbeResponse> probes;
  /// Speed of each probe's amplitude maximum found by the sweep [rpm].
  std::vector<double> peakSpeedsRpm;
  double operatingSpeedRpm = 0.0;
  double computeMs = 0.0;
  bool operator==(const UnbalanceRun&) const = default;
};

/// A sampled channel of a run (probe displacement [m]).
struct RunTrace
{
  std::string name;
  std::vector<double> values;
  bool operator==(const RunTrace&) const = default;
};

/// An amplitude spectrum of one probe (zero-to-peak [m] against Hz).
struct RunSpectrum
{
  std::string name;
  std::vector<double> frequencyHz;
  std::vector<double> amplitudeM;
  bool operator==(const RunSpectrum&) const = default;
};

/// An orbit of one probe station (x, y [m]) with the samples at the keyphasor pulses.
struct RunOrbit
{
  std::string name;
  std::string group;     ///< the probe station
  bool filtered = false; ///< nx-filtered (true) or direct (false)
  std::vector<double> xM;
  std::vector<double> yM;
  std::vector<std::size_t> keyphasorIndices;
  bool operator==(const RunOrbit&) const = default;
};

/// A run-up map (waterfall): amplitude [m] per row (speed or time) and frequency.
struct RunWaterfall
{
  std::string name;
  std::string rowTitle;
  std::vector<double> frequencyHz;
  std::vector<double> rows;
  std::vector<std::vector<double>> amplitudeM;
  bool operator==(const RunWaterfall&) const = default;
};

/// The PI speed controller of a run (sim::SpeedController) and the drive it turned.
struct RunController
{
  double kpNmsPerRad = 0.0;
  double kiNmPerRad = 0.0;
  double torqueLimitNm = 0.0;
  double driveInertiaKgM2 = 0.0;
  bool operator==(const RunController&) const = default;
};

/// Analysis "speed-control": a time response with PI speed control (sim::runSpeedControlled)
/// and what the signal library finds in it (keyphasor, orbits, spectra, run-up maps).
struct SpeedControlRun
{
  double sampleRateHz = 0.0;
  double durationS = 0.0;
  std::vector<RunTrace> probes;
  std::vector<double> shaftSpeedRpm;
  std::vector<double> referenceRpm;
  std::vector<double> motorTorqueNm;
  RunController controller;
  double finalSpeedRpm = 0.0;
  std::size_t lateralBasisSize = 0;
  std::vector<double> keyphasorTimesS;
  std::vector<RunOrbit> orbits;
  std::vector<RunWaterfall> waterfalls;
  std::vector<RunSpectrum> spectra;
  double computeMs = 0.0;
  bool operator==(const SpeedControlRun&) const = default;
};

/// A breathing crack of a time response (sim/faults/BreathingCrack.h): where it is, how deep,
/// its opening law and the stiffness it takes from its element when fully open.
struct RunCrack
{
  double positionM = 0.0;
  double depthRatio = 0.0; ///< a/D
  double angleDeg = 0.0;   ///< angle of the crack front in the rotating frame
  std::string model;       ///< "hinge" or "cos"
  /// Relative loss of bending stiffness about the crack's own axes (xi along its front).
  double stiffnessLossXi = 0.0;
  double stiffnessLossEta = 0.0;
  double elementStartM = 0.0;
  double elementLengthM = 0.0;
  bool operator==(const RunCrack&) const = default;
};

/// A force of a time response read from a rig log (sim/faults/TimeSeriesForce.h).
struct RunForce
{
  std::string source; ///< sim::faults::TimeSeriesForce::source(): the file and its channels
  double positionM = 0.0;
  bool operator==(const RunForce&) const = default;
};

/// Analysis "time-response": a time response at constant speed (sim::simulateUnbalance,
/// sim::faults::simulateWithForces or, with a crack, sim::faults::simulateBreathingCrack; the
/// rotor starts at rest, so the first samples hold the start transient) and what the signal
/// library finds in it (keyphasor at shaft angle zero, orbits, spectra, a waterfall against
/// time).
struct TimeResponseRun
{
  double speedRpm = 0.0;
  double sampleRateHz = 0.0;
  double durationS = 0.0;
  std::string method;    ///< "state-space" or "newmark"
  bool unbalance = true; ///< the model's unbalances were loads
  bool gravity = false;  ///< the weight -g M u_y was a load
  /// The force read from a rig log, if any.
  std::optional<RunForce> force;
  std::optional<RunCrack> crack;
  std::size_t systemDofs = 0; ///< of the assembled model; 0 for a crack run (not reported)
  std::size_t basisSize = 0;  ///< 0: the full system was integrated
  /// Estimated relative truncation error of the reduced basis at the run speed; none for the
  /// full system, a force run or a crack run.
  std::optional<double> truncationErrorEstimate;
  std::vector<RunTrace> probes;
  /// The crack's open fraction at each sample (0 closed .. 1 open); empty without a crack.
  std::vector<double> crackOpenFraction;
  std::vector<double> keyphasorTimesS;
  std::vector<RunOrbit> orbits;
  std::vector<RunWaterfall> waterfalls;
  std::vector<RunSpectrum> spectra;
  double computeMs = 0.0;
  bool operator==(const TimeResponseRun&) const = default;
};

/// A run: the result of one analysis.
using RunResult = std::
  variant<ModesRun, CampbellRun, CriticalSpeedsRun, UnbalanceRun, TimeResponseRun, SpeedControlRun>;

/// The analysis id of a result as documents and projects name it: "modes", "campbell",
/// "critical-speeds", "unbalance", "time-response", "speed-control".
std::string analysisOf(const RunResult& result);

} // namespace rotortwin::twin
