#pragma once
/// The typed run results (twin/RunResults.h) of the sim library's analyses, shared by
/// `rotortwin-cli modal|campbell|critical-speeds` and the workbench's analysis jobs, so both
/// front ends fill a run the same way from the same library calls.

#include "sim/CampbellDiagram.h"
#include "sim/CriticalSpeeds.h"
#include "sim/ModalAnalysis.h"
#include "sim/RotorAssembler.h"
#include "twin/RunResults.h"

#include <vector>

namespace rotortwin::twin
{

/// Modes of `analysis` at `speedRpm` (at most `count`, shapes per node when `withShapes`),
/// solver and DOF count from the analysis; rigid-body modes are the 0 Hz (< 0.01 Hz) modes of
/// a laterally free rotor (sim::laterallyFree). computeMs is left for the caller to set.
ModesRun modesRunOf(const sim::ModalAnalysis& analysis,
                    double speedRpm,
                    std::size_t count,
                    bool withShapes);

RunCriticalSpeed runCriticalSpeedOf(const sim::CriticalSpeed& c);
std::vector<RunCriticalSpeed> runCriticalSpeedsOf(const std::vector<sim::CriticalSpeed>& list);

/// A Campbell diagram (tracks per speed) with the critical speeds found on it.
CampbellRun campbellRunOf(const sim::CampbellDiagram& diagram,
                          const std::vector<int>& orders,
                          const std::vector<sim::CriticalSpeed>& critical);

} // namespace rotortwin::twin
