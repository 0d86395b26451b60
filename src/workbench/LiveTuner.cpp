#include "workbench/LiveTuner.h"

#include "workbench/WorkerPool.h"

#include <QCoreApplication>
#include <QtConcurrent/QtConcurrentRun>

namespace rotortwin::workbench
{

LiveTuner::LiveTuner(QObject* parent)
  : QObject(parent)
  , m_session(std::make_unique<SteadyStateSession>())
{
  qRegisterMetaType<rotortwin::workbench::SteadyStateResult>();
  connect(&m_watcher, &QFutureWatcher<SteadyStateResult>::finished, this, &LiveTuner::finished);
}

LiveTuner::~LiveTuner()
{
  m_pending.reset();
  m_watcher.waitForFinished();
}

void LiveTuner::request(SteadyStateRequest request)
{
  ++m_requests;
  if (m_running)
  {
    if (m_pending)
      ++m_dropped;
    m_pending = std::move(request);
    return;
  }
  start(std::move(request));
}

void LiveTuner::start(SteadyStateRequest request)
{
  m_running = true;
  ++m_computes;
  m_watcher.setFuture(QtConcurrent::run(workerPool(),
                                        [session = m_session.get(), r = std::move(request)]()
                                        { return session->compute(r); }));
}

void LiveTuner::finished()
{
  const SteadyStateResult result = m_watcher.result();
  m_running = false;
  if (m_pending)
  {
    auto next = std::move(*m_pending);
    m_pending.reset();
    start(std::move(next));
  }
  Q_EMIT resultReady(result);
}

void LiveTuner::waitIdle()
{
  while (m_running || m_pending)
  {
    m_watcher.waitForFinished();
    QCoreApplication::processEvents();
  }
}

} // namespace rotortwin::workbench
