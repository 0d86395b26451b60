#include "workbench/LogReadJob.h"

#include "io/RigLogError.h"

namespace rotortwin::workbench
{

LogReadJob::LogReadJob(LogErrorPlace place, QObject* parent)
  : QObject(parent)
{
  m_runner.setErrorText([place](const std::exception& e) { return logErrorText(e, place); });
  connect(&m_runner, &JobRunner::progress, this, &LogReadJob::progress);
  connect(&m_runner,
          &JobRunner::cancelled,
          this,
          [this]
          {
            LogReadOutcome outcome;
            outcome.cancelled = true;
            Q_EMIT finished(outcome);
          });
}

void LogReadJob::start(Work work)
{
  m_runner.start<std::shared_ptr<const io::RigLog>>(
    [work = std::move(work)](const JobContext& job)
    {
      io::ReadOptions options;
      options.cancel = job.cancelFlag();
      options.progress = [&job](std::uint64_t done, std::uint64_t total)
      {
        if (total > 0)
          job.setProgress(static_cast<double>(done) / static_cast<double>(total));
        return !job.isCancelled();
      };
      try
      {
        return work(options);
      }
      catch (const io::ImportCancelled&)
      {
        throw JobCancelled();
      }
    },
    [this](std::shared_ptr<const io::RigLog> log)
    {
      LogReadOutcome outcome;
      outcome.log = std::move(log);
      Q_EMIT finished(outcome);
    },
    [this](const QString& error)
    {
      LogReadOutcome outcome;
      outcome.error = error;
      Q_EMIT finished(outcome);
    });
}

} // namespace rotortwin::workbench
