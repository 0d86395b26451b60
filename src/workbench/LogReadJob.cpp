#include "workbench/LogReadJob.h"

#include "io/RigLogError.h"
#include "workbench/WorkerPool.h"

#include <QEventLoop>
#include <QtConcurrent/QtConcurrentRun>

namespace rotortwin::workbench
{

LogReadJob::LogReadJob(LogErrorPlace place, QObject* parent)
  : QObject(parent)
  , m_place(place)
{
  m_poll.setInterval(50);
  connect(&m_poll,
          &QTimer::timeout,
          this,
          [this]
          {
            if (m_current)
              Q_EMIT progress(m_current->perMille.load());
          });
}

LogReadJob::~LogReadJob()
{
  // The worker holds its own share of the flags; it stops at its next progress check and its
  // result goes nowhere (the watcher that would deliver it is deleted with this object).
  if (m_current)
    m_current->cancel = true;
}

void LogReadJob::start(Work work)
{
  if (m_current)
    m_current->cancel = true;
  auto running = std::make_shared<Running>();
  m_current = running;
  m_running = true;
  const quint64 generation = ++m_generation;
  auto* watcher = new QFutureWatcher<LogReadOutcome>(this);
  connect(watcher,
          &QFutureWatcher<LogReadOutcome>::finished,
          this,
          [this, watcher, generation, running]
          {
            LogReadOutcome outcome = watcher->result();
            watcher->deleteLater();
            if (generation != m_generation)
              return; // superseded by a newer start(); its finished() reports instead
            m_running = false;
            m_current.reset();
            m_poll.stop();
            if (running->cancel.load())
            {
              outcome = {};
              outcome.cancelled = true;
            }
            Q_EMIT finished(outcome);
          });
  const LogErrorPlace place = m_place;
  watcher->setFuture(QtConcurrent::run(
    workerPool(),
    [work = std::move(work), running, place]() -> LogReadOutcome
    {
      io::ReadOptions options;
      options.cancel = &running->cancel;
      options.progress = [running](std::uint64_t done, std::uint64_t total)
      {
        if (total > 0)
          running->perMille = static_cast<int>(std::min<std::uint64_t>(1000, done * 1000 / total));
        return !running->cancel.load();
      };
      LogReadOutcome outcome;
      try
      {
        outcome.log = work(options);
      }
      catch (const io::ImportCancelled&)
      {
        outcome.cancelled = true;
      }
      catch (const std::exception& e)
      {
        outcome.error = logErrorText(e, place);
      }
      return outcome;
    }));
  m_poll.start();
  Q_EMIT progress(0);
}

void LogReadJob::cancel()
{
  if (!m_current)
    return;
  m_current->cancel = true;
  // Report at once: the worker's result is dropped when it arrives.
  ++m_generation;
  m_current.reset();
  m_running = false;
  m_poll.stop();
  LogReadOutcome outcome;
  outcome.cancelled = true;
  Q_EMIT finished(outcome);
}

void LogReadJob::waitInEventLoop()
{
  if (!m_running)
    return;
  QEventLoop loop;
  const auto connection = connect(this, &LogReadJob::finished, &loop, &QEventLoop::quit);
  loop.exec();
  disconnect(connection);
}

} // namespace rotortwin::workbench
