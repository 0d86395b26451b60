#pragma once
/// An event-loop stall probe for the GUI tests: a timer that fires every few milliseconds while
/// a scenario runs and records the longest gap between two of its ticks, i.e. the longest time
/// the GUI thread did not get back to its event loop (a frozen window for a person). The gap is
/// logged per scenario with qInfo, never asserted as a time (speed goals live in
/// rotortwin-bench); issue 9's goal is no gap over 50 ms.
///
/// A gap includes whatever the test itself does synchronously between event-loop turns (a grab,
/// a wait on a worker), so the figure is an upper bound of what the window makes a person wait.
///
/// On a loaded machine a gap also includes the time the GUI thread waited for a core while it
/// was ready to run. The probe therefore also records the GUI thread's own CPU time between two
/// ticks (CLOCK_THREAD_CPUTIME_ID): the longest such busy stretch is the work of the events
/// delivered between two ticks, whatever the load ("busy" in the log line); with an
/// EventCpuApplication as the test's application it also logs the longest single event.

#include "EventCpuApplication.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <algorithm>
#include <ctime>

namespace rotortwin::test
{

class StallProbe : public QObject
{
public:
  explicit StallProbe(int intervalMs = 5)
  {
    m_timer.setInterval(intervalMs);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, [this] { tick(); });
  }

  /// Start a scenario: forget the previous one.
  void start()
  {
    m_longestGapMs = 0.0;
    m_longestBusyMs = 0.0;
    m_ticks = 0;
    m_clock.start();
    m_lastNs = 0;
    m_lastCpuNs = threadCpuNs();
    if (auto* app = dynamic_cast<EventCpuApplication*>(QCoreApplication::instance()))
      app->resetLongest();
    m_timer.start();
  }

  /// End the scenario, log its longest gap (the gap still open counts too) and return it.
  double stop(const QString& scenario)
  {
    tick();
    m_timer.stop();
    qInfo("stall probe: %s: longest event-loop gap %.1f ms, longest GUI-thread busy stretch %.1f "
          "ms (%lld ticks in %.0f ms)",
          qPrintable(scenario),
          m_longestGapMs,
          m_longestBusyMs,
          static_cast<long long>(m_ticks),
          m_clock.nsecsElapsed() * 1e-6);
    if (auto* app = dynamic_cast<EventCpuApplication*>(QCoreApplication::instance()))
      qInfo("stall probe: %s: longest single GUI-thread event %.1f ms of its CPU (%s, event "
            "type %d)",
            qPrintable(scenario),
            app->longestEventMs(),
            qPrintable(app->longestReceiver()),
            app->longestEventType());
    return m_longestGapMs;
  }

  double longestGapMs() const { return m_longestGapMs; }
  /// The most CPU time the GUI thread spent between two ticks [ms].
  double longestBusyMs() const { return m_longestBusyMs; }

private:
  void tick()
  {
    const qint64 now = m_clock.nsecsElapsed();
    m_longestGapMs = std::max(m_longestGapMs, (now - m_lastNs) * 1e-6);
    m_lastNs = now;
    const qint64 cpu = threadCpuNs();
    m_longestBusyMs = std::max(m_longestBusyMs, (cpu - m_lastCpuNs) * 1e-6);
    m_lastCpuNs = cpu;
    ++m_ticks;
  }

  static qint64 threadCpuNs()
  {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<qint64>(t.tv_sec) * 1000000000 + t.tv_nsec;
  }

  QTimer m_timer;
  QElapsedTimer m_clock;
  qint64 m_lastNs = 0;
  qint64 m_ticks = 0;
  qint64 m_lastCpuNs = 0;
  double m_longestGapMs = 0.0;
  double m_longestBusyMs = 0.0;
};

} // namespace rotortwin::test
