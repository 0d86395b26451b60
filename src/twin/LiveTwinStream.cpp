#include "twin/LiveTwinStream.h"
#include "twin/NxVectors.h"

#include <algorithm>
#include <span>
#include <stdexcept>

namespace rotortwin::twin
{

LiveTwinStream::LiveTwinStream(const model::Rotor& rotor, LiveStreamSettings settings)
  : m_settings(std::move(settings))
{
  checkLiveTwinOptions(m_settings.twin);
  if (!m_settings.tracking)
    return;
  if (rotor.disks.empty())
  {
    addNote("the model has no disk: no tracking twin (it estimates the unbalance per disk plane)");
    return;
  }
  if (rotor.probes.empty())
  {
    addNote("the model has no probe: no tracking twin");
    return;
  }
  m_twin = std::make_unique<LiveTwin>(rotor, m_settings.twin);
  for (; m_twinNotesTaken < m_twin->notes().size(); ++m_twinNotesTaken)
    addNote(m_twin->notes()[m_twinNotesTaken]);
}

LiveTwinStream::~LiveTwinStream() = default;

void LiveTwinStream::addNote(const std::string& note)
{
  if (std::find(m_notes.begin(), m_notes.end(), note) == m_notes.end())
    m_notes.push_back(note);
}

LiveStreamStep LiveTwinStream::push(const io::SampleBlock& block, bool continuesPrevious)
{
  LiveStreamStep step;
  if (!m_tracker || block.channels != m_channels)
  {
    // Forget the old set first: a failed assignment leaves no tracker, so the next block with
    // these channels tries again (and throws again, the caller says it once).
    m_tracker.reset();
    m_channels.clear();
    io::LiveChannelRoles roles =
      io::assignLiveChannels(block.channels, m_settings.keyphasor, m_settings.probes);
    signal::RevolutionTrackerSettings ts;
    ts.keepWaveforms = m_settings.keepWaveforms;
    // The twin's one definition of the synchronous resampling (twin/NxVectors.h), so a
    // replayed log's vectors are those `rotortwin-cli vectors` and the Faults pages measure.
    ts.samplesPerRevolution = static_cast<std::size_t>(NxVectorOptions{}.samplesPerRevolution);
    m_tracker =
      std::make_unique<signal::RevolutionTracker>(roles.probeNames, roles.metresPerUnit, ts);
    m_roles = std::move(roles);
    m_channels = block.channels;
    step.channelsChanged = true;
  }
  std::vector<std::span<const double>> spans;
  spans.reserve(m_roles.probes.size());
  for (std::size_t c : m_roles.probes)
    spans.emplace_back(block.samples[c]);
  for (auto& r : m_tracker->push(block.firstSampleTimeS,
                                 block.sampleRateHz,
                                 block.samples[m_roles.keyphasor],
                                 spans,
                                 continuesPrevious))
  {
    LiveStreamRevolution out;
    if (m_twin)
    {
      try
      {
        out.tracked = m_twin->add(r.vectors);
      }
      catch (const std::invalid_argument& e)
      {
        // None of the model's probes in this channel set, or a clock that went back: this
        // revolution is not tracked; the twin keeps its state for the next one.
        addNote(std::string("a revolution was not tracked: ") + e.what());
      }
      for (; m_twinNotesTaken < m_twin->notes().size(); ++m_twinNotesTaken)
        addNote(m_twin->notes()[m_twinNotesTaken]);
    }
    out.revolution = std::move(r);
    step.revolutions.push_back(std::move(out));
  }
  return step;
}

} // namespace rotortwin::twin
