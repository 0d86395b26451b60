#include "sim/balancing/BalancingPlan.h"

#include <algorithm>
#include <cmath>

namespace rotortwin::sim::balancing
{

std::vector<double> defaultScrewMassesKg()
{
  return { 0.1e-3, 0.2e-3, 0.3e-3, 0.4e-3, 0.5e-3, 0.6e-3, 0.8e-3, 1.0e-3, 1.2e-3, 1.5e-3, 2.0e-3 };
}

BalancingPlan planBalancing(const InfluenceMatrix& m,
                            const BalancingRun& state,
                            const PlanOptions& o)
{
  BalancingPlan plan;
  plan.estimate = estimateUnbalance(m, state, o.estimate);
  const auto P = static_cast<Eigen::Index>(m.planes.size());
  Eigen::VectorXcd leftOn = o.leftOnKgM.size() == P ? o.leftOnKgM : Eigen::VectorXcd::Zero(P);
  Eigen::VectorXcd added = leftOn;
  std::vector<PlaneShare> before, after;
  for (const auto& pe : plan.estimate.planes)
  {
    const auto d = static_cast<Eigen::Index>(std::find(m.planes.begin(), m.planes.end(), pe.plane) -
                                             m.planes.begin());
    PlaneCorrection c;
    c.plane = pe.plane;
    const std::complex<double> present = pe.unbalanceKgM + leftOn(d);
    c.correctionKgM = -present;
    c.split = splitOntoHoles(c.correctionKgM, o.holes, o.screwMassesKg, o.maxHolesPerPlane);
    c.residualAfterKgM = present + c.split.mountedKgM;
    added(d) += c.split.mountedKgM;
    const double z = static_cast<std::size_t>(d) < o.planePositionsM.size()
                       ? o.planePositionsM[static_cast<std::size_t>(d)]
                       : 0.0;
    before.push_back({ z, std::abs(present) * 1e6 });
    after.push_back({ z, std::abs(c.residualAfterKgM) * 1e6 });
    plan.corrections.push_back(c);
  }
  const auto predicted = predictAfterAdding(m, state, added);
  double maxSpeed = 0.0;
  for (std::size_t i = 0; i < m.channels.size(); ++i)
  {
    plan.predictions.push_back({ m.channels[i], state.meanM(i), predicted[i] });
    maxSpeed = std::max(maxSpeed, m.channels[i].speedRpm);
  }
  plan.serviceSpeedRpm = std::isfinite(o.serviceSpeedRpm) ? o.serviceSpeedRpm : maxSpeed;
  if (o.rotorMassKg > 0.0 && plan.serviceSpeedRpm > 0.0)
  {
    plan.gradeBefore = balanceGrade(before, o.rotorMassKg, o.centreOfMassM, plan.serviceSpeedRpm);
    plan.gradeAfter = balanceGrade(after, o.rotorMassKg, o.centreOfMassM, plan.serviceSpeedRpm);
    plan.gradeKnown = true;
  }
  return plan;
}

} // namespace rotortwin::sim::balancing
