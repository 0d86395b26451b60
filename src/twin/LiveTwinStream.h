#pragma once
/// Use case: the live twin on a stream of sample blocks. One pipeline for both front ends
/// (rotortwin-cli live and the workbench's Live panel): the stream's channels are given their
/// roles (io::assignLiveChannels: the keyphasor and the displacement probes by name and unit),
/// every block goes through the per-revolution tracker (signal::RevolutionTracker: speed, 1X/2X
/// per probe, the revolution's waveform when asked for) and every revolution through the
/// tracking twin (LiveTwin: the twin at the measured speed, residuals against learned
/// thresholds, the estimated unbalance per disk plane, the deflection at disks and bearings,
/// findings). Both front ends calling this one class is what makes their per-revolution numbers
/// the same on the same stream (tests/live/LiveFrontEndsAgreeTest.cpp).
///
/// A change of the channel set (a channel that disappears or appears) assigns the roles again
/// and restarts the revolution tracker (its learned trigger level goes with it); the tracking
/// twin is kept and maps its probes to the new channels by name. A gap in the stream
/// (continuesPrevious false) resynchronises the tracker: no revolution spans a gap.

#include "io/LiveChannels.h"
#include "io/SampleStream.h"
#include "model/Rotor.h"
#include "signal/RevolutionTracker.h"
#include "twin/LiveTwin.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::twin
{

struct LiveStreamSettings
{
  /// Keyphasor channel; empty: recognised by name (io::assignLiveChannels).
  std::string keyphasor;
  /// Displacement probe channels; empty: recognised by name and unit.
  std::vector<std::string> probes;
  /// Keep each revolution's resampled waveform (orbits; the CLI does not need them).
  bool keepWaveforms = false;
  /// Build the tracking twin (it needs a model with a disk; without one the revolutions are
  /// still tracked and notes() says why there is no twin).
  bool tracking = true;
  LiveTwinOptions twin;
};

/// One revolution of the stream.
struct LiveStreamRevolution
{
  signal::TrackedRevolution revolution;
  /// The tracking twin's result for it; empty without a tracking twin or when the twin could
  /// not take this revolution (notes() says why, once per reason).
  std::optional<LiveTwinRevolution> tracked;
};

/// What one block gave.
struct LiveStreamStep
{
  /// The block's channel set differs from the previous block's (or it is the first block):
  /// the roles were assigned again and the revolution tracker restarted.
  bool channelsChanged = false;
  std::vector<LiveStreamRevolution> revolutions;
};

class LiveTwinStream
{
public:
  /// Builds the tracking twin (0.1-0.4 s on the RK 4 models; run it off the GUI thread).
  /// Throws std::invalid_argument for a bad twin option (naming it) and model::ModelError for an
  /// invalid model; a model the twin cannot follow (no disk, no probe) gives no twin and a note.
  LiveTwinStream(const model::Rotor& rotor, LiveStreamSettings settings = {});
  ~LiveTwinStream();
  LiveTwinStream(const LiveTwinStream&) = delete;
  LiveTwinStream& operator=(const LiveTwinStream&) = delete;

  /// One block. Throws std::runtime_error when the block's channels have no keyphasor or no
  /// probe (io::assignLiveChannels' message, naming the channels); the next block tries again.
  LiveStreamStep push(const io::SampleBlock& block, bool continuesPrevious);

  /// The roles of the current channel set (valid after the first block pushed).
  const io::LiveChannelRoles& roles() const { return m_roles; }
  bool hasRoles() const { return m_tracker != nullptr; }
  const std::vector<io::StreamChannel>& channels() const { return m_channels; }
  /// The tracking twin, or null (notes() says why).
  const LiveTwin* twin() const { return m_twin.get(); }
  /// What the user should know (no twin and why, the twin's notes on the match of stream and
  /// model, a revolution the twin could not take), each said once, in the order they arose.
  const std::vector<std::string>& notes() const { return m_notes; }

private:
  void addNote(const std::string& note);

  LiveStreamSettings m_settings;
  std::unique_ptr<LiveTwin> m_twin;
  std::unique_ptr<signal::RevolutionTracker> m_tracker;
  std::vector<io::StreamChannel> m_channels;
  io::LiveChannelRoles m_roles;
  std::vector<std::string> m_notes;
  std::size_t m_twinNotesTaken = 0;
};

} // namespace rotortwin::twin
