#include "sim/balancing/TrialWeight.h"

#include "sim/balancing/BalancingFrame.h"

#include <cstdio>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

std::string toString(TrialAction action)
{
  return action == TrialAction::Added ? "added" : "removed";
}

std::complex<double> TrialWeight::unbalanceKgM() const
{
  const std::complex<double> u = polarVector(massKg * radiusM, angleDeg);
  return action == TrialAction::Added ? u : -u;
}

std::string TrialWeight::describe(const std::vector<std::string>& planeNames) const
{
  char text[160];
  std::snprintf(text,
                sizeof text,
                "%.2f g at %.1f mm, %.1f deg (hole scale), %s, %s",
                massKg * 1e3,
                radiusM * 1e3,
                angleDeg,
                toString(action).c_str(),
                leftOn ? "left on" : "taken off after its run");
  const std::string name = plane < planeNames.size() ? planeNames[plane] : "plane ?";
  return name + ": " + text;
}

std::vector<Eigen::VectorXcd> addedPerRun(const std::vector<TrialWeight>& trials,
                                          std::size_t planes)
{
  std::vector<Eigen::VectorXcd> runs;
  Eigen::VectorXcd standing = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(planes));
  runs.push_back(standing);
  for (const auto& t : trials)
  {
    if (t.plane >= planes)
      throw std::invalid_argument("a trial weight names a plane that is not balanced");
    Eigen::VectorXcd run = standing;
    run(static_cast<Eigen::Index>(t.plane)) += t.unbalanceKgM();
    runs.push_back(run);
    if (t.leftOn)
      standing(static_cast<Eigen::Index>(t.plane)) += t.unbalanceKgM();
  }
  return runs;
}

Eigen::VectorXcd leftOnAfterTrials(const std::vector<TrialWeight>& trials, std::size_t planes)
{
  Eigen::VectorXcd standing = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(planes));
  for (const auto& t : trials)
    if (t.leftOn && t.plane < planes)
      standing(static_cast<Eigen::Index>(t.plane)) += t.unbalanceKgM();
  return standing;
}

} // namespace rotortwin::sim::balancing
