#include "workbench/MeasurementSummary.h"
#include "core/Conventions.h"

#include "signal/Keyphasor.h"
#include "signal/OrderTracking.h"

#include <array>

namespace rotortwin::workbench
{

double metresPerUnit(const std::string& unit)
{
  return rotortwin::metresPerUnit(unit).value_or(0.0);
}

std::vector<twin::ProbeChannel> probeChannelsOf(const LoadedLog& log)
{
  std::vector<twin::ProbeChannel> out;
  for (const auto& m : log.reference.channels)
    if (m.role == ChannelMapping::Role::Probe)
    {
      // A mapped log names the channel after its probe; the raw name is the fallback.
      out.push_back({ m.probeName.toStdString(), m.probeName.toStdString() });
      out.push_back({ m.probeName.toStdString(), m.channelName.toStdString() });
    }
  return out;
}

twin::TwinDiagnosisInput twinDiagnosisInputOf(const LoadedLog& log, const model::Rotor& rotor)
{
  twin::TwinDiagnosisInput input;
  input.log = log.log.get();
  input.logName = "log '" + log.reference.name.toStdString() + "'";
  input.rotor = &rotor;
  input.mapping = probeChannelsOf(log);
  return input;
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
  // The twin's one measurement (its default orders 1x and 2x and samples per revolution).
  const twin::NxVectorOptions options;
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
      const auto track = twin::trackChannelVectors(*c, kp, pulses, options);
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
