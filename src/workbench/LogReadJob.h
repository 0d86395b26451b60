#pragma once
/// Reading (and mapping) a rig log on a worker thread, for the Import panel and the main window:
/// the io reader streams the file and reports bytes read, the job shows that figure as progress,
/// Cancel sets the reader's cancel flag. The result (a log or the error text in the user's words)
/// arrives on the GUI thread through finished(); a job that was cancelled or superseded by a
/// newer start() reports nothing, so a stale result never reaches the project. Runs on the
/// workbench's JobRunner.

#include "io/RigLog.h"
#include "io/RigLogReader.h"
#include "workbench/JobRunner.h"
#include "workbench/LogLoader.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>

namespace rotortwin::workbench
{

/// What a read job produced: the log, or the error text to show (never both).
struct LogReadOutcome
{
  std::shared_ptr<const io::RigLog> log;
  QString error;
  bool cancelled = false;
};

class LogReadJob : public QObject
{
  Q_OBJECT

public:
  /// Work done on the worker with the reader's options (progress and cancel filled in); it
  /// returns the log or throws (io::RigLogError, std::exception).
  using Work = std::function<std::shared_ptr<const io::RigLog>(const io::ReadOptions& options)>;

  explicit LogReadJob(LogErrorPlace place, QObject* parent = nullptr);

  /// Start `work` on a worker; a job still running is cancelled and its result dropped.
  void start(Work work);
  /// Cancel the running job: finished() is emitted with cancelled set, and the worker stops at
  /// the reader's next progress check.
  void cancel() { m_runner.cancel(); }
  bool isRunning() const { return m_runner.isRunning(); }
  /// Block in a local event loop (the GUI keeps painting and handling input) until the job
  /// started last has finished; returns at once when none is running.
  void waitInEventLoop() { m_runner.waitInEventLoop(); }

Q_SIGNALS:
  /// Fraction of the file read, 0..1000, every 50 ms while a job runs.
  void progress(int perMille);
  void finished(const rotortwin::workbench::LogReadOutcome& outcome);

private:
  JobRunner m_runner;
};

} // namespace rotortwin::workbench
