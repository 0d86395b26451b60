#include "io/StreamSession.h"

namespace rotortwin::io
{

StreamSession::StreamSession(std::unique_ptr<SampleSource> source,
                             std::string recordPath,
                             StreamMonitorSettings monitor,
                             StreamRecorderSettings recorder)
  : m_source(std::move(source))
  , m_monitor(monitor)
  , m_start(std::chrono::steady_clock::now())
{
  if (!recordPath.empty())
  {
    if (recorder.sourceDescription.empty())
      recorder.sourceDescription = m_source->description();
    m_recorder = std::make_unique<StreamRecorder>(std::move(recordPath), recorder);
  }
}

StreamSession::~StreamSession()
{
  if (m_source)
    m_source->stop();
}

double StreamSession::wallTimeS() const
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

void StreamSession::record(const StreamEvent& e)
{
  if (m_recorder)
    m_recorder->note(e);
}

StreamPoll StreamSession::poll(std::chrono::milliseconds timeout)
{
  StreamPoll out;
  if (m_ended)
  {
    out.status = SourceStatus::Ended;
    return out;
  }
  out.status = m_source->next(out.block, timeout);
  for (const auto& text : m_source->takeNotices())
    out.events.push_back(m_monitor.notice(text));
  const double now = wallTimeS();
  if (out.status == SourceStatus::Block)
  {
    BlockVerdict v = m_monitor.check(out.block, now);
    for (auto& e : v.events)
      out.events.push_back(std::move(e));
    if (v.take)
    {
      out.continuesPrevious = v.continuesPrevious;
      if (m_recorder)
        m_recorder->write(out.block, v.continuesPrevious);
    }
    else
    {
      out.status = SourceStatus::Waiting;
      out.block = {};
    }
  }
  else if (out.status == SourceStatus::Waiting)
  {
    for (auto& e : m_monitor.idle(now))
      out.events.push_back(std::move(e));
    if (m_recorder)
      m_recorder->flushIfDue(); // nothing arrives: the last second still reaches the disk
  }
  else
  {
    m_ended = true;
    out.events.push_back(m_monitor.ended());
  }
  for (const auto& e : out.events)
    record(e);
  if (m_ended && m_recorder)
    m_recorder->close();
  return out;
}

void StreamSession::stop()
{
  m_source->stop();
}

} // namespace rotortwin::io
