#pragma once
/// The View menu's Show <view> actions (Alt+1 ... Alt+9): each brings one view tab to the front
/// (ViewUpdateQueue then brings its page up to date). The menu's dock entries are the docks' own
/// toggle actions.

class QMenu;
class QObject;
class QTabWidget;

namespace rotortwin::workbench
{

/// Adds to `menu` one action per tab of `tabs`, in tab order, named actView<index> (their texts
/// come from the window's retranslate), each a child of `parent`.
void addShowViewTabActions(QMenu* menu, QTabWidget* tabs, QObject* parent);

} // namespace rotortwin::workbench
