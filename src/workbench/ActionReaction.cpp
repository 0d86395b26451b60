#include "workbench/ActionReaction.h"

#include <QAction>

namespace rotortwin::workbench
{

ActionReaction::ActionReaction(QAction* action)
  : QObject(action)
{
  connect(action, &QAction::triggered, this, [this] { triggered(); });
}

} // namespace rotortwin::workbench
