#pragma once
/// Watches the sequence of blocks a live source delivers and says what happened to the stream:
/// blocks lost on the way, blocks arriving late or twice, a source that stalls and resumes, a
/// change of sample rate or of the channel set, a jump of the clock. Each is a StreamEvent with
/// a message in the user's words; the verdict on every block says whether it is taken and
/// whether it continues the previous one without a gap (else the consumers resynchronise: the
/// recorder starts a new segment, the revolution tracker waits for the next keyphasor pulse).
/// Nothing is filled in for what was lost.

#include "io/SampleStream.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rotortwin::io
{

enum class StreamEventKind
{
  Started,         ///< first block: rate and channels
  BlocksDropped,   ///< the block counter jumped forward: blocks lost on the way
  LateBlock,       ///< a block older than one already taken (late, repeated): discarded
  BadBlock,        ///< a block that cannot be used (SampleBlock::problem): discarded
  TimeJump,        ///< the block's first sample is not where the previous block ended
  Stalled,         ///< no block for longer than the stall timeout
  Resumed,         ///< blocks come again after a stall
  RateChanged,     ///< another sample rate than the previous block
  ChannelsChanged, ///< channels disappeared, appeared or changed unit
  SourceNotice,    ///< something the source reported (SampleSource::takeNotices)
  Ended            ///< the source finished
};

/// Short stable name of a kind ("blocks_dropped", ...) for JSON output and logs.
std::string eventKindName(StreamEventKind kind);

struct StreamEvent
{
  StreamEventKind kind = StreamEventKind::Started;
  /// Stream time the event refers to [s] (first sample of the block concerned, or the end of
  /// the last block taken for a stall).
  double streamTimeS = 0.0;
  /// Blocks lost (BlocksDropped) or discarded (LateBlock, BadBlock); else 0.
  std::uint64_t blocks = 0;
  std::string message;
};

struct StreamMonitorSettings
{
  /// No block for this long (wall clock) is a stall.
  double stallAfterS = 1.0;
  /// A first-sample time off the expected one by more than this many sample periods is a jump.
  double timeToleranceSamples = 0.5;
};

struct StreamStatistics
{
  std::uint64_t blocksTaken = 0;
  std::uint64_t blocksDropped = 0; ///< counted from gaps of the block counter
  std::uint64_t blocksLate = 0;
  std::uint64_t blocksBad = 0;
  std::uint64_t stalls = 0;
  std::uint64_t discontinuities = 0; ///< resynchronisations (drops, jumps, rate/channel changes)
  std::uint64_t framesTaken = 0;
};

struct BlockVerdict
{
  bool take = false;
  /// The block follows the previous taken one exactly (same channels and rate, no gap).
  bool continuesPrevious = false;
  std::vector<StreamEvent> events;
};

class StreamMonitor
{
public:
  explicit StreamMonitor(StreamMonitorSettings settings = {});

  /// Judge the next block as it arrived; wallTimeS is wall time [s] since the session
  /// started (for stall bookkeeping).
  BlockVerdict check(const SampleBlock& block, double wallTimeS);
  /// Call when the source had nothing for a while: a Stalled event once the stall timeout has
  /// passed since the last block (once per stall).
  std::vector<StreamEvent> idle(double wallTimeS);
  /// The Ended event with a summary of the statistics.
  StreamEvent ended() const;
  /// A notice of the source as an event.
  StreamEvent notice(const std::string& text) const;

  const StreamStatistics& statistics() const { return m_stats; }
  /// Channels and rate of the last block taken (empty before the first).
  const std::vector<StreamChannel>& channels() const { return m_channels; }
  double sampleRateHz() const { return m_rateHz; }

private:
  StreamMonitorSettings m_settings;
  StreamStatistics m_stats;
  bool m_started = false;
  bool m_stalled = false;
  std::uint64_t m_nextSequence = 0;
  double m_expectedTimeS = 0.0;
  double m_lastBlockWallS = 0.0;
  double m_rateHz = 0.0;
  std::vector<StreamChannel> m_channels;
};

} // namespace rotortwin::io
