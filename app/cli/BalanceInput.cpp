#include "BalanceInput.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <stdexcept>

namespace rotortwin::cli
{

namespace sb = sim::balancing;

io::VectorTable readBalancingTable(const std::string& path)
{
  io::VectorTable table = io::readVectorTable(path);
  if (table.mappingName == "rk4-campaign-features")
    table = io::readVectorTable(path, io::shippedVectorMapping("rk4-campaign-response"));
  std::erase_if(table.vectors, [](const io::MeasuredVector& v) { return v.order != 1; });
  if (table.vectors.empty())
    throw std::runtime_error(path + ": no 1X vector to balance with");
  return table;
}

std::vector<sb::BalancingChannel> channelsOf(const io::VectorTable& table)
{
  std::vector<double> speeds;
  for (const auto& v : table.vectors)
    speeds.push_back(v.speedRpm);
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
  std::vector<sb::BalancingChannel> channels;
  for (double s : centres)
    for (const auto& p : table.probes())
    {
      const bool any = std::any_of(table.vectors.begin(),
                                   table.vectors.end(),
                                   [&](const io::MeasuredVector& v) {
                                     return v.probe == p && std::abs(v.speedRpm - s) <= 0.03 * s;
                                   });
      if (any)
        channels.push_back({ p, s });
    }
  return channels;
}

sb::BalancingRun runOf(const io::VectorTable& table,
                       const std::vector<sb::BalancingChannel>& channels,
                       const std::string& runPrefix)
{
  sb::BalancingRun run;
  run.name = runPrefix.empty() ? table.sourcePath : runPrefix;
  run.repeatsM.assign(channels.size(), {});
  for (const auto& v : table.vectors)
  {
    if (!runPrefix.empty() &&
        (v.row >= table.rowRuns.size() || table.rowRuns[v.row].rfind(runPrefix, 0) != 0))
      continue;
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (channels[i].probe == v.probe &&
          std::abs(v.speedRpm - channels[i].speedRpm) <= 0.03 * channels[i].speedRpm)
      {
        run.repeatsM[i].push_back(v.phasorM);
        break;
      }
  }
  return run;
}

std::vector<sb::LabelledCondition> campaignConditions(const io::VectorTable& table,
                                                      const std::vector<sb::BalancingChannel>& ch)
{
  for (const char* a : { "condition_id", "config", "U1_re", "U1_im", "U2_re", "U2_im" })
    if (std::find(table.attributeNames.begin(), table.attributeNames.end(), a) ==
        table.attributeNames.end())
      throw std::runtime_error(table.sourcePath + ": not a labelled campaign table (no column '" +
                               a + "')");
  const auto index = [&](const std::string& name)
  {
    return static_cast<std::size_t>(
      std::find(table.attributeNames.begin(), table.attributeNames.end(), name) -
      table.attributeNames.begin());
  };
  const std::size_t idCol = index("condition_id"), configCol = index("config");
  std::vector<std::string> order;
  std::map<std::string, sb::LabelledCondition> byName;
  for (const auto& v : table.vectors)
  {
    const auto& attrs = table.rowAttributes.at(v.row);
    const std::string& id = attrs.at(idCol);
    auto it = byName.find(id);
    if (it == byName.end())
    {
      sb::LabelledCondition c;
      c.name = id;
      c.config = attrs.at(configCol);
      c.isTrial = c.config == "D1" || c.config == "D2" || c.config == "baseline";
      const auto num = [&](const char* name)
      {
        const auto x = table.attributeNumber(v.row, name);
        if (!x)
          throw std::runtime_error(table.sourcePath + ":" + std::to_string(v.line) + ": column '" +
                                   name + "' is empty for condition " + id);
        return *x;
      };
      c.run.name = id;
      c.run.addedKgM.resize(2);
      c.run.addedKgM(0) = std::complex<double>(num("U1_re"), num("U1_im")) * 1e-6;
      c.run.addedKgM(1) = std::complex<double>(num("U2_re"), num("U2_im")) * 1e-6;
      c.run.repeatsM.assign(ch.size(), {});
      it = byName.emplace(id, std::move(c)).first;
      order.push_back(id);
    }
    for (std::size_t i = 0; i < ch.size(); ++i)
      if (ch[i].probe == v.probe && std::abs(v.speedRpm - ch[i].speedRpm) <= 0.03 * ch[i].speedRpm)
      {
        it->second.run.repeatsM[i].push_back(v.phasorM);
        break;
      }
  }
  std::vector<sb::LabelledCondition> out;
  for (const auto& id : order)
    out.push_back(byName.at(id));
  return out;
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

} // namespace rotortwin::cli
