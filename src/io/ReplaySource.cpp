#include "io/ReplaySource.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace rotortwin::io
{

ReplaySource::ReplaySource(RigLog log, ReplaySettings settings)
  : m_log(std::move(log))
  , m_settings(std::move(settings))
{
  const std::string& file = m_log.sourcePath;
  if (!(m_settings.blockDurationS > 0.0) || !std::isfinite(m_settings.blockDurationS))
    throw std::runtime_error("replay of " + file + ": the block length must be positive");
  if (!(m_settings.speedFactor >= 0.0) || !std::isfinite(m_settings.speedFactor))
    throw std::runtime_error("replay of " + file +
                             ": the speed must be 0 (as fast as possible) "
                             "or positive");
  if (!m_settings.channels.empty())
  {
    for (const auto& name : m_settings.channels)
    {
      const Channel* c = m_log.find(name);
      if (!c)
        throw std::runtime_error("replay of " + file + ": no channel '" + name + "'");
      m_channels.push_back(c);
    }
  }
  else
  {
    const Channel* reference = nullptr;
    if (m_log.keyphasorChannel && *m_log.keyphasorChannel < m_log.channels.size())
      reference = &m_log.channels[*m_log.keyphasorChannel];
    for (const auto& c : m_log.channels)
      if (!reference && c.sampleRateHz > 0.0 && !c.samples.empty())
        reference = &c;
    if (!reference)
      throw std::runtime_error("replay of " + file + ": the log holds no time series");
    for (const auto& c : m_log.channels)
    {
      if (c.sampleRateHz == reference->sampleRateHz && !c.samples.empty() &&
          c.startOffsetS == reference->startOffsetS)
        m_channels.push_back(&c);
      else
        m_skipped.push_back(c.name);
    }
  }
  const double rate = m_channels.front()->sampleRateHz;
  if (!(rate > 0.0))
    throw std::runtime_error("replay of " + file + ": channel '" + m_channels.front()->name +
                             "' has no sample rate");
  m_frames = m_channels.front()->samples.size();
  for (const Channel* c : m_channels)
  {
    if (c->sampleRateHz != rate)
      throw std::runtime_error("replay of " + file + ": channel '" + c->name + "' is sampled at " +
                               std::to_string(c->sampleRateHz) + " Hz, '" +
                               m_channels.front()->name + "' at " + std::to_string(rate) +
                               " Hz; replay channels of one rate");
    m_frames = std::min(m_frames, c->samples.size());
  }
  m_blockFrames = std::max<std::size_t>(
    1, static_cast<std::size_t>(std::llround(m_settings.blockDurationS * rate)));
  if (!m_skipped.empty())
  {
    std::string names;
    for (const auto& n : m_skipped)
      names += (names.empty() ? "" : ", ") + n;
    m_notices.push_back("replay of " + file + " leaves out channel(s) " + names +
                        " (another sample rate or start time than the others)");
  }
}

SourceStatus ReplaySource::next(SampleBlock& block, std::chrono::milliseconds timeout)
{
  if (m_stop || m_nextFrame >= m_frames)
    return SourceStatus::Ended;
  const double rate = m_channels.front()->sampleRateHz;
  const std::size_t end = std::min(m_frames, m_nextFrame + m_blockFrames);
  if (m_settings.speedFactor > 0.0)
  {
    const auto now = std::chrono::steady_clock::now();
    if (!m_startedClock)
    {
      m_startedClock = true;
      m_start = now;
    }
    // The block is due when its last sample would have been acquired.
    const double dueS = static_cast<double>(end) / rate / m_settings.speedFactor;
    const auto due = m_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(dueS));
    if (due > now)
    {
      std::unique_lock lock(m_mutex);
      const auto until = std::min(due, now + timeout);
      m_wake.wait_until(lock, until, [this] { return m_stop.load(); });
      if (m_stop)
        return SourceStatus::Ended;
      if (std::chrono::steady_clock::now() < due)
        return SourceStatus::Waiting;
    }
  }
  block.sequence = m_sequence++;
  block.sampleRateHz = rate;
  block.firstSampleTimeS =
    m_channels.front()->startOffsetS + static_cast<double>(m_nextFrame) / rate;
  block.channels.resize(m_channels.size());
  block.samples.resize(m_channels.size());
  for (std::size_t c = 0; c < m_channels.size(); ++c)
  {
    block.channels[c] = { m_channels[c]->name, m_channels[c]->unit };
    const auto& s = m_channels[c]->samples;
    block.samples[c].assign(s.begin() + static_cast<std::ptrdiff_t>(m_nextFrame),
                            s.begin() + static_cast<std::ptrdiff_t>(end));
  }
  m_nextFrame = end;
  return SourceStatus::Block;
}

void ReplaySource::stop()
{
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
}

std::string ReplaySource::description() const
{
  char speed[32];
  if (m_settings.speedFactor > 0.0)
    std::snprintf(speed, sizeof speed, "%gx real time", m_settings.speedFactor);
  else
    std::snprintf(speed, sizeof speed, "full speed");
  return "replay of " + m_log.sourcePath + " at " + speed;
}

std::vector<std::string> ReplaySource::takeNotices()
{
  std::vector<std::string> out;
  out.swap(m_notices);
  return out;
}

double ReplaySource::durationS() const
{
  return static_cast<double>(m_frames) / m_channels.front()->sampleRateHz;
}

ReplaySpec parseReplaySpec(const std::string& text)
{
  std::string rest = text;
  if (rest.rfind("replay:", 0) == 0)
    rest = rest.substr(7);
  ReplaySpec spec;
  // Options are trailing ",key=value" items; the file name may itself hold commas.
  for (;;)
  {
    const auto comma = rest.rfind(',');
    if (comma == std::string::npos)
      break;
    const std::string item = rest.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      break;
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key != "speed" && key != "block")
      throw std::invalid_argument("replay source: unknown setting '" + key +
                                  "' (speed=N or speed=max, block=SECONDS)");
    double v = 0.0;
    if (key == "speed" && value == "max")
      v = 0.0;
    else
    {
      const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
      if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !std::isfinite(v) ||
          v < 0.0 || (key == "block" && v <= 0.0))
        throw std::invalid_argument(
          "replay source: '" + item + "' is not a valid " +
          (key == "speed" ? "speed (a factor > 0, or max)" : "block length in seconds"));
    }
    if (key == "speed")
    {
      if (value != "max" && v <= 0.0)
        throw std::invalid_argument("replay source: speed must be above 0 (or max)");
      spec.settings.speedFactor = v;
    }
    else
      spec.settings.blockDurationS = v;
    rest = rest.substr(0, comma);
  }
  if (rest.empty())
    throw std::invalid_argument("replay source: no file named (replay:FILE[,speed=N])");
  spec.path = rest;
  return spec;
}

} // namespace rotortwin::io
