/// `info LOG`: what a rig log holds, read through io::readRigLog. Channels with unit, rate,
/// length, duration, min/max/RMS; spectra with frequency range and resolution; scalars and
/// the reader's warnings. A table, or with --json one document on stdout.

#include "CommandOutput.h"
#include "CommandRegistry.h"

#include "io/ChannelMap.h"
#include "io/RigLogReader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace rotortwin::cli
{
namespace
{

using nlohmann::ordered_json;

struct Stats
{
  double min = 0, max = 0, rms = 0;
};

Stats stats(const std::vector<double>& x)
{
  Stats s;
  if (x.empty())
    return s;
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  long double sum = 0;
  for (double v : x)
    sum += static_cast<long double>(v) * v;
  s.rms = static_cast<double>(std::sqrt(sum / static_cast<long double>(x.size())));
  return s;
}

std::string fmtNumber(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int runInfo(const Args& args)
{
  const std::string path = args.positional(0, "LOG");
  if (args.positionals().size() > 1)
    throw UsageError("info takes one LOG");
  io::ReadOptions options;
  options.sampleRateHz = args.number("rate", 0.0);
  if (args.value("rate") && !(options.sampleRateHz > 0.0))
    throw UsageError("--rate must be a positive sample rate in Hz");
  if (auto map = args.value("map"))
    options.channelMap = io::ChannelMap::load(*map);
  options.skipUnsupported = args.flag("skip-unsupported");
  const std::string format = options.format.empty() ? io::detectRigLogFormat(path) : "";
  const io::RigLog log = io::readRigLog(path, options);

  if (args.flag("json"))
  {
    ordered_json doc;
    doc["file"] = log.sourcePath;
    doc["format"] = format;
    doc["start_time"] = log.startTime;
    ordered_json channels = ordered_json::array();
    for (std::size_t i = 0; i < log.channels.size(); ++i)
    {
      const io::Channel& c = log.channels[i];
      const Stats s = stats(c.samples);
      ordered_json j = { { "name", c.name },
                         { "unit", c.unit },
                         { "sample_rate_hz", c.sampleRateHz },
                         { "samples", c.samples.size() },
                         { "duration_s", c.durationS() },
                         { "start_offset_s", c.startOffsetS },
                         { "min", s.min },
                         { "max", s.max },
                         { "rms", s.rms },
                         { "keyphasor", log.keyphasorChannel && *log.keyphasorChannel == i } };
      if (c.probe)
        j["probe"] = { { "source_channel", c.probe->sourceChannel },
                       { "station", c.probe->station },
                       { "angle_deg", c.probe->angleDeg } };
      channels.push_back(std::move(j));
    }
    doc["channels"] = std::move(channels);
    ordered_json spectra = ordered_json::array();
    for (const auto& s : log.spectra)
    {
      const std::size_t n = s.frequencyHz.size();
      const double lo = n ? s.frequencyHz.front() : 0.0;
      const double hi = n ? s.frequencyHz.back() : 0.0;
      spectra.push_back({ { "name", s.name },
                          { "unit", s.unit },
                          { "lines", n },
                          { "frequency_min_hz", lo },
                          { "frequency_max_hz", hi },
                          { "resolution_hz", n > 1 ? (hi - lo) / static_cast<double>(n - 1) : 0.0 },
                          { "magnitude_only", s.magnitudeOnly },
                          { "decibel", s.decibel } });
    }
    doc["spectra"] = std::move(spectra);
    doc["scalars"] = log.scalars;
    doc["warnings"] = log.warnings;
    printJson(doc);
    return 0;
  }

  std::cout << log.sourcePath << " (" << format << ")";
  if (!log.startTime.empty())
    std::cout << ", start " << log.startTime;
  std::cout << "\n";
  if (!log.channels.empty())
  {
    std::printf("%-24s %-8s %10s %10s %10s %12s %12s %12s\n",
                "channel",
                "unit",
                "rate_Hz",
                "samples",
                "duration_s",
                "min",
                "max",
                "rms");
    for (std::size_t i = 0; i < log.channels.size(); ++i)
    {
      const io::Channel& c = log.channels[i];
      const Stats s = stats(c.samples);
      std::string name = c.name;
      if (log.keyphasorChannel && *log.keyphasorChannel == i)
        name += " [KP]";
      std::printf("%-24s %-8s %10s %10zu %10s %12s %12s %12s\n",
                  name.c_str(),
                  c.unit.c_str(),
                  fmtNumber(c.sampleRateHz).c_str(),
                  c.samples.size(),
                  fmtNumber(c.durationS()).c_str(),
                  fmtNumber(s.min).c_str(),
                  fmtNumber(s.max).c_str(),
                  fmtNumber(s.rms).c_str());
      if (c.probe)
        std::printf("  probe at station %s, %s deg (file channel %s)\n",
                    c.probe->station.c_str(),
                    fmtNumber(c.probe->angleDeg).c_str(),
                    c.probe->sourceChannel.c_str());
    }
  }
  if (!log.spectra.empty())
  {
    std::printf("%-28s %-12s %8s %12s %12s %14s %s\n",
                "spectrum",
                "unit",
                "lines",
                "f_min_Hz",
                "f_max_Hz",
                "resolution_Hz",
                "kind");
    for (const auto& s : log.spectra)
    {
      const std::size_t n = s.frequencyHz.size();
      const double lo = n ? s.frequencyHz.front() : 0.0;
      const double hi = n ? s.frequencyHz.back() : 0.0;
      const std::string kind =
        s.magnitudeOnly ? (s.decibel ? "magnitude (dB)" : "magnitude") : "complex";
      std::printf("%-28s %-12s %8zu %12s %12s %14s %s\n",
                  s.name.c_str(),
                  s.unit.c_str(),
                  n,
                  fmtNumber(lo).c_str(),
                  fmtNumber(hi).c_str(),
                  fmtNumber(n > 1 ? (hi - lo) / static_cast<double>(n - 1) : 0.0).c_str(),
                  kind.c_str());
    }
  }
  for (const auto& [name, value] : log.scalars)
    std::cout << "scalar " << name << " = " << fmtNumber(value) << "\n";
  for (const auto& w : log.warnings)
    std::cout << "warning: " << w << "\n";
  return 0;
}

const CommandRegistrar kInfo{
  { "info",
    "channels (unit, rate, length, duration, min/max/RMS) and spectra (range, resolution) of a "
    "rig log (.csv .tsv .mat .lvm .uff .unv .wav)",
    [](CommandLine& line)
    {
      line.positional("LOG", "the rig log (.csv .tsv .mat .lvm .uff .unv .wav)");
      line.value("rate", "HZ", "sample rate [Hz] for a log that does not store one");
      line.value("map", "MAP.json", "channel map: names, units, scale factors, probe angles");
      line.flag("skip-unsupported", "skip variables the reader cannot use instead of failing");
      line.json();
    },
    &runInfo }
};

} // namespace
} // namespace rotortwin::cli
