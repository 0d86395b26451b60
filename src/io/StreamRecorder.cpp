#include "io/StreamRecorder.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace rotortwin::io
{

namespace
{
std::string errnoText()
{
  return std::strerror(errno);
}

int openForAppend(const std::string& path)
{
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 0)
    throw std::runtime_error(path + ": the file exists already; a recording never overwrites one "
                                    "(choose another name)");
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(path + ": cannot be written (" + errnoText() + ")");
  return fd;
}

void appendNumber(std::string& out, double v)
{
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, static_cast<float>(v));
  out.append(b, r.ptr);
}

void appendTime(std::string& out, double t)
{
  char b[64];
  const auto r = std::to_chars(b, b + sizeof b, t, std::chars_format::fixed, 9);
  out.append(b, r.ptr);
}
} // namespace

std::string recordingSegmentPath(const std::string& path, std::size_t n)
{
  if (n <= 1)
    return path;
  const std::filesystem::path p(path);
  return (p.parent_path() /
          (p.stem().string() + ".part" + std::to_string(n) + p.extension().string()))
    .string();
}

StreamRecorder::StreamRecorder(std::string path, StreamRecorderSettings settings)
  : m_path(std::move(path))
  , m_settings(std::move(settings))
  , m_lastFlush(std::chrono::steady_clock::now())
{
  if (m_path.empty())
    throw std::runtime_error("no file name given for the recording");
  m_eventsFd = openForAppend(eventsPath());
  // The first segment's name is checked now, so a clash is said before the session starts.
  std::error_code ec;
  if (std::filesystem::exists(m_path, ec) && std::filesystem::file_size(m_path, ec) > 0)
  {
    ::close(m_eventsFd);
    ::unlink(eventsPath().c_str());
    m_eventsFd = -1;
    throw std::runtime_error(m_path + ": the file exists already; a recording never overwrites "
                                      "one (choose another name)");
  }
}

StreamRecorder::~StreamRecorder()
{
  try
  {
    close();
  }
  catch (...)
  {
  }
}

void StreamRecorder::appendRaw(int fd, const std::string& text, const std::string& path)
{
  std::size_t done = 0;
  while (done < text.size())
  {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0)
    {
      if (errno == EINTR)
        continue;
      throw std::runtime_error(path + ": writing the recording failed (" + errnoText() + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  if (m_settings.sync)
    ::fdatasync(fd);
}

void StreamRecorder::flush()
{
  if (m_fd >= 0 && !m_buffer.empty())
  {
    appendRaw(m_fd, m_buffer, m_segments.back());
    m_buffer.clear();
  }
  m_lastFlush = std::chrono::steady_clock::now();
}

void StreamRecorder::openSegment(const SampleBlock& block)
{
  flush();
  if (m_fd >= 0)
    ::close(m_fd);
  m_fd = -1;
  if (!m_haveOrigin)
  {
    m_haveOrigin = true;
    m_originS = block.firstSampleTimeS;
  }
  const std::string path = recordingSegmentPath(m_path, m_segments.size() + 1);
  m_fd = openForAppend(path);
  m_segments.push_back(path);
  char origin[64];
  std::snprintf(origin, sizeof origin, "%.9f", m_originS);
  char rate[48];
  std::snprintf(rate, sizeof rate, "%.10g", block.sampleRateHz);
  std::string head = "# RotorTwin live recording, segment " + std::to_string(m_segments.size()) +
                     "\n# source: " + m_settings.sourceDescription +
                     "\n# time origin (stream clock) [s]: " + origin + "\n# sample rate: " + rate +
                     " Hz\nt [s]";
  for (const auto& c : block.channels)
    head += "," + c.name + (c.unit.empty() ? "" : " [" + c.unit + "]");
  head += "\n";
  m_buffer = head;
  flush();
  StreamEvent e;
  e.kind = StreamEventKind::SourceNotice;
  e.streamTimeS = block.firstSampleTimeS;
  e.message = "segment " + std::to_string(m_segments.size()) + " opened: " + path;
  note(e);
}

void StreamRecorder::write(const SampleBlock& block, bool continuesPrevious)
{
  if (m_closed)
    throw std::runtime_error(m_path + ": the recording is closed");
  if (m_fd < 0 || !continuesPrevious)
    openSegment(block);
  const std::size_t frames = block.frames();
  const double dt = 1.0 / block.sampleRateHz;
  m_buffer.reserve(m_buffer.size() + frames * (12 + 14 * block.channels.size()));
  for (std::size_t k = 0; k < frames; ++k)
  {
    appendTime(m_buffer, block.firstSampleTimeS - m_originS + static_cast<double>(k) * dt);
    for (const auto& channel : block.samples)
    {
      m_buffer.push_back(',');
      appendNumber(m_buffer, channel[k]);
    }
    m_buffer.push_back('\n');
  }
  m_frames += frames;
  flushIfDue();
}

void StreamRecorder::flushIfDue()
{
  const double sinceFlushS =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - m_lastFlush).count();
  if (sinceFlushS >= m_settings.flushIntervalS)
    flush();
}

void StreamRecorder::note(const StreamEvent& event)
{
  if (m_eventsFd < 0)
    return;
  char t[48];
  std::snprintf(t, sizeof t, "%.6f", event.streamTimeS);
  appendRaw(m_eventsFd,
            std::string(t) + "\t" + eventKindName(event.kind) + "\t" + event.message + "\n",
            eventsPath());
}

void StreamRecorder::close()
{
  if (m_closed)
    return;
  m_closed = true;
  flush();
  if (m_fd >= 0)
    ::close(m_fd);
  if (m_eventsFd >= 0)
    ::close(m_eventsFd);
  m_fd = m_eventsFd = -1;
}

} // namespace rotortwin::io
