#pragma once
/// Findings (signal/Finding.h) from the residual monitor's exceedances (sim/faults/
/// ResidualMonitor.h, where the rules and the confidence are stated): one per order with any
/// exceedance, the worst probe as evidence, most confident first. In the twin layer because it
/// joins a sim result to the signal layer's finding type (sim does not link signal).

#include "signal/Finding.h"
#include "sim/faults/ResidualMonitor.h"

#include <vector>

namespace rotortwin::twin
{

std::vector<signal::Finding> residualFindings(
  const std::vector<sim::faults::ProbeOrderResidual>& residuals,
  double speedRpm);

} // namespace rotortwin::twin
