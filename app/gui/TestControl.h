#pragma once
/// `rotortwin --test-control`: the window also takes one-line commands on standard input, so
/// that a test can start the real program, make it work, and kill it (tests/gui/KillTest.cpp).
/// Every command does what a menu entry, button or field does when the user uses it (it calls
/// the same slot or sets the same widget); file names stand for what a file dialog returns.
/// Each command is answered by one line on standard output, "ok[ VALUE]" or "error MESSAGE".
///
/// Commands:
///   trigger ACTION          a menu action by object name (actSave, actUndo, actRedo, ...)
///   click BUTTON            a push button by object name
///   set WIDGET VALUE        a spin box, combo box (item data or text) or line edit
///   cell TAB ROW COL TEXT   a cell of the model editor (TAB 0..4: sections ... unbalances)
///   save PATH               File > Save project as, PATH chosen in the dialog
///   export-report PATH      File > Export report, PATH chosen in the dialog
///   autosave                what the autosave timer does
///   answer BUTTON           press a button (by text, e.g. Yes) of the message box shown
///   dump PATH               write the project as it is in memory (for comparing, not a save)
///   get KEY                 started | modified | title | status | running | recovery-folder |
///                           tab (index of the view tab shown) | active-log
///   quit                    close the window

#include <QByteArray>

class QSocketNotifier;

namespace rotortwin::workbench
{
class MainWindow;
}

class TestControl
{
public:
  explicit TestControl(rotortwin::workbench::MainWindow* window);
  ~TestControl();
  /// The start-up sequence (recovery, command-line files) is done.
  void setStarted() { m_started = true; }

private:
  void readInput();
  QByteArray execute(const QByteArray& line);

  rotortwin::workbench::MainWindow* m_window;
  QSocketNotifier* m_notifier;
  QByteArray m_buffer;
  bool m_started = false;
};
