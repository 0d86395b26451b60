#pragma once
/// What the GUI tests do to the real main window as a user does it, in one place: wait until the
/// window has settled after an edit or import, save a screenshot for a person to look at, find a
/// panel's dock, type into fields, pick drop-down entries, click view tabs and drag sliders with
/// the mouse. Every wait takes its timeout as an argument (the tests choose it for what they
/// start); none asserts a time.
///
/// Screenshots are saved only when ROTORTWIN_SCREENSHOT_DIR names a folder.

#include "workbench/ImportPanel.h"
#include "workbench/LiveTuner.h"
#include "workbench/MainWindow.h"

#include <QAbstractSlider>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionButton>
#include <QStyleOptionSlider>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

namespace rotortwin::test
{

/// How long a test waits for the window system (a window exposed or made active, a resize
/// applied) [ms]. QtTest's default of 5 s is short for a 2-core machine at load 10, where the
/// X server and the test each get a fraction of a core; the waits return as soon as the
/// condition holds, so a long timeout costs nothing when all is well.
constexpr int kWindowWaitMs = 60000;

/// How long a test waits for the views to take work done on a worker (a log's measured views,
/// a view shown after its tab is clicked) [ms]; QtTest's default of 5 s is too short under load.
constexpr int kViewWaitMs = 120000;

/// The child of `root` with this objectName (a test finds widgets as a person's script would,
/// by name); the test stops with the name when there is none.
template<class Widget>
Widget* childNamed(const QObject* root, const QString& name)
{
  Widget* w = root ? root->findChild<Widget*>(name) : nullptr;
  if (!w)
    qFatal("no %s named '%s'", Widget::staticMetaObject.className(), qPrintable(name));
  return w;
}

/// The Faults window's tabs (objectName "faultsPages").
inline QTabWidget* faultsPages(const QWidget* faultsPanel)
{
  return childNamed<QTabWidget>(faultsPanel, QStringLiteral("faultsPages"));
}

/// The message a Faults page shows in place (its "pageMessage" line); empty when none.
inline QString faultsPageMessage(const QWidget* faultsPanel, int page)
{
  QWidget* w = faultsPages(faultsPanel)->widget(page);
  return childNamed<QLabel>(w, QStringLiteral("pageMessage"))->text();
}

/// Waits until the window has settled: the active log's measured views computed (on a worker),
/// the live model's response computed (on the tuner's worker) and shown, with an answer (speeds)
/// or an error. False when that did not happen within timeoutMs.
inline bool waitLive(workbench::MainWindow& w, int timeoutMs)
{
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < timeoutMs)
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (!w.measuredViewsPending() && !w.liveTuner()->isBusy() &&
        (!w.liveResult().speedsRpm.empty() || !w.liveResult().error.empty()))
      return true;
  }
  return false;
}

