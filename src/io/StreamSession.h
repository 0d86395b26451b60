#pragma once
/// One live session's intake: a source, the stream monitor and (optionally) the recorder, run
/// by one consumer thread. poll() waits for the next block, judges it, records it, and returns
/// it with every event that happened since the last call (source notices, drops, stalls, rate
/// or channel changes, the end), each event also written to the recording's events file.
/// What a consumer does with the block (per-revolution processing, drawing) is its own
/// business; a block the monitor discards is never returned.

#include "io/SampleStream.h"
#include "io/StreamMonitor.h"
#include "io/StreamRecorder.h"

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotortwin::io
{

struct StreamPoll
{
  SourceStatus status = SourceStatus::Waiting;
  /// The block taken (status Block); its verdict says whether it continues the previous one.
  SampleBlock block;
  bool continuesPrevious = false;
  std::vector<StreamEvent> events;
};

class StreamSession
{
public:
  /// recordPath empty: no recording. Throws what StreamRecorder throws (an existing file).
  StreamSession(std::unique_ptr<SampleSource> source,
                std::string recordPath = {},
                StreamMonitorSettings monitor = {},
                StreamRecorderSettings recorder = {});
  ~StreamSession();

  /// Wait at most `timeout` for a block. Returns Block with a block that was taken, Waiting
  /// (maybe with events, e.g. a stall or a block discarded), or Ended once (with the Ended
  /// event; the recording is then closed).
  StreamPoll poll(std::chrono::milliseconds timeout);
  /// Stop the source (from any thread); poll returns Ended soon after.
  void stop();

  const StreamMonitor& monitor() const { return m_monitor; }
  const StreamRecorder* recorder() const { return m_recorder.get(); }
  SampleSource& source() { return *m_source; }
  double wallTimeS() const;

private:
  void record(const StreamEvent& e);

  std::unique_ptr<SampleSource> m_source;
  StreamMonitor m_monitor;
  std::unique_ptr<StreamRecorder> m_recorder;
  std::chrono::steady_clock::time_point m_start;
  bool m_ended = false;
};

} // namespace rotortwin::io
