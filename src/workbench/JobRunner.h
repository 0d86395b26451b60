#pragma once
/// One way to run long work off the GUI thread: a JobRunner starts a function on a worker with a
/// JobContext (a cancel token it polls, a progress fraction it sets), and delivers the typed
/// result, or the error text, on the GUI thread through the callbacks given to start(). A job
/// that was cancelled, or superseded by a newer start() on the same runner, delivers nothing:
/// a stale result never reaches the project.
///
/// runWithProgressDialog() is the blocking form for what the user waits for anyway (opening a
/// model or project, saving): a modal progress dialog with Cancel, shown when the work takes
/// longer than a moment, while a local event loop keeps the window painting.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

class QWidget;

namespace rotortwin::workbench
{

/// Thrown by work that stops because its cancel token was set (JobContext::throwIfCancelled).
class JobCancelled : public std::runtime_error
{
public:
  JobCancelled()
    : std::runtime_error("cancelled")
  {
  }
};

/// What the work sees of its job: the cancel token and the progress fraction.
class JobContext
{
public:
  JobContext(std::shared_ptr<std::atomic<bool>> cancel, std::shared_ptr<std::atomic<int>> perMille)
    : m_cancel(std::move(cancel))
    , m_perMille(std::move(perMille))
  {
  }
  bool isCancelled() const { return m_cancel->load(); }
  void throwIfCancelled() const
  {
    if (isCancelled())
      throw JobCancelled();
  }
  /// Fraction done, clamped to [0, 1].
  void setProgress(double fraction) const
  {
    m_perMille->store(static_cast<int>(1000.0 * std::clamp(fraction, 0.0, 1.0)));
  }
  /// The token itself, for library code that takes an atomic flag (io::ReadOptions::cancel).
  const std::atomic<bool>* cancelFlag() const { return m_cancel.get(); }

private:
  std::shared_ptr<std::atomic<bool>> m_cancel;
  std::shared_ptr<std::atomic<int>> m_perMille;
};

class JobRunner : public QObject
{
  Q_OBJECT

public:
  /// Turns an exception of the work into the text the user reads (default: what()).
  using ErrorText = std::function<QString(const std::exception&)>;

  explicit JobRunner(QObject* parent = nullptr);
  /// Cancels the running job; its result goes nowhere.
  ~JobRunner() override;

  void setErrorText(ErrorText errorText) { m_errorText = std::move(errorText); }

  /// Start `work` on a worker (a job still running is cancelled and dropped). On the GUI thread
  /// afterwards: `done` with its result, or `failed` with the error text. Cancelled: neither,
  /// cancelled() is emitted.
  template<class Result>
  void start(std::function<Result(const JobContext&)> work,
             std::function<void(Result)> done,
             std::function<void(const QString&)> failed = {})
  {
    startErased(
      [work = std::move(work),
       done = std::move(done),
       failed = std::move(failed),
       errorText = m_errorText](const JobContext& context) -> std::function<void()>
      {
        try
        {
          auto result = std::make_shared<Result>(work(context));
          return [done, result]() mutable
          {
            if (done)
              done(std::move(*result));
          };
        }
        catch (const JobCancelled&)
        {
          return {};
        }
        catch (const std::exception& e)
        {
          const QString text = errorText ? errorText(e) : QString::fromUtf8(e.what());
          return [failed, text]
          {
            if (failed)
              failed(text);
          };
        }
      });
  }

  /// Set the running job's cancel token and report at once (cancelled()); the worker stops at
  /// its next check and its result is dropped.
  void cancel();
  bool isRunning() const { return static_cast<bool>(m_current); }
  /// Workers of this runner that have not returned yet: a cancelled or superseded job's worker
  /// runs on until its next check of the token, after isRunning() has turned false.
  int activeWorkers() const { return m_activeWorkers; }
  /// Block in a local event loop (the window keeps painting and taking input) until no job
  /// runs; returns at once when none does.
  void waitInEventLoop();

Q_SIGNALS:
  /// Fraction done, 0..1000, every 50 ms while a job runs.
  void progress(int perMille);
  /// The job ended: its callback (done or failed) has run, or it was cancelled.
  void finished();
  void cancelled();
  /// A worker of this runner returned (its result delivered, dropped or cancelled); see
  /// activeWorkers().
  void workerEnded();

private:
  struct Running
  {
    std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
    std::shared_ptr<std::atomic<int>> perMille = std::make_shared<std::atomic<int>>(0);
  };
  void startErased(std::function<std::function<void()>(const JobContext&)> work);

  ErrorText m_errorText;
  std::shared_ptr<Running> m_current;
  QTimer m_poll;
  quint64 m_generation = 0;
  int m_activeWorkers = 0;
};

/// How a job run with runWithProgressDialog ended.
template<class Result>
struct DialogJobOutcome
{
  std::optional<Result> value;
  QString error;
  bool cancelled = false;
};

namespace detail
{
/// Shows `label` in a modal progress dialog over `parent` (after 300 ms) with Cancel wired to
/// `runner`, and waits in an event loop until the runner's job ends.
void waitWithProgressDialog(QWidget* parent, const QString& label, JobRunner& runner);
} // namespace detail

/// Run `work` on a worker while a modal progress dialog with Cancel keeps the user informed;
/// returns when it ended (value, error text, or cancelled).
template<class Result>
DialogJobOutcome<Result> runWithProgressDialog(QWidget* parent,
                                               const QString& label,
                                               std::function<Result(const JobContext&)> work,
                                               JobRunner::ErrorText errorText = {})
{
  DialogJobOutcome<Result> outcome;
  JobRunner runner;
  if (errorText)
    runner.setErrorText(std::move(errorText));
  QObject::connect(&runner, &JobRunner::cancelled, [&outcome] { outcome.cancelled = true; });
  runner.start<Result>(
    std::move(work),
    [&outcome](Result r) { outcome.value = std::move(r); },
    [&outcome](const QString& e) { outcome.error = e; });
  detail::waitWithProgressDialog(parent, label, runner);
  return outcome;
}

} // namespace rotortwin::workbench
