#pragma once
/// Menu and toolbar actions as small reaction classes (one job each, as ParaView's reactions):
/// each owns what its action does when triggered, so MainWindow::createActions only makes the
/// actions and hands them over.

#include <QObject>

class QAction;
class QDockWidget;
class QMainWindow;
class QWidget;

namespace rotortwin::workbench
{

/// Shows and raises a dock, then gives the keyboard focus to one of its widgets (File > Import
/// log: the path field of the Import panel).
class ShowDockReaction : public QObject
{
public:
  ShowDockReaction(QAction* action, QDockWidget* dock, QWidget* focus);

private:
  void trigger();
  QDockWidget* m_dock;
  QWidget* m_focus;
};

/// Analysis > Fault studies: the studies want the window's width and half its height, more than
/// the docked layout leaves below the views at 1600 x 1000, so the first time they open as their
/// own window centred over the main one, within the screen (a 1280 x 800 screen leaves about
/// 770 px below the title bar); later the dock shows where the user left it.
class FaultStudiesReaction : public QObject
{
public:
  FaultStudiesReaction(QAction* action, QMainWindow* window, QDockWidget* dock);

private:
  void trigger();
  QMainWindow* m_window;
  QDockWidget* m_dock;
};

/// Help > About.
class AboutReaction : public QObject
{
public:
  AboutReaction(QAction* action, QWidget* parent);
};

} // namespace rotortwin::workbench
