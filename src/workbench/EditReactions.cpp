#include "workbench/EditReactions.h"

#include "workbench/AppSettings.h"
#include "workbench/ProjectDocument.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/SettingsDialog.h"

#include <QAction>
#include <QMainWindow>
#include <QUndoStack>

namespace rotortwin::workbench
{

UndoRedoActions::UndoRedoActions(QUndoStack* stack, QObject* parent)
  : undo(stack->createUndoAction(parent))
  , redo(stack->createRedoAction(parent))
{
  undo->setIcon(QIcon(QStringLiteral(":/icons/undo.svg")));
  undo->setShortcut(QKeySequence::Undo);
  undo->setObjectName(QStringLiteral("actUndo"));
  redo->setIcon(QIcon(QStringLiteral(":/icons/redo.svg")));
  redo->setShortcuts(
    { QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z) });
  redo->setObjectName(QStringLiteral("actRedo"));
}

SettingsReaction::SettingsReaction(QMainWindow* window,
                                   ProjectDocument* document,
                                   QTranslator* translator)
  : QObject(window)
  , m_window(window)
  , m_document(document)
  , m_translator(translator)
{
  apply();
}

void SettingsReaction::setAction(QAction* action, std::function<void()> applied)
{
  m_applied = std::move(applied);
  connect(action, &QAction::triggered, this, &SettingsReaction::trigger);
}

void SettingsReaction::apply()
{
  AppSettings::installTranslator(m_translator, AppSettings::language());
  if (QString error; !RecoveryFiles::claimOwnSet(&error))
    qWarning("%s", qPrintable(error));
  m_document->setAutosaveIntervalMs(AppSettings::autosaveSeconds() * 1000);
}

void SettingsReaction::trigger()
{
  SettingsDialog dialog(m_window);
  if (dialog.exec() != QDialog::Accepted)
    return;
  apply();
  if (m_applied)
    m_applied();
}

} // namespace rotortwin::workbench
