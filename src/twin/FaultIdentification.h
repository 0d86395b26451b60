#pragma once
/// Use case "identify faults from a log": the measured nx vectors of a log at the model's
/// probes (twin::measureNxVectors, orders 1 and 2; it needs a keyphasor) as equivalent fault
/// loads fitted at every node of the rotor (sim::faults::FaultForceIdentifier, complex least
/// squares) for each order asked for, and, when asked for, the thesis' Monte Carlo search
/// beside it, one node at a time so that a front end sees progress and Cancel between nodes.
/// Node k of the Monte Carlo search draws from seed + k (reproducible, independent of the
/// others). Phasors P = A e^{-i phi}, A zero-to-peak in metres (core/Conventions.h).

#include "io/RigLog.h"
#include "model/Rotor.h"
#include "sim/faults/FaultForceIdentifier.h"
#include "twin/JobControl.h"
#include "twin/NxVectors.h"

#include <string>
#include <utility>
#include <vector>

namespace rotortwin::twin
{

struct FaultIdentificationOptions
{
  /// Which orders, each as which equivalent load (1x as an unbalance, 2x as a force: the
  /// front ends' defaults).
  std::vector<std::pair<int, sim::faults::EquivalentLoad>> orders{
    { 1, sim::faults::EquivalentLoad::Unbalance },
    { 2, sim::faults::EquivalentLoad::Force }
  };
  /// The thesis' Monte Carlo search beside the least squares.
  bool monteCarlo = true;
  sim::faults::MonteCarloSearchOptions monteCarloOptions;
};

struct FaultIdentificationResult
{
  double speedRpm = 0.0; ///< the keyphasor's mean speed
  /// Per order asked for, in that order; monteCarlo is empty when it was not asked for.
  std::vector<sim::faults::OrderIdentification> leastSquares;
  std::vector<sim::faults::OrderIdentification> monteCarlo;
  /// The largest measured 1x and 2x amplitude over the probes [m, zero-to-peak]: a 2x below
  /// 1 % of the 1x describes noise, not a fault.
  double largestOneXM = 0.0;
  double largestTwoXM = 0.0;
  std::vector<std::string> notes; ///< the measurement's notes: what was left out, and why
};

/// The thesis' Monte Carlo search at each node of `leastSquares` (its candidates, in their
/// order) one node at a time: node k draws its samples from options.seed + k, so a node's
/// answer does not depend on which other nodes were searched, and `control` sees progress
/// (from progressFrom to progressTo) and may cancel between nodes. The one Monte Carlo of
/// rotortwin-cli identify-faults and the workbench's Faults > Identification page.
sim::faults::OrderIdentification monteCarloByNode(
  const sim::faults::FaultForceIdentifier& identifier,
  const sim::faults::OrderIdentification& leastSquares,
  const sim::faults::MonteCarloSearchOptions& options,
  const JobControl& control = {},
  double progressFrom = 0.0,
  double progressTo = 1.0);

/// Identify the fault loads behind `log` (named `source` in errors) on `rotor`. `mapping` gives
/// the log channel of each probe (empty: channels named like the probes). Throws
/// std::runtime_error naming the log and what is missing (no keyphasor, no probe measured,
/// no order asked for); `control.check()` may throw the front end's cancel between steps.
FaultIdentificationResult identifyFaults(const io::RigLog& log,
                                         const std::string& source,
                                         const model::Rotor& rotor,
                                         const std::vector<ProbeChannel>& mapping,
                                         const FaultIdentificationOptions& options,
                                         const JobControl& control = {});

} // namespace rotortwin::twin
