#pragma once
/// The Analysis menu's Run analysis (F5), Cancel analysis and Live... actions. (Fault studies
/// and Balancing are FloatingDockReaction, MenuReactions.h.)

#include "workbench/ActionReaction.h"

#include <QCoreApplication>
#include <QObject>

class QAction;
class QWidget;

namespace rotortwin::workbench
{

class ProjectDocument;
class SimulationPanel;

/// Run analysis starts the Simulation panel's chosen analysis; Cancel analysis cancels it and
/// is enabled only while one runs. Escape is not Cancel's shortcut (a window shortcut would take
/// the key from drop-downs, cell editors and line edits): the window passes on the Escape no
/// widget used (MainWindow::keyPressEvent).
class AnalysisRunReaction : public QObject
{
public:
  AnalysisRunReaction(QAction* run, QAction* cancel, SimulationPanel* simulation);
};

/// Live...: the running rig against the twin, in a window of its own (it wants the screen:
/// 1400 x 860 at most, within the screen less 40 x 90 px), made the first time it is asked for
/// as a child window of `window` and shown again later.
class LiveWindowReaction : public ActionReaction
{
  /// The texts keep the main window's translation context (translations/rotortwin_*.ts).
  Q_DECLARE_TR_FUNCTIONS(rotortwin::workbench::MainWindow)

public:
  LiveWindowReaction(QAction* action, QWidget* window, ProjectDocument* document);

private:
  void triggered() override;
  QWidget* m_window;
  ProjectDocument* m_document;
};

} // namespace rotortwin::workbench
