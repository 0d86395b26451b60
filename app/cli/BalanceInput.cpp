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

std::vector<sb::VectorRecord> recordsOf(const io::VectorTable& table)
{
  std::vector<sb::VectorRecord> out;
  for (const auto& v : table.vectors)
    if (v.order == 1)
      out.push_back({ v.probe,
                      v.speedRpm,
                      v.phasorM,
                      v.row < table.rowRuns.size() ? table.rowRuns[v.row] : std::string() });
  return out;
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

} // namespace rotortwin::cli
