#pragma once
/// Use cases "unbalance response sweep", "time response at constant speed" and "time response
/// with speed control" of a model, as both front ends run them (rotortwin-cli
/// unbalance|simulate [--speed-control] and the simulation panel's jobs): the sim library's
/// computation and its typed run (twin/RunResults.h), so a run printed by the CLI with --json and a
/// run of the workbench are the same numbers from the same calls.

#include "model/Rotor.h"
#include "sim/SpeedControlledRun.h"
#include "sim/TimeResponse.h"
#include "sim/UnbalanceResponse.h"
#include "sim/faults/BreathingCrack.h"
#include "sim/faults/TimeSeriesForce.h"
#include "twin/JobControl.h"
#include "twin/RunResults.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::twin
{

/// What an unbalance response sweep is asked. Speeds in rpm.
struct UnbalanceSweepOptions
{
  /// The speeds of the sweep (>= 0, finite); the operating speed is added to them, so that its
  /// point lies on the Bode curve too.
  std::vector<double> speedsRpm;
  /// Speed of the run's operating phasors [rpm]; NaN: the highest speed of the sweep.
  double operatingSpeedRpm = std::numeric_limits<double>::quiet_NaN();
  /// Insert speeds near the resonances (adaptive grid, peaks polished) or keep the given ones.
  bool refine = true;
  /// Modal basis: < 0 chosen by speed (sim::UnbalanceResponseOptions), 0 the full model,
  /// N > 0 that many modes.
  int modeCount = -1;
};

/// The sweep of every harmonic order the model's loads have, and the run of its 1x response.
struct UnbalanceSweepResult
{
  UnbalanceRun run;
  /// One per order present in the loads (the unbalances: order 1), on the refined grid.
  std::vector<sim::HarmonicSweep> sweeps;
  std::vector<std::string> probeNames;
  std::size_t systemDofs = 0;
  std::size_t basisSize = 0; ///< 0: the full model was solved
};

/// Throws std::runtime_error naming the model's field when it has no probes (/probes) or no
/// unbalance (/unbalances), std::invalid_argument for a negative or non-finite speed.
UnbalanceSweepResult sweepUnbalance(const model::Rotor& rotor,
                                    const UnbalanceSweepOptions& options,
                                    const JobControl& control = {});

/// What a time response at constant speed is asked: the speed, the record, the integration
/// and its loads. The rotor starts at rest in its undeformed position (so the record begins
/// with the start transient).
struct TimeResponseOptions
{
  double speedRpm = 1200.0;
  double durationS = 2.0;
  double sampleRateHz = 2048.0;
  /// Modes of the reduced basis: < 0 chosen by speed (modes below 3 Omega, at least 8, plus
  /// static corrections for the loads and bearings), 0 the full system.
  int modeCount = -1;
  sim::TimeIntegration method = sim::TimeIntegration::StateSpace;
  /// The model's unbalances as 1x loads.
  bool includeUnbalance = true;
  /// The weight -g M u_y (g = 9.80665 m/s^2) as a constant load.
  bool gravity = false;
  /// Forces read from rig logs (sim/faults/TimeSeriesForce.h); the run names the first.
  std::vector<sim::faults::TimeSeriesForce> forces;
  /// A breathing crack: the full system is then integrated by Newmark with the crack's
  /// stiffness updated at every step (modeCount and method do not apply, forces are refused).
  std::optional<sim::faults::BreathingCrackParameters> crack;
  /// Integrator steps per sample of a crack run (1..1000).
  int crackSubsteps = 2;
  /// Find the keyphasor, orbits, waterfalls and spectra of the run; false leaves them empty
  /// (for a caller that only writes the samples).
  bool withSignals = true;
};

/// A time response at constant speed: the run, and the samples as the integrator gave them
/// (for a CSV of the record without a second copy).
struct TimeResponseResult
{
  TimeResponseRun run;
  /// t [s] and one column per probe [m], probes named as run.probes are.
  sim::TimeSignals traces;
  /// A crack run's static deflection of the healthy rotor under its weight at each probe [m]
  /// (K^-1 f_g; zeros without gravity); empty without a crack.
  std::vector<double> staticHealthyM;
};

/// Throws std::invalid_argument naming the option for a speed, duration or rate that is not
/// finite and >= 0 (speed) or > 0, for forces with a crack, and from the sim library (a crack
/// outside the shaft ...); std::runtime_error naming the model's field when it has no probes
/// (/probes), and when the integration became non-finite (with what to try).
TimeResponseResult runTimeResponse(const model::Rotor& rotor,
                                   const TimeResponseOptions& options,
                                   const JobControl& control = {});

/// The run of a speed-controlled time response of `system` (built from `rotor`) that
/// sim::runSpeedControlled returned for `sampleRateHz` and `durationS`: the probe traces
/// [m], shaft and reference speed [rpm] and motor torque [N m], and from them (signal
/// library) the keyphasor of the run (twin::pulsesFromShaftSpeed), the orbits of each probe
/// station over the last revolutions, a run-up map of the first probe of each station and
/// each probe's amplitude spectrum (4 averages above 4096 samples). computeMs is left for
/// the caller. Throws std::runtime_error when the run is not finite.
SpeedControlRun speedControlRunOf(const model::Rotor& rotor,
                                  const sim::SpeedControlledSystem& system,
                                  const sim::SpeedControlledRunResult& run,
                                  double sampleRateHz,
                                  double durationS,
                                  const JobControl& control = {});

} // namespace rotortwin::twin
