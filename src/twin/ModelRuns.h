#pragma once
/// Use cases "unbalance response sweep" and "time response with speed control" of a model, as
/// both front ends run them (rotortwin-cli unbalance|simulate --speed-control and the
/// simulation panel's jobs): the sim library's computation and its typed run
/// (twin/RunResults.h), so a run printed by the CLI with --json and a run of the workbench are
/// the same numbers from the same calls.

#include "model/Rotor.h"
#include "sim/SpeedControlledRun.h"
#include "sim/UnbalanceResponse.h"
#include "twin/JobControl.h"
#include "twin/RunResults.h"

#include <cmath>
#include <cstddef>
#include <limits>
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
