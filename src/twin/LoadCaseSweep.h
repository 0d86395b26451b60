#pragma once
/// Use case "load-case study": the thesis' sensitivity study (sim::faults::LoadCaseStudy: every
/// case's parameter paths scaled together by each increment, the model's unbalance response at
/// the probes) with its 1x amplitudes compared with a measured run: a log's 1x vectors at the
/// model's probes (twin::measureNxVectors; the study then runs at the log's keyphasor speed),
/// the thesis digest's 20 Hz run (sim::faults::digestMeasured20Hz, 1200 rpm), or nothing
/// (amplitudes only, at the options' speed). One study item after another, so a front end sees
/// progress and Cancel between items.

#include "io/RigLog.h"
#include "model/Rotor.h"
#include "sim/faults/LoadCaseStudy.h"
#include "twin/JobControl.h"
#include "twin/NxVectors.h"

#include <string>
#include <vector>

namespace rotortwin::twin
{

struct LoadCaseSweepOptions
{
  /// Cases, increments and (compared with nothing) the speed.
  sim::faults::SweepConfig sweep;
  enum class Measured
  {
    Log,          ///< the log given to runLoadCaseSweep
    ThesisDigest, ///< the thesis digest's 20 Hz run
    None          ///< amplitudes only
  };
  Measured measured = Measured::None;
};

struct LoadCaseSweepResult
{
  sim::faults::SweepResult sweep;
  std::vector<std::string> notes; ///< the measurement's notes: what was left out, and why
};

/// Run the study on `rotor`. With Measured::Log, `log` (named `source` in errors, `mapping` its
/// probe channels) must not be null and needs a keyphasor. Throws std::runtime_error naming
/// what is wrong; `control.check()` may throw the front end's cancel between items.
LoadCaseSweepResult runLoadCaseSweep(const model::Rotor& rotor,
                                     const LoadCaseSweepOptions& options,
                                     const io::RigLog* log,
                                     const std::string& source,
                                     const std::vector<ProbeChannel>& mapping,
                                     const JobControl& control = {});

} // namespace rotortwin::twin
