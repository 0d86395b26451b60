#pragma once
/// Menu and toolbar actions as small reaction classes (one job each, as ParaView's reactions):
/// each owns what its action does when triggered, so MainWindow::createActions only makes the
/// actions and hands them over.

#include "workbench/ActionReaction.h"

#include <QCoreApplication>
#include <QObject>
#include <QSize>

class QAction;
class QDockWidget;
class QMainWindow;
class QWidget;

namespace rotortwin::workbench
{

/// Shows and raises a dock, then gives the keyboard focus to one of its widgets (File > Import
/// log: the path field of the Import panel).
class ShowDockReaction : public ActionReaction
{
public:
  ShowDockReaction(QAction* action, QDockWidget* dock, QWidget* focus);

private:
  void triggered() override;
  QDockWidget* m_dock;
  QWidget* m_focus;
};

/// A dock that wants more room than the docked layout leaves: the first time it is asked for,
/// it opens as its own window of at most `maxSize`, within the screen (less 40 px across and
/// 90 px down for the title bar and panel), centred over the main window (`withinWindow`, also
/// no larger than the window less 40 x 60 px) or over the screen; later the dock shows where
/// the user left it.
/// Analysis > Fault studies: the studies want the window's width and half its height, more than
/// the docked layout leaves below the views at 1600 x 1000 (1300 x 760 over the window; a
/// 1280 x 800 screen leaves about 770 px below the title bar). Analysis > Balancing: 1250 x 900
/// over the screen.
class FloatingDockReaction : public ActionReaction
{
public:
  FloatingDockReaction(QAction* action,
                       QMainWindow* window,
                       QDockWidget* dock,
                       QSize maxSize,
                       bool withinWindow);

private:
  void triggered() override;
  QMainWindow* m_window;
  QDockWidget* m_dock;
  QSize m_maxSize;
  bool m_withinWindow;
};

/// Help > About.
class AboutReaction : public ActionReaction
{
  /// The texts keep the main window's translation context (translations/rotortwin_*.ts).
  Q_DECLARE_TR_FUNCTIONS(rotortwin::workbench::MainWindow)

public:
  AboutReaction(QAction* action, QWidget* parent);

private:
  void triggered() override;
  QWidget* m_parent;
};

} // namespace rotortwin::workbench
