#include "workbench/AnalysisReactions.h"

#include "workbench/LivePanel.h"
#include "workbench/SimulationPanel.h"

#include <QAction>
#include <QScreen>

#include <algorithm>

namespace rotortwin::workbench
{

AnalysisRunReaction::AnalysisRunReaction(QAction* run, QAction* cancel, SimulationPanel* simulation)
  : QObject(run)
{
  connect(run, &QAction::triggered, simulation, &SimulationPanel::run);
  connect(cancel, &QAction::triggered, simulation, &SimulationPanel::cancel);
  cancel->setEnabled(false);
  connect(simulation, &SimulationPanel::runningChanged, cancel, &QAction::setEnabled);
}

LiveWindowReaction::LiveWindowReaction(QAction* action, QWidget* window, ProjectDocument* document)
  : ActionReaction(action)
  , m_window(window)
  , m_document(document)
{
}

void LiveWindowReaction::triggered()
{
  auto* live = m_window->findChild<LivePanel*>();
  if (!live)
  {
    live = new LivePanel(m_document, m_window);
    live->setWindowFlag(Qt::Window);
    live->setWindowTitle(tr("Live"));
    const QRect screen =
      m_window->screen() ? m_window->screen()->availableGeometry() : QRect(0, 0, 1280, 800);
    live->resize(std::min(1400, screen.width() - 40), std::min(860, screen.height() - 90));
  }
  live->show();
  live->raise();
  live->activateWindow();
}

} // namespace rotortwin::workbench
