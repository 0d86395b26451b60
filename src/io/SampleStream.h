#pragma once
/// Live sample streams: blocks of uniformly sampled channels as they arrive from a source
/// (replay of a log, MQTT, a sound card in the GUI), with their timestamps and channel
/// metadata. Every source delivers the same SampleBlock; StreamMonitor.h checks the sequence
/// of blocks (drops, late blocks, stalls, rate and channel changes) and StreamRecorder.h writes
/// them to disk as they come.
///
/// Clock: firstSampleTimeS is the time of a block's first sample in seconds on the source's
/// clock (a replay: seconds from the log's first sample; MQTT: what the publisher states, e.g.
/// seconds since its start or Unix time). Sample k of the block is at
/// firstSampleTimeS + k / sampleRateHz. Consecutive blocks of an unbroken stream follow each
/// other exactly: next.firstSampleTimeS = this.firstSampleTimeS + frames() / sampleRateHz.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::io
{

/// Name and unit of one channel of a stream ("X1", "m"; "KP", "V").
struct StreamChannel
{
  std::string name;
  std::string unit;

  bool operator==(const StreamChannel&) const = default;
};

/// A block of samples of every channel of a stream, all at one rate.
struct SampleBlock
{
  /// The source's block counter: 0, 1, 2, ... A jump forward means blocks were lost on the
  /// way; a value below the expected one is a late (out of order) or repeated block.
  std::uint64_t sequence = 0;
  double sampleRateHz = 0.0;
  double firstSampleTimeS = 0.0;
  std::vector<StreamChannel> channels;
  /// samples[c][k]: channel c, sample k, in channels[c].unit. Every channel has frames()
  /// samples.
  std::vector<std::vector<double>> samples;

  std::size_t frames() const { return samples.empty() ? 0 : samples.front().size(); }
  double durationS() const
  {
    return sampleRateHz > 0.0 ? static_cast<double>(frames()) / sampleRateHz : 0.0;
  }
  /// Time just after the last sample (the next block's expected first-sample time).
  double endTimeS() const { return firstSampleTimeS + durationS(); }
  /// Index of the channel with this name, if any.
  std::optional<std::size_t> channelIndex(const std::string& name) const;
  /// Empty when the block is usable; else what is wrong with it, in the user's words (no
  /// channels, no rate, channels of unequal length, a non-finite sample).
  std::string problem() const;
};

/// What a source tells besides blocks.
enum class SourceStatus
{
  Block,   ///< a block was returned
  Waiting, ///< nothing arrived within the timeout; the source is still live
  Ended    ///< the source has no more blocks (end of a replay, stopped, connection given up)
};

/// A live source of sample blocks. next() is called from one thread (a worker); stop() may be
/// called from any thread and makes a waiting next() return promptly.
class SampleSource
{
public:
  virtual ~SampleSource() = default;
  /// Wait at most `timeout` for the next block. Returns Block with `block` filled, Waiting
  /// when none came in time, Ended when the source has finished.
  virtual SourceStatus next(SampleBlock& block, std::chrono::milliseconds timeout) = 0;
  virtual void stop() = 0;
  /// Where the blocks come from, for messages ("replay of run3.csv at 10x",
  /// "mqtt://localhost:1883/rig/probes").
  virtual std::string description() const = 0;
  /// Problems the source met that did not end it (a payload it could not decode, a lost
  /// connection it re-established), in order, each once; taken by the caller.
  virtual std::vector<std::string> takeNotices() { return {}; }
};

} // namespace rotortwin::io
