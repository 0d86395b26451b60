/// `rotortwin-cli vectors TABLE`: processed vector tables (io/VectorTable.h). A table opens with
/// a shipped mapping chosen by its header, or with --mapping (a shipped name or a JSON file);
/// the summary lists each probe and order with its speed range and largest vector, --rows lists
/// every vector, --out writes the RotorTwin table (which reads back the same vectors).
#include "CommandsVectors.h"

#include "CommandOutput.h"
#include "CommandRegistry.h"
#include "io/RigLogError.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace rotortwin::cli
{

namespace
{
using nlohmann::ordered_json;

std::string firstLineOf(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#')
      return line;
  return {};
}
} // namespace

io::AmplitudeUnit displacementUnitOf(const std::string& channel, const std::string& unit)
{
  if (auto u = io::parseAmplitudeUnit(unit))
    return *u;
  throw std::runtime_error("channel '" + channel + "' is in '" + unit +
                           "', not a displacement (m, mm, um, mil): scale it with a channel "
                           "map before writing a vector table");
}

std::optional<io::VectorColumnMapping> vectorMappingOption(const Args& args)
{
  const auto m = args.value("mapping");
  if (!m)
    return std::nullopt;
  const auto names = io::shippedVectorMappingNames();
  if (std::find(names.begin(), names.end(), *m) != names.end())
    return io::shippedVectorMapping(*m);
  std::ifstream in(*m, std::ios::binary);
  if (!in)
  {
    std::string known;
    for (const auto& n : names)
      known += (known.empty() ? "" : ", ") + n;
    throw UsageError("--mapping: '" + *m + "' is neither a mapping file nor a shipped mapping (" +
                     known + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return io::parseVectorMapping(text.str(), *m);
}

bool isVectorTableCall(const Args& args)
{
  if (args.value("mapping"))
    return true;
  if (args.value("keyphasor") || args.positionals().empty())
    return false;
  const std::string& file = args.positionals().front();
  std::string header = firstLineOf(file);
  std::vector<std::string> fields;
  std::string field;
  const char delimiter = header.find(',') != std::string::npos ? ',' : ';';
  for (char c : header + delimiter)
    if (c == delimiter)
    {
      while (!field.empty() && (field.back() == '\r' || field.back() == ' '))
        field.pop_back();
      fields.push_back(field);
      field.clear();
    }
    else
      field += c;
  return io::detectVectorMapping(fields).has_value();
}

int runVectorTable(const Args& args)
{
  for (const char* logOnly : { "orders",
                               "channels",
                               "samples-per-rev",
                               "slow-roll-rpm",
                               "polarity",
                               "threshold",
                               "rate" })
    if (args.value(logOnly))
      throw UsageError(std::string("--") + logOnly + " is for a raw log, not a vector table");
  if (args.flag("per-revolution"))
    throw UsageError("--per-revolution is for a raw log, not a vector table");
  const std::string path = args.positional(0, "TABLE");
  io::VectorTable table = io::readVectorTable(path, vectorMappingOption(args));
  if (auto probe = args.value("probe"))
  {
    const auto names = table.probes();
    if (std::find(names.begin(), names.end(), *probe) == names.end())
    {
      std::string known;
      for (const auto& n : names)
        known += (known.empty() ? "" : ", ") + n;
      throw UsageError("--probe: the table has no probe '" + *probe + "' (probes: " + known + ")");
    }
    std::erase_if(table.vectors, [&](const io::MeasuredVector& v) { return v.probe != *probe; });
  }
  if (auto order = args.value("order"))
  {
    const double n = parseNumber(*order, "--order");
    std::erase_if(table.vectors, [&](const io::MeasuredVector& v) { return v.order != n; });
    if (table.vectors.empty())
      throw UsageError("--order: no vector of order " + *order + " in the table");
  }
  if (auto out = args.value("out"))
    io::writeVectorTable(table, *out);

  struct Group
  {
    std::string probe;
    int order = 1;
    std::size_t count = 0;
    double minRpm = 1e300, maxRpm = -1e300;
    const io::MeasuredVector* largest = nullptr;
  };
  std::vector<Group> groups;
  for (const auto& v : table.vectors)
  {
    auto it =
      std::find_if(groups.begin(),
                   groups.end(),
                   [&](const Group& g) { return g.probe == v.probe && g.order == v.order; });
    if (it == groups.end())
    {
      groups.push_back({ v.probe, v.order });
      it = groups.end() - 1;
    }
    ++it->count;
    it->minRpm = std::min(it->minRpm, v.speedRpm);
    it->maxRpm = std::max(it->maxRpm, v.speedRpm);
    if (!it->largest || v.amplitudeM() > it->largest->amplitudeM())
      it->largest = &v;
  }

  if (args.flag("json"))
  {
    ordered_json j;
    j["file"] = path;
    j["mapping"] = table.mappingName;
    j["keyphasor"] = table.keyphasor;
    j["notes"] = table.notes;
    j["convention"] = "amplitude_m zero-to-peak in metres; phase_lag_deg the Bently lag from the "
                      "keyphasor pulse, degrees 0..360";
    auto gj = ordered_json::array();
    for (const auto& g : groups)
      gj.push_back({ { "probe", g.probe },
                     { "order", g.order },
                     { "vectors", g.count },
                     { "min_speed_rpm", g.minRpm },
                     { "max_speed_rpm", g.maxRpm },
                     { "largest_amplitude_m", g.largest->amplitudeM() },
                     { "largest_at_rpm", g.largest->speedRpm },
                     { "largest_phase_lag_deg", g.largest->phaseLagDeg() } });
    j["summary"] = gj;
    if (args.flag("rows"))
    {
      auto vj = ordered_json::array();
      for (const auto& v : table.vectors)
        vj.push_back({ { "run", table.rowRuns[v.row] },
                       { "line", v.line },
                       { "speed_rpm", v.speedRpm },
                       { "probe", v.probe },
                       { "order", v.order },
                       { "amplitude_m", v.amplitudeM() },
                       { "phase_lag_deg", v.phaseLagDeg() } });
      j["vectors"] = vj;
    }
    printJson(j, JsonLayout::Compact);
    return 0;
  }
  std::cout << path << ": vector table (mapping " << table.mappingName << "), "
            << table.vectors.size() << " vectors"
            << (table.keyphasor.empty() ? "" : "; keyphasor: " + table.keyphasor) << "\n";
  for (const auto& n : table.notes)
    std::cout << "  note: " << n << "\n";
  std::cout << "  probe  order  vectors   speed_rpm            largest_um_pk  at_rpm  lag_deg\n";
  for (const auto& g : groups)
    std::cout << "  " << g.probe << std::string(g.probe.size() < 7 ? 7 - g.probe.size() : 1, ' ')
              << fmt("%3.0f", g.order) << "x  " << fmt("%7.0f", static_cast<double>(g.count))
              << "   " << fmt("%7.1f", g.minRpm) << " .. " << fmt("%7.1f", g.maxRpm) << "  "
              << fmt("%12.4f", g.largest->amplitudeM() / 1e-6) << "  "
              << fmt("%7.1f", g.largest->speedRpm) << "  " << fmt("%7.1f", g.largest->phaseLagDeg())
              << "\n";
  if (args.flag("rows"))
  {
    std::cout << "  line  run                 speed_rpm  probe  order  amplitude_um_pk  lag_deg\n";
    for (const auto& v : table.vectors)
      std::cout << "  " << fmt("%5.0f", static_cast<double>(v.line)) << "  " << table.rowRuns[v.row]
                << std::string(
                     table.rowRuns[v.row].size() < 18 ? 18 - table.rowRuns[v.row].size() : 1, ' ')
                << fmt("%10.2f", v.speedRpm) << "  " << v.probe << "  " << fmt("%4.0f", v.order)
                << "x  " << fmt("%14.5f", v.amplitudeM() / 1e-6) << "  "
                << fmt("%7.2f", v.phaseLagDeg()) << "\n";
  }
  if (auto out = args.value("out"))
    std::cout << "wrote " << *out << "\n";
  return 0;
}

} // namespace rotortwin::cli