/// Saves `widget` as ROTORTWIN_SCREENSHOT_DIR/name.png after letting pending paints run for
/// settleMs (nothing when the variable is not set).
inline void screenshot(const QString& name, QWidget* widget, int settleMs = 200)
{
  const QString dir = qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR");
  if (dir.isEmpty() || !widget)
    return;
  QCoreApplication::processEvents();
  QTest::qWait(settleMs);
  widget->grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

/// The dock that holds `panel` (directly or inside a scroll area), or nullptr.
inline QDockWidget* dockOf(QMainWindow& window, QWidget* panel)
{
  for (auto* d : window.findChildren<QDockWidget*>())
    if (d->widget() == panel)
      return d;
  for (auto* d : window.findChildren<QDockWidget*>())
    if (d->isAncestorOf(panel))
      return d;
  return nullptr;
}

/// What a dock looks like now, for a failure message: hidden or shown, floating, its area, and
/// for a dock in a tab group the group's titles with the current one marked.
inline QString dockState(QMainWindow& window, QDockWidget* dock)
{
  QString s = QStringLiteral("main window %6; dock \"%1\": %2, %3, area %4, widget %5")
                .arg(dock->windowTitle(),
                     dock->isHidden() ? QStringLiteral("hidden") : QStringLiteral("not hidden"),
                     dock->isFloating() ? QStringLiteral("floating") : QStringLiteral("docked"))
                .arg(int(window.dockWidgetArea(dock)))
                .arg(dock->widget() && dock->widget()->isVisible() ? QStringLiteral("visible")
                                                                   : QStringLiteral("not visible"))
                .arg(window.isVisible() ? QStringLiteral("shown") : QStringLiteral("closed"));
  for (QTabBar* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == dock->windowTitle())
      {
        QStringList titles;
        for (int j = 0; j < bar->count(); ++j)
          titles << (j == bar->currentIndex() ? QStringLiteral("[%1]") : QStringLiteral("%1"))
                      .arg(bar->tabText(j));
        s += QStringLiteral("; tab group: ") + titles.join(QStringLiteral(", "));
      }
  return s;
}

/// Brings a docked panel to the front as a user does: shows a closed dock (as its View menu
/// entry does) and clicks its tab when it shares a tab group, then waits until its panel is
/// visible. Empty when it is; else what the dock looked like (QWidget::raise() alone does not
/// switch the tab when the dock is already its window's last child).
inline QString showDock(QMainWindow& window, QDockWidget* dock)
{
  if (dock->isHidden())
    dock->show();
  for (QTabBar* bar : window.findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
  {
    if (!bar->isVisible())
      continue;
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == dock->windowTitle() && bar->currentIndex() != i)
        QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
  }
  QElapsedTimer t;
  t.start();
  while (!(dock->widget() && dock->widget()->isVisible()) && t.elapsed() < kWindowWaitMs)
    QTest::qWait(20);
  return dock->widget() && dock->widget()->isVisible() ? QString() : dockState(window, dock);
}

/// Types a path into the Import panel's file field and presses Return, as a user does (the
/// panel starts reading the file on its worker; this does not wait).
inline void typePath(workbench::ImportPanel* panel, const QString& path)
{
  panel->pathEdit()->setFocus();
  panel->pathEdit()->selectAll();
  QTest::keyClick(panel->pathEdit(), Qt::Key_Backspace);
  QTest::keyClicks(panel->pathEdit(), path);
  QTest::keyClick(panel->pathEdit(), Qt::Key_Return);
}

/// Waits until the Import panel's worker is done (a preview or an import); false on timeout.
inline bool waitImportIdle(workbench::ImportPanel* panel, int timeoutMs)
{
  QElapsedTimer t;
  t.start();
  while (panel->isBusy() && t.elapsed() < timeoutMs)
    QTest::qWait(20);
  return !panel->isBusy();
}

inline int decimalsOf(QDoubleSpinBox* b)
{
  return b->decimals();
}
inline int decimalsOf(QSpinBox*)
{
  return 0;
}

/// Types a value into a spin box as a user would (select all, type in the box's locale,
/// Return) and checks that the box took it.
template<class Spin>
void typeInto(Spin* box, double value)
{
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, box->locale().toString(value, 'f', decimalsOf(box)));
  QTest::keyClick(box, Qt::Key_Return);
  QCOMPARE(static_cast<double>(box->value()), value);
}

/// Clicks a check box where a user does, on its indicator (a check box in a form row is as wide
/// as the row, and a click at its centre, beyond its text, does not toggle it).
inline void clickCheckBox(QCheckBox* box)
{
  QStyleOptionButton option;
  option.initFrom(box);
  const QRect indicator = box->style()->subElementRect(QStyle::SE_CheckBoxIndicator, &option, box);
  QTest::mouseClick(box, Qt::LeftButton, {}, indicator.center());
}

/// Picks a combo box entry by its text with the keyboard (Home, then Down), as a user would.
inline bool chooseByKeys(QComboBox* combo, const QString& text)
{
  combo->setFocus();
  QTest::keyClick(combo, Qt::Key_Home);
  for (int i = 0; i < combo->count() && combo->currentText() != text; ++i)
    QTest::keyClick(combo, Qt::Key_Down);
  return combo->currentText() == text;
}

/// Clicks a tab of a tab widget with the mouse.
inline void clickTab(QTabWidget* tabs, int index)
{
  QTabBar* bar = tabs->tabBar();
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(index).center());
  QCoreApplication::processEvents();
}

/// The centre of a slider's handle, in the slider's coordinates.
inline QPoint sliderHandleCentre(QSlider* slider)
{
  QStyleOptionSlider opt;
  opt.initFrom(slider);
  opt.orientation = slider->orientation();
  opt.minimum = slider->minimum();
  opt.maximum = slider->maximum();
  opt.sliderPosition = slider->sliderPosition();
  opt.sliderValue = slider->value();
  opt.upsideDown = slider->invertedAppearance();
  opt.subControls = QStyle::SC_SliderHandle;
  return slider->style()
    ->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, slider)
    .center();
}

/// Drags a horizontal slider's handle by dxPx pixels with the mouse in `steps` moves, letting
/// the event loop run stepMs between moves (a person's drag), and releases it.
inline void dragSlider(QSlider* slider, int dxPx, int steps, int stepMs)
{
  const QPoint from = sliderHandleCentre(slider);
  QTest::mousePress(slider, Qt::LeftButton, {}, from);
  for (int i = 1; i <= steps; ++i)
  {
    QTest::mouseMove(slider, from + QPoint(dxPx * i / steps, 0));
    QTest::qWait(stepMs);
  }
  QTest::mouseRelease(slider, Qt::LeftButton, {}, from + QPoint(dxPx, 0));
}

} // namespace rotortwin::test
