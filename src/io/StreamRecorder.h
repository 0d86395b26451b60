#pragma once
/// Records a live session to disk as it arrives, as logs the project reads back
/// (io::readRigLog), so that a crash loses at most the last second.
///
/// Layout. The session is one or more segments, each a CSV log of uniformly sampled channels
/// with a time column (CsvReader.h): the first segment is the path given (run.csv), later
/// ones run.part2.csv, run.part3.csv, ... A new segment starts whenever the stream does not
/// continue exactly (blocks lost, a clock jump, a rate change, a channel that disappears or
/// appears; StreamMonitor.h), because a log is uniformly sampled and nothing may be filled in
/// for what never arrived. Every segment starts with '#' comment lines (recorder, source,
/// segment number, time origin, sample rate), then the header "t [s],NAME [unit],...".
/// The time column is the stream time minus the session's time origin (the first block's
/// first-sample time, stated in the comment), so it stays precise for Unix-time clocks.
/// Beside the segments, run.csv.events.txt lists, one line each, every segment opened and
/// every stream event (drops, stalls, changes), appended and flushed at once.
///
/// Durability: rows are formatted into memory and appended to the file with write(2) in whole
/// lines at least once per flushIntervalS of wall time (and at every segment change and at
/// close), followed by fdatasync when `sync` is set. A process killed at any instant leaves
/// each segment a prefix of complete lines: readable, with at most the last flush interval of
/// samples missing. Samples are written at float32 precision (the shortest text that reads
/// back as the same float32, as the MQTT payload carries them).

#include "io/SampleStream.h"
#include "io/StreamMonitor.h"

#include <chrono>
#include <string>
#include <vector>

namespace rotortwin::io
{

struct StreamRecorderSettings
{
  double flushIntervalS = 1.0;
  /// fdatasync after each flush (survives a power cut, costs a disk round trip per second).
  bool sync = false;
  /// Written into each segment's comments.
  std::string sourceDescription;
};

class StreamRecorder
{
public:
  /// Opens nothing yet; the first block opens the first segment at `path`. Refuses (throws
  /// std::runtime_error naming the file) when the folder cannot be written or `path` exists
  /// and is not empty, so that a recording never overwrites an earlier one.
  StreamRecorder(std::string path, StreamRecorderSettings settings = {});
  ~StreamRecorder();
  StreamRecorder(const StreamRecorder&) = delete;
  StreamRecorder& operator=(const StreamRecorder&) = delete;

  /// Append a block taken by the monitor; continuesPrevious false opens a new segment.
  void write(const SampleBlock& block, bool continuesPrevious);
  /// Append an event line to the events file (flushed at once).
  void note(const StreamEvent& event);
  /// Write what is buffered (a no-op when nothing is).
  void flush();
  /// flush() when the flush interval has passed since the last one (call while idle).
  void flushIfDue();
  /// Flush and close; further writes throw.
  void close();

  /// Segment files written so far, in order.
  const std::vector<std::string>& segments() const { return m_segments; }
  std::string eventsPath() const { return m_path + ".events.txt"; }
  std::uint64_t framesWritten() const { return m_frames; }

private:
  void openSegment(const SampleBlock& block);
  void appendRaw(int fd, const std::string& text, const std::string& path);

  std::string m_path;
  StreamRecorderSettings m_settings;
  std::vector<std::string> m_segments;
  std::string m_buffer;
  int m_fd = -1;
  int m_eventsFd = -1;
  bool m_closed = false;
  bool m_haveOrigin = false;
  double m_originS = 0.0;
  std::uint64_t m_frames = 0;
  std::chrono::steady_clock::time_point m_lastFlush;
};

/// Path of segment n (1-based) of a recording at `path`: run.csv, run.part2.csv, ...
std::string recordingSegmentPath(const std::string& path, std::size_t n);

} // namespace rotortwin::io
