#pragma once
/// The Faults window's one job at a time: a progress bar, Cancel and a status line under the
/// pages, over the workbench's JobRunner (cancel token, progress, error text). A page starts
/// its study with start(): the work runs on a worker with a JobContext, and on the GUI thread
/// afterwards `done` gets the typed result, or `failed` the error text. Cancel sets the token;
/// the strip stays busy ("Cancelling ...") until the worker has really returned, then says
/// "Cancelled" and the page's previous result is untouched (a cancelled job delivers nothing).
/// The status of a finished job gives its wall and worker CPU time.

#include "workbench/JobRunner.h"

#include <QWidget>

#include <ctime>
#include <exception>
#include <functional>

class QLabel;
class QProgressBar;
class QPushButton;

namespace rotortwin::workbench
{

class FaultsJobStrip : public QWidget
{
  Q_OBJECT

public:
  explicit FaultsJobStrip(QWidget* parent = nullptr);

  /// Texts of one job: what it is ("load-case study"), what Cancel says while the worker winds
  /// down, and what the status says once it has (empty: the strip's own wording).
  struct JobTexts
  {
    QString what;
    QString cancelling;
    std::function<QString()> cancelled;
  };

  /// Start `work` unless a job (or a cancelled job's worker) is still running; false then.
  template<class Result>
  bool start(int page,
             JobTexts texts,
             std::function<Result(const JobContext&)> work,
             std::function<void(Result)> done,
             std::function<void(const QString&)> failed)
  {
    if (isRunning())
      return false;
    begin(page, std::move(texts));
    m_runner.start<Timed<Result>>(
      [work = std::move(work)](const JobContext& context)
      {
        const double wall0 = nowMs(CLOCK_MONOTONIC);
        const double cpu0 = nowMs(CLOCK_THREAD_CPUTIME_ID);
        Timed<Result> out{ work(context), 0.0, 0.0 };
        out.elapsedMs = nowMs(CLOCK_MONOTONIC) - wall0;
        out.cpuMs = nowMs(CLOCK_THREAD_CPUTIME_ID) - cpu0;
        return out;
      },
      [this, done = std::move(done), failed](Timed<Result> r)
      {
        succeeded(r.elapsedMs, r.cpuMs);
        try
        {
          if (done)
            done(std::move(r.value));
        }
        catch (const std::exception& e)
        {
          if (failed)
            failed(QString::fromUtf8(e.what()));
        }
        end();
      },
      [this, failed = std::move(failed)](const QString& error)
      {
        showFailed();
        if (failed)
          failed(error);
        end();
      });
    return true;
  }

  /// A job runs, or a cancelled one's worker has not returned yet.
  bool isRunning() const { return m_page >= 0; }
  /// The page whose job runs (-1: none).
  int runningPage() const { return m_page; }
  /// True from Cancel until the cancelled job's worker has returned.
  bool isCancelling() const { return m_cancelling; }
  QString statusText() const;
  QProgressBar* progressBar() const { return m_progress; }
  /// A running job's own report (e.g. the optimiser's iteration): the bar's value and text and
  /// the status line; ignored once Cancel was clicked.
  void report(int perMille, const QString& barText, const QString& status);

public Q_SLOTS:
  void cancel();

Q_SIGNALS:
  void runningChanged(bool running);
  /// The job of `page` ended (done, failed, or cancelled and its worker returned).
  void finished(int page);
  /// The running job's progress (0..1000), every 50 ms.
  void progress(int perMille);

private:
  template<class Result>
  struct Timed
  {
    Result value;
    double elapsedMs;
    double cpuMs;
  };
  static double nowMs(clockid_t clock)
  {
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
  }

  void begin(int page, JobTexts texts);
  void succeeded(double elapsedMs, double cpuMs);
  void showFailed();
  void end();
  void workerReturned();

  JobRunner m_runner;
  QProgressBar* m_progress;
  QPushButton* m_cancel;
  QLabel* m_status;
  int m_page = -1;
  bool m_cancelling = false;
  JobTexts m_texts;
};

} // namespace rotortwin::workbench
