#pragma once
/// Delivers new data to the central views without one long GUI-thread event. The view on screen
/// (the current tab, or any widget that is not a tab) gets its data at once; a view on a hidden
/// tab keeps only the latest update posted for it, applied when its tab is shown or, once the
/// updates have paused for kHiddenDelayMs, one view per event-loop turn. A slider drag thus
/// redraws what the user sees at the rate of the drag, and the hidden views follow when it stops.
///
/// Whoever reads a view (tests, the report, chart export) calls flush() first, so nobody ever
/// sees a view older than the data posted for it.

#include <QObject>
#include <QTimer>

#include <functional>
#include <vector>

class QTabWidget;
class QWidget;

namespace rotortwin::workbench
{

class ViewUpdateQueue : public QObject
{
  Q_OBJECT

public:
  /// Hidden views are brought up to date this long after the last update posted.
  static constexpr int kHiddenDelayMs = 300;

  explicit ViewUpdateQueue(QTabWidget* tabs, QObject* parent = nullptr);

  /// Apply `update` to `view` now if it is on screen, else keep it (replacing the one pending).
  void post(QWidget* view, std::function<void()> update);
  /// Apply what is pending for one view (nullptr: for all views) now.
  void flush(QWidget* view = nullptr);
  bool isPending(QWidget* view = nullptr) const;

private:
  struct Pending
  {
    QWidget* view = nullptr;
    std::function<void()> update;
  };
  bool isOnScreen(QWidget* view) const;
  void applyNext();

  QTabWidget* m_tabs;
  std::vector<Pending> m_pending;
  QTimer m_idle;
};

} // namespace rotortwin::workbench
