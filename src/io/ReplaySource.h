#pragma once
/// Replay of a rig log (any file io::readRigLog reads) as a live stream: blocks of
/// blockDurationS, released when their last sample would have been acquired at `speedFactor`
/// times real time (0 = as fast as the consumer takes them), for teaching and for tests.
/// Block times are the log's own sample times (first sample of a channel at its
/// startOffsetS), so what the replay delivers is exactly the file's samples, in order.

#include "io/RigLog.h"
#include "io/SampleStream.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

namespace rotortwin::io
{

struct ReplaySettings
{
  /// 1 = real time, 10 = ten times faster, 0 = no pacing.
  double speedFactor = 1.0;
  double blockDurationS = 0.1;
  /// Channels to replay (empty = every channel at the rate of the first one, or of the
  /// keyphasor when the log names one).
  std::vector<std::string> channels;
};

class ReplaySource : public SampleSource
{
public:
  /// Throws std::runtime_error naming the file and channel when a requested channel is missing,
  /// has another rate than the others, or the log has no time series.
  ReplaySource(RigLog log, ReplaySettings settings = {});

  SourceStatus next(SampleBlock& block, std::chrono::milliseconds timeout) override;
  void stop() override;
  std::string description() const override;
  std::vector<std::string> takeNotices() override;

  /// Total duration of the replayed record [s].
  double durationS() const;
  /// Channels a replay leaves out (other rate), said once as notices.
  const std::vector<std::string>& skippedChannels() const { return m_skipped; }

private:
  RigLog m_log;
  ReplaySettings m_settings;
  std::vector<const Channel*> m_channels;
  std::vector<std::string> m_skipped;
  std::vector<std::string> m_notices;
  std::size_t m_frames = 0;
  std::size_t m_blockFrames = 0;
  std::size_t m_nextFrame = 0;
  std::uint64_t m_sequence = 0;
  bool m_startedClock = false;
  std::chrono::steady_clock::time_point m_start;
  std::atomic<bool> m_stop{ false };
  std::mutex m_mutex;
  std::condition_variable m_wake;
};

/// Parse the replay part of a source text "replay:FILE[,speed=N][,block=S]" (speed "max" = 0).
/// Throws std::invalid_argument naming the bad item.
struct ReplaySpec
{
  std::string path;
  ReplaySettings settings;
};
ReplaySpec parseReplaySpec(const std::string& text);

} // namespace rotortwin::io
