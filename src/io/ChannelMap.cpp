// The JSON library's type and range errors carry the JSON pointer of the value at fault, which
// model::plainJsonError puts into words. The library keeps this variant in its own ABI-tagged
// namespace, so this file links beside files built without it.
#define JSON_DIAGNOSTICS 1

#include "io/ChannelMap.h"
#include "core/Conventions.h"

#include "io/AtomicFile.h"
#include "io/JsonSideFile.h"
#include "io/RigLogError.h"
#include "model/JsonErrorText.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace rotortwin::io
{
namespace
{

/// Glob match with '*' only (any run of characters, also empty).
bool globMatch(std::string_view pattern, std::string_view text)
{
  std::size_t p = 0, t = 0, starP = std::string_view::npos, starT = 0;
  while (t < text.size())
  {
    if (p < pattern.size() && pattern[p] == '*')
    {
      starP = p++;
      starT = t;
    }
    else if (p < pattern.size() && pattern[p] == text[t])
    {
      ++p;
      ++t;
    }
    else if (starP != std::string_view::npos)
    {
      p = starP + 1;
      t = ++starT;
    }
    else
      return false;
  }
  while (p < pattern.size() && pattern[p] == '*')
    ++p;
  return p == pattern.size();
}

/// A transducer's electrical output unit (the numerator of a sensitivity such as V/mm): a voltage
/// (V, mV, uV) or a charge (pC), from the one unit table (core/Conventions.h).
std::optional<UnitScale> electricalUnit(std::string_view name)
{
  const auto u = unitScale(name);
  if (!u || u->scaling != AmplitudeScaling::Instantaneous ||
      (u->quantity != PhysicalQuantity::Voltage && u->quantity != PhysicalQuantity::Charge))
    return std::nullopt;
  return u;
}

/// The physical unit a sensitivity is per (its denominator: a displacement, velocity,
/// acceleration or force), from the same table.
std::optional<UnitScale> physicalUnit(std::string_view name)
{
  const auto u = unitScale(name);
  if (!u || u->scaling != AmplitudeScaling::Instantaneous ||
      u->quantity == PhysicalQuantity::Voltage || u->quantity == PhysicalQuantity::Charge)
    return std::nullopt;
  return u;
}

/// Factor from a voltage unit to another (V, mV, uV), or nullopt when not both voltages.
std::optional<double> voltageRatio(const std::string& from, const std::string& to)
{
  const auto a = electricalUnit(from);
  const auto b = electricalUnit(to);
  if (!a || !b || a->quantity != b->quantity)
    return std::nullopt;
  return a->toSi / b->toSi;
}

double finiteNumber(const nlohmann::json& value, const std::string& file, const std::string& field)
{
  if (!value.is_number())
    throw RigLogError(file, field + ": expected a number, got " + value.dump());
  const double x = value.get<double>();
  if (!std::isfinite(x))
    throw RigLogError(file, field + ": not a finite number");
  return x;
}

std::string text(const nlohmann::json& value, const std::string& file, const std::string& field)
{
  if (value.is_string())
    return value.get<std::string>();
  if (value.is_number_integer())
    return std::to_string(value.get<long long>());
  if (value.is_number())
  {
    std::ostringstream s;
    s << value.get<double>();
    return s.str();
  }
  throw RigLogError(file, field + ": expected text, got " + value.dump());
}

/// The channel map of a parsed document (the library's own exceptions pass through).
ChannelMap channelMapFromDocument(const nlohmann::json& doc, const std::string& sourceName)
{
  if (!doc.is_object())
    throw RigLogError(sourceName, "a channel map is a JSON object with a \"channels\" list");

  ChannelMap map;
  map.sourcePath = sourceName;
  for (const auto& [key, value] : doc.items())
  {
    if (key == "rig")
      map.rigName = text(value, sourceName, "rig");
    else if (key != "channels" && key != "comment")
      throw RigLogError(sourceName, "unknown key \"" + key + "\" (expected rig, channels)");
  }
  if (!doc.contains("channels") || !doc["channels"].is_array())
    throw RigLogError(sourceName, "missing \"channels\" list");

  std::set<std::string> probeNames;
  bool haveKeyphasor = false;
  std::size_t index = 0;
  for (const auto& item : doc["channels"])
  {
    const std::string where = "channels[" + std::to_string(index++) + "]";
    if (!item.is_object())
      throw RigLogError(sourceName, where + ": expected an object");
    ChannelMapEntry e;
    bool haveScale = false;
    for (const auto& [key, value] : item.items())
    {
      const std::string field = where + "." + key;
      if (key == "channel")
        e.channel = text(value, sourceName, field);
      else if (key == "probe")
        e.probe = text(value, sourceName, field);
      else if (key == "station")
        e.station = text(value, sourceName, field);
      else if (key == "angle_deg")
        e.angleDeg = finiteNumber(value, sourceName, field);
      else if (key == "keyphasor")
      {
        if (!value.is_boolean())
          throw RigLogError(sourceName, field + ": expected true or false");
        e.keyphasor = value.get<bool>();
      }
      else if (key == "scale")
      {
        e.scale = finiteNumber(value, sourceName, field);
        haveScale = true;
      }
      else if (key == "offset")
        e.offset = finiteNumber(value, sourceName, field);
      else if (key == "unit")
        e.unit = text(value, sourceName, field);
      else if (key == "input_unit")
        e.inputUnit = text(value, sourceName, field);
      else if (key == "sensitivity")
        e.sensitivity = finiteNumber(value, sourceName, field);
      else if (key == "sensitivity_unit")
        e.sensitivityUnit = text(value, sourceName, field);
      else if (key != "comment")
        throw RigLogError(sourceName, field + ": unknown key");
    }
    if (e.channel.empty())
      throw RigLogError(sourceName, where + ": missing \"channel\" (the name in the log file)");
    if (haveScale && e.sensitivity)
      throw RigLogError(sourceName, where + ": give either scale or sensitivity, not both");
    if (haveScale && e.scale == 0.0)
      throw RigLogError(sourceName, where + ".scale: must not be zero");
    if (e.sensitivity)
    {
      if (*e.sensitivity == 0.0)
        throw RigLogError(sourceName, where + ".sensitivity: must not be zero");
      const auto slash = e.sensitivityUnit.find('/');
      if (slash == std::string::npos)
        throw RigLogError(sourceName,
                          where +
                            ".sensitivity_unit: expected ELECTRICAL/PHYSICAL "
                            "such as V/mm, got \"" +
                            e.sensitivityUnit + "\"");
      const std::string num = e.sensitivityUnit.substr(0, slash);
      const std::string den = e.sensitivityUnit.substr(slash + 1);
      const auto el = electricalUnit(num);
      const auto ph = physicalUnit(den);
      if (!el || !ph)
        throw RigLogError(sourceName,
                          where + ".sensitivity_unit: unknown unit \"" + e.sensitivityUnit + "\"");
      // input [num] / sensitivity [num/den] = value [den]; times ph->toSi gives SI.
      e.scale = ph->toSi / *e.sensitivity;
      e.inputUnit = num;
      const std::string siUnit = siUnitOf(ph->quantity);
      if (!e.unit.empty() && e.unit != siUnit)
        throw RigLogError(sourceName,
                          where + ".unit: a sensitivity in " + e.sensitivityUnit + " gives " +
                            siUnit + ", not " + e.unit);
      e.unit = siUnit;
    }
    if (!e.probe.empty() && !probeNames.insert(e.probe).second)
      throw RigLogError(sourceName, where + ".probe: duplicate probe name \"" + e.probe + "\"");
    if (e.keyphasor)
    {
      if (haveKeyphasor)
        throw RigLogError(sourceName, where + ": a second keyphasor entry");
      haveKeyphasor = true;
    }
    map.entries.push_back(std::move(e));
  }
  return map;
}

} // namespace

bool ChannelMapEntry::matches(const std::string& channelName) const
{
  return channel.find('*') == std::string::npos ? channel == channelName
                                                : globMatch(channel, channelName);
}

ChannelMap ChannelMap::fromJson(std::string_view jsonText, const std::string& sourceName)
{
  const nlohmann::json doc = parseJsonSideFile<nlohmann::json>(jsonText, sourceName);
  try
  {
    return channelMapFromDocument(doc, sourceName);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw RigLogError(sourceName, model::plainJsonError(e.what(), jsonText));
  }
}

ChannelMap ChannelMap::load(const std::string& path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw RigLogError(path, "is a folder, not a channel map");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw RigLogError(path, "cannot open channel map");
  std::ostringstream s;
  s << in.rdbuf();
  return fromJson(s.str(), path);
}

std::string ChannelMap::toJson() const
{
  nlohmann::json doc;
  if (!rigName.empty())
    doc["rig"] = rigName;
  doc["channels"] = nlohmann::json::array();
  for (const auto& e : entries)
  {
    nlohmann::json j;
    j["channel"] = e.channel;
    if (!e.probe.empty())
      j["probe"] = e.probe;
    if (!e.station.empty())
      j["station"] = e.station;
    if (e.angleDeg)
      j["angle_deg"] = *e.angleDeg;
    if (e.keyphasor)
      j["keyphasor"] = true;
    if (e.sensitivity)
    {
      j["sensitivity"] = *e.sensitivity;
      j["sensitivity_unit"] = e.sensitivityUnit;
    }
    else
    {
      if (e.scale != 1.0)
        j["scale"] = e.scale;
      if (!e.unit.empty())
        j["unit"] = e.unit;
      if (!e.inputUnit.empty())
        j["input_unit"] = e.inputUnit;
    }
    if (e.offset != 0.0)
      j["offset"] = e.offset;
    doc["channels"].push_back(std::move(j));
  }
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void ChannelMap::save(const std::string& path) const
{
  try
  {
    writeFileAtomically(path, toJson());
  }
  catch (const FileWriteError& e)
  {
    throw RigLogError(path, e.reason());
  }
}

const ChannelMapEntry* ChannelMap::entryFor(const std::string& channelName) const
{
  for (const auto& e : entries)
    if (e.channel.find('*') == std::string::npos && e.channel == channelName)
      return &e;
  for (const auto& e : entries)
    if (e.channel.find('*') != std::string::npos && globMatch(e.channel, channelName))
      return &e;
  return nullptr;
}

void ChannelMap::apply(RigLog& log) const
{
  const std::string mapName = sourcePath.empty() ? std::string("channel map") : sourcePath;
  std::vector<bool> used(entries.size(), false);
  std::vector<std::string> newNames;
  std::optional<std::size_t> keyphasor;
  // Work on a copy so that a failure leaves the caller's log as it was.
  std::vector<Channel> channels = log.channels;
  for (std::size_t i = 0; i < channels.size(); ++i)
  {
    Channel& c = channels[i];
    const ChannelMapEntry* e = entryFor(c.name);
    if (!e)
      continue;
    used[static_cast<std::size_t>(e - entries.data())] = true;
    double factor = e->scale;
    if (!e->inputUnit.empty() && !c.unit.empty() && c.unit != e->inputUnit)
    {
      const auto ratio = voltageRatio(c.unit, e->inputUnit);
      if (!ratio)
        throw RigLogError(mapName,
                          "channel \"" + c.name + "\" of " + log.sourcePath + " is in " + c.unit +
                            ", but its entry expects " + e->inputUnit);
      factor *= *ratio;
    }
    if (factor != 1.0 || e->offset != 0.0)
      for (double& x : c.samples)
        x = x * factor + e->offset;
    if (!e->unit.empty())
      c.unit = e->unit;
    if (!e->station.empty() || e->angleDeg)
      c.probe = ProbeLocation{ c.name, e->station, e->angleDeg.value_or(0.0) };
    if (!e->probe.empty())
    {
      if (e->channel.find('*') != std::string::npos)
      {
        // A pattern entry with a probe name: only one channel may take it.
        for (const auto& n : newNames)
          if (n == e->probe)
            throw RigLogError(mapName,
                              "pattern \"" + e->channel +
                                "\" matches more than one "
                                "channel of " +
                                log.sourcePath + " but names one probe \"" + e->probe + "\"");
      }
      c.name = e->probe;
    }
    newNames.push_back(c.name);
    if (e->keyphasor)
      keyphasor = i;
  }
  std::set<std::string> seen;
  for (const auto& c : channels)
    if (!seen.insert(c.name).second)
      throw RigLogError(mapName,
                        "after mapping, two channels of " + log.sourcePath + " are named \"" +
                          c.name + "\"");
  log.channels = std::move(channels);
  if (keyphasor)
    log.keyphasorChannel = keyphasor;
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (!used[k])
      log.warnings.push_back(mapName + ": entry \"" + entries[k].channel +
                             "\" matches no channel of " + log.sourcePath);
}

} // namespace rotortwin::io
