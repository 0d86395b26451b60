#include "workbench/JobRunner.h"

#include "workbench/WorkerPool.h"

#include <QEventLoop>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrentRun>

namespace rotortwin::workbench
{

JobRunner::JobRunner(QObject* parent)
  : QObject(parent)
{
  m_poll.setInterval(50);
  connect(&m_poll,
          &QTimer::timeout,
          this,
          [this]
          {
            if (m_current)
              Q_EMIT progress(m_current->perMille->load());
          });
}

JobRunner::~JobRunner()
{
  // The worker keeps its own share of the token; it stops at its next check and its result
  // goes nowhere (the watcher that would deliver it is deleted with this object).
  if (m_current)
    m_current->cancel->store(true);
}

void JobRunner::startErased(std::function<std::function<void()>(const JobContext&)> work)
{
  if (m_current)
    m_current->cancel->store(true);
  auto running = std::make_shared<Running>();
  m_current = running;
  const quint64 generation = ++m_generation;
  auto* watcher = new QFutureWatcher<std::function<void()>>(this);
  connect(watcher,
          &QFutureWatcher<std::function<void()>>::finished,
          this,
          [this, watcher, generation, running]
          {
            std::function<void()> deliver = watcher->result();
            watcher->deleteLater();
            --m_activeWorkers;
            if (generation != m_generation)
            {
              Q_EMIT workerEnded(); // superseded or cancelled: reported already
              return;
            }
            m_current.reset();
            m_poll.stop();
            if (running->cancel->load() || !deliver)
              Q_EMIT cancelled();
            else
              deliver();
            Q_EMIT finished();
            Q_EMIT workerEnded();
          });
  ++m_activeWorkers;
  watcher->setFuture(
    QtConcurrent::run(workerPool(),
                      [work = std::move(work), running]
                      { return work(JobContext(running->cancel, running->perMille)); }));
  m_poll.start();
  Q_EMIT progress(0);
}

void JobRunner::cancel()
{
  if (!m_current)
    return;
  m_current->cancel->store(true);
  ++m_generation; // the worker's result is dropped when it arrives
  m_current.reset();
  m_poll.stop();
  Q_EMIT cancelled();
  Q_EMIT finished();
}

void JobRunner::waitInEventLoop()
{
  if (!isRunning())
    return;
  QEventLoop loop;
  const auto connection = connect(this, &JobRunner::finished, &loop, &QEventLoop::quit);
  loop.exec();
  disconnect(connection);
}

namespace detail
{
void waitWithProgressDialog(QWidget* parent, const QString& label, JobRunner& runner)
{
  if (!runner.isRunning())
    return;
  QProgressDialog dialog(label, JobRunner::tr("Cancel"), 0, 1000, parent);
  dialog.setObjectName(QStringLiteral("jobProgress"));
  dialog.setWindowModality(Qt::ApplicationModal);
  dialog.setMinimumDuration(300);
  dialog.setAutoReset(false);
  dialog.setAutoClose(false);
  dialog.setValue(0);
  QObject::connect(&runner, &JobRunner::progress, &dialog, &QProgressDialog::setValue);
  QObject::connect(&dialog, &QProgressDialog::canceled, &runner, &JobRunner::cancel);
  runner.waitInEventLoop();
}
} // namespace detail

} // namespace rotortwin::workbench
