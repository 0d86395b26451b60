#include "io/StreamMonitor.h"

#include <cmath>
#include <cstdio>

namespace rotortwin::io
{

namespace
{
std::string seconds(double s)
{
  char b[48];
  std::snprintf(b, sizeof b, "%.3f s", s);
  return b;
}

std::string hertz(double f)
{
  char b[48];
  std::snprintf(b, sizeof b, "%g Hz", f);
  return b;
}

std::string channelNames(const std::vector<StreamChannel>& channels)
{
  std::string s;
  for (const auto& c : channels)
    s += (s.empty() ? "" : ", ") + c.name + (c.unit.empty() ? "" : " [" + c.unit + "]");
  return s;
}

/// What changed between two channel sets, e.g. "Y2 disappeared; X4 [m] appeared".
std::string channelChange(const std::vector<StreamChannel>& before,
                          const std::vector<StreamChannel>& after)
{
  std::string gone, added, unit;
  for (const auto& b : before)
  {
    bool found = false;
    for (const auto& a : after)
      if (a.name == b.name)
      {
        found = true;
        if (a.unit != b.unit)
          unit +=
            (unit.empty() ? "" : ", ") + b.name + " from '" + b.unit + "' to '" + a.unit + "'";
      }
    if (!found)
      gone += (gone.empty() ? "" : ", ") + b.name;
  }
  for (const auto& a : after)
  {
    bool found = false;
    for (const auto& b : before)
      found = found || a.name == b.name;
    if (!found)
      added += (added.empty() ? "" : ", ") + a.name;
  }
  std::string s;
  if (!gone.empty())
    s += "channel(s) " + gone + " disappeared";
  if (!added.empty())
    s += (s.empty() ? "" : "; ") + std::string("channel(s) ") + added + " appeared";
  if (!unit.empty())
    s += (s.empty() ? "" : "; ") + std::string("unit changed: ") + unit;
  if (s.empty())
    s = "channel order changed";
  return s;
}
} // namespace

std::string eventKindName(StreamEventKind kind)
{
  switch (kind)
  {
    case StreamEventKind::Started:
      return "started";
    case StreamEventKind::BlocksDropped:
      return "blocks_dropped";
    case StreamEventKind::LateBlock:
      return "late_block";
    case StreamEventKind::BadBlock:
      return "bad_block";
    case StreamEventKind::TimeJump:
      return "time_jump";
    case StreamEventKind::Stalled:
      return "stalled";
    case StreamEventKind::Resumed:
      return "resumed";
    case StreamEventKind::RateChanged:
      return "rate_changed";
    case StreamEventKind::ChannelsChanged:
      return "channels_changed";
    case StreamEventKind::SourceNotice:
      return "source_notice";
    case StreamEventKind::Ended:
      return "ended";
  }
  return "unknown";
}

StreamMonitor::StreamMonitor(StreamMonitorSettings settings)
  : m_settings(settings)
{
}

BlockVerdict StreamMonitor::check(const SampleBlock& block, double wallTimeS)
{
  BlockVerdict v;
  const std::string problem = block.problem();
  if (!problem.empty())
  {
    ++m_stats.blocksBad;
    v.events.push_back({ StreamEventKind::BadBlock,
                         block.firstSampleTimeS,
                         1,
                         "block " + std::to_string(block.sequence) + " discarded: " + problem });
    return v;
  }
  if (m_stalled)
  {
    m_stalled = false;
    v.events.push_back(
      { StreamEventKind::Resumed,
        block.firstSampleTimeS,
        0,
        "blocks arrive again after " + seconds(wallTimeS - m_lastBlockWallS) + " without any" });
  }
  m_lastBlockWallS = wallTimeS;
  if (!m_started)
  {
    m_started = true;
    v.take = true;
    v.events.push_back({ StreamEventKind::Started,
                         block.firstSampleTimeS,
                         0,
                         "stream started at " + seconds(block.firstSampleTimeS) + ": " +
                           hertz(block.sampleRateHz) + ", channels " +
                           channelNames(block.channels) });
  }
  else
  {
    const double periodS = 1.0 / block.sampleRateHz;
    const bool restarted = block.sequence < m_nextSequence &&
                           block.firstSampleTimeS > m_expectedTimeS - 0.5 * periodS &&
                           block.sequence == 0;
    if (block.sequence < m_nextSequence && !restarted)
    {
      ++m_stats.blocksLate;
      v.events.push_back({ StreamEventKind::LateBlock,
                           block.firstSampleTimeS,
                           1,
                           "block " + std::to_string(block.sequence) + " (first sample at " +
                             seconds(block.firstSampleTimeS) + ") came after block " +
                             std::to_string(m_nextSequence - 1) +
                             " had been taken: discarded (late or repeated)" });
      return v;
    }
    v.take = true;
    bool continuous = true;
    if (restarted)
    {
      continuous = false;
      v.events.push_back(
        { StreamEventKind::SourceNotice,
          block.firstSampleTimeS,
          0,
          "the source restarted its block count at " + seconds(block.firstSampleTimeS) });
    }
    else if (block.sequence > m_nextSequence)
    {
      const std::uint64_t lost = block.sequence - m_nextSequence;
      m_stats.blocksDropped += lost;
      continuous = false;
      v.events.push_back({ StreamEventKind::BlocksDropped,
                           m_expectedTimeS,
                           lost,
                           std::to_string(lost) + " block(s) lost before block " +
                             std::to_string(block.sequence) + " (" +
                             seconds(block.firstSampleTimeS - m_expectedTimeS) +
                             " of samples missing from " + seconds(m_expectedTimeS) + ")" });
    }
    if (block.sampleRateHz != m_rateHz)
    {
      continuous = false;
      v.events.push_back({ StreamEventKind::RateChanged,
                           block.firstSampleTimeS,
                           0,
                           "sample rate changed from " + hertz(m_rateHz) + " to " +
                             hertz(block.sampleRateHz) + " at " +
                             seconds(block.firstSampleTimeS) });
    }
    if (block.channels != m_channels)
    {
      continuous = false;
      v.events.push_back(
        { StreamEventKind::ChannelsChanged,
          block.firstSampleTimeS,
          0,
          channelChange(m_channels, block.channels) + " at " + seconds(block.firstSampleTimeS) });
    }
    const double offsetS = block.firstSampleTimeS - m_expectedTimeS;
    if (continuous && std::abs(offsetS) > m_settings.timeToleranceSamples * periodS)
    {
      continuous = false;
      v.events.push_back({ StreamEventKind::TimeJump,
                           block.firstSampleTimeS,
                           0,
                           "block " + std::to_string(block.sequence) + " starts at " +
                             seconds(block.firstSampleTimeS) + ", " + seconds(offsetS) +
                             (offsetS > 0 ? " after" : " before") +
                             " the end of the previous one" });
    }
    v.continuesPrevious = continuous;
    if (!continuous)
      ++m_stats.discontinuities;
  }
  m_nextSequence = block.sequence + 1;
  m_expectedTimeS = block.endTimeS();
  m_rateHz = block.sampleRateHz;
  if (block.channels != m_channels)
    m_channels = block.channels;
  ++m_stats.blocksTaken;
  m_stats.framesTaken += block.frames();
  return v;
}

std::vector<StreamEvent> StreamMonitor::idle(double wallTimeS)
{
  std::vector<StreamEvent> events;
  if (m_started && !m_stalled && wallTimeS - m_lastBlockWallS > m_settings.stallAfterS)
  {
    m_stalled = true;
    ++m_stats.stalls;
    events.push_back({ StreamEventKind::Stalled,
                       m_expectedTimeS,
                       0,
                       "no block for " + seconds(wallTimeS - m_lastBlockWallS) +
                         " (source stalled after stream time " + seconds(m_expectedTimeS) +
                         "); waiting" });
  }
  return events;
}

StreamEvent StreamMonitor::ended() const
{
  return { StreamEventKind::Ended,
           m_expectedTimeS,
           0,
           "stream ended: " + std::to_string(m_stats.blocksTaken) + " blocks taken, " +
             std::to_string(m_stats.blocksDropped) + " lost, " +
             std::to_string(m_stats.blocksLate) + " late, " + std::to_string(m_stats.blocksBad) +
             " unusable, " + std::to_string(m_stats.stalls) + " stall(s), " +
             std::to_string(m_stats.discontinuities) + " resynchronisation(s)" };
}

StreamEvent StreamMonitor::notice(const std::string& text) const
{
  return { StreamEventKind::SourceNotice, m_expectedTimeS, 0, text };
}

} // namespace rotortwin::io
