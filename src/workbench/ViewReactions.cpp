#include "workbench/ViewReactions.h"

#include <QAction>
#include <QMenu>
#include <QTabWidget>

namespace rotortwin::workbench
{

void addShowViewTabActions(QMenu* menu, QTabWidget* tabs, QObject* parent)
{
  for (int i = 0; i < tabs->count(); ++i)
  {
    auto* a = new QAction(parent);
    a->setObjectName(QStringLiteral("actView%1").arg(i));
    a->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + i)));
    QObject::connect(a, &QAction::triggered, tabs, [tabs, i] { tabs->setCurrentIndex(i); });
    menu->addAction(a);
  }
}

} // namespace rotortwin::workbench
