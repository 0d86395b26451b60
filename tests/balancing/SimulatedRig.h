#pragma once
/// A simulated rig for the balancing tests: the 1X at every probe and speed of a rotor state
/// from the full finite-element harmonic solution (sim::unbalanceProbePhasors), not from the
/// reduced basis the model-based influence matrix uses.

#include "model/Rotor.h"
#include "sim/ProbeReceptance.h"
#include "sim/RotorAssembler.h"
#include "sim/balancing/InfluenceMatrix.h"

#include <string>
#include <vector>

namespace rotortwin::test
{

inline const std::vector<double>& simulatedSpeedsRpm()
{
  static const std::vector<double> speeds = { 1005.0, 1206.0 };
  return speeds;
}

/// The channels of the simulated runs: every model probe at each speed, speed-major.
inline std::vector<sim::balancing::BalancingChannel> simulatedChannels(const model::Rotor& rotor)
{
  std::vector<sim::balancing::BalancingChannel> ch;
  for (double s : simulatedSpeedsRpm())
    for (const auto& p : rotor.probes)
      ch.push_back({ p.name, s });
  return ch;
}

/// The rotor's own (residual) unbalances plus `addedKgM` on the disks in order (rig frame,
/// turned into model phases by `frame`): one repeat per channel of simulatedChannels.
inline sim::balancing::BalancingRun simulateRun(const model::Rotor& base,
                                                const sim::balancing::BalancingFrame& frame,
                                                const Eigen::VectorXcd& addedKgM,
                                                const std::string& name)
{
  model::Rotor r = base;
  for (Eigen::Index d = 0; d < addedKgM.size(); ++d)
    if (std::abs(addedKgM(d)) > 0.0)
      r.unbalances.push_back({ "added on " + r.disks[static_cast<std::size_t>(d)].name,
                               r.disks[static_cast<std::size_t>(d)].positionM,
                               std::abs(addedKgM(d)),
                               frame.modelPhaseDeg(sim::balancing::angleDegOf(addedKgM(d))) });
  const sim::RotorAssembler assembler(r);
  sim::balancing::BalancingRun run;
  run.name = name;
  run.addedKgM = addedKgM;
  for (double s : simulatedSpeedsRpm())
  {
    const Eigen::VectorXcd p = sim::unbalanceProbePhasors(assembler, s);
    for (Eigen::Index k = 0; k < p.size(); ++k)
      run.repeatsM.push_back({ p(k) });
  }
  return run;
}

} // namespace rotortwin::test
