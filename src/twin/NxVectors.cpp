#include "twin/NxVectors.h"

#include "core/Conventions.h"
#include "signal/Diagnosis.h"
#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace rotortwin::twin
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(std::complex<double> z)
{
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}

/// The keyphasor channel: the one named in the options, else the log's; nullptr when none.
const io::Channel* keyphasorOf(const io::RigLog& log,
                               const std::string& name,
                               const std::string& source)
{
  if (!name.empty())
  {
    const io::Channel* c = log.find(name);
    if (c == nullptr)
      throw std::runtime_error(source + ": no keyphasor channel '" + name + "'");
    return c;
  }
  if (log.keyphasorChannel && *log.keyphasorChannel < log.channels.size())
    return &log.channels[*log.keyphasorChannel];
  return nullptr;
}

/// The log channel of a probe: the mapped one first, else one named like the probe.
const io::Channel* channelOf(const io::RigLog& log,
                             const std::string& probe,
                             const std::vector<ProbeChannel>& mapping)
{
  for (const auto& m : mapping)
    if (m.probe == probe)
      if (const io::Channel* c = log.find(m.channel))
        return c;
  return log.find(probe);
}
} // namespace

const OptionTable<NxVectorOptions>& nxVectorOptionTable()
{
  static const OptionTable<NxVectorOptions> table{
    { "orders",
      "Orders",
      "harmonic orders of the vectors, e.g. 1,2 for 1x and 2x",
      "",
      &NxVectorOptions::orders,
      1,
      31 },
    { "samples-per-rev",
      "Samples per revolution",
      "synchronous samples per shaft turn between keyphasor pulses (more than twice the "
      "highest order)",
      "",
      &NxVectorOptions::samplesPerRevolution,
      8,
      4096 },
    { "keyphasor",
      "Keyphasor channel",
      "the keyphasor channel; empty = the one the log or its channel map names",
      "",
      &NxVectorOptions::keyphasorChannel },
    { "rpm",
      "Shaft speed",
      "the run's shaft speed; 0 = the keyphasor's mean speed (required without a keyphasor)",
      "rpm",
      &NxVectorOptions::speedRpm,
      0.0,
      1e6 },
  };
  return table;
}

void checkNxVectorOptions(const NxVectorOptions& options)
{
  checkOptions(options, nxVectorOptionTable());
  for (int n : options.orders)
    if (2 * n >= options.samplesPerRevolution)
      throw OptionError("Orders: " + std::to_string(n) + "x needs more than " +
                        std::to_string(2 * n) + " samples per revolution");
}

signal::VectorTrack trackChannelVectors(const io::Channel& channel,
                                        const io::Channel& keyphasor,
                                        const signal::KeyphasorPulses& pulses,
                                        const NxVectorOptions& options)
{
  return signal::trackVectors(
    signal::resampleSynchronous(channel.samples,
                                channel.sampleRateHz,
                                pulses,
                                static_cast<std::size_t>(options.samplesPerRevolution),
                                channel.startOffsetS - keyphasor.startOffsetS),
    options.orders,
    channel.unit);
}

