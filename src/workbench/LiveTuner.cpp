#include "workbench/LiveTuner.h"

#include <QEventLoop>
#include <QTimer>

namespace rotortwin::workbench
{

LiveTuner::LiveTuner(QObject* parent)
  : QObject(parent)
  , m_session(std::make_shared<SteadyStateSession>())
{
  qRegisterMetaType<rotortwin::workbench::SteadyStateResult>();
  connect(&m_runner, &JobRunner::workerEnded, this, &LiveTuner::workerReturned);
}

LiveTuner::~LiveTuner()
{
  // The running computation keeps its share of the session and its result goes nowhere.
  cancel();
}

void LiveTuner::request(SteadyStateRequest request)
{
  ++m_requests;
  if (m_runner.activeWorkers() > 0)
  {
    if (m_pending)
      ++m_dropped;
    m_pending = std::move(request);
    return;
  }
  start(std::move(request));
}

void LiveTuner::cancel()
{
  if (m_pending)
    ++m_dropped;
  m_pending.reset();
  m_runner.cancel();
}

void LiveTuner::start(SteadyStateRequest request)
{
  ++m_computes;
  m_runner.start<SteadyStateResult>(
    [session = m_session, r = std::move(request)](const JobContext&)
    { return session->compute(r); },
    [this](SteadyStateResult result) { Q_EMIT resultReady(result); },
    // compute() reports problems in its result; what escapes it (out of memory) is shown as one.
    [this](const QString& error)
    {
      SteadyStateResult failed;
      failed.error = error.toStdString();
      Q_EMIT resultReady(failed);
    });
}

void LiveTuner::workerReturned()
{
  if (m_runner.activeWorkers() > 0 || !m_pending)
    return;
  auto next = std::move(*m_pending);
  m_pending.reset();
  start(std::move(next));
}

void LiveTuner::waitIdle()
{
  while (isBusy())
  {
    QEventLoop loop;
    connect(&m_runner, &JobRunner::workerEnded, &loop, &QEventLoop::quit);
    QTimer::singleShot(50, &loop, &QEventLoop::quit);
    loop.exec();
  }
}

} // namespace rotortwin::workbench
