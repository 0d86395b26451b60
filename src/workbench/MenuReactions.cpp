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
  : ActionReaction(action)
  , m_dock(dock)
  , m_focus(focus)
{
}

void ShowDockReaction::triggered()
{
  m_dock->show();
  m_dock->raise();
  if (m_focus)
    m_focus->setFocus();
}

FloatingDockReaction::FloatingDockReaction(QAction* action,
                                           QMainWindow* window,
                                           QDockWidget* dock,
                                           QSize maxSize,
                                           bool withinWindow)
  : ActionReaction(action)
  , m_window(window)
  , m_dock(dock)
  , m_maxSize(maxSize)
  , m_withinWindow(withinWindow)
{
}

void FloatingDockReaction::triggered()
{
  // Whether it was placed is kept on the dock ("placed"), so it can be placed anew.
  if (m_dock->isHidden() && !m_dock->property("placed").toBool())
  {
    m_dock->setFloating(true);
    const QRect screen =
      m_window->screen() ? m_window->screen()->availableGeometry() : QRect(0, 0, 1280, 800);
    QSize size(std::min(m_maxSize.width(), screen.width() - 40),
               std::min(m_maxSize.height(), screen.height() - 90));
    if (m_withinWindow)
      size = size.boundedTo(QSize(m_window->width() - 40, m_window->height() - 60));
    m_dock->resize(size);
    const QPoint centre = m_withinWindow ? m_window->geometry().center() : screen.center();
    QRect placed(centre - QPoint(size.width() / 2, size.height() / 2), size);
    placed.moveLeft(std::clamp(placed.left(), screen.left(), screen.right() - size.width()));
    placed.moveTop(std::clamp(placed.top(), screen.top() + 30, screen.bottom() - size.height()));
    m_dock->move(placed.topLeft());
    m_dock->setProperty("placed", true);
  }
  m_dock->show();
  m_dock->raise();
}

AboutReaction::AboutReaction(QAction* action, QWidget* parent)
  : ActionReaction(action)
  , m_parent(parent)
{
}

void AboutReaction::triggered()
{
  QMessageBox::about(m_parent,
                     tr("About RotorTwin"),
                     tr("<b>RotorTwin</b> %1<br>Digital-twin workbench for rotor test rigs "
                        "(Bently Nevada RK 4).<br>GPL-3.0-or-later.")
                       .arg(QApplication::applicationVersion()));
}

} // namespace rotortwin::workbench
