#pragma once
/// An event-loop stall probe for the GUI tests: a timer that fires every few milliseconds while
/// a scenario runs and records the longest gap between two of its ticks, i.e. the longest time
/// the GUI thread did not get back to its event loop (a frozen window for a person). The gap is
/// logged per scenario with qInfo, never asserted as a time (speed goals live in
/// rotortwin-bench); issue 9's goal is no gap over 50 ms.
///
/// A gap includes whatever the test itself does synchronously between event-loop turns (a grab,
/// a wait on a worker), so the figure is an upper bound of what the window makes a person wait.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <algorithm>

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
    m_ticks = 0;
    m_clock.start();
    m_lastNs = 0;
    m_timer.start();
  }

  /// End the scenario, log its longest gap (the gap still open counts too) and return it.
  double stop(const QString& scenario)
  {
    tick();
    m_timer.stop();
    qInfo("stall probe: %s: longest event-loop gap %.1f ms (%lld ticks in %.0f ms)",
          qPrintable(scenario),
          m_longestGapMs,
          static_cast<long long>(m_ticks),
          m_clock.nsecsElapsed() * 1e-6);
    return m_longestGapMs;
  }

  double longestGapMs() const { return m_longestGapMs; }

private:
  void tick()
  {
    const qint64 now = m_clock.nsecsElapsed();
    m_longestGapMs = std::max(m_longestGapMs, (now - m_lastNs) * 1e-6);
    m_lastNs = now;
    ++m_ticks;
  }

  QTimer m_timer;
  QElapsedTimer m_clock;
  qint64 m_lastNs = 0;
  qint64 m_ticks = 0;
  double m_longestGapMs = 0.0;
};

} // namespace rotortwin::test
