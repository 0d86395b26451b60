#pragma once
/// The Edit menu: Undo and Redo of the project's model edits, and Settings... with applying the
/// settings to the running window.

#include <QCoreApplication>
#include <QObject>

#include <functional>

class QAction;
class QMainWindow;
class QTranslator;
class QUndoStack;

namespace rotortwin::workbench
{

class ProjectDocument;

/// Edit > Undo and Redo: the undo stack's own actions (their texts name the edit, they are
/// enabled while there is one), with the project's icons and keys: Ctrl+Z; Ctrl+Y and
/// Ctrl+Shift+Z for redo on every platform (QKeySequence::Redo is only Ctrl+Shift+Z on X11).
struct UndoRedoActions
{
  UndoRedoActions(QUndoStack* stack, QObject* parent);
  QAction* undo;
  QAction* redo;
};

/// Edit > Settings...: the settings dialog, and applying what is stored to the running window:
/// its language (into the window's translator, so every widget gets a LanguageChange), the autosave
/// interval, and this process's recovery set (claimed and locked for the life of the process,
/// so another instance never writes, offers or removes it).
class SettingsReaction : public QObject
{
public:
  /// Applies the stored settings at once (before the window's widgets are made, so they are
  /// made in the chosen language).
  /// `translator` is the window's (it outlives the window's widgets).
  SettingsReaction(QMainWindow* window, ProjectDocument* document, QTranslator* translator);
  /// `action` opens the dialog; `applied` runs after accepted settings were applied (the window
  /// retranslates and redraws what is shown in the display unit).
  void setAction(QAction* action, std::function<void()> applied);

private:
  void apply();
  void trigger();
  QMainWindow* m_window;
  ProjectDocument* m_document;
  QTranslator* m_translator;
  std::function<void()> m_applied;
};

} // namespace rotortwin::workbench
