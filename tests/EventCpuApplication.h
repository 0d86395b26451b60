#pragma once
/// A QApplication that measures the GUI thread's own CPU time (CLOCK_THREAD_CPUTIME_ID) of every
/// outermost event it delivers on the GUI thread, and keeps the longest since the last reset
/// with what received it. Issue 9's goal is "no GUI-thread event over 50 ms"; the StallProbe's
/// busy stretch is the CPU time between two of its timer ticks, which adds up every event Qt
/// delivers back to back before a timer is serviced (a finished job's result, the window's
/// repaint, the chart scene's update), so it is an upper bound of the longest event, this is the
/// event itself. A test's main creates this in place of QApplication; the StallProbe then logs
/// the longest event with its own figures. Logged, never asserted (speed goals are benchmarks).

#include <QApplication>
#include <QEvent>
#include <QString>
#include <QThread>

#include <ctime>

namespace rotortwin::test
{

class EventCpuApplication : public QApplication
{
public:
  using QApplication::QApplication;

  bool notify(QObject* receiver, QEvent* event) override
  {
    // Events of other threads (a worker's queued calls) and events nested in another event
    // (sent from inside it) are not counted on their own.
    if (m_depth > 0 || QThread::currentThread() != thread())
      return QApplication::notify(receiver, event);
    const double startMs = threadCpuMs();
    const int type = event->type(); // the event may be deleted by its delivery
    const QString who = QString::fromLatin1(receiver->metaObject()->className());
    ++m_depth;
    const bool handled = QApplication::notify(receiver, event);
    --m_depth;
    const double ms = threadCpuMs() - startMs;
    if (ms > m_longestMs)
    {
      m_longestMs = ms;
      m_longestReceiver = who;
      m_longestType = type;
    }
    return handled;
  }

  void resetLongest()
  {
    m_longestMs = 0.0;
    m_longestReceiver.clear();
    m_longestType = 0;
  }
  /// The most GUI-thread CPU time one event took since resetLongest() [ms].
  double longestEventMs() const { return m_longestMs; }
  QString longestReceiver() const { return m_longestReceiver; }
  int longestEventType() const { return m_longestType; }

private:
  static double threadCpuMs()
  {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  }

  int m_depth = 0;
  double m_longestMs = 0.0;
  QString m_longestReceiver;
  int m_longestType = 0;
};

} // namespace rotortwin::test
