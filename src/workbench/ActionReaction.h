#pragma once
/// The base of the menu and tool-bar reactions (as ParaView's pqReaction): a reaction is a child
/// of its action (deleted with it) and does that action's job each time it is triggered, so the
/// window only makes the actions and hands each to its reaction.

#include <QObject>

class QAction;

namespace rotortwin::workbench
{

class ActionReaction : public QObject
{
public:
  explicit ActionReaction(QAction* action);

protected:
  /// What the action does, each time it is triggered.
  virtual void triggered() = 0;
};

} // namespace rotortwin::workbench
