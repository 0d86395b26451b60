#include "workbench/MenuReactions.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMainWindow>
#include <QMessageBox>
#include <QScreen>

#include <algorithm>

namespace rotortwin::workbench
{

ShowDockReaction::ShowDockReaction(QAction* action, QDockWidget* dock, QWidget* focus)
  : QObject(action)
  , m_dock(dock)
  , m_focus(focus)
{
  connect(action, &QAction::triggered, this, &ShowDockReaction::trigger);
}

void ShowDockReaction::trigger()
{
  m_dock->show();
  m_dock->raise();
  if (m_focus)
    m_focus->setFocus();
}

FaultStudiesReaction::FaultStudiesReaction(QAction* action, QMainWindow* window, QDockWidget* dock)
  : QObject(action)
  , m_window(window)
  , m_dock(dock)
{
  connect(action, &QAction::triggered, this, &FaultStudiesReaction::trigger);
}

void FaultStudiesReaction::trigger()
{
  // Whether it was placed is kept on the dock ("placed"), so it can be placed anew.
  if (m_dock->isHidden() && !m_dock->property("placed").toBool())
  {
    m_dock->setFloating(true);
    const QRect screen =
      m_window->screen() ? m_window->screen()->availableGeometry() : QRect(0, 0, 1280, 800);
    const QSize size(std::min({ 1300, m_window->width() - 40, screen.width() - 40 }),
                     std::min({ 760, m_window->height() - 60, screen.height() - 90 }));
    m_dock->resize(size);
    QRect placed(m_window->geometry().center() - QPoint(size.width() / 2, size.height() / 2), size);
    placed.moveLeft(std::clamp(placed.left(), screen.left(), screen.right() - size.width()));
    placed.moveTop(std::clamp(placed.top(), screen.top() + 30, screen.bottom() - size.height()));
    m_dock->move(placed.topLeft());
    m_dock->setProperty("placed", true);
  }
  m_dock->show();
  m_dock->raise();
}

AboutReaction::AboutReaction(QAction* action, QWidget* parent)
  : QObject(action)
{
  connect(action,
          &QAction::triggered,
          this,
          [parent]
          {
            QMessageBox::about(
              parent,
              QCoreApplication::translate("rotortwin::workbench::MainWindow", "About RotorTwin"),
              QCoreApplication::translate(
                "rotortwin::workbench::MainWindow",
                "<b>RotorTwin</b> %1<br>Digital-twin workbench for rotor test rigs "
                "(Bently Nevada RK 4).<br>GPL-3.0-or-later.")
                .arg(QApplication::applicationVersion()));
          });
}

} // namespace rotortwin::workbench