NxVectorResult measureNxVectors(const io::RigLog& log,
                                const model::Rotor& rotor,
                                const NxVectorOptions& options,
                                const std::vector<ProbeChannel>& mapping,
                                std::string source)
{
  if (source.empty())
    source = log.sourcePath;
  checkNxVectorOptions(options);
  if (rotor.probes.empty())
    throw std::runtime_error("the model has no probes: nothing to compare the channels of " +
                             source + " with");
  NxVectorResult out;
  out.source = source;
  out.orders = options.orders;
  const io::Channel* kp = keyphasorOf(log, options.keyphasorChannel, source);
  std::optional<signal::KeyphasorPulses> pulses;
  if (kp != nullptr)
  {
    try
    {
      pulses = signal::detectKeyphasor(kp->samples, kp->sampleRateHz);
    }
    catch (const std::invalid_argument& e)
    {
      throw std::runtime_error(source + ": keyphasor channel '" + kp->name + "': " + e.what());
    }
  }
  out.withPhase = pulses.has_value();
  out.speedRpm = options.speedRpm;
  out.speedSource = "entered";
  if (!(out.speedRpm > 0.0) && pulses)
  {
    out.speedRpm = signal::speedProfile(*pulses).meanRpm();
    out.speedSource = "keyphasor";
  }
  if (!(out.speedRpm > 0.0) || !std::isfinite(out.speedRpm))
    throw std::runtime_error(
      pulses ? source + ": the keyphasor gives no finite running speed"
             : source + ": no keyphasor; give the run's shaft speed in rpm for amplitudes "
                        "without phase");

  const std::complex<double> missing(kNaN, kNaN);
  for (const auto& probe : rotor.probes)
  {
    ProbeVectors pv;
    pv.probe = probe.name;
    pv.phasorM.assign(options.orders.size(), missing);
    const io::Channel* ch = channelOf(log, probe.name, mapping);
    if (ch == nullptr || ch->samples.size() < 2 || !(ch->sampleRateHz > 0.0))
    {
      out.notes.push_back(probe.name + ": not in " + source + " (left out)");
      out.probes.push_back(pv);
      continue;
    }
    pv.channel = ch->name;
    pv.unit = ch->unit;
    const auto metres = metresPerUnit(ch->unit);
    if (!metres)
    {
      out.notes.push_back(probe.name + ": " + notALengthText(ch->name, ch->unit) + " (left out)");
      pv.channel.clear();
      out.probes.push_back(pv);
      continue;
    }
    try
    {
      if (pulses)
      {
        const signal::VectorTrack track = trackChannelVectors(*ch, *kp, *pulses, options);
        for (std::size_t k = 0; k < options.orders.size(); ++k)
          pv.phasorM[k] = track.mean(options.orders[k]).phasor() * *metres;
        pv.firstOrderSpreadM = track.amplitudeSpread(options.orders.front()) * *metres;
        out.revolutions = track.revolutions();
      }
      else
      {
        signal::DiagnosisOptions o;
        o.shaftHz = hzFromRpm(out.speedRpm);
        o.channel = ch->name;
        o.unit = ch->unit;
        const signal::ChannelDiagnosis d =
          signal::diagnoseChannel(ch->samples, ch->sampleRateHz, o);
        for (std::size_t k = 0; k < options.orders.size(); ++k)
        {
          const auto n = static_cast<std::size_t>(options.orders[k]);
          if (n >= 1 && n <= d.harmonicAmplitude.size())
            pv.phasorM[k] = d.harmonicAmplitude[n - 1] * *metres;
        }
      }
    }
    catch (const std::invalid_argument& e)
    {
      out.notes.push_back(probe.name + ": channel '" + ch->name + "': " + e.what() + " (left out)");
      pv.phasorM.assign(options.orders.size(), missing);
      pv.channel.clear();
      out.probes.push_back(pv);
      continue;
    }
    bool allFinite = true;
    for (const auto& z : pv.phasorM)
      allFinite = allFinite && finite(z);
    if (!allFinite)
    {
      out.notes.push_back(probe.name + ": the measured vector is NaN (non-finite samples in '" +
                          ch->name + "'; left out)");
      pv.phasorM.assign(options.orders.size(), missing);
      pv.channel.clear();
      out.probes.push_back(pv);
      continue;
    }
    pv.measured = true;
    ++out.measuredCount;
    out.probes.push_back(pv);
  }
  if (out.measuredCount == 0)
  {
    std::string why;
    for (const auto& n : out.notes)
      why += (why.empty() ? "" : "; ") + n;
    throw std::runtime_error(source + " has no usable channel for a model probe (" +
                             rotor.probes.front().name + ", ...): " + why);
  }
  return out;
}

} // namespace rotortwin::twin
