#include "workbench/MeasurementSummary.h"

#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"

#include <array>

namespace rotortwin::workbench
{

double metresPerUnit(const std::string& unit)
{
  if (unit == "m")
    return 1.0;
  if (unit == "mm")
    return 1e-3;
  if (unit == "um" || unit == "µm" || unit == "\xc2\xb5m" || unit == "micron")
    return 1e-6;
  if (unit == "mil" || unit == "mils")
    return 25.4e-6;
  return 0.0;
}

MeasurementSummary summariseMeasurement(const LoadedLog& loaded)
{
  MeasurementSummary summary;
  const io::RigLog& log = *loaded.log;
  if (!log.keyphasorChannel || *log.keyphasorChannel >= log.channels.size())
  {
    summary.note = "no keyphasor channel: 1x vectors need one (map it in the import panel)";
    return summary;
  }
  const io::Channel& kp = log.channels[*log.keyphasorChannel];
  signal::KeyphasorPulses pulses;
  try
  {
    pulses = signal::detectKeyphasor(kp.samples, kp.sampleRateHz);
  }
  catch (const std::exception& e)
  {
    summary.note = std::string("keyphasor ") + kp.name + ": " + e.what();
    return summary;
  }
  summary.hasKeyphasor = true;
  summary.pulses = pulses;
  summary.speedRpm = signal::speedProfile(pulses).meanRpm();
  const std::array<int, 2> orders = { 1, 2 };
  for (const auto& mapping : loaded.reference.channels)
  {
    if (mapping.role != ChannelMapping::Role::Probe)
      continue;
    const std::string name = mapping.probeName.toStdString();
    const io::Channel* c = log.find(name);
    if (!c)
      c = log.find(mapping.channelName.toStdString());
    if (!c)
      continue;
    try
    {
      const auto sync = signal::resampleSynchronous(
        c->samples, c->sampleRateHz, pulses, 64, c->startOffsetS - kp.startOffsetS);
      const auto track = signal::trackVectors(sync, orders, c->unit);
      MeasuredProbe p;
      p.channel = c->name;
      p.probe = name;
      p.unit = c->unit;
      p.oneX = track.mean(1).phasor();
      p.twoX = track.mean(2).phasor();
      p.oneXSpread = track.amplitudeSpread(1);
      summary.revolutions = track.revolutions();
      summary.probes.push_back(p);
    }
    catch (const std::exception& e)
    {
      summary.note += c->name + ": " + e.what() + "; ";
    }
  }
  return summary;
}

} // namespace rotortwin::workbench
