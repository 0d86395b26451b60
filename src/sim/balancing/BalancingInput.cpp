#include "sim/balancing/BalancingInput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace rotortwin::sim::balancing
{

namespace
{
bool near(double a, double channelRpm)
{
  return std::abs(a - channelRpm) <= 0.03 * channelRpm;
}
} // namespace

std::vector<BalancingChannel> channelsOf(const std::vector<VectorRecord>& vectors)
{
  std::vector<double> speeds;
  std::vector<std::string> probes;
  for (const auto& v : vectors)
  {
    speeds.push_back(v.speedRpm);
    if (std::find(probes.begin(), probes.end(), v.probe) == probes.end())
      probes.push_back(v.probe);
  }
  std::sort(speeds.begin(), speeds.end());
  std::vector<double> centres;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= speeds.size(); ++i)
    if (i == speeds.size() || speeds[i] > speeds[i - 1] * 1.02 + 1e-9)
    {
      double sum = 0.0;
      for (std::size_t k = start; k < i; ++k)
        sum += speeds[k];
      centres.push_back(sum / static_cast<double>(i - start));
      start = i;
    }
  std::vector<BalancingChannel> channels;
  for (double s : centres)
    for (const auto& p : probes)
      if (std::any_of(vectors.begin(),
                      vectors.end(),
                      [&](const VectorRecord& v) { return v.probe == p && near(v.speedRpm, s); }))
        channels.push_back({ p, s });
  return channels;
}

BalancingRun runOf(const std::vector<VectorRecord>& vectors,
                   const std::vector<BalancingChannel>& channels,
                   const std::string& runPrefix)
{
  BalancingRun run;
  run.name = runPrefix;
  run.repeatsM.assign(channels.size(), {});
  for (const auto& v : vectors)
  {
    if (!runPrefix.empty() && v.run.rfind(runPrefix, 0) != 0)
      continue;
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (channels[i].probe == v.probe && near(v.speedRpm, channels[i].speedRpm))
      {
        run.repeatsM[i].push_back(v.phasorM);
        break;
      }
  }
  return run;
}

void subtractReference(BalancingRun& run,
                       const BalancingRun& reference,
                       const std::vector<BalancingChannel>& channels)
{
  for (std::size_t i = 0; i < channels.size() && i < run.repeatsM.size(); ++i)
  {
    if (run.repeatsM[i].empty())
      continue;
    const auto m = reference.meanM(i);
    if (!std::isfinite(m.real()))
    {
      char speed[32];
      std::snprintf(speed, sizeof speed, "%.0f", channels[i].speedRpm);
      throw std::invalid_argument("the reference run has no vector of probe " + channels[i].probe +
                                  " near " + speed + " rpm (the measurement has one)");
    }
    for (auto& v : run.repeatsM[i])
      v -= m;
  }
}

RotorMass rotorMassOf(const model::Rotor& rotor)
{
  double mass = 0.0, moment = 0.0, z = 0.0;
  for (const auto& s : rotor.sections)
  {
    double rho = 0.0;
    for (const auto& m : rotor.materials)
      if (m.name == s.material)
        rho = m.densityKgPerM3;
    const auto frustum = [&](double d0, double d1)
    { return std::numbers::pi / 12.0 * s.lengthM * (d0 * d0 + d0 * d1 + d1 * d1); };
    const double m = rho * (frustum(s.outerDiameterStartM, s.outerDiameterEndM) -
                            frustum(s.innerDiameterStartM, s.innerDiameterEndM));
    mass += m;
    moment += m * (z + 0.5 * s.lengthM);
    z += s.lengthM;
  }
  for (const auto& d : rotor.disks)
  {
    mass += d.massKg;
    moment += d.massKg * d.positionM;
  }
  return { mass, mass > 0.0 ? moment / mass : 0.0 };
}

} // namespace rotortwin::sim::balancing
